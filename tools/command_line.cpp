// The hashire command line. User mistakes (UserError, bad options) print one line and exit 2;
// anything else is a bug or an environment failure and exits 1.

#include "tools/command_line.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "base/user_error.h"
#include "motion/commands/paper_commands.h"
#include "motion/commands/text_input.h"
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

// An option the subcommand does not have: named, with its nearest one when that is a near miss.
std::string unknownOption(const CLI::App& sub, const std::string& given) {
  const std::string name = given.substr(0, given.find('='));
  std::string best;
  std::size_t bestDistance = 3;  // at most two edits away
  for (const CLI::Option* opt : sub.get_options())
    for (const std::string& l : opt->get_lnames()) {
      const std::size_t d = motion::editDistance(motion::normaliseInput(name), motion::normaliseInput("--" + l));
      if (d < bestDistance) bestDistance = d, best = "--" + l;
    }
  // A film's own settings, which a user may look for among the options.
  if (name == "--seed" && sub.get_option_no_throw("--frames"))
    return fmt::format("{} has no option '--seed': a film's seed is its script's setting (seed = N)", sub.get_name());
  return best.empty() ? fmt::format("{} has no option '{}' (hashire {} --help lists them)", sub.get_name(), name, sub.get_name())
                      : fmt::format("{} has no option '{}' (did you mean '{}'?)", sub.get_name(), name, best);
}

// CLI11 reads an empty value as 0 for a number ("--run ''"): every option's value must be given.
void refuseEmptyValues(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->get_expected_min() < 1 || opt->get_positional()) continue;
    for (const std::string& value : opt->results())
      if (value.empty()) throw UserError(SourceLocation{{}, 0, 0, opt->get_name()}, "needs a value (got an empty one)");
  }
}

}  // namespace

int runCommandLine(int argc, char** argv) {
  CLI::App app("hashire: ray-traced film renderer for procedurally generated running and jumping", "hashire");
  app.set_version_flag("--version", "hashire " HASHIRE_VERSION);
  app.require_subcommand(1);
  const std::vector<Runner> runners = {addRenderGeometry(app), addBench(app),  addFit(app),   addSample(app),  addPlan(app),
                                       addRender(app),         addExport(app), addSweep(app), addAnalyze(app), addLive(app)};
  // CLI11 answers a mistyped subcommand, or an unknown option before it, with "A subcommand is
  // required", which hides the typo.
  if (argc > 1 && argv[1][0] == '-') {
    const std::string option = std::string(argv[1]).substr(0, std::string(argv[1]).find('='));
    if (option != "-h" && option != "--help" && option != "--version") {
      fmt::print(stderr,
                 "hashire: error: unknown option '{}' (before a subcommand, only --help and --version; a subcommand's options come after it)\n",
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
  } catch (const CLI::ExtrasError& e) {
    // The first argument the subcommand did not take.
    for (const CLI::App* sub : app.get_subcommands())
      for (const std::string& extra : sub->remaining())
        if (extra.rfind("--", 0) == 0) {
          fmt::print(stderr, "hashire: error: {}\n", unknownOption(*sub, extra));
          return kUserError;
        }
    fmt::print(stderr, "hashire: error: {}\n", oneLine(e.what()));
    return kUserError;
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "hashire: error: {}\n", oneLine(e.what()));
    return kUserError;
  }
  try {
    for (const CLI::App* sub : app.get_subcommands()) refuseEmptyValues(*sub);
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
