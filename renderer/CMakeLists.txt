# renderer/: light and pixels, no commands. Geometry description in, images out.
find_package(Freetype REQUIRED)  # burn-in text (renderer/burn_in.*)
find_package(OpenEXR CONFIG REQUIRED)  # EXR written directly (renderer/exr_writer.h)
find_package(ZLIB REQUIRED)      # CRCs of PNG chunks (renderer/image_check.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)  # burn-in text decoding
# No OpenImageIO here: its calls are in libhashire_images.so (oiio/), which image_library.cpp loads on
# the first image, so that a command that writes none never maps OIIO's 250 libraries.
add_subdirectory(oiio)
add_library(hashire_renderer
  adaptive_sampling.cpp
  bare_trace.cpp
  burn_in.cpp
  camera.cpp
  camera_silhouette.cpp
  display_encoder.cpp
  embree_device.cpp
  exr_pixels.cpp
  exr_writer.cpp
  filtered_checker.cpp
  image_check.cpp
  image_format.cpp
  image_library.cpp
  image_output.cpp
  integrator.cpp
  open_ground.cpp
  packet/kernel_avx2.cpp
  packet/kernel_sse2.cpp
  packet/packet_scene.cpp
  quality_benchmark.cpp
  render_frame.cpp
  render_settings.cpp
  traceable_scene.cpp)
target_include_directories(hashire_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_renderer
  PUBLIC hashire_geometry embree glm::glm TBB::tbb
  PRIVATE OpenEXR::OpenEXR Freetype::Freetype PkgConfig::UTF8PROC ZLIB::ZLIB fmt::fmt ${CMAKE_DL_LIBS} hashire_warnings)
# Whatever links the renderer can load the image library: it is built first, and its build path is
# the loader's second place to look (the first is beside the executable).
add_dependencies(hashire_renderer hashire_images)
# The packet kernel's AVX2 build (packet/packet_scene.h): AVX2's instructions, never a fused multiply-add,
# so that it gives the bits of the SSE2 build; the CPU is asked before it runs. Optimised even in a
# Debug build: at -O0 the file would emit its own (AVX2) copies of the headers' trivial inline
# functions, which the linker may keep for everyone (tests/packet_isa.cmake checks there are none).
set_property(SOURCE packet/kernel_avx2.cpp APPEND PROPERTY COMPILE_OPTIONS -mavx2 -mno-fma $<$<CONFIG:Debug>:-O1>)
set_property(SOURCE image_library.cpp APPEND PROPERTY COMPILE_DEFINITIONS HASHIRE_IMAGE_LIBRARY_BUILD_PATH="$<TARGET_FILE:hashire_images>")
