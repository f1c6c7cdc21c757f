#pragma once
// `hashire bench --race 1,4,16,64`: what a crowd costs a frame. For each runner count, a race of that
// many runners in a grid of lanes (8 abreast, rows 2.5 m apart, speeds 10-16 km/h), all seen through
// one fixed camera that frames the largest crowd, rendered at the bench settings (1280x720, 16 spp,
// 1 bounce) 3 s in; timed: building the frame's scene description, the Embree update (each runner's
// BVH and the top level), and tracing; and the memory Embree holds for the scene. Each count is run
// `repeat` times, interleaved so that the shared machine's load hits them alike; the best is kept.

#include <string>
#include <vector>

#include "renderer/integrator.h"
#include "sequence/model_loading.h"

namespace hashire::sequence {

struct RaceBenchArgs {
  std::vector<int> counts{1, 4, 16, 64};
  std::string modelsDir = kDefaultModelDir;
  int repeat = 2;
  int threads = 0;
};

struct RaceBenchRow {
  int runners = 0;
  double describeSeconds = 0.0;  // the poses and capsules of every runner at the instant
  double updateSeconds = 0.0;    // TraceableScene::update: buffers, each body's BVH, the top level
  double traceSeconds = 0.0;
  render::RayCounts rays;
  double coverage = 0.0;     // of the picture's pixels, those showing a body
  double embreeBytes = 0.0;  // what Embree holds for the scene
};

// The crowd script (docs/races.md has its form): public so that a test can check what is timed.
std::string crowdScript(int runners, int framedRunners);

// Throws UserError for a count outside 1-256.
std::vector<RaceBenchRow> benchRace(const RaceBenchArgs& args);

}  // namespace hashire::sequence
