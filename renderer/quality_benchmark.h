#pragma once
// `hashire bench --quality`: time to quality. A reference of the same renderer at many samples, then
// fixed sample counts and adaptive thresholds, each timed and scored by its relative MSE against the
// reference, and the time each way of sampling needs to reach given errors, in one process.
//
// relMSE = mean over pixels and R, G, B of (x − ref)² / (ref² + 0.01), as Cycles' and tev's: a
// relative squared error that a dark pixel cannot blow up. The reference has its own error; it is
// rendered with another seed (seed + 1), so that no image shares samples with it, and the error
// measured is the image's plus the reference's (a 1024-spp reference's share is about 1/1024 of a
// 1-spp image's relMSE, or less: Sobol' samples converge faster than 1/n).

#include <optional>
#include <string>
#include <vector>

#include "geometry/scene_description.h"
#include "renderer/film.h"
#include "renderer/render_settings.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

double relativeMse(const Film& image, const Film& reference);

struct QualityBenchArgs {
  int width = 1280, height = 720, bounces = 1, threads = 0;
  int repeat = 1;  // runs of each image, interleaved; the fastest is kept (the error is the same every time)
  int referenceSpp = 1024;
  std::vector<int> fixedSpp = {1, 2, 4, 8, 16, 32, 64, 128, 256};
  std::vector<double> thresholds = {0.1, 0.05, 0.02, 0.01, 0.005};
  int adaptiveSpp = 1024;  // the most an adaptive pixel takes
  std::vector<double> targets = {3e-4, 1e-4, 5e-5, 2e-5, 1e-5};
};

struct QualityPoint {
  int spp = 0;             // fixed: the count; adaptive: the maximum
  double threshold = 0.0;  // 0 for fixed sampling
  double seconds = 0.0;
  double cpuSeconds = 0.0;  // the process's user + system time: on a shared machine, steadier than the wall clock
  double relMse = 0.0;
  double meanSpp = 0.0;  // camera samples per pixel, as taken
};

struct QualitySeries {
  std::string name;
  std::vector<QualityPoint> points;
  std::vector<std::optional<double>> timeToTarget;     // per target: seconds, empty if not reached
  std::vector<std::optional<double>> cpuTimeToTarget;  // the same in CPU seconds
};

struct QualityBenchResult {
  double referenceSeconds = 0.0;
  std::vector<QualitySeries> series;  // fixed, adaptive, adaptive without the open-ground model
};

QualityBenchResult benchQuality(const TraceableScene& scene, const SceneDescription& desc, const QualityBenchArgs& args);

// The time to reach `target`: interpolated log-log between the last point above it and the first at
// or below it, in the order measured (more samples, or a tighter threshold); the first point's time
// if that is already below; empty if no point reaches it.
// `cost` picks what is interpolated (seconds by default; cpuSeconds, meanSpp).
std::optional<double> timeToReach(const std::vector<QualityPoint>& points, double target, double QualityPoint::*cost = &QualityPoint::seconds);

}  // namespace hashire::render
