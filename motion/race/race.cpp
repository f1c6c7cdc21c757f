#include "motion/race/race.h"

#include <algorithm>

#include "base/check.h"

namespace hashire::motion {

Race::Race(const Script& script, const RunningModel& running, const JumpingModel& jumping) : film_(script) {
  if (!script.isRace()) {
    runners_.emplace_back(script, running, jumping);
    return;
  }
  film_.runners.clear();  // each runner's script lives in their timeline
  for (const Script& runner : script.runners) runners_.emplace_back(runner, running, jumping);
  equalDurations();
}

Race::Race(Script film, std::vector<Timeline> runners) : film_(std::move(film)), runners_(std::move(runners)) {
  HASHIRE_CHECK(!runners_.empty(), "Race: no runners");
  if (runners_.size() > 1)
    for (std::size_t i = 0; i < runners_.size(); ++i) {
      HASHIRE_CHECK(!name(i).empty(), "Race: runner {} has no name", i);
      for (std::size_t j = 0; j < i; ++j) HASHIRE_CHECK(name(i) != name(j), "Race: two runners are called {}", name(i));
    }
  equalDurations();
}

void Race::equalDurations() {
  // Without a duration each runner's film ends when their motion is at rest; the race's when the
  // last one's is. The others are resumed to that end (their motion before it is unchanged).
  double longest = 0.0;
  for (const auto& r : runners_) longest = std::max(longest, r.duration());
  for (auto& r : runners_) {
    if (r.duration() == longest) continue;
    Script longer = r.script();
    longer.settings.duration = longest;
    r = Timeline(r, std::move(longer));
  }
}

const Timeline* Race::find(const std::string& name) const {
  for (const auto& r : runners_)
    if (r.script().runner == name) return &r;
  return nullptr;
}

std::optional<std::array<double, 3>> raceColour(const Timeline& runner, std::size_t index) {
  if (const auto& own = runner.script().settings.colour) return own;
  if (index == 0) return std::nullopt;
  return kRaceColours[(index - 1) % kRaceColours.size()];
}

}  // namespace hashire::motion
