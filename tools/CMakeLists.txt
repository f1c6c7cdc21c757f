# tools/: the hashire executable. One file per subcommand: its options, what it prints and its exit
# codes; the work is the libraries' (sequence/ for films).
# Everything but main() is a library (hashire_cli), linked by the executable.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The live page's files, embedded (tools/live/web_assets.h): rebuilt when one changes.
foreach(asset PAGE:index.html SCRIPT:live.js STYLE:live.css)
  string(REPLACE ":" ";" pair ${asset})
  list(GET pair 0 name)
  list(GET pair 1 file)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/live/web/${file} LIVE_${name})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/live/web/${file})
endforeach()
configure_file(live/web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)

add_library(hashire_cli STATIC
  cmd_analyze.cpp
  cmd_render_geometry.cpp
  cmd_bench.cpp
  cmd_export.cpp
  cmd_fit.cpp
  cmd_plan.cpp
  cmd_render.cpp
  cmd_sweep.cpp
  cmd_sample.cpp
  cmd_live.cpp
  live/live_server.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  command_line.cpp
  interruption.cpp
  render_options.cpp
  sweep_values.cpp
  progress_printer.cpp)

target_include_directories(hashire_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_cli PUBLIC hashire_sequence hashire_renderer hashire_geometry hashire_motion hashire_motion_fit
                      CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads PkgConfig::HTTPLIB PRIVATE hashire_warnings)
target_compile_definitions(hashire_cli PUBLIC HASHIRE_VERSION="${PROJECT_VERSION}" HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hashire main.cpp)
target_link_libraries(hashire PRIVATE hashire_cli hashire_warnings)
