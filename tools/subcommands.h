#pragma once
// Each subcommand registers its options on the app and returns the function that runs it once the
// command line has been parsed. Runners return the process exit code and throw UserError for mistakes.

#include <functional>

#include <CLI/CLI.hpp>

namespace hashire::tools {

using Runner = std::function<int()>;

Runner addRenderGeometry(CLI::App& app);
Runner addBench(CLI::App& app);
Runner addFit(CLI::App& app);
Runner addSample(CLI::App& app);
Runner addPlan(CLI::App& app);
Runner addRender(CLI::App& app);
Runner addExport(CLI::App& app);
Runner addSweep(CLI::App& app);
Runner addAnalyze(CLI::App& app);
Runner addLive(CLI::App& app);

}  // namespace hashire::tools
