# motion/: bodies and words, no pixels. Rule enforced by tests/layering: nothing here includes an
# Embree or OIIO header.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)

# The runtime: BVH files, fitted models, the body. What the timeline and the renderer's caller use.
add_library(hashire_motion
  analysis/gait_metrics.cpp
  analysis/motion_analysis.cpp
  analysis/motion_frames.cpp
  body/body_dimensions.cpp
  body/leg_ik.cpp
  body/running_bounce.cpp
  body/bvh_skeleton.cpp
  body/model_poses.cpp
  body/skeleton.cpp
  bvh/bvh.cpp
  bvh/bvh_writer.cpp
  commands/command.cpp
  commands/command_parser.cpp
  commands/natural_language.cpp
  commands/paper_commands.cpp
  commands/text_input.cpp
  race/race.cpp
  script/script.cpp
  timeline/timeline.cpp
  timeline/timeline_pose.cpp
  timeline/timeline_flights.cpp
  timeline/timeline_resume.cpp
  timeline/timeline_root_drop.cpp
  timeline/timeline_bvh.cpp
  timeline/timeline_frames.cpp
  models/jumping_model.cpp
  models/model_files.cpp
  models/running_model.cpp)
target_include_directories(hashire_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_motion PUBLIC hashire_base hashire_geometry glm::glm fmt::fmt
                      PRIVATE nlohmann_json::nlohmann_json PkgConfig::UTF8PROC hashire_warnings)

# Fitting: captures → model parameters. Depends on the runtime, never the reverse (as ozz's offline
# library on its runtime).
add_library(hashire_motion_fit
  capture/sagittal.cpp
  fit/clip_manifest.cpp
  fit/fit_jumping.cpp
  fit/fit_models.cpp
  fit/fit_running.cpp
  fit/gait_events.cpp
  fit/harmonic_fit.cpp
  fit/least_squares.cpp)
target_include_directories(hashire_motion_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_motion_fit PUBLIC hashire_motion PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json hashire_warnings)
