#pragma once
// A BVH motion capture file (Biovision hierarchy): the joint tree with offsets and channels, and the
// frames of channel values. Reads any well-formed file — ROOT/JOINT/End Site, any channel order and
// count per joint, LF or CRLF — and rejects malformed ones with file:line:column errors.

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace hashire::motion {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhJoint {
  std::string name;  // End Sites are named "<parent>_End"
  int parent = -1;   // index into BvhClip::joints; −1 for the root
  glm::dvec3 offset{0.0};
  std::vector<BvhChannel> channels;
  int firstChannel = 0;  // index of channels[0] in a frame's values
  bool endSite = false;
};

struct BvhClip {
  std::string source;            // file name, for messages
  std::vector<BvhJoint> joints;  // parents always precede children
  int channelCount = 0;
  double frameTime = 0.0;      // seconds
  std::vector<double> values;  // frameCount() × channelCount, row-major

  int frameCount() const { return channelCount > 0 ? static_cast<int>(values.size()) / channelCount : 0; }
  const double* frame(int f) const { return values.data() + static_cast<std::size_t>(f) * channelCount; }
  // Index of the joint with this name, or −1.
  int find(const std::string& name) const;
  // Like find(), but a missing joint is a UserError naming the file and the joint.
  int require(const std::string& name) const;
};

// Joints may nest at most this deep (the root is level 0): real skeletons are a few dozen deep, and
// the reader recurses per level.
constexpr int kMaxBvhDepth = 256;

BvhClip parseBvh(const std::string& text, const std::string& file);
BvhClip loadBvh(const std::string& path);

// World transforms of every joint for one frame (in the file's units and axes): joint j's
// worldFromJoint[j] maps its local frame to world; its position is the last column.
std::vector<glm::dmat4> worldFromJoints(const BvhClip& clip, int frame);
std::vector<glm::dvec3> jointPositions(const BvhClip& clip, int frame);

}  // namespace hashire::motion
