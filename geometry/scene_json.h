#pragma once
// Reading and writing the geometry description as JSON (schema: docs/geometry.md; the bench scene
// ../shared/bench/pose.json is an example). Reading is strict: unknown fields, wrong types and bad
// values are UserErrors naming the file and the field, or the line:column of a syntax error.

#include <string>

#include "geometry/scene_description.h"

namespace hashire {

// `file` is only used in error messages.
SceneDescription sceneFromJson(const std::string& text, const std::string& file);
SceneDescription loadScene(const std::string& path);

// Writes every field (defaults included), so the file alone reproduces the render.
std::string sceneToJson(const SceneDescription& scene);

}  // namespace hashire
