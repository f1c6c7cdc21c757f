# renderer/: light and pixels, no commands. Geometry description in, images out.
find_package(Freetype REQUIRED)  # burn-in text (renderer/burn_in.*)
find_package(ZLIB REQUIRED)      # CRCs of PNG chunks (renderer/image_check.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)  # burn-in text decoding
add_library(hashire_renderer
  adaptive_sampling.cpp
  bare_trace.cpp
  burn_in.cpp
  camera.cpp
  embree_device.cpp
  exr_pixels.cpp
  filtered_checker.cpp
  image_check.cpp
  image_output.cpp
  integrator.cpp
  open_ground.cpp
  quality_benchmark.cpp
  render_frame.cpp
  render_settings.cpp
  traceable_scene.cpp)
target_include_directories(hashire_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_renderer
  PUBLIC hashire_geometry embree glm::glm TBB::tbb
  PRIVATE OpenImageIO::OpenImageIO Freetype::Freetype PkgConfig::UTF8PROC ZLIB::ZLIB fmt::fmt hashire_warnings)
