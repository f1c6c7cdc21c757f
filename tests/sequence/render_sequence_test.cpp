// One frame of a film through the sequence library: what its EXR says of the runner agrees with what
// the burn-in shows (the heading in [0, 360), the state's names), and the observer hears of it.

#include "sequence/render_sequence.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "base/atomic_file.h"
#include "sequence/model_loading.h"

namespace hashire::sequence {
namespace {

namespace fs = std::filesystem;

struct Counting : SequenceObserver {
  int traced = 0, written = 0;
  void frameTraced(const TracedFrame&) override { ++traced; }
  void frameWritten(int, double) override { ++written; }
};

TEST(CompassDegrees, IsInZeroTo360) {
  EXPECT_DOUBLE_EQ(compassDegrees(0.0), 0.0);
  EXPECT_NEAR(compassDegrees(-std::numbers::pi / 2), 270.0, 1e-9);
  EXPECT_NEAR(compassDegrees(5 * std::numbers::pi / 2), 90.0, 1e-9);
  EXPECT_LT(compassDegrees(-1e-18), 360.0);
}

TEST(RenderSequence, TheFramesMetadataAgreesWithTheBurnIn) {
  const fs::path dir = fs::temp_directory_path() / ("hashire-sequence-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string script = (dir / "turn.txt").string();
  writeFileAtomically(script, "speed = 13\n0 走れ\n0.5 右折\n");
  const LoadedScript loaded = loadScript(script, kDefaultModelDir);
  FilmLook look;
  look.render.width = 16, look.render.height = 9, look.render.spp = 1;
  look.shutterDeg = 0.0;
  const int frame = 72;  // 3 s: the right turn done, heading −90°
  const SequenceJob job = filmJob(loaded, {(dir / "f.####.exr").string()}, FrameRange{frame, frame}, look, ExistingFrames::kOverwrite);
  const render::EmbreeDevice device;
  Counting counting;
  const SequenceReport report = renderSequence(device, job, nullptr, &counting);
  EXPECT_EQ(report.rendered, 1);
  EXPECT_EQ(counting.traced, 1);
  EXPECT_EQ(counting.written, 1);

  auto in = OIIO::ImageInput::open((dir / "f.0072.exr").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  const double heading = spec.get_float_attribute("hashire:heading_deg", -1.0f);
  EXPECT_NEAR(heading, 270.0, 0.5);
  const std::vector<std::string> lines = burnInLines(loaded.race[0], frame / 24.0);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find(fmt::format("方位 {:.0f}°", heading)), std::string::npos) << lines[1];
  EXPECT_EQ(spec.get_string_attribute("hashire:state"), "running");
  EXPECT_NE(lines[1].find("走行中"), std::string::npos) << lines[1];
  EXPECT_EQ(spec.get_string_attribute("hashire:seed"), "0");
  EXPECT_EQ(spec.get_string_attribute("hashire:settings_hash"), job.settingsHash);
  in->close();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hashire::sequence
