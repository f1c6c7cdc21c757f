#include "sequence/loaded_script.h"

#include <cstdint>
#include <filesystem>

#include <fmt/format.h>

#include "base/check.h"
#include "base/text_file.h"
#include "base/user_error.h"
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
  return LoadedScript{path, std::move(text), modelsDir, form, runningHash, jumpingHash, motion::Race(script, running, jumping)};
}

LoadedScript withSettings(const LoadedScript& base, const motion::ScriptSettings& settings) {
  HASHIRE_CHECK(base.race.solo(), "withSettings: a race's settings are its runners'");
  motion::Script script = base.script();
  script.settings = settings;
  return LoadedScript{base.path,
                      base.text,
                      base.modelsDir,
                      base.runningForm,
                      base.runningModelHash,
                      base.jumpingModelHash,
                      motion::Race(script, base.runningModel(), base.jumpingModel())};
}

LoadedScript oneRunner(LoadedScript loaded) {
  if (loaded.race.solo() || loaded.race.size() != 1) return loaded;
  motion::Script script = loaded.race[0].script();
  script.runner.clear();
  script.runnerLine = 0;
  const motion::RunningModel running = loaded.runningModel();
  const motion::JumpingModel jumping = loaded.jumpingModel();
  loaded.race = motion::Race(script, running, jumping);
  return loaded;
}

const motion::Timeline& LoadedScript::runner(const std::string& name, const std::string& option) const {
  if (race.solo()) {
    if (!name.empty())
      throw UserError(SourceLocation{{}, 0, 0, option}, fmt::format("{} is not a race: it has one runner, no 'runner NAME:' blocks", path));
    return race[0];
  }
  std::string names;
  for (std::size_t i = 0; i < race.size(); ++i) names += (i ? ", " : "") + race.name(i);
  if (name.empty())
    throw UserError(SourceLocation{path, race[0].script().runnerLine, 1, {}},
                    fmt::format("a race of {} runners: choose one with {} NAME ({})", race.size(), option, names));
  if (const motion::Timeline* t = race.find(name)) return *t;
  throw UserError(SourceLocation{{}, 0, 0, option}, fmt::format("no runner {} in {} (its runners: {})", name, path, names));
}

}  // namespace hashire::sequence
