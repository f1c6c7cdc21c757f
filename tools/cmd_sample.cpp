// hashire sample --run KMH | --jump METRES [--seconds S] [--fps F] [--csv]: prints the models' angles
// and root over time (columns t, the eight angles, root_x, root_y; seconds, degrees, metres).

#include <cmath>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/body/model_poses.h"
#include "sequence/model_loading.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;

struct Args {
  double run = 0.0, jump = 0.0;
  bool running = false, jumping = false;  // which of --run / --jump was given
  double seconds = 0.0;                   // default (not given): two strides, or the whole jump
  bool secondsGiven = false;
  double fps = 24.0;
  bool csv = false;
  std::string models = kDefaultModelDir;
  std::string form = "default";
  double bodyHeight = 1.70;
};

double clampWithWarning(double value, double lo, double hi, const char* what, const char* unit) {
  if (value >= lo && value <= hi) return value;
  const double clamped = std::clamp(value, lo, hi);
  fmt::print(stderr, "hashire: warning: {} {} {} is outside the model's valid range [{}, {}]; using {}\n", what, value, unit, lo, hi, clamped);
  return clamped;
}

int run(const Args& a) {
  if (a.running == a.jumping) throw UserError("give exactly one of --run KMH or --jump METRES");
  if (!(a.fps > 0 && a.fps <= 1000)) throw UserError(SourceLocation{{}, 0, 0, "--fps"}, fmt::format("must be in (0, 1000] (got {})", a.fps));
  if (a.secondsGiven && !(a.seconds > 0 && a.seconds <= 3600))  // NaN fails too
    throw UserError(SourceLocation{{}, 0, 0, "--seconds"}, fmt::format("must be in (0, 3600] (got {})", a.seconds));
  const double value = a.running ? a.run : a.jump;
  if (!std::isfinite(value)) throw UserError(SourceLocation{{}, 0, 0, a.running ? "--run" : "--jump"}, "must be a finite number");
  // Clamping (below) is for a speed or distance beyond what the model was fitted on; a negative one is
  // neither, and running backwards is not what the user meant.
  if (value < 0)
    throw UserError(SourceLocation{{}, 0, 0, a.running ? "--run" : "--jump"},
                    fmt::format("{} cannot be negative (got {})", a.running ? "a speed" : "a distance", value));
  const BodyDimensions body = BodyDimensions::fromHeight(a.bodyHeight);

  std::vector<std::pair<double, BodyPose>> rows;
  if (a.running) {
    const RunningModel model = loadRunningModel(a.models, a.form);
    const double v = clampWithWarning(a.run, model.minSpeed(), model.maxSpeed(), "speed", "km/h");
    const double seconds = !a.secondsGiven ? 2.0 * model.strideSeconds(v) : a.seconds;
    for (int f = 0; f <= static_cast<int>(std::floor(seconds * a.fps + 1e-9)); ++f) {
      const double t = f / a.fps;
      const double phase = model.omega(v) * t;
      BodyPose pose = runningPose(model, body, v, phase);
      // Steady travel with the captured surge; the waist's spring–mass height (model_poses.h).
      pose.root.x = v / 3.6 * t + model.rootSurge(v, phase) * body.legLength();
      pose.root.y = runningWaistHeight(model, body, v, model.stanceFraction(v), phase);
      rows.push_back({t, pose});
    }
  } else {
    const JumpingModel model = loadJumpingModel(a.models);
    const double d = clampWithWarning(a.jump, model.minDistance(), model.maxDistance(), "distance", "m");
    const double seconds = !a.secondsGiven ? model.durationSeconds(d) : a.seconds;
    for (int f = 0; f <= static_cast<int>(std::floor(seconds * a.fps + 1e-9)); ++f) {
      const double t = f / a.fps;
      rows.push_back({t, jumpingPose(model, body, d, t)});
    }
  }
  const char* sep = a.csv ? "," : " ";
  std::string header = "t";
  for (auto n : kAngleNames) header += std::string(sep) + std::string(n);
  header += std::string(sep) + "root_x" + sep + "root_y";
  if (a.csv) {
    fmt::print("{}\n", header);
    for (const auto& [t, p] : rows) {
      fmt::print("{:.4f}", t);
      for (double x : p.right) fmt::print(",{:.3f}", x);
      fmt::print(",{:.4f},{:.4f}\n", p.root.x, p.root.y);
    }
  } else {
    fmt::print("{:>7}", "t");
    for (auto n : kAngleNames) fmt::print(" {:>9}", n);
    fmt::print(" {:>8} {:>8}\n", "root_x", "root_y");
    for (const auto& [t, p] : rows) {
      fmt::print("{:7.3f}", t);
      for (double x : p.right) fmt::print(" {:9.2f}", x);
      fmt::print(" {:8.3f} {:8.3f}\n", p.root.x, p.root.y);
    }
  }
  return 0;
}

}  // namespace

Runner addSample(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sample", "print the models' angles over time (right side; degrees, metres)");
  auto* runSpeed = cmd->add_option("--run", args->run, "running speed in km/h");
  cmd->add_option("--jump", args->jump, "jump distance in metres")->excludes(runSpeed);
  cmd->add_option("--seconds", args->seconds, "how long (default: two strides, or the whole jump)")->each([args](const std::string&) {
    args->secondsGiven = true;
  });
  cmd->add_option("--fps", args->fps, "samples per second")->capture_default_str();
  cmd->add_flag("--csv", args->csv, "comma-separated with a header line");
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  cmd->add_option("--form", args->form, "running model: default (the lower held-out error), sine (the paper's) or fourier")->capture_default_str();
  cmd->add_option("--body-height", args->bodyHeight, "body height in metres")->capture_default_str();
  return [cmd, args] {
    if (!cmd->parsed()) return -1;
    args->running = cmd->count("--run") > 0;
    args->jumping = cmd->count("--jump") > 0;
    return run(*args);
  };
}

}  // namespace hashire::tools
