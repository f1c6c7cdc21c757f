#include "sequence/movie.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "renderer/image_output.h"

extern char** environ;

namespace hashire::sequence {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw UserError(SourceLocation{{}, 0, 0, "--movie"}, message); }

// out/run.####.png → out/run.%04d.png, the form ffmpeg's image2 reader takes.
std::string printfPattern(const std::string& pattern) {
  std::smatch m;
  if (std::regex_search(pattern, m, std::regex("#+"))) return m.prefix().str() + fmt::format("%0{}d", m.length(0)) + m.suffix().str();
  return pattern;  // already %04d
}

std::string lastLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  fail("ffmpeg is not installed (on Debian: apt install ffmpeg), or not on PATH");
}

std::string displayPattern(const std::vector<std::string>& patterns) {
  for (const auto& p : patterns)
    if (!render::isLinearFormat(p)) return p;
  fail("encodes PNG frames: give a .png pattern, or --png beside the EXR one");
}

void checkMoviePath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".mp4" && ext != ".mov" && ext != ".mkv") fail(fmt::format("'{}' is not a .mp4, .mov or .mkv file", path));
  try {
    ensureOutputFolder(path);  // made now, when missing: a mistake costs nothing before the frames
  } catch (const UserError& e) {
    fail(e.message());
  }
}

void encodeMovie(const std::string& ffmpeg, const std::string& pattern, const FrameRange& range, double fps, const std::string& output) {
  const fs::path target(output);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  AtomicFile file(output);  // ffmpeg writes the temporary; the extension tells it the container
  const fs::path& temporary = file.temporary();
  const fs::path log = folder / fmt::format(".{}.ffmpeg-{}.log", target.stem().string(), ::getpid());
  // Odd sizes are padded to even ones: yuv420p, which every player decodes, needs them.
  std::vector<std::string> args = {ffmpeg,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-framerate",
                                   fmt::format("{}", fps),
                                   "-start_number",
                                   std::to_string(range.first),
                                   "-i",
                                   printfPattern(pattern),
                                   "-frames:v",
                                   std::to_string(range.count()),
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-crf",
                                   "18",
                                   "-movflags",
                                   "+faststart",
                                   temporary.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned == 0) ::waitpid(pid, &status, 0);
  std::ostringstream messages;
  messages << std::ifstream(log).rdbuf();
  std::error_code ec;
  fs::remove(log, ec);
  if (spawned != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = spawned != 0 ? std::string(std::strerror(spawned)) : lastLine(messages.str());
    fail(fmt::format("ffmpeg failed for {}: {}", output, why.empty() ? "no message" : why));
  }
  file.commit();
}

}  // namespace hashire::sequence
