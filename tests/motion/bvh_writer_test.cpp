// writeBvh against parseBvh: the vendored CMU clips write back to the same skeleton and motion, a
// synthetic clip with values that need rounding re-reads within micrometres, and the text has the parts
// other tools look for (End Sites, each joint's own channel order, Frames and Frame Time).

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "motion/bvh/bvh.h"
#include "motion/bvh/bvh_writer.h"

namespace hashire::motion {
namespace {

std::string cmuPath(const std::string& name) { return std::string(HASHIRE_SOURCE_DIR "/motion/mocap/cmu/") + name; }

void expectSameHierarchy(const BvhClip& a, const BvhClip& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  EXPECT_EQ(a.channelCount, b.channelCount);
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    SCOPED_TRACE(a.joints[j].name);
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].endSite, b.joints[j].endSite);
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
    EXPECT_EQ(a.joints[j].firstChannel, b.joints[j].firstChannel);
    EXPECT_LE(glm::length(a.joints[j].offset - b.joints[j].offset), 1e-6);
  }
}

double largestPositionError(const BvhClip& a, const BvhClip& b, int frame) {
  const auto pa = jointPositions(a, frame), pb = jointPositions(b, frame);
  double largest = 0.0;
  for (std::size_t j = 0; j < pa.size(); ++j) largest = std::max(largest, glm::length(pa[j] - pb[j]));
  return largest;
}

// CMU's files have five decimals and Z Y X rotation channels: written with six, every value and
// offset reads back exactly, and so does every joint position (to rounding in the kinematics).
TEST(BvhWriter, CmuClipsRoundTrip) {
  for (const char* name : {"16_35.bvh", "105_41.bvh"}) {
    SCOPED_TRACE(name);
    const BvhClip original = loadBvh(cmuPath(name));
    const BvhClip reread = parseBvh(writeBvh(original), "written.bvh");
    expectSameHierarchy(original, reread);
    ASSERT_EQ(reread.frameCount(), original.frameCount());
    EXPECT_EQ(reread.frameTime, original.frameTime);
    EXPECT_EQ(reread.values, original.values);
    const int n = original.frameCount();
    for (const int f : {0, 1, n / 3, n / 2, n - 1}) EXPECT_LE(largestPositionError(original, reread, f), 1e-9) << "frame " << f;
  }
}

// A clip whose numbers have more digits than the file keeps, in metres, with two End Sites on one
// joint, a joint with position channels and one with none, and three different rotation orders.
BvhClip syntheticClip() {
  BvhClip clip;
  clip.source = "synthetic";
  using C = BvhChannel;
  auto add = [&](std::string name, int parent, glm::dvec3 offset, std::vector<BvhChannel> channels, bool end = false) {
    BvhJoint j{std::move(name), parent, offset, std::move(channels), end ? 0 : clip.channelCount, end};  // as parseBvh
    clip.channelCount += static_cast<int>(j.channels.size());
    clip.joints.push_back(j);
  };
  add("Root", -1, {0.1234567891, 0.0, -0.0000001}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation});
  add("Thigh", 0, {0.0, -0.0901, 0.0877777777}, {C::Zrotation, C::Xrotation, C::Yrotation});
  add("Shank", 1, {0.0, -0.41654321, 0.0}, {C::Yrotation, C::Xrotation, C::Zrotation});
  add("Foot", 2, {0.0, -0.4182222, 0.0}, {C::Xrotation, C::Zrotation});
  add("Foot_End", 3, {-0.0646, 0.0289, 0.0}, {}, true);
  add("Foot_End", 3, {0.1938, 0.0, 0.0}, {}, true);
  add("Spine", 0, {0.0, 0.0, 0.0}, {});
  add("Arm", 6, {0.0, 0.4896, 0.1904}, {C::Xposition, C::Zrotation, C::Xrotation, C::Yrotation});
  add("Arm_End", 7, {0.0, -0.3162, 0.0}, {}, true);
  clip.frameTime = 1.0 / 24.0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), metres(-30.0, 30.0);
  for (int f = 0; f < 20; ++f)
    for (int c = 0; c < clip.channelCount; ++c) clip.values.push_back(c < 3 || c == 14 ? metres(random) : angle(random));
  return clip;
}

// Six decimals put each number within 5e-7 of its value; a joint's position sums several of them (the
// root's three coordinates, the offsets and position channels on its path, and rotations of up to
// 180° that turn those errors around), so the bound is a few times that: 2e-6 m here, at ±30 m.
TEST(BvhWriter, RoundedValuesReReadWithinMicrometres) {
  const BvhClip clip = syntheticClip();
  const BvhClip reread = parseBvh(writeBvh(clip), "synthetic.bvh");
  expectSameHierarchy(clip, reread);
  ASSERT_EQ(reread.frameCount(), clip.frameCount());
  EXPECT_EQ(reread.frameTime, 1.0 / 24.0) << "the frame time is written in full";
  double largest = 0.0;
  for (int f = 0; f < clip.frameCount(); ++f) largest = std::max(largest, largestPositionError(clip, reread, f));
  EXPECT_LE(largest, 2e-6);
  EXPECT_GT(largest, 1e-7) << "the clip has digits the file drops, so the test measures rounding";
}

TEST(BvhWriter, TextHasTheHierarchyAndMotionSections) {
  const BvhClip clip = syntheticClip();
  const std::string text = writeBvh(clip);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT Root\n{\n\tOFFSET 0.123457 0.000000 0.000000\n"
                       "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                       "\tJOINT Thigh\n",
                       0),
            0u)
      << text.substr(0, 300);
  EXPECT_NE(text.find("\n\t\t\tCHANNELS 3 Yrotation Xrotation Zrotation\n"), std::string::npos);
  EXPECT_NE(text.find("\n\t\t\t\tCHANNELS 2 Xrotation Zrotation\n\t\t\t\tEnd Site\n\t\t\t\t{\n"
                      "\t\t\t\t\tOFFSET -0.064600 0.028900 0.000000\n\t\t\t\t}\n\t\t\t\tEnd Site\n"),
            std::string::npos);
  EXPECT_NE(text.find("\tJOINT Spine\n\t{\n\t\tOFFSET 0.000000 0.000000 0.000000\n\t\tCHANNELS 0\n\t\tJOINT Arm\n"), std::string::npos);
  EXPECT_NE(text.find("MOTION\nFrames: 20\nFrame Time: 0.041666666666666664\n"), std::string::npos);
  EXPECT_EQ(text.find("-0.000000"), std::string::npos) << "a negative value that rounds to zero is written as 0";
  EXPECT_EQ(text.back(), '\n');
}

// Values are written in the order the joints are written, whatever layout the clip was built with.
TEST(BvhWriter, ChannelsAreWrittenInTreeOrder) {
  BvhClip clip = syntheticClip();
  // Swap where Thigh's and Shank's values live in each frame, and say so in firstChannel.
  const int thigh = clip.joints[1].firstChannel, shank = clip.joints[2].firstChannel;
  BvhClip swapped = clip;
  swapped.joints[1].firstChannel = shank, swapped.joints[2].firstChannel = thigh;
  for (int f = 0; f < clip.frameCount(); ++f)
    for (int c = 0; c < 3; ++c) {
      swapped.values[static_cast<std::size_t>(f * clip.channelCount + shank + c)] = clip.frame(f)[thigh + c];
      swapped.values[static_cast<std::size_t>(f * clip.channelCount + thigh + c)] = clip.frame(f)[shank + c];
    }
  EXPECT_EQ(writeBvh(swapped), writeBvh(clip));
}

TEST(BvhWriter, ClipsNoFileCanHoldAreBugs) {
  BvhClip clip = syntheticClip();
  BvhClip childOfEndSite = clip;
  childOfEndSite.joints[6].parent = 4;
  EXPECT_THROW(writeBvh(childOfEndSite), std::logic_error);
  BvhClip noFrameTime = clip;
  noFrameTime.frameTime = 0.0;
  EXPECT_THROW(writeBvh(noFrameTime), std::logic_error);
  BvhClip twoLines = clip;
  twoLines.joints[1].name = "Th\nigh";
  EXPECT_THROW(writeBvh(twoLines), std::logic_error);
}

}  // namespace
}  // namespace hashire::motion
