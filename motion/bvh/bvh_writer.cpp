#include "motion/bvh/bvh_writer.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "base/check.h"

namespace hashire::motion {

namespace {

const char* channelName(BvhChannel c) {
  switch (c) {
    case BvhChannel::Xposition: return "Xposition";
    case BvhChannel::Yposition: return "Yposition";
    case BvhChannel::Zposition: return "Zposition";
    case BvhChannel::Xrotation: return "Xrotation";
    case BvhChannel::Yrotation: return "Yrotation";
    case BvhChannel::Zrotation: return "Zrotation";
  }
  HASHIRE_CHECK(false, "writeBvh: unknown channel {}", static_cast<int>(c));
}

// Six decimals; a value that rounds to zero is written "0.000000", never "-0.000000", so that equal
// poses give equal text.
void appendNumber(std::string& out, double v) {
  const std::size_t at = out.size();
  fmt::format_to(std::back_inserter(out), "{:.6f}", v);
  if (out[at] == '-' && out.find_first_not_of("0.", at + 1) == std::string::npos) out.erase(at, 1);
}

class Writer {
 public:
  explicit Writer(const BvhClip& clip) : clip_(clip), children_(clip.joints.size()) {
    HASHIRE_CHECK(!clip.joints.empty() && clip.joints[0].parent == -1, "writeBvh: the first joint must be the root");
    HASHIRE_CHECK(clip.frameTime > 0.0 && std::isfinite(clip.frameTime), "writeBvh: the frame time must be > 0 s (got {})", clip.frameTime);
    for (std::size_t j = 0; j < clip.joints.size(); ++j) {
      const BvhJoint& joint = clip.joints[j];
      HASHIRE_CHECK(j == 0 || (joint.parent >= 0 && static_cast<std::size_t>(joint.parent) < j),
                    "writeBvh: joint {} ('{}') needs a parent listed before it", j, joint.name);
      HASHIRE_CHECK(joint.name.find_first_of("\r\n") == std::string::npos && (joint.endSite || !joint.name.empty()),
                    "writeBvh: joint {} has no name that fits on a line", j);
      HASHIRE_CHECK(!joint.endSite || (joint.channels.empty() && j != 0), "writeBvh: an End Site has no channels and is not the root");
      if (j > 0) {
        HASHIRE_CHECK(!clip.joints[static_cast<std::size_t>(joint.parent)].endSite, "writeBvh: an End Site has no children");
        children_[static_cast<std::size_t>(joint.parent)].push_back(j);
      }
      for (std::size_t c = 0; c < joint.channels.size(); ++c)
        HASHIRE_CHECK(joint.firstChannel >= 0 && joint.firstChannel + static_cast<int>(c) < clip.channelCount,
                      "writeBvh: joint '{}' has channels outside the frame", joint.name);
    }
  }

  std::string text() {
    out_ = "HIERARCHY\n";
    joint(0, 0);
    const int frames = clip_.frameCount();
    fmt::format_to(std::back_inserter(out_), "MOTION\nFrames: {}\nFrame Time: {}\n", frames, clip_.frameTime);
    // Values in the order the joints are written, which is the order a reader assigns channels in;
    // a clip built with another channel layout still writes a file that reads back as the same motion.
    for (int f = 0; f < frames; ++f) {
      const double* v = clip_.frame(f);
      bool first = true;
      for (const std::size_t j : order_)
        for (std::size_t c = 0; c < clip_.joints[j].channels.size(); ++c) {
          if (!first) out_ += ' ';
          first = false;
          appendNumber(out_, v[clip_.joints[j].firstChannel + static_cast<int>(c)]);
        }
      out_ += '\n';
    }
    return std::move(out_);
  }

 private:
  void joint(std::size_t j, int depth) {
    const BvhJoint& joint = clip_.joints[j];
    const std::string indent(static_cast<std::size_t>(depth), '\t');
    if (j == 0)
      out_ += "ROOT " + joint.name + "\n";
    else if (joint.endSite)
      out_ += indent + "End Site\n";
    else
      out_ += indent + "JOINT " + joint.name + "\n";
    out_ += indent + "{\n" + indent + "\tOFFSET";
    for (int i = 0; i < 3; ++i) appendNumber(out_ += ' ', joint.offset[i]);
    out_ += '\n';
    if (!joint.endSite) {
      order_.push_back(j);
      out_ += fmt::format("{}\tCHANNELS {}", indent, joint.channels.size());
      for (const BvhChannel c : joint.channels) (out_ += ' ') += channelName(c);
      out_ += '\n';
    }
    for (const std::size_t child : children_[j]) this->joint(child, depth + 1);
    out_ += indent + "}\n";
  }

  const BvhClip& clip_;
  std::vector<std::vector<std::size_t>> children_;
  std::vector<std::size_t> order_;  // joints with channels, as written
  std::string out_;
};

}  // namespace

std::string writeBvh(const BvhClip& clip) { return Writer(clip).text(); }

}  // namespace hashire::motion
