// A race on film: two runners in one frame are each as they are alone wherever the other does not
// reach (their body, shadow and light), the EXR names every runner and their ids, and the tracking
// camera frames them all or follows the one it is told to.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "base/atomic_file.h"
#include "renderer/render_frame.h"
#include "sequence/frame_scene.h"
#include "sequence/model_loading.h"
#include "sequence/render_sequence.h"

namespace hashire::sequence {
namespace {

namespace fs = std::filesystem;

motion::Race raceOf(const std::string& text) {
  return motion::Race(motion::parseScript(text, "race.txt"), loadRunningModel(kDefaultModelDir, "default"), loadJumpingModel(kDefaultModelDir));
}

// Runner a at the origin, runner b 8 m to the right running faster, both seen by one fixed camera.
constexpr const char* kFilm = "camera = fixed\ncamera_target = 3, 4\ncamera_view_height = 12\nduration = 2\n";
constexpr const char* kA = "colour = 0.6, 0.3, 0.2\n0 走れ\n";
constexpr const char* kB = "start = 0, 8\ncolour = 0.2, 0.3, 0.6\nspeed = 14\n0 走れ\n";

render::Film renderAt(const SceneDescription& scene, int bounces) {
  const render::EmbreeDevice device;
  const render::TraceableScene traceable(device, scene);
  render::RenderSettings settings;
  settings.width = 320, settings.height = 180, settings.spp = 4, settings.bounces = bounces;
  return render::renderFrame(traceable, scene, settings).film;
}

SceneDescription sceneOf(const motion::Race& race, double t) {
  const FrameCamera camera(race.runners(), 16.0 / 9.0);
  return frameScene(race.runners(), camera, t);
}

// Pixels where `with` differs from `without` in colour or coverage: what a body reaches.
std::vector<bool> reach(const render::Film& with, const render::Film& without) {
  std::vector<bool> mask(static_cast<std::size_t>(with.width() * with.height()));
  for (int y = 0; y < with.height(); ++y)
    for (int x = 0; x < with.width(); ++x)
      for (int c = 0; c <= render::Film::kA; ++c)
        if (with.pixel(x, y)[c] != without.pixel(x, y)[c]) mask[static_cast<std::size_t>(y * with.width() + x)] = true;
  return mask;
}

struct Comparison {
  int compared = 0, differing = 0;
};
// Compares channels [0, lastChannel] of the pixels outside `skip`.
Comparison compareOutside(const render::Film& a, const render::Film& b, const std::vector<bool>& skip, int lastChannel) {
  Comparison result;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (skip[static_cast<std::size_t>(y * a.width() + x)]) continue;
      ++result.compared;
      for (int c = 0; c <= lastChannel; ++c)
        if (a.pixel(x, y)[c] != b.pixel(x, y)[c]) {
          ++result.differing;
          break;
        }
    }
  return result;
}

TEST(RaceFilm, TwoRunnersAreEachAsAloneWhereTheOtherDoesNotReach) {
  const motion::Race race = raceOf(fmt::format("{}runner a:\n{}runner b:\n{}", kFilm, kA, kB));
  const motion::Race a = raceOf(fmt::format("{}{}", kFilm, kA)), b = raceOf(fmt::format("{}{}", kFilm, kB));
  const double t = 1.25;
  SceneDescription both = sceneOf(race, t), onlyA = sceneOf(a, t), onlyB = sceneOf(b, t);
  ASSERT_EQ(both.camera.target, onlyA.camera.target);  // the one camera the film gives
  SceneDescription empty = onlyA;
  empty.capsules.clear(), empty.spheres.clear();
  // Without bounces a pixel sees a body directly or by its shadow: outside the other's reach the
  // race is the runner alone bit for bit, and its ids name the same objects.
  const render::Film filmBoth = renderAt(both, 0), filmA = renderAt(onlyA, 0), filmB = renderAt(onlyB, 0), ground = renderAt(empty, 0);
  const std::vector<bool> reachA = reach(filmA, ground), reachB = reach(filmB, ground);
  const auto count = [](const std::vector<bool>& m) { return std::count(m.begin(), m.end(), true); };
  ASSERT_GT(count(reachA), 150);  // each body covers some of the picture
  ASSERT_GT(count(reachB), 150);
  const Comparison asA = compareOutside(filmBoth, filmA, reachB, render::Film::kAlbedo + 2);
  const Comparison asB = compareOutside(filmBoth, filmB, reachA, render::Film::kAlbedo + 2);
  EXPECT_EQ(asA.differing, 0) << asA.compared;
  EXPECT_EQ(asB.differing, 0) << asB.compared;
  const std::vector<std::string> raceNames = both.objectNames(), aNames = onlyA.objectNames(), bNames = onlyB.objectNames();
  const auto objectName = [](const std::vector<std::string>& names, const float* pixel, const char* prefix) {
    const int id = static_cast<int>(pixel[render::Film::kId]);
    return id <= 0 ? std::to_string(id) : prefix + names[static_cast<std::size_t>(id - 1)];
  };
  int sameNames = 0;
  for (int y = 0; y < filmBoth.height(); ++y)
    for (int x = 0; x < filmBoth.width(); ++x) {
      const std::size_t p = static_cast<std::size_t>(y * filmBoth.width() + x);
      const std::string seen = objectName(raceNames, filmBoth.pixel(x, y), "");
      if (!reachB[p]) {
        EXPECT_EQ(seen, objectName(aNames, filmA.pixel(x, y), "a/")) << x << "," << y;
      }
      if (!reachA[p]) {
        EXPECT_EQ(seen, objectName(bNames, filmB.pixel(x, y), "b/")) << x << "," << y;
      }
      sameNames += seen.size() > 2 && (!reachA[p] || !reachB[p]);
    }
  EXPECT_GT(sameNames, 100);  // bodies' pixels among them, not only the ground's
  // And the race does hold both: where each reaches, the race differs from the other alone.
  EXPECT_GT(compareOutside(filmBoth, filmA, reachA, render::Film::kA).differing, 0);
  // With a bounce, light reflected off the other runner may reach a pixel, rarely at 8 m.
  const render::Film bouncedBoth = renderAt(both, 1), bouncedA = renderAt(onlyA, 1), bouncedGround = renderAt(empty, 1);
  const Comparison bounced = compareOutside(bouncedBoth, bouncedA, reach(renderAt(onlyB, 1), bouncedGround), render::Film::kA);
  EXPECT_LT(bounced.differing, bounced.compared / 100) << bounced.differing << " of " << bounced.compared;
}

TEST(RaceFilm, TheExrNamesEveryRunnerAndTheirIds) {
  const fs::path dir = fs::temp_directory_path() / ("hashire-race-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string script = (dir / "race.txt").string();
  writeFileAtomically(script, fmt::format("{}runner a:\n{}runner b:\n{}", kFilm, kA, kB));
  const LoadedScript loaded = loadScript(script, kDefaultModelDir);
  FilmLook look;
  look.render.width = 192, look.render.height = 108, look.render.spp = 1;
  look.shutterDeg = 0.0;
  const SequenceJob job = filmJob(loaded, {(dir / "f.####.exr").string()}, FrameRange{30, 30}, look, ExistingFrames::kOverwrite);
  const render::EmbreeDevice device;
  ASSERT_EQ(renderSequence(device, job, nullptr).rendered, 1);
  auto in = OIIO::ImageInput::open((dir / "f.0030.exr").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.get_string_attribute("hashire:runners"), "a,b");
  // 14 capsules and 3 spheres a body: ids 1–28 the capsules, 29–34 the spheres.
  EXPECT_EQ(spec.get_string_attribute("hashire:runner_ids"), "a=1-14,29-31;b=15-28,32-34");
  EXPECT_EQ(spec.get_string_attribute("hashire:runner:a:state"), "running");
  EXPECT_NEAR(spec.get_float_attribute("hashire:runner:b:speed_kmh"), loaded.race[1].stateAt(30 / 24.0).speedKmh, 1e-3);
  EXPECT_EQ(spec.get_string_attribute("hashire:state", "none"), "none");  // one runner's keys are not a race's
  std::vector<std::string> objects;
  const std::string list = spec.get_string_attribute("hashire:objects");
  for (std::size_t from = 0; from <= list.size();) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    objects.push_back(list.substr(from, comma - from));
    from = comma + 1;
  }
  ASSERT_EQ(objects.size(), 35u);
  EXPECT_EQ(objects[1], "a/r_thigh");
  EXPECT_EQ(objects[29], "a/r_hand");
  // Every body pixel's id names a runner's object, and both runners are seen.
  std::vector<float> pixels(static_cast<std::size_t>(spec.width * spec.height * spec.nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  const int id = spec.channelindex("id");
  ASSERT_GE(id, 0);
  int seenA = 0, seenB = 0;
  for (int p = 0; p < spec.width * spec.height; ++p) {
    const int object = static_cast<int>(pixels[static_cast<std::size_t>(p * spec.nchannels + id)]);
    if (object <= 0) continue;
    ASSERT_LT(object, 35);
    const std::string_view name = objects[static_cast<std::size_t>(object)];
    seenA += name.starts_with("a/"), seenB += name.starts_with("b/");
    EXPECT_TRUE(name.starts_with("a/") || name.starts_with("b/")) << name;
  }
  EXPECT_GT(seenA, 20);
  EXPECT_GT(seenB, 20);
  in->close();
  fs::remove_all(dir);
}

TEST(RaceFilm, TheBurnInHasALineARunnerAsManyAsFit) {
  const motion::Race three = raceOf("runner a:\n0 走れ\nrunner b:\n0 走れ\n1 停止\nrunner c:\n0 停止\n");
  const std::vector<std::string> lines = burnInLines(three.runners(), 2.0);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(lines[0].starts_with("a  走行中")) << lines[0];
  EXPECT_TRUE(lines[1].starts_with("b  ")) << lines[1];
  EXPECT_TRUE(lines[1].ends_with("停止")) << lines[1];  // the command in force
  std::string crowd;
  for (int k = 0; k < 12; ++k) crowd += fmt::format("runner r{}:\n0 走れ\n", k);
  const std::vector<std::string> many = burnInLines(raceOf(crowd).runners(), 1.0);
  ASSERT_EQ(many.size(), 4u);
  EXPECT_TRUE(many[2].starts_with("r2  "));
  EXPECT_EQ(many[3], "… and 9 more runners");
}

// Where a world point falls in the view, in units of the view's half-height and half-width.
glm::dvec2 inView(const ObliqueOrthographicCamera& camera, double aspect, const glm::dvec3& p) {
  const CameraAxes axes = cameraAxes(camera);
  const glm::dvec3 d = p - camera.target;
  return {glm::dot(d, axes.right) / (0.5 * camera.view_height * aspect), glm::dot(d, axes.up) / (0.5 * camera.view_height)};
}

TEST(RaceFilm, TheTrackingCameraFramesEveryRunnerOrFollowsOne) {
  const motion::Race race = raceOf("duration = 8\nrunner slow:\nspeed = 9\n0 走れ\nrunner fast:\nspeed = 18\n0 走れ\n3 左折\nrunner late:\n2 走れ\n");
  const double aspect = 16.0 / 9.0;
  const FrameCamera camera(race.runners(), aspect);
  double widest = 0.0;
  for (double t = 0.0; t <= race.duration(); t += 0.5) {
    const ObliqueOrthographicCamera c = camera.at(t);
    widest = std::max(widest, c.view_height);
    for (const auto& r : race.runners()) {
      const glm::dvec3 p = r.stateAt(t).position;
      for (double y : {0.0, r.body().height}) {
        const glm::dvec2 v = inView(c, aspect, {p.x, y, p.z});
        EXPECT_LE(std::abs(v.x), 1.0) << r.script().runner << " at " << t;
        EXPECT_LE(std::abs(v.y), 1.0) << r.script().runner << " at " << t;
      }
    }
  }
  EXPECT_EQ(camera.at(0.0).view_height, 3.0);  // together at the start: camera_view_height
  EXPECT_GT(widest, 10.0);                     // the fast one's lead widens the view

  const motion::Race followed = raceOf("camera_runner = b\nrunner a:\n0 走れ\nrunner b:\nspeed = 15\n0 走れ\n");
  const FrameCamera following(followed.runners(), aspect);
  for (double t : {0.5, 2.0, 3.5}) {
    const glm::dvec3 p = followed[1].stateAt(t).position;
    EXPECT_EQ(following.at(t).target.x, p.x);
    EXPECT_EQ(following.at(t).target.z, p.z);
    EXPECT_EQ(following.at(t).view_height, 3.0);
  }
}

}  // namespace
}  // namespace hashire::sequence
