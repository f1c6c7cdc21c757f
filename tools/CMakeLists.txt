# tools/: the hashire executable. One file per subcommand; argument parsing and exit codes live here.
add_executable(hashire
  main.cpp
  cmd_render_geometry.cpp
  cmd_bench.cpp
  cmd_export.cpp
  cmd_fit.cpp
  cmd_plan.cpp
  cmd_render.cpp
  frame_pattern.cpp
  cmd_sample.cpp
  model_loading.cpp
  render_options.cpp
  script_scene.cpp
  report/line_plot.cpp
  text_output.cpp)
target_link_libraries(hashire PRIVATE hashire_renderer hashire_geometry hashire_motion hashire_motion_fit OpenImageIO::OpenImageIO CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json hashire_warnings)
target_compile_definitions(hashire PRIVATE HASHIRE_VERSION="${PROJECT_VERSION}"
                                           HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
