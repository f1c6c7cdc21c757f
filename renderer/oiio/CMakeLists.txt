# libhashire_images.so: every call into OpenImageIO, loaded by the process on its first image
# (renderer/image_library.h says why). A module, not linked by anything: hashire and the tests find
# it beside the executable or at its build path (renderer/image_library.cpp). Built into tools/,
# beside hashire. Only its entry point is exported, so that loading it binds one symbol of ours.
add_library(hashire_images MODULE
  library_entry.cpp
  oiio_jpeg.cpp
  oiio_read.cpp
  oiio_tile_sheet.cpp
  oiio_write.cpp
  # The display encoder and the format test, compiled here too (the executable keeps its own copies:
  # the reports' plots, and EXR, which it writes itself).
  ../display_encoder.cpp
  ../image_format.cpp)
set_target_properties(hashire_images PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(hashire_images PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_images PRIVATE OpenImageIO::OpenImageIO glm::glm fmt::fmt hashire_warnings)
