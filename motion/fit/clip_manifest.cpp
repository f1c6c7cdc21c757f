#include "motion/fit/clip_manifest.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "motion/models/model_files.h"

namespace hashire::motion {

ClipManifest loadManifest(const std::string& folder) {
  const std::string path = (std::filesystem::path(folder) / "clips.json").string();
  if (!std::filesystem::is_directory(folder)) throw UserError(SourceLocation{folder, 0, 0, {}}, "not a folder");
  if (!std::filesystem::exists(path))
    throw UserError(SourceLocation{path, 0, 0, {}}, "missing: the folder needs a clips.json listing its runs and jumps");
  const auto fail = [&](const std::string& field, const std::string& m) { throw UserError(SourceLocation{path, 0, 0, field}, m); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readTextFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's byte offset → line and column, and its message without the "[json.exception…]" prefix.
    const std::string text = readTextFile(path);
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) text[i] == '\n' ? (++line, column = 1) : ++column;
    std::string what = e.what();
    if (const auto at = what.find("column "); at != std::string::npos)
      if (const auto colon = what.find(": ", at); colon != std::string::npos) what = what.substr(colon + 2);
    throw UserError(SourceLocation{path, line, column, {}}, "invalid JSON: " + what);
  } catch (const nlohmann::json::exception& e) {
    fail("", std::string("invalid JSON: ") + e.what());
  }
  ClipManifest m;
  m.folder = folder;
  if (!j.is_object()) fail("", "expected an object");
  for (const auto& [key, value] : j.items())
    if (key != "metres_per_unit" && key != "skip_frames" && key != "clips")
      fail(key, "unknown field (expected one of: metres_per_unit, skip_frames, clips)");
  if (!j.contains("metres_per_unit") || !j["metres_per_unit"].is_number() || !(j["metres_per_unit"].get<double>() > 0))
    fail("metres_per_unit", "expected a number > 0");
  m.metresPerUnit = j["metres_per_unit"].get<double>();
  if (j.contains("skip_frames")) {
    if (!j["skip_frames"].is_number_integer() || j["skip_frames"].get<int>() < 0) fail("skip_frames", "expected an integer >= 0");
    m.skipFrames = j["skip_frames"].get<int>();
  }
  if (!j.contains("clips") || !j["clips"].is_array() || j["clips"].empty()) fail("clips", "expected a non-empty array");
  for (std::size_t i = 0; i < j["clips"].size(); ++i) {
    const auto& c = j["clips"][i];
    const std::string at = fmt::format("clips[{}]", i);
    if (!c.is_object() || !c.contains("file") || !c["file"].is_string()) fail(at + ".file", "expected a file name");
    static constexpr const char* kKinds = "\"run\", \"jump\", \"start\" or \"running_jump\"";
    if (!c.contains("kind") || !c["kind"].is_string()) fail(at + ".kind", fmt::format("expected {}", kKinds));
    for (const auto& [key, value] : c.items())
      if (key != "file" && key != "kind" && key != "subject" && key != "frame_time")
        fail(at + "." + key, "unknown field (expected one of: file, kind, subject, frame_time)");
    const std::string kind = c["kind"].get<std::string>();
    ClipEntry entry;
    entry.file = c["file"].get<std::string>();
    if (kind == "run")
      entry.kind = ClipKind::kRun;
    else if (kind == "jump")
      entry.kind = ClipKind::kJump;
    else if (kind == "start")
      entry.kind = ClipKind::kStart;
    else if (kind == "running_jump")
      entry.kind = ClipKind::kRunningJump;
    else
      fail(at + ".kind", fmt::format("expected {}, found \"{}\"", kKinds, kind));
    if (c.contains("subject")) {
      if (!c["subject"].is_string() || c["subject"].get<std::string>().empty()) fail(at + ".subject", "expected a non-empty string");
      entry.subject = c["subject"].get<std::string>();
    } else {
      entry.subject = entry.file.substr(0, entry.file.find('_'));
    }
    if (c.contains("frame_time")) {
      if (!c["frame_time"].is_number() || !(c["frame_time"].get<double>() > 0.0) || !std::isfinite(c["frame_time"].get<double>()))
        fail(at + ".frame_time", "expected a number of seconds > 0");
      entry.frameTime = c["frame_time"].get<double>();
    }
    m.clips.push_back(entry);
  }
  return m;
}

const ClipEntry* findClip(const ClipManifest& manifest, const std::string& file) {
  for (const ClipEntry& c : manifest.clips)
    if (c.file == file) return &c;
  return nullptr;
}

}  // namespace hashire::motion
