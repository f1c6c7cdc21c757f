// hashire fit MOCAP_DIR -o OUT_DIR [--report DIR]: fits the running and jumping models to the clips
// listed in MOCAP_DIR/clips.json, writes the model files and a report (plots and an RMSE table).

#include <filesystem>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "motion/fit/fit_models.h"
#include "sequence/report/fit_report.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;

struct Args {
  std::string mocap;
  std::string out;
  std::string report;  // default: OUT/report
  bool quiet = false;
};

int run(const Args& args) {
  namespace fs = std::filesystem;
  const ClipManifest manifest = loadManifest(args.mocap);
  const std::string reportDir = args.report.empty() ? (fs::path(args.out) / "report").string() : args.report;

  const FitResults r = fitModels(manifest);  // first: a bad capture must leave nothing behind
  ensureFolder(args.out, args.out);          // made when missing, as every output folder is
  ensureFolder(reportDir, reportDir);
  auto provenance = [&](ModelProvenance p) {
    p.source = fmt::format("hashire fit {} (clips.json)", fs::path(args.mocap).filename().string());
    return p;
  };
  const auto out = [&](const char* name) { return (fs::path(args.out) / name).string(); };
  writeFileAtomically(out("running_sine.json"), runningModelToJson(r.sine, provenance(r.sineProvenance)));
  writeFileAtomically(out("running_fourier.json"), runningModelToJson(r.fourier, provenance(r.fourierProvenance)));
  writeFileAtomically(out("jumping.json"), jumpingModelToJson(r.jumping, provenance(r.jumpingProvenance)));

  writeFitReport(reportDir, r);

  if (!args.quiet) {
    fmt::print("running (sine): valid {:.1f}–{:.1f} km/h, held-out RMSE {:.2f}°\n", r.sine.minSpeedKmh, r.sine.maxSpeedKmh,
               r.sineProvenance.heldOutMeanRmseDeg);
    fmt::print("running (Fourier, K = {}): valid {:.1f}–{:.1f} km/h, held-out RMSE {:.2f}°\n", r.fourier.harmonics, r.fourier.minSpeedKmh,
               r.fourier.maxSpeedKmh, r.fourierProvenance.heldOutMeanRmseDeg);
    fmt::print("default running model: {}\n", r.defaultForm);
    fmt::print("jumping: valid {:.2f}–{:.2f} m\n", r.jumping.minDistance, r.jumping.maxDistance);
    fmt::print("wrote {}/running_sine.json, running_fourier.json, jumping.json; report in {}\n", args.out, reportDir);
  }
  return 0;
}

}  // namespace

Runner addFit(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("fit", "fit the running and jumping models to motion capture (docs/motion.md)");
  cmd->add_option("mocap", args->mocap, "folder with BVH clips and clips.json")->required();
  cmd->add_option("-o,--output", args->out, "folder for the model files (e.g. motion/models)")->required();
  cmd->add_option("--report", args->report, "folder for the report (default: OUTPUT/report)");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing on success");
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
