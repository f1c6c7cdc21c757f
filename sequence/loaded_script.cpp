#include "sequence/loaded_script.h"

#include <cstdint>
#include <filesystem>

#include <fmt/format.h>

#include "base/text_file.h"
#include "sequence/model_loading.h"

namespace hashire::sequence {

std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

LoadedScript loadScript(const std::string& path, const std::string& modelsDir) {
  std::string text = readTextFile(path);
  motion::Script script = motion::parseScript(text, path);
  const std::string form = resolveRunningForm(modelsDir, script.settings.model);
  motion::RunningModel running = loadRunningModel(modelsDir, form);
  motion::JumpingModel jumping = loadJumpingModel(modelsDir);
  const std::filesystem::path dir(modelsDir);
  const std::string runningHash = fnv1a(readTextFile((dir / ("running_" + form + ".json")).string()));
  const std::string jumpingHash = fnv1a(readTextFile((dir / "jumping.json").string()));
  return LoadedScript{
      path, std::move(text), modelsDir, form, runningHash, jumpingHash, motion::Timeline(std::move(script), std::move(running), std::move(jumping))};
}

LoadedScript withSettings(const LoadedScript& base, const motion::ScriptSettings& settings) {
  motion::Script script = base.script();
  script.settings = settings;
  const motion::Timeline& t = base.timeline;
  return LoadedScript{base.path,
                      base.text,
                      base.modelsDir,
                      base.runningForm,
                      base.runningModelHash,
                      base.jumpingModelHash,
                      motion::Timeline(std::move(script), t.runningModel(), t.jumpingModel())};
}

}  // namespace hashire::sequence
