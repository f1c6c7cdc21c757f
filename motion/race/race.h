#pragma once
// The runners of one film. A one-runner script is a race of one; a race script (`runner NAME:`
// blocks, docs/races.md) or a sweep's variants side by side (`sweep --race`) are several. Each runner
// has a timeline of their own, simulated alone (runners do not see each other), and all of them last
// as long as the longest: a runner who finishes early stands until the film ends.

#include <array>
#include <string>
#include <vector>

#include "motion/timeline/timeline.h"

namespace hashire::motion {

class Race {
 public:
  // The runners of `script`, with one pair of models for all.
  Race(const Script& script, const RunningModel& running, const JumpingModel& jumping);
  // Runners already simulated (a sweep's variants); `film` is the script whose film settings (fps,
  // camera) the race is shown with. Names must be distinct and non-empty when there are several.
  Race(Script film, std::vector<Timeline> runners);

  // A race of one: the script's own timeline, its script with every event.
  bool solo() const { return runners_.size() == 1 && runners_.front().script().runner.empty(); }
  std::size_t size() const { return runners_.size(); }
  const Timeline& operator[](std::size_t i) const { return runners_[i]; }
  const std::vector<Timeline>& runners() const { return runners_; }
  // Empty for a race of one made from a one-runner script.
  const std::string& name(std::size_t i) const { return runners_[i].script().runner; }
  // The script as read: its file, and the film's settings (fps, duration, camera) that every runner shares.
  const Script& film() const { return film_; }
  // The runner called `name`, or nullptr.
  const Timeline* find(const std::string& name) const;

  double duration() const { return runners_.front().duration(); }
  int frameCount() const { return runners_.front().frameCount(); }

 private:
  void equalDurations();

  Script film_;
  std::vector<Timeline> runners_;
};

// The suit colour the race's runner number `index` wears: their `colour`, or for runners after the
// first kRaceColours in turn; nullopt for the scene's own `body` material.
std::optional<std::array<double, 3>> raceColour(const Timeline& runner, std::size_t index);

}  // namespace hashire::motion
