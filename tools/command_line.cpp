// The hashire command line. User mistakes (UserError, bad options) print one line and exit 2;
// anything else is a bug or an environment failure and exits 1.

#include "tools/command_line.h"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/user_error.h"
#include "tools/subcommands.h"

namespace hashire::tools {
namespace {

// Embree, OIIO and TBB messages can span lines; the contract is one line per error.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int runCommandLine(int argc, char** argv) {
  CLI::App app("hashire: ray-traced film renderer for procedurally generated running and jumping", "hashire");
  app.set_version_flag("--version", "hashire " HASHIRE_VERSION);
  app.require_subcommand(1);
  const std::vector<Runner> runners = {addRenderGeometry(app), addBench(app), addFit(app),    addSample(app),
                                       addPlan(app),           addRender(app), addExport(app), addSweep(app),
                                       addAnalyze(app)};
  // CLI11 answers a mistyped subcommand, or an unknown option before it, with "A subcommand is
  // required", which hides the typo.
  if (argc > 1 && argv[1][0] == '-') {
    const std::string option = std::string(argv[1]).substr(0, std::string(argv[1]).find('='));
    if (option != "-h" && option != "--help" && option != "--version") {
      fmt::print(stderr, "hashire: error: unknown option '{}' (before a subcommand, only --help and --version; a subcommand's options come after it)\n",
                 option);
      return kUserError;
    }
  }
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      found = found || sub->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) {
      fmt::print(stderr, "hashire: error: unknown subcommand '{}' (known: {})\n", argv[1], known);
      return kUserError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "hashire: error: {}\n", oneLine(e.what()));
    return kUserError;
  }
  try {
    for (const auto& runner : runners)
      if (const int code = runner(); code >= 0) return code;
    return kUserError;
  } catch (const UserError& e) {
    fmt::print(stderr, "hashire: error: {}\n", oneLine(e.what()));
    return kUserError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hashire: internal error: {}\n", oneLine(e.what()));
    return kInternalError;
  } catch (...) {
    fmt::print(stderr, "hashire: internal error: an exception of unknown type\n");
    return kInternalError;
  }
}

}  // namespace hashire::tools
