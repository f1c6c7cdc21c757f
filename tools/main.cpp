// The hashire command line. User mistakes (UserError, bad options) print one line and exit 2;
// anything else is a bug or an environment failure and exits 1.

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "base/user_error.h"
#include "tools/subcommands.h"

namespace {

constexpr int kUserError = 2;
constexpr int kInternalError = 1;

// Embree, OIIO and TBB messages can span lines; the contract is one line per error.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("hashire: ray-traced film renderer for procedurally generated running and jumping", "hashire");
  app.set_version_flag("--version", "hashire " HASHIRE_VERSION);
  app.require_subcommand(1);
  using hashire::tools::Runner;
  const std::vector<Runner> runners = {hashire::tools::addRenderGeometry(app), hashire::tools::addBench(app),
                                       hashire::tools::addFit(app), hashire::tools::addSample(app),
                                       hashire::tools::addPlan(app), hashire::tools::addRender(app),
                                       hashire::tools::addExport(app), hashire::tools::addSweep(app)};
  // CLI11 answers a mistyped subcommand with "A subcommand is required", which hides the typo.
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
  } catch (const hashire::UserError& e) {
    fmt::print(stderr, "hashire: error: {}\n", oneLine(e.what()));
    return kUserError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hashire: internal error: {}\n", oneLine(e.what()));
    return kInternalError;
  }
}
