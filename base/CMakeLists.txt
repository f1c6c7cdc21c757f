add_library(hashire_base INTERFACE)
target_include_directories(hashire_base INTERFACE ${PROJECT_SOURCE_DIR})
