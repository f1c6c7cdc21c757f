// Runs the bad-input corpus (corpus.txt, written by CMakeLists.txt) in one process: each case calls
// hashire's command line with stdout and stderr redirected to files, then checks the contract of
// docs/bad-input.md: exit code 2, exactly the expected line on stderr, nothing on stdout and an
// empty output folder (hidden files too). Run from tests/cli, as the messages name files from there.
//
//   corpus_runner corpus.txt GROUP   runs the cases named GROUP.*; prints one line per failure

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/command_line.h"

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  fs::path folder;  // the case's own output folder: empty before, and it must stay empty
  std::string expect;
  std::vector<std::string> args;
};

std::vector<Case> readManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the corpus manifest");
  std::vector<Case> cases;
  Case current;
  std::string line;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "case")
      current = Case{value, {}, {}, {}};
    else if (key == "folder")
      current.folder = value;
    else if (key == "expect")
      current.expect = value;
    else if (key == "arg")
      current.args.push_back(value);
    else if (key == "end")
      cases.push_back(current);
    else
      throw std::runtime_error(path + ": unexpected line '" + line + "'");
  }
  return cases;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Points a standard descriptor at a file for the lifetime of the object, flushing both sides.
class Redirect {
 public:
  Redirect(int fd, const fs::path& file) : fd_(fd), saved_(dup(fd)) {
    flushAll();
    const int target = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (saved_ < 0 || target < 0) throw std::runtime_error("cannot redirect to " + file.string());
    dup2(target, fd_);
    close(target);
  }
  ~Redirect() {
    flushAll();
    dup2(saved_, fd_);
    close(saved_);
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;

 private:
  static void flushAll() {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(stdout);
    std::fflush(stderr);
  }
  int fd_;
  int saved_;
};

// Returns what is wrong with the case's run, or nothing.
std::string runCase(const Case& c, const fs::path& scratch) {
  fs::remove_all(c.folder);
  fs::create_directories(c.folder);
  std::vector<std::string> storage = {"hashire"};
  storage.insert(storage.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (auto& arg : storage) argv.push_back(arg.data());
  argv.push_back(nullptr);

  const fs::path outFile = scratch / "stdout", errFile = scratch / "stderr";
  int code = 0;
  {
    Redirect out(STDOUT_FILENO, outFile), err(STDERR_FILENO, errFile);
    code = hashire::tools::runCommandLine(static_cast<int>(storage.size()), argv.data());
  }
  std::string failed;
  if (code != hashire::tools::kUserError) failed += "exit code " + std::to_string(code) + ", expected 2; ";
  if (std::string err = readAll(errFile); err != c.expect + "\n") {
    if (!err.empty() && err.back() == '\n') err.pop_back();
    failed += "stderr was '" + err + "', expected '" + c.expect + "'; ";
  }
  if (const std::string out = readAll(outFile); !out.empty()) failed += "stdout was '" + out + "'; ";
  for (const auto& left : fs::directory_iterator(c.folder)) failed += "left behind " + left.path().filename().string() + "; ";
  return failed;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: corpus_runner corpus.txt GROUP\n";
    return 2;
  }
  const std::string group = std::string(argv[2]) + ".";
  const fs::path scratch = fs::temp_directory_path() / ("hashire-corpus-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  int ran = 0, failures = 0;
  for (const Case& c : readManifest(argv[1])) {
    if (c.name.rfind(group, 0) != 0) continue;
    ++ran;
    if (const std::string failed = runCase(c, scratch); !failed.empty()) {
      ++failures;
      std::cout << "FAIL " << c.name << ": hashire";
      for (const auto& arg : c.args) std::cout << ' ' << arg;
      std::cout << "\n  " << failed << "\n";
    }
  }
  fs::remove_all(scratch);
  std::cout << ran << " cases of " << argv[2] << ", " << failures << " failed\n";
  return ran == 0 || failures > 0 ? 1 : 0;
}
