#include "sequence/frame_scene.h"

namespace hashire::sequence {

using namespace hashire::motion;

ObliqueOrthographicCamera frameCamera(const Timeline& timeline, double t) {
  const auto& settings = timeline.script().settings;
  const MotionState s = timeline.stateAt(settings.camera == "tracking" ? t : 0.0);
  ObliqueOrthographicCamera camera;
  camera.target = {s.position.x, 0.55 * timeline.body().height, s.position.z};
  camera.azimuth_deg = settings.cameraAzimuth;
  camera.elevation_deg = settings.cameraElevation;
  camera.view_height = settings.cameraViewHeight;
  return camera;
}

SceneDescription frameScene(const Timeline& timeline, double t) {
  SceneDescription scene;
  appendBodyGeometry(markers(timeline.poseAt(t), timeline.body()), timeline.body(), scene.capsules, scene.spheres);
  scene.camera = frameCamera(timeline, t);
  return scene;
}

std::vector<SceneDescription> shutterScenes(const Timeline& timeline, double t, double shutterSeconds) {
  std::vector<SceneDescription> instants;
  const int n = shutterSeconds > 0.0 ? kShutterInstants : 1;
  for (int k = 0; k < n; ++k) {
    const double at = n == 1 ? t : t + shutterSeconds * (static_cast<double>(k) / (n - 1) - 0.5);
    instants.push_back(frameScene(timeline, at));
  }
  // One camera per frame, at the frame's own time.
  const auto camera = frameCamera(timeline, t);
  for (auto& s : instants) s.camera = camera;
  return instants;
}

}  // namespace hashire::sequence
