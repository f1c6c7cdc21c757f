#include "motion/bvh/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "base/user_error.h"

namespace {

using hashire::UserError;
using hashire::motion::BvhChannel;
using hashire::motion::BvhClip;
using hashire::motion::jointPositions;
using hashire::motion::loadBvh;
using hashire::motion::parseBvh;
using hashire::motion::worldFromJoints;

// ---------------------------------------------------------------------------------------------
// Helpers

std::string toCrlf(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

// `text` with the one occurrence of `from` replaced by `to` (a test fails if there is not exactly one).
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once";
    return text;
  }
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// The what() of the UserError parseBvh throws, or a marker when it throws none.
std::string errorOf(const std::string& text, const std::string& file = "t.bvh") {
  try {
    (void)parseBvh(text, file);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string str(const glm::dvec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

::testing::AssertionResult near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-12) {
  if (glm::length(actual - expected) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << str(actual) << ", expected " << str(expected);
}

// A joint's world position must be the translation column of its world transform.
void expectPositionsMatchTransforms(const BvhClip& clip, int frame) {
  const auto world = worldFromJoints(clip, frame);
  const auto positions = jointPositions(clip, frame);
  ASSERT_EQ(world.size(), clip.joints.size());
  ASSERT_EQ(positions.size(), clip.joints.size());
  for (std::size_t j = 0; j < world.size(); ++j) {
    EXPECT_TRUE(near(positions[j], glm::dvec3(world[j][3]), 0.0)) << clip.joints[j].name;
    EXPECT_EQ(world[j][3][3], 1.0);
  }
}

// ---------------------------------------------------------------------------------------------
// 1. Structure of a small hand-written file

// Hips (6 channels) with two branches: Chest -> Neck -> End Site, and Leg (0 channels) -> End Site.
const std::string kTree = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0.5 -1.25 2
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Chest
	{
		OFFSET 0 3 0
		CHANNELS 3 Zrotation Yrotation Xrotation
		JOINT Neck
		{
			OFFSET 0.1 2.5 -0.2
			CHANNELS 2 Yrotation Xposition
			End Site
			{
				OFFSET 0 1.5 0
			}
		}
	}
	JOINT Left Leg
	{
		OFFSET 1 -4 0
		CHANNELS 0
		End Site
		{
			OFFSET 0 -5 1e-1
		}
	}
}
MOTION
Frames: 3
Frame Time: 0.04
1 2 3 4 5 6 7 8 9 10 11
-1 -2 -3 -4 -5 -6 -7 -8 -9 -10 -11
+0.5 1e2 -2.5E-1 0 0 0 0 0 0 .25 90
)";

TEST(BvhParse, JointTree) {
  const BvhClip clip = parseBvh(kTree, "tree.bvh");
  EXPECT_EQ(clip.source, "tree.bvh");
  ASSERT_EQ(clip.joints.size(), 6u);

  const std::vector<std::string> names = {"Hips", "Chest", "Neck", "Neck_End", "Left Leg", "Left Leg_End"};
  const std::vector<int> parents = {-1, 0, 1, 2, 0, 4};
  const std::vector<bool> endSites = {false, false, false, true, false, true};
  const std::vector<glm::dvec3> offsets = {{0.5, -1.25, 2}, {0, 3, 0}, {0.1, 2.5, -0.2}, {0, 1.5, 0}, {1, -4, 0}, {0, -5, 0.1}};
  for (std::size_t j = 0; j < names.size(); ++j) {
    SCOPED_TRACE(names[j]);
    EXPECT_EQ(clip.joints[j].name, names[j]);
    EXPECT_EQ(clip.joints[j].parent, parents[j]);
    EXPECT_EQ(clip.joints[j].endSite, endSites[j]);
    EXPECT_EQ(clip.joints[j].offset, offsets[j]);  // exact: each is the nearest double to the text
    EXPECT_EQ(clip.find(names[j]), static_cast<int>(j));
    EXPECT_EQ(clip.require(names[j]), static_cast<int>(j));
  }
  EXPECT_EQ(clip.find("Nope"), -1);
  EXPECT_EQ(clip.find("Left"), -1);  // names are whole lines, not first words
}

TEST(BvhParse, ChannelsAndFirstChannel) {
  const BvhClip clip = parseBvh(kTree, "tree.bvh");
  using C = BvhChannel;
  EXPECT_EQ(clip.joints[0].channels, (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}));
  EXPECT_EQ(clip.joints[1].channels, (std::vector<C>{C::Zrotation, C::Yrotation, C::Xrotation}));
  EXPECT_EQ(clip.joints[2].channels, (std::vector<C>{C::Yrotation, C::Xposition}));
  EXPECT_TRUE(clip.joints[3].channels.empty());
  EXPECT_TRUE(clip.joints[4].channels.empty());
  EXPECT_TRUE(clip.joints[5].channels.empty());
  EXPECT_EQ(clip.joints[0].firstChannel, 0);
  EXPECT_EQ(clip.joints[1].firstChannel, 6);
  EXPECT_EQ(clip.joints[2].firstChannel, 9);
  EXPECT_EQ(clip.joints[4].firstChannel, 11);  // CHANNELS 0: where its channels would start
  EXPECT_EQ(clip.channelCount, 11);
}

TEST(BvhParse, MotionSection) {
  const BvhClip clip = parseBvh(kTree, "tree.bvh");
  EXPECT_EQ(clip.frameTime, 0.04);
  EXPECT_EQ(clip.frameCount(), 3);
  ASSERT_EQ(clip.values.size(), 33u);
  for (int c = 0; c < 11; ++c) {
    EXPECT_EQ(clip.frame(0)[c], c + 1.0);
    EXPECT_EQ(clip.frame(1)[c], -(c + 1.0));
  }
  // Leading '+', exponents in either case, a leading '.'.
  const std::vector<double> last = {0.5, 100, -0.25, 0, 0, 0, 0, 0, 0, 0.25, 90};
  EXPECT_EQ(std::vector<double>(clip.frame(2), clip.frame(2) + 11), last);
  EXPECT_EQ(clip.frame(2), clip.values.data() + 22);
}

TEST(BvhParse, ZeroFramesAndNoTrailingNewline) {
  const std::string text = R"(HIERARCHY
ROOT R
{
  OFFSET 0 0 0
  CHANNELS 1 Zrotation
  End Site
  {
    OFFSET 1 0 0
  }
}
MOTION
Frames: 0
Frame Time: 1)";
  const BvhClip clip = parseBvh(text, "empty.bvh");
  EXPECT_EQ(clip.frameCount(), 0);
  EXPECT_TRUE(clip.values.empty());
  EXPECT_EQ(clip.frameTime, 1.0);
  EXPECT_EQ(clip.channelCount, 1);
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_EQ(clip.joints[1].name, "R_End");
}

TEST(BvhParse, TokensNeedNotBeOnSeparateLines) {
  // In the hierarchy, whitespace of any kind separates tokens; only joint names end at the end of
  // their line. In the motion, each frame is one line (tabs and repeated blanks are fine).
  const std::string text =
      "  HIERARCHY ROOT  Pelvis \t \n { OFFSET 1 2 3 CHANNELS 2 Xrotation Zposition\n"
      "End   Site { OFFSET 4 5 6 } }\n\n MOTION Frames: 2 Frame Time: 0.5\n10 20\n30\t  40\n\n";
  const BvhClip clip = parseBvh(text, "x.bvh");
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_EQ(clip.joints[0].name, "Pelvis");  // trailing blanks trimmed
  EXPECT_EQ(clip.joints[0].offset, glm::dvec3(1, 2, 3));
  EXPECT_EQ(clip.joints[1].name, "Pelvis_End");
  EXPECT_EQ(clip.joints[1].offset, glm::dvec3(4, 5, 6));
  EXPECT_EQ(clip.values, (std::vector<double>{10, 20, 30, 40}));
  EXPECT_EQ(clip.frameCount(), 2);
}

TEST(BvhParse, AFrameSplitOverTwoLinesIsRefused) {
  const std::string text =
      "HIERARCHY\nROOT Pelvis\n{\n OFFSET 0 0 0\n CHANNELS 2 Xrotation Zposition\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.5\n10\n20 30\n40\n";
  try {
    parseBvh(text, "split.bvh");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "split.bvh:14:1: frame 1 has 1 value; every frame needs 2 on one line");
  }
}

TEST(BvhParse, AFrameWithAnExtraValueIsNamedOnItsOwnLine) {
  // The extra value must not be counted as the next frame's first: the error is on the long line.
  const std::string text =
      "HIERARCHY\nROOT Pelvis\n{\n OFFSET 0 0 0\n CHANNELS 2 Xrotation Zposition\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.5\n10 20\n30 40 50\n";
  try {
    parseBvh(text, "long.bvh");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "long.bvh:15:7: frame 2 has more than 2 values; every frame needs 2 on one line");
  }
}

TEST(BvhParse, AUtf8ByteOrderMarkIsIgnored) {
  const std::string plain =
      "HIERARCHY\nROOT P\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.5\n7\n";
  const BvhClip clip = parseBvh("\xEF\xBB\xBF" + plain, "bom.bvh");
  EXPECT_EQ(clip.joints[0].name, "P");
  EXPECT_EQ(clip.values, std::vector<double>{7});
}

TEST(BvhParse, RequireNamesFileAndJoint) {
  const BvhClip clip = parseBvh(kTree, "dir/tree.bvh");
  try {
    (void)clip.require("Nope");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "dir/tree.bvh: missing joint 'Nope'");
    EXPECT_EQ(e.message(), "missing joint 'Nope'");
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Forward kinematics against hand-computed answers

// A root with the given channels at OFFSET rootOffset, one child at OFFSET childOffset with the
// given channels, and the child's End Site at OFFSET endOffset; one frame of `values`.
std::string chain(const std::string& rootChannels, const std::string& rootOffset, const std::string& childChannels, const std::string& childOffset,
                  const std::string& endOffset, const std::string& values) {
  auto count = [](const std::string& channels) {
    std::istringstream in(channels);
    std::string word;
    int n = 0;
    while (in >> word) ++n;
    return std::to_string(n);
  };
  return "HIERARCHY\nROOT Root\n{\n  OFFSET " + rootOffset + "\n  CHANNELS " + count(rootChannels) + " " + rootChannels +
         "\n  JOINT Child\n  {\n    OFFSET " + childOffset + "\n    CHANNELS " + count(childChannels) + " " + childChannels +
         "\n    End Site\n    {\n      OFFSET " + endOffset + "\n    }\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n" + values + "\n";
}

// World positions of Root, Child, Child_End.
std::vector<glm::dvec3> positions(const std::string& text) {
  const BvhClip clip = parseBvh(text, "fk.bvh");
  EXPECT_EQ(clip.joints.size(), 3u);
  expectPositionsMatchTransforms(clip, 0);
  return jointPositions(clip, 0);
}

const std::string kPos = "Xposition Yposition Zposition ";

TEST(BvhForwardKinematics, RestPoseAddsOffsets) {
  const auto p = positions(chain(kPos + "Zrotation Xrotation Yrotation", "0.5 0 0", "Zrotation", "0 1 0", "0 0 2", "1 2 3 0 0 0 0"));
  // Root: offset + position channels.
  EXPECT_TRUE(near(p[0], {1.5, 2, 3}));
  EXPECT_TRUE(near(p[1], {1.5, 3, 3}));
  EXPECT_TRUE(near(p[2], {1.5, 3, 5}));
}

TEST(BvhForwardKinematics, RootZrotation) {
  // Rotating +Y by +90 degrees about Z gives -X; the root itself stays at its position.
  const auto p = positions(chain(kPos + "Zrotation Xrotation Yrotation", "0 0 0", "", "0 1 0", "0 0 1", "1 2 3 90 0 0"));
  EXPECT_TRUE(near(p[0], {1, 2, 3}));
  EXPECT_TRUE(near(p[1], {0, 2, 3}));
  EXPECT_TRUE(near(p[2], {0, 2, 4}));  // +Z is on the rotation axis
}

TEST(BvhForwardKinematics, RootXrotation) {
  // About X, +90 degrees takes +Y to +Z and +Z to -Y.
  const auto p = positions(chain(kPos + "Zrotation Xrotation Yrotation", "0 0 0", "", "0 1 0", "0 0 1", "1 2 3 0 90 0"));
  EXPECT_TRUE(near(p[1], {1, 2, 4}));
  EXPECT_TRUE(near(p[2], {1, 1, 4}));
}

TEST(BvhForwardKinematics, RootYrotation) {
  // About Y, +90 degrees takes +Z to +X and +X to -Z; +Y is on the axis.
  const auto p = positions(chain(kPos + "Zrotation Xrotation Yrotation", "0 0 0", "", "0 0 1", "1 0 0", "1 2 3 0 0 90"));
  EXPECT_TRUE(near(p[1], {2, 2, 3}));
  EXPECT_TRUE(near(p[2], {2, 2, 2}));
  const auto q = positions(chain(kPos + "Yrotation", "0 0 0", "", "0 1 0", "0 0 0", "1 2 3 90"));
  EXPECT_TRUE(near(q[1], {1, 3, 3}));
}

TEST(BvhForwardKinematics, NegativeAndNonRightAngles) {
  // -90 about Z takes +Y to +X; 30 about Z takes +X to (cos 30, sin 30, 0).
  const auto p = positions(chain("Zrotation", "0 0 0", "Zrotation", "0 1 0", "2 0 0", "-90 120"));
  EXPECT_TRUE(near(p[1], {1, 0, 0}));
  // The child's frame is rotated by -90 + 120 = 30 degrees in total.
  EXPECT_TRUE(near(p[2], glm::dvec3(1, 0, 0) + 2.0 * glm::dvec3(std::sqrt(3.0) / 2, 0.5, 0)));
}

TEST(BvhForwardKinematics, WorldTransformOfRoot) {
  const BvhClip clip = parseBvh(chain(kPos + "Zrotation", "0 0 0", "", "0 1 0", "0 0 0", "4 5 6 90"), "m.bvh");
  const glm::dmat4 m = worldFromJoints(clip, 0)[0];
  // Columns are the images of the local axes: x -> +Y, y -> -X, z -> +Z; then the translation.
  EXPECT_TRUE(near(glm::dvec3(m[0]), {0, 1, 0}));
  EXPECT_TRUE(near(glm::dvec3(m[1]), {-1, 0, 0}));
  EXPECT_TRUE(near(glm::dvec3(m[2]), {0, 0, 1}));
  EXPECT_TRUE(near(glm::dvec3(m[3]), {4, 5, 6}));
  EXPECT_NEAR(m[0][3], 0.0, 1e-15);
  EXPECT_NEAR(m[1][3], 0.0, 1e-15);
  EXPECT_NEAR(m[2][3], 0.0, 1e-15);
}

TEST(BvhForwardKinematics, ValuesGoToTheirChannelsInOrder) {
  // Same channels, the 90 on the first or on the second.
  const auto xFirst = positions(chain("Xrotation Zrotation", "0 0 0", "", "0 1 0", "0 0 0", "90 0"));
  const auto zSecond = positions(chain("Xrotation Zrotation", "0 0 0", "", "0 1 0", "0 0 0", "0 90"));
  EXPECT_TRUE(near(xFirst[1], {0, 0, 1}));
  EXPECT_TRUE(near(zSecond[1], {-1, 0, 0}));
}

TEST(BvhForwardKinematics, RotationOrderMatters) {
  // local = T * R(first listed) * R(second): the last listed rotation acts on the offset first.
  // "Zrotation Xrotation", 90 each: Rz(Rx(+Y)) = Rz(+Z) = +Z.
  const auto zx = positions(chain("Zrotation Xrotation", "0 0 0", "", "0 1 0", "1 0 0", "90 90"));
  EXPECT_TRUE(near(zx[1], {0, 0, 1}));
  // and the End Site: Rz(Rx(+X)) = Rz(+X) = +Y.
  EXPECT_TRUE(near(zx[2], {0, 1, 1}));
  // "Xrotation Zrotation", 90 each: Rx(Rz(+Y)) = Rx(-X) = -X; Rx(Rz(+X)) = Rx(+Y) = +Z.
  const auto xz = positions(chain("Xrotation Zrotation", "0 0 0", "", "0 1 0", "1 0 0", "90 90"));
  EXPECT_TRUE(near(xz[1], {-1, 0, 0}));
  EXPECT_TRUE(near(xz[2], {-1, 0, 1}));
}

TEST(BvhForwardKinematics, ThreeRotationsIntrinsic) {
  // "Zrotation Yrotation Xrotation" (CMU's order), 90 each, on +Y: Rz(Ry(Rx(+Y))) = Rz(Ry(+Z)) = Rz(+X) = +Y.
  // An extrinsic reading (Rx(Ry(Rz(+Y))) = Rx(Ry(-X)) = Rx(+Z) = -Y) would differ.
  const auto p = positions(chain("Zrotation Yrotation Xrotation", "0 0 0", "", "0 1 0", "0 0 1", "90 90 90"));
  EXPECT_TRUE(near(p[1], {0, 1, 0}));
  // On +Z: Rz(Ry(Rx(+Z))) = Rz(Ry(-Y)) = Rz(-Y) = +X.
  EXPECT_TRUE(near(p[2], {1, 1, 0}));
}

TEST(BvhForwardKinematics, SixChannelsInUnusualOrder) {
  // Xrotation=90 Yposition=5 Zrotation=90 Xposition=7 Zposition=-2 Yrotation=90, root OFFSET 0.5 0 0:
  // translation (0.5 + 7, 5, -2), rotation Rx(90) Rz(90) Ry(90).
  // Child offset +Z: Ry -> +X, Rz -> +Y, Rx -> +Z.  End offset +X: Ry -> -Z, Rz -> -Z, Rx -> +Y.
  const auto p = positions(chain("Xrotation Yposition Zrotation Xposition Zposition Yrotation", "0.5 0 0", "", "0 0 1", "1 0 0", "90 5 90 7 -2 90"));
  EXPECT_TRUE(near(p[0], {7.5, 5, -2}));
  EXPECT_TRUE(near(p[1], {7.5, 5, -1}));
  EXPECT_TRUE(near(p[2], {7.5, 6, -1}));
}

TEST(BvhForwardKinematics, PositionChannelsOnANonRootJoint) {
  // Root: Zrotation 90. Child: OFFSET 1 0 0 plus (X 3, Y 2, Z 4) = (4, 2, 4) in the root's frame,
  // i.e. Rz(90) (4, 2, 4) = (-2, 4, 4) in the world; then Xrotation 90 in the child's frame takes
  // its End Site's +Y to +Z: world -2, 4, 4 + Rz(90)(+Z) = (-2, 4, 5).
  const auto p = positions(chain("Zrotation", "0 0 0", "Yposition Xposition Zposition Xrotation", "1 0 0", "0 1 0", "90 2 3 4 90"));
  EXPECT_TRUE(near(p[0], {0, 0, 0}));
  EXPECT_TRUE(near(p[1], {-2, 4, 4}));
  EXPECT_TRUE(near(p[2], {-2, 4, 5}));
}

TEST(BvhForwardKinematics, EachFrameUsesItsOwnValues) {
  std::string text = chain(kPos + "Zrotation", "0 0 0", "", "0 1 0", "0 0 0", "1 2 3 0\n4 5 6 90\n7 8 9 -90");
  text = replaced(text, "Frames: 1", "Frames: 3");
  const BvhClip clip = parseBvh(text, "frames.bvh");
  ASSERT_EQ(clip.frameCount(), 3);
  EXPECT_TRUE(near(jointPositions(clip, 0)[1], {1, 3, 3}));
  EXPECT_TRUE(near(jointPositions(clip, 1)[1], {3, 5, 6}));
  EXPECT_TRUE(near(jointPositions(clip, 2)[1], {8, 8, 9}));
  for (int f = 0; f < 3; ++f) expectPositionsMatchTransforms(clip, f);
}

TEST(BvhForwardKinematics, BranchesDoNotAffectEachOther) {
  // kTree, frame 2: Hips at (0.5 + 0.5, -1.25 + 100, 2 - 0.25) with no rotation; Chest rotations 0;
  // Neck: Yrotation 0.25 degrees and Xposition 90. Left Leg has no channels.
  const BvhClip clip = parseBvh(kTree, "tree.bvh");
  const auto p = jointPositions(clip, 2);
  const glm::dvec3 hips(1.0, 98.75, 1.75);
  EXPECT_TRUE(near(p[0], hips));
  EXPECT_TRUE(near(p[1], hips + glm::dvec3(0, 3, 0)));
  const glm::dvec3 neck = hips + glm::dvec3(0, 3, 0) + glm::dvec3(0.1 + 90, 2.5, -0.2);
  EXPECT_TRUE(near(p[2], neck, 1e-12));
  EXPECT_TRUE(near(p[3], neck + glm::dvec3(0, 1.5, 0), 1e-12));  // +Y is on the Y axis
  EXPECT_TRUE(near(p[4], hips + glm::dvec3(1, -4, 0)));
  EXPECT_TRUE(near(p[5], hips + glm::dvec3(1, -9, 0.1)));
}

// ---------------------------------------------------------------------------------------------
// 3. Line endings

TEST(BvhParse, CrlfParsesLikeLf) {
  const std::string crlf = toCrlf(kTree);
  ASSERT_NE(crlf, kTree);
  const BvhClip a = parseBvh(kTree, "a.bvh");
  const BvhClip b = parseBvh(crlf, "a.bvh");
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);  // no stray '\r' in names
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].offset, b.joints[j].offset);
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
    EXPECT_EQ(a.joints[j].firstChannel, b.joints[j].firstChannel);
    EXPECT_EQ(a.joints[j].endSite, b.joints[j].endSite);
  }
  EXPECT_EQ(a.channelCount, b.channelCount);
  EXPECT_EQ(a.frameTime, b.frameTime);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(b.joints[4].name, "Left Leg");
}

// ---------------------------------------------------------------------------------------------
// 4. The vendored CMU clips

const char* const kCmuClips[] = {"09_01.bvh", "09_07.bvh", "102_10.bvh", "105_41.bvh", "105_44.bvh", "13_32.bvh", "16_06.bvh", "16_35.bvh"};

std::string cmuPath(const std::string& name) { return std::string(HASHIRE_SOURCE_DIR "/motion/mocap/cmu/") + name; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What the test reads from the file itself, independently of the reader.
struct FileFacts {
  int frames = -1;
  int endSites = 0;
  int namedJoints = 0;  // ROOT and JOINT lines
  int channels = 0;     // sum of CHANNELS counts
  std::vector<double> firstRow, lastRow;
  bool crlf = false;
};

FileFacts factsOf(const std::string& text) {
  FileFacts facts;
  facts.crlf = text.find("\r\n") != std::string::npos;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> rows;
  bool motion = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (motion) {
      if (first.rfind("Frames:", 0) == 0) {
        words >> facts.frames;
      } else if (first != "Frame" && !first.empty()) {
        rows.push_back(line);
      }
      continue;
    }
    if (first == "MOTION") motion = true;
    if (first == "End") ++facts.endSites;
    if (first == "ROOT" || first == "JOINT") ++facts.namedJoints;
    if (first == "CHANNELS") {
      int n = 0;
      words >> n;
      facts.channels += n;
    }
  }
  auto parseRow = [](const std::string& row) {
    std::istringstream words(row);
    std::vector<double> values;
    double v = 0;
    while (words >> v) values.push_back(v);
    return values;
  };
  if (!rows.empty()) {
    facts.firstRow = parseRow(rows.front());
    facts.lastRow = parseRow(rows.back());
  }
  EXPECT_EQ(static_cast<int>(rows.size()), facts.frames) << "one row per frame";
  return facts;
}

TEST(BvhCmu, EveryClipLoads) {
  int crlfClips = 0;
  for (const char* name : kCmuClips) {
    SCOPED_TRACE(name);
    const std::string path = cmuPath(name);
    const FileFacts facts = factsOf(readFile(path));
    crlfClips += facts.crlf ? 1 : 0;
    const BvhClip clip = loadBvh(path);
    EXPECT_EQ(clip.source, path);

    // Skeleton.
    EXPECT_EQ(facts.namedJoints, 31);
    int named = 0, ends = 0;
    for (const auto& j : clip.joints) (j.endSite ? ends : named)++;
    EXPECT_EQ(named, 31);
    EXPECT_EQ(ends, facts.endSites);
    EXPECT_GT(ends, 0);
    ASSERT_FALSE(clip.joints.empty());
    EXPECT_EQ(clip.joints[0].name, "Hips");
    EXPECT_EQ(clip.joints[0].parent, -1);
    EXPECT_EQ(clip.joints[0].channels.size(), 6u);
    EXPECT_EQ(clip.find("Hips"), 0);
    std::set<std::string> names;
    int channelSum = 0;
    for (std::size_t j = 0; j < clip.joints.size(); ++j) {
      const auto& joint = clip.joints[j];
      names.insert(joint.name);
      EXPECT_EQ(joint.name.find('\r'), std::string::npos);
      if (j > 0) {
        EXPECT_GE(joint.parent, 0) << joint.name;
        EXPECT_LT(joint.parent, static_cast<int>(j)) << joint.name;  // parents precede children
        EXPECT_FALSE(clip.joints[static_cast<std::size_t>(joint.parent)].endSite) << joint.name;
      }
      if (joint.endSite) {
        EXPECT_TRUE(joint.channels.empty());
        EXPECT_EQ(joint.name, clip.joints[static_cast<std::size_t>(joint.parent)].name + "_End");
      } else {
        EXPECT_EQ(joint.firstChannel, channelSum) << joint.name;
      }
      channelSum += static_cast<int>(joint.channels.size());
    }
    EXPECT_EQ(names.size(), clip.joints.size()) << "names are unique";
    EXPECT_EQ(channelSum, clip.channelCount);
    EXPECT_EQ(clip.channelCount, 96);
    EXPECT_EQ(clip.channelCount, facts.channels);

    // Motion.
    EXPECT_NEAR(clip.frameTime, 1.0 / 120.0, 1e-6);
    EXPECT_DOUBLE_EQ(clip.frameTime, 0.0083333);
    EXPECT_GT(facts.frames, 0);
    EXPECT_EQ(clip.frameCount(), facts.frames);
    EXPECT_EQ(clip.values.size(), static_cast<std::size_t>(facts.frames) * 96u);
    ASSERT_EQ(facts.firstRow.size(), 96u);
    ASSERT_EQ(facts.lastRow.size(), 96u);
    EXPECT_EQ(std::vector<double>(clip.frame(0), clip.frame(0) + 96), facts.firstRow);
    const int last = clip.frameCount() - 1;
    EXPECT_EQ(std::vector<double>(clip.frame(last), clip.frame(last) + 96), facts.lastRow);
  }
  EXPECT_EQ(crlfClips, 2) << "16_35 and 09_01 are CRLF, so both line endings are exercised";
}

TEST(BvhCmu, BoneLengthsAreConstant) {
  for (const char* name : kCmuClips) {
    SCOPED_TRACE(name);
    const BvhClip clip = loadBvh(cmuPath(name));
    ASSERT_GT(clip.frameCount(), 0);
    double longest = 0.0;
    for (const auto& j : clip.joints) longest = std::max(longest, glm::length(j.offset));
    ASSERT_GT(longest, 0.0);
    int checked = 0;
    for (int f = 0; f < clip.frameCount(); ++f) {
      const auto p = jointPositions(clip, f);
      for (std::size_t j = 1; j < clip.joints.size(); ++j) {
        const auto& joint = clip.joints[j];
        bool hasPosition = false;
        for (const auto c : joint.channels)
          hasPosition = hasPosition || c == BvhChannel::Xposition || c == BvhChannel::Yposition || c == BvhChannel::Zposition;
        if (hasPosition) continue;
        // Only rotations act between a joint and its parent, so the bone keeps its OFFSET's length.
        const double expected = glm::length(joint.offset);
        const double actual = glm::distance(p[j], p[static_cast<std::size_t>(joint.parent)]);
        EXPECT_NEAR(actual, expected, 1e-9 * std::max(expected, 1e-3 * longest)) << joint.name << " frame " << f;
        ++checked;
      }
    }
    EXPECT_GT(checked, 30 * clip.frameCount());
    // The figure actually moves, so the check above is not vacuous.
    const auto first = jointPositions(clip, 0), lastPose = jointPositions(clip, clip.frameCount() - 1);
    double moved = 0.0;
    for (std::size_t j = 0; j < first.size(); ++j) moved = std::max(moved, glm::distance(first[j], lastPose[j]));
    EXPECT_GT(moved, 0.1 * longest);
  }
}

TEST(BvhCmu, RootPositionIsItsPositionChannels) {
  const BvhClip clip = loadBvh(cmuPath("16_35.bvh"));
  const auto& hips = clip.joints[0];
  ASSERT_EQ(hips.channels.size(), 6u);
  ASSERT_EQ(hips.channels[0], BvhChannel::Xposition);
  ASSERT_EQ(hips.channels[1], BvhChannel::Yposition);
  ASSERT_EQ(hips.channels[2], BvhChannel::Zposition);
  ASSERT_EQ(hips.offset, glm::dvec3(0.0));
  for (int f = 0; f < clip.frameCount(); ++f) {
    const double* v = clip.frame(f);
    EXPECT_TRUE(near(jointPositions(clip, f)[0], {v[0], v[1], v[2]}, 0.0)) << "frame " << f;
  }
  expectPositionsMatchTransforms(clip, clip.frameCount() / 2);
}

// ---------------------------------------------------------------------------------------------
// 5. Malformed input: exact messages and locations

// Line numbers (1-based) in kBase:
//  1 HIERARCHY          7   {                    13     }        19 1 2 3 4
//  2 ROOT Hips          8     OFFSET 0 1 0       14   }          20 5 6 7 8
//  3 {                  9     CHANNELS 1 Zrot..  15 }            (21: end of file)
//  4   OFFSET 0 0 0    10     End Site           16 MOTION
//  5   CHANNELS 3 ...  11     {                  17 Frames: 2
//  6   JOINT Spine     12       OFFSET 0 2 0     18 Frame Time: 0.5
const std::string kBase = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT Spine
  {
    OFFSET 0 1 0
    CHANNELS 1 Zrotation
    End Site
    {
      OFFSET 0 2 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
1 2 3 4
5 6 7 8
)";

TEST(BvhErrors, BaseIsValid) {
  EXPECT_EQ(errorOf(kBase), "(no error)");
  const BvhClip clip = parseBvh(kBase, "t.bvh");
  EXPECT_EQ(clip.joints.size(), 3u);
  EXPECT_EQ(clip.frameCount(), 2);
}

TEST(BvhErrors, MissingHierarchy) {
  EXPECT_EQ(errorOf(replaced(kBase, "HIERARCHY\n", "")), "t.bvh:1:1: expected 'HIERARCHY', found 'ROOT'");
  EXPECT_EQ(errorOf(replaced(kBase, "HIERARCHY\n", "\n\n   ")), "t.bvh:3:4: expected 'HIERARCHY', found 'ROOT'");
  EXPECT_EQ(errorOf(""), "t.bvh:1:1: unexpected end of file, expected 'HIERARCHY'");
  EXPECT_EQ(errorOf(" \n\t\n"), "t.bvh:3:1: unexpected end of file, expected 'HIERARCHY'");
  EXPECT_EQ(errorOf(replaced(kBase, "ROOT Hips", "JOINT Hips")), "t.bvh:2:1: expected 'ROOT', found 'JOINT'");
}

TEST(BvhErrors, MissingNames) {
  EXPECT_EQ(errorOf(replaced(kBase, "ROOT Hips", "ROOT")), "t.bvh:2:5: expected the root's name");
  EXPECT_EQ(errorOf(replaced(kBase, "ROOT Hips", "ROOT  \t")), "t.bvh:2:8: expected the root's name");
  EXPECT_EQ(errorOf(replaced(kBase, "JOINT Spine", "JOINT")), "t.bvh:6:8: expected a joint name");
}

TEST(BvhErrors, BadStructure) {
  EXPECT_EQ(errorOf(replaced(kBase, "ROOT Hips\n{", "ROOT Hips\n(")), "t.bvh:3:1: expected '{', found '('");
  EXPECT_EQ(errorOf(replaced(kBase, "  OFFSET 0 0 0\n", "")), "t.bvh:4:3: expected 'OFFSET', found 'CHANNELS'");
  EXPECT_EQ(errorOf(replaced(kBase, "    CHANNELS 1 Zrotation\n", "")), "t.bvh:9:5: expected 'CHANNELS', found 'End'");
  EXPECT_EQ(errorOf(replaced(kBase, "End Site", "End Sight")), "t.bvh:10:9: expected 'Site', found 'Sight'");
  EXPECT_EQ(errorOf(replaced(kBase, "JOINT Spine", "JOINTS Spine")), "t.bvh:6:3: expected JOINT, End Site or '}', found 'JOINTS'");
  EXPECT_EQ(errorOf(replaced(kBase, "}\nMOTION", "}\n}\nMOTION")), "t.bvh:16:1: expected 'MOTION', found '}'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time:", "FrameTime:")), "t.bvh:18:1: expected 'Frame', found 'FrameTime:'");
}

TEST(BvhErrors, UnknownChannel) {
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 1 Zrotation", "CHANNELS 1 Wrotation")),
            "t.bvh:9:16: unknown channel 'Wrotation' (expected X/Y/Z position or rotation)");
  EXPECT_EQ(errorOf(replaced(kBase, "Yposition", "yposition")), "t.bvh:5:24: unknown channel 'yposition' (expected X/Y/Z position or rotation)");
  // A count larger than the names given runs into the next keyword.
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 3", "CHANNELS 4")), "t.bvh:6:3: unknown channel 'JOINT' (expected X/Y/Z position or rotation)");
}

TEST(BvhErrors, ChannelCountOutOfRange) {
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 3", "CHANNELS 7")), "t.bvh:5:12: expected a channel count from 0 to 6, found '7'");
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 3", "CHANNELS x")), "t.bvh:5:12: expected a channel count from 0 to 6, found 'x'");
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 3", "CHANNELS -1")), "t.bvh:5:12: expected a channel count from 0 to 6, found '-1'");
  EXPECT_EQ(errorOf(replaced(kBase, "CHANNELS 1 Z", "CHANNELS 1.0 Z")), "t.bvh:9:14: expected a channel count from 0 to 6, found '1.0'");
}

TEST(BvhErrors, OffsetNotANumber) {
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 1 0", "OFFSET 0 one 0")), "t.bvh:8:14: expected an OFFSET coordinate, found 'one'");
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 1 0", "OFFSET 0 1,5 0")), "t.bvh:8:14: expected an OFFSET coordinate, found '1,5'");
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 1 0", "OFFSET 0 1")), "t.bvh:9:5: expected an OFFSET coordinate, found 'CHANNELS'");
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 2 0", "OFFSET 0 2 inf")), "t.bvh:12:18: expected an OFFSET coordinate, found 'inf'");
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 0 0", "OFFSET 0 0 1e999")), "t.bvh:4:14: expected an OFFSET coordinate, found '1e999'");
}

TEST(BvhErrors, UnexpectedEndOfFile) {
  // The hierarchy stops after line 14: the root's closing brace is missing.
  const std::string cut = kBase.substr(0, kBase.find("}\nMOTION"));
  EXPECT_EQ(errorOf(cut), "t.bvh:15:1: unexpected end of file, expected JOINT, End Site or '}'");
  // Without a final newline the end of file is at the end of line 14.
  EXPECT_EQ(errorOf(cut.substr(0, cut.size() - 1)), "t.bvh:14:4: unexpected end of file, expected JOINT, End Site or '}'");
  // The closing brace is missing and MOTION follows.
  EXPECT_EQ(errorOf(replaced(kBase, "  }\n}\nMOTION", "  }\nMOTION")), "t.bvh:15:1: expected JOINT, End Site or '}', found 'MOTION'");
  // No MOTION section at all.
  EXPECT_EQ(errorOf(kBase.substr(0, kBase.find("MOTION"))), "t.bvh:16:1: unexpected end of file, expected 'MOTION'");
  EXPECT_EQ(errorOf(kBase.substr(0, kBase.find("Frame Time"))), "t.bvh:18:1: unexpected end of file, expected 'Frame'");
  EXPECT_EQ(errorOf(kBase.substr(0, kBase.find("0.5"))), "t.bvh:18:13: unexpected end of file, expected a frame time");
}

TEST(BvhErrors, FewerValuesThanDeclared) {
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8\n", "5 6 7\n")), "t.bvh:21:1: the file declares 2 frames of 4 channels but ends in frame 2");
  // Without a final newline the end of file is on line 20, after the last value.
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8\n", "5 6 7")), "t.bvh:20:6: the file declares 2 frames of 4 channels but ends in frame 2");
  EXPECT_EQ(errorOf(replaced(kBase, "1 2 3 4\n5 6 7 8\n", "")), "t.bvh:19:1: the file declares 2 frames of 4 channels but ends in frame 1");
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: 3")), "t.bvh:21:1: the file declares 3 frames of 4 channels but ends in frame 3");
}

TEST(BvhErrors, HugeFrameCountIsAnErrorNotAnAllocation) {
  // The declared count must not be trusted for allocation before the values are seen.
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: 2000000000")),
            "t.bvh:21:1: the file declares 2000000000 frames of 4 channels but ends in frame 3");
}

TEST(BvhErrors, MoreValuesThanDeclared) {
  // An extra value on the last frame's line makes that frame too long; on a line of its own, it is
  // one value more than the file declares.
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8\n", "5 6 7 8 9\n")), "t.bvh:20:9: frame 2 has more than 4 values; every frame needs 4 on one line");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8\n", "5 6 7 8\n9\n")), "t.bvh:21:1: more values than the 2 frames declared");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8\n", "5 6 7 8\n\n  x\n")), "t.bvh:22:3: more values than the 2 frames declared");
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: 1")), "t.bvh:20:1: more values than the 1 frame declared");
}

TEST(BvhErrors, BadFrameCount) {
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: -1")), "t.bvh:17:9: expected a frame count, found '-1'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: 2.5")), "t.bvh:17:9: expected a frame count, found '2.5'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frames: 2", "Frames: 99999999999")), "t.bvh:17:9: expected a frame count, found '99999999999'");
}

TEST(BvhErrors, NonNumericValue) {
  EXPECT_EQ(errorOf(replaced(kBase, "1 2 3 4", "1 2 x 4")), "t.bvh:19:5: expected a channel value, found 'x'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "5 6 7 8e")), "t.bvh:20:7: expected a channel value, found '8e'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "5 6 -- 8")), "t.bvh:20:5: expected a channel value, found '--'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "5 6 7 0x8")), "t.bvh:20:7: expected a channel value, found '0x8'");
}

TEST(BvhErrors, NonFiniteValue) {
  EXPECT_EQ(errorOf(replaced(kBase, "1 2 3 4", "1 2 nan 4")), "t.bvh:19:5: expected a channel value, found 'nan'");
  EXPECT_EQ(errorOf(replaced(kBase, "1 2 3 4", "1 NaN 3 4")), "t.bvh:19:3: expected a channel value, found 'NaN'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "5 6 7 inf")), "t.bvh:20:7: expected a channel value, found 'inf'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "-inf 6 7 8")), "t.bvh:20:1: expected a channel value, found '-inf'");
  EXPECT_EQ(errorOf(replaced(kBase, "5 6 7 8", "5 6 7 1e400")), "t.bvh:20:7: expected a channel value, found '1e400'");
}

TEST(BvhErrors, BadFrameTime) {
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time: 0.5", "Frame Time: 0")), "t.bvh:18:13: expected a frame time > 0 seconds, found '0'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time: 0.5", "Frame Time: -0.5")), "t.bvh:18:13: expected a frame time > 0 seconds, found '-0.5'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time: 0.5", "Frame Time: nan")), "t.bvh:18:13: expected a frame time > 0 seconds, found 'nan'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time: 0.5", "Frame Time: inf")), "t.bvh:18:13: expected a frame time > 0 seconds, found 'inf'");
  EXPECT_EQ(errorOf(replaced(kBase, "Frame Time: 0.5", "Frame Time: 0.5s")), "t.bvh:18:13: expected a frame time > 0 seconds, found '0.5s'");
}

TEST(BvhErrors, EndSiteWithChannels) {
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 2 0\n", "OFFSET 0 2 0\n      CHANNELS 1 Zrotation\n")),
            "t.bvh:13:7: expected '}' closing the End Site, found 'CHANNELS'");
  EXPECT_EQ(errorOf(replaced(kBase, "OFFSET 0 2 0\n", "OFFSET 0 2 0\n      JOINT Tip\n")),
            "t.bvh:13:7: expected '}' closing the End Site, found 'JOINT'");
}

TEST(BvhErrors, CrlfReportsTheSameLocations) {
  const std::vector<std::string> broken = {
      replaced(kBase, "CHANNELS 1 Zrotation", "CHANNELS 1 Wrotation"),
      replaced(kBase, "OFFSET 0 1 0", "OFFSET 0 one 0"),
      replaced(kBase, "5 6 7 8\n", "5 6 7\n"),
      replaced(kBase, "5 6 7 8\n", "5 6 7 8 9\n"),
      replaced(kBase, "ROOT Hips", "ROOT"),
      replaced(kBase, "JOINT Spine", "JOINT "),
      kBase.substr(0, kBase.find("}\nMOTION")),
  };
  for (const auto& text : broken) {
    const std::string lf = errorOf(text);
    EXPECT_NE(lf, "(no error)");
    EXPECT_EQ(errorOf(toCrlf(text)), lf);
  }
}

TEST(BvhErrors, ErrorCarriesItsParts) {
  try {
    (void)parseBvh(replaced(kBase, "1 2 3 4", "1 2 x 4"), "some/dir/clip.bvh");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.where().file, "some/dir/clip.bvh");
    EXPECT_EQ(e.where().line, 19);
    EXPECT_EQ(e.where().column, 5);
    EXPECT_EQ(e.message(), "expected a channel value, found 'x'");
  }
}

TEST(BvhErrors, LoadMissingFile) {
  const std::string path = cmuPath("no_such_clip.bvh");
  try {
    (void)loadBvh(path);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
  }
}

// A file nested far deeper than any skeleton (200 000 levels, as a hostile or broken file might be)
// is refused with a line and column, not a crash of the recursive reader.
TEST(BvhParse, NestingDeeperThanAnySkeletonIsRefused) {
  const int cap = hashire::motion::kMaxBvhDepth;
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  const int depth = 200000;
  for (int i = 0; i < depth; ++i) text += "JOINT J\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  for (int i = 0; i <= depth; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  try {
    parseBvh(text, "deep.bvh");
    FAIL() << "accepted";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "deep.bvh:" + std::to_string(6 + 4 * (cap - 1)) + ":1: joints nest deeper than " + std::to_string(cap) +
                                         " levels (a skeleton is a few dozen deep)");
  }
  // As deep as allowed still reads.
  std::string ok = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  for (int i = 0; i < cap - 1; ++i) ok += "JOINT J\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  for (int i = 0; i < cap; ++i) ok += "}\n";
  ok += "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  EXPECT_EQ(parseBvh(ok, "ok.bvh").joints.size(), static_cast<std::size_t>(cap));
}

}  // namespace
