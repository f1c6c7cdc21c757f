#include "renderer/quality_benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/check.h"
#include "renderer/render_frame.h"

namespace hashire::render {

namespace {
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}
}  // namespace

double relativeMse(const Film& image, const Film& reference) {
  HASHIRE_CHECK(image.width() == reference.width() && image.height() == reference.height(), "relMSE of a {}x{} image against a {}x{} one",
                image.width(), image.height(), reference.width(), reference.height());
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float *a = image.pixel(x, y), *r = reference.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double d = static_cast<double>(a[Film::kR + c]) - r[Film::kR + c];
        sum += d * d / (static_cast<double>(r[Film::kR + c]) * r[Film::kR + c] + 0.01);
      }
    }
  return sum / (3.0 * image.width() * image.height());
}

std::optional<double> timeToReach(const std::vector<QualityPoint>& points, double target, double QualityPoint::*cost) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].relMse > target) continue;
    if (i == 0) return points[0].*cost;
    const QualityPoint &a = points[i - 1], &b = points[i];
    const double f = (std::log(target) - std::log(a.relMse)) / (std::log(b.relMse) - std::log(a.relMse));
    return std::exp(std::log(a.*cost) + f * (std::log(b.*cost) - std::log(a.*cost)));
  }
  return std::nullopt;
}

QualityBenchResult benchQuality(const TraceableScene& scene, const SceneDescription& desc, const QualityBenchArgs& args) {
  RenderSettings base;
  base.width = args.width, base.height = args.height, base.bounces = args.bounces, base.threads = args.threads;
  auto run = [&](const RenderSettings& settings, const Film& reference) {
    const double cpuBefore = processCpuSeconds();
    const FrameResult frame = renderFrame(scene, desc, settings);
    QualityPoint p;
    p.spp = settings.spp, p.threshold = settings.noiseThreshold, p.seconds = frame.seconds, p.cpuSeconds = processCpuSeconds() - cpuBefore;
    p.relMse = relativeMse(frame.film, reference);
    p.meanSpp = static_cast<double>(frame.rays.camera) / (static_cast<double>(settings.width) * settings.height);
    return p;
  };

  RenderSettings referenceSettings = base;
  referenceSettings.spp = args.referenceSpp;
  referenceSettings.seed = base.seed + 1;  // no image below shares a sample with it
  const FrameResult reference = renderFrame(scene, desc, referenceSettings);

  QualityBenchResult result;
  result.referenceSeconds = reference.seconds;
  QualitySeries fixed, adaptive, plain;
  fixed.name = "fixed", adaptive.name = "adaptive", plain.name = "adaptive, no open-ground model";
  std::vector<std::pair<QualitySeries*, RenderSettings>> runs;
  for (int spp : args.fixedSpp) {
    RenderSettings s = base;
    s.spp = spp;
    runs.emplace_back(&fixed, s);
  }
  for (double threshold : args.thresholds)
    for (QualitySeries* series : {&adaptive, &plain}) {
      RenderSettings s = base;
      s.spp = args.adaptiveSpp, s.noiseThreshold = threshold, s.openGroundModel = series == &adaptive;
      runs.emplace_back(series, s);
    }
  // Repeats go round every image in turn, so that the shared machine's drifts hit them alike.
  std::vector<QualityPoint> best(runs.size());
  for (int r = 0; r < std::max(1, args.repeat); ++r)
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const QualityPoint p = run(runs[i].second, reference.film);
      if (r == 0 || p.seconds < best[i].seconds) best[i].seconds = p.seconds;
      if (r == 0 || p.cpuSeconds < best[i].cpuSeconds) best[i].cpuSeconds = p.cpuSeconds;
      if (r == 0) best[i].spp = p.spp, best[i].threshold = p.threshold, best[i].relMse = p.relMse, best[i].meanSpp = p.meanSpp;
    }
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].first->points.push_back(best[i]);
  for (QualitySeries* series : {&fixed, &adaptive, &plain}) {
    for (double target : args.targets) {
      series->timeToTarget.push_back(timeToReach(series->points, target));
      series->cpuTimeToTarget.push_back(timeToReach(series->points, target, &QualityPoint::cpuSeconds));
    }
    result.series.push_back(std::move(*series));
  }
  return result;
}

}  // namespace hashire::render
