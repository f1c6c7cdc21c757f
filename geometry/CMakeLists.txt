# The geometry description: what motion/ produces and renderer/ consumes (schema: docs/geometry.md).
add_library(hashire_geometry scene_description.cpp scene_json.cpp)
target_include_directories(hashire_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hashire_geometry PUBLIC hashire_base glm::glm fmt::fmt PRIVATE hashire_warnings)
