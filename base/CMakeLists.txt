# base/: what every library shares: user errors, reading and atomically writing files. Header-only.
add_library(hashire_base INTERFACE)
target_include_directories(hashire_base INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_base INTERFACE fmt::fmt)
