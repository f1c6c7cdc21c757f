# motion/: bodies and words, no pixels. Rule enforced by tests/layering: nothing here includes an
# Embree or OIIO header.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(hashire_motion
  bvh/bvh.cpp
  capture/sagittal.cpp
  fit/fit_running.cpp
  fit/gait_events.cpp
  fit/harmonic_fit.cpp
  models/running_model.cpp)
target_include_directories(hashire_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_motion PUBLIC hashire_base hashire_geometry glm::glm fmt::fmt PRIVATE Eigen3::Eigen hashire_warnings)
