#include "motion/fit/clip_manifest.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "base/json_document.h"
#include "base/user_error.h"
#include "motion/models/model_files.h"

namespace hashire::motion {

ClipManifest loadManifest(const std::string& folder) {
  const std::string path = (std::filesystem::path(folder) / "clips.json").string();
  if (!std::filesystem::is_directory(folder)) throw UserError(SourceLocation{folder, 0, 0, {}}, "not a folder");
  if (!std::filesystem::exists(path))
    throw UserError(SourceLocation{path, 0, 0, {}}, "missing: the folder needs a clips.json listing its runs and jumps");
  const JsonDocument doc = JsonDocument::load(path);
  JsonObject top(doc, doc.root(), "");
  ClipManifest m;
  m.folder = folder;
  m.metresPerUnit = top.number("metres_per_unit");
  if (!(m.metresPerUnit > 0)) top.fail("metres_per_unit", "expected a number > 0");
  if (const Json* skip = top.optional("skip_frames")) m.skipFrames = static_cast<int>(doc.integer(*skip, "skip_frames", 0, 1'000'000));
  const Json& clips = doc.array(top.required("clips"), "clips");
  if (clips.empty()) top.fail("clips", "expected a non-empty array");
  for (std::size_t i = 0; i < clips.size(); ++i) {
    JsonObject c(doc, clips[i], JsonDocument::index("clips", i));
    ClipEntry entry;
    entry.file = c.string("file");
    const std::string kind = c.string("kind");
    static constexpr const char* kKinds = "\"run\", \"jump\", \"start\" or \"running_jump\"";
    if (kind == "run")
      entry.kind = ClipKind::kRun;
    else if (kind == "jump")
      entry.kind = ClipKind::kJump;
    else if (kind == "start")
      entry.kind = ClipKind::kStart;
    else if (kind == "running_jump")
      entry.kind = ClipKind::kRunningJump;
    else
      c.fail("kind", fmt::format("expected {}, found \"{}\"", kKinds, kind));
    entry.subject = entry.file.substr(0, entry.file.find('_'));
    c.read("subject", entry.subject);
    if (entry.subject.empty()) c.fail("subject", "expected a non-empty string");
    if (const Json* t = c.optional("frame_time")) {
      entry.frameTime = doc.number(*t, c.field("frame_time"));
      if (!(entry.frameTime > 0.0)) c.fail("frame_time", "expected a number of seconds > 0");
    }
    c.finish();
    m.clips.push_back(entry);
  }
  top.finish();
  return m;
}

const ClipEntry* findClip(const ClipManifest& manifest, const std::string& file) {
  for (const ClipEntry& c : manifest.clips)
    if (c.file == file) return &c;
  return nullptr;
}

}  // namespace hashire::motion
