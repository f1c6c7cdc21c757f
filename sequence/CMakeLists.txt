# sequence/: a script rendered as a film. Above motion/ and renderer/ (it joins them), below tools/
# (which only parses options, prints and chooses exit codes). Rule enforced by tests/layering: nothing
# here includes a tools/ header.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft)
find_package(Freetype REQUIRED)
add_library(hashire_sequence STATIC
  frame_claim.cpp
  frame_metadata.cpp
  frame_pattern.cpp
  frame_scene.cpp
  frame_selection.cpp
  live/live_session.cpp
  live/live_view.cpp
  loaded_script.cpp
  model_loading.cpp
  movie.cpp
  render_sequence.cpp
  resolved_settings.cpp
  sequence_benchmark.cpp
  race_benchmark.cpp
  timeline_benchmark.cpp
  sequence_limits.cpp
  report/analysis_report.cpp
  report/contact_sheet.cpp
  report/fit_report.cpp
  report/line_plot.cpp
  report/sweep_report.cpp)
target_include_directories(hashire_sequence PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_sequence PUBLIC hashire_renderer hashire_geometry hashire_motion fmt::fmt Threads::Threads
                      PRIVATE hashire_motion_fit nlohmann_json::nlohmann_json PkgConfig::CAIRO Freetype::Freetype hashire_warnings)
target_compile_definitions(hashire_sequence PUBLIC HASHIRE_VERSION="${PROJECT_VERSION}" HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
