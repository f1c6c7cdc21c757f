#pragma once
// Which pixels' camera samples might meet a body: every capsule and sphere projected by the
// orthographic camera (over the shutter, the hull of where it is at two successive instants, which
// holds every position Embree interpolates between them) and widened by the filter's reach and a
// pixel of margin, rasterised once per frame. The packet kernel asks it before the body's box: the box of a
// runner covers about four times the pixels the runner does, and most of the camera rays it lets
// through call Embree only to miss.
//
// Conservative: a pixel it leaves out has no sample whose ray meets a body, so asking it changes
// no pixel (CameraSilhouette.* tests; PacketTrace.* compare whole frames with the scalar path).

#include <cstdint>
#include <vector>

#include "renderer/camera.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

class CameraSilhouette {
 public:
  // `parts`: TraceableScene::bodyParts, instant by instant.
  CameraSilhouette(const std::vector<std::vector<BodyPart>>& parts, const OrthographicCamera& camera, int width, int height);

  // One byte a pixel, row by row: non-zero where a body may be seen.
  const std::uint8_t* pixels() const { return covered_.data(); }
  bool mayBeSeen(int px, int py) const { return covered_[static_cast<std::size_t>(py) * width_ + px] != 0; }
  double coverage() const;  // the share of pixels it keeps

 private:
  int width_, height_;
  std::vector<std::uint8_t> covered_;
};

}  // namespace hashire::render
