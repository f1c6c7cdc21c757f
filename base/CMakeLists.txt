# base/: what every library shares: user errors, reading JSON and other files, atomically writing files.
add_library(hashire_base json_document.cpp)
target_include_directories(hashire_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_base PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE hashire_warnings)
