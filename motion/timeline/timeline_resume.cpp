// Resuming a simulation: a script that agrees with an earlier one up to some moment has the same
// motion up to it, because every step of the simulation depends only on the steps before it and the
// commands given by then. So a timeline keeps what the simulation carried at each checkpoint, and a
// later script's timeline starts from the last checkpoint before the scripts part, with copies of
// everything before it. The post passes (root drop, flights) look a little ahead and behind; they
// keep what no later step can change and redo the rest (timeline_root_drop.cpp, timeline_flights.cpp).

#include <algorithm>

#include "motion/timeline/timeline.h"

namespace hashire::motion {

namespace {

template <typename T>
std::vector<T> prefix(const std::vector<T>& all, std::size_t count) {
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(count, all.size()))};
}

}  // namespace

Timeline::Checkpoint Timeline::checkpoint(int step, const MotionState& s, std::size_t next, const std::deque<int>& waiting) const {
  Checkpoint c;
  c.step = step;
  c.state = s;
  c.carry = carry_;
  c.nextEvent = next;
  c.waiting.assign(waiting.begin(), waiting.end());
  c.footsteps = footsteps_.size(), c.jumps = jumps_.size(), c.leaps = leaps_.size(), c.warnings = warnings_.size();
  for (int side = 0; side < 2; ++side)
    if (carry_.openStep[side] >= 0) c.open[side] = footsteps_[static_cast<std::size_t>(carry_.openStep[side])];
  return c;
}

int Timeline::checkpointFor(const Script& script) const {
  // The settings shape every step (the body, the starting speed, its warning's line).
  ScriptSettings mine = script_.settings, theirs = script.settings;
  mine.duration.reset(), theirs.duration.reset();
  auto myLines = script_.settingLines, theirLines = script.settingLines;
  myLines.erase("duration"), theirLines.erase("duration");
  if (mine != theirs || script.file != script_.file || myLines != theirLines) return -1;
  std::size_t common = 0;
  while (common < script.events.size() && common < script_.events.size() && script.events[common] == script_.events[common]) ++common;
  const double dt = 1.0 / kStepsPerSecond, end = initialDuration(script);
  for (auto index = static_cast<int>(checkpoints_.size()) - 1; index >= 0; --index) {
    const Checkpoint* c = &checkpoints_[static_cast<std::size_t>(index)];
    // Every step before the checkpoint must have run alike in both: the same commands taken by then
    // (the simulation takes an event at the first step t with its time ≤ t + 1e-9), none of the new
    // script's later ones due yet, and none of those steps past the new script's end.
    const double last = (c->step - 1) * dt;
    if (c->nextEvent > common) continue;
    if (c->nextEvent < script.events.size() && script.events[c->nextEvent].time <= last + 1e-9) continue;
    if (last > end + 1e-9) continue;
    return index;
  }
  return -1;
}

Timeline::Timeline(const Timeline& earlier, Script script)
    : script_(std::move(script)),
      running_(earlier.running_),
      jumping_(earlier.jumping_),
      body_(BodyDimensions::fromHeight(script_.settings.bodyHeight)) {
  const int index = earlier.checkpointFor(script_);
  if (index < 0) {
    buildFromStart();
    return;
  }
  const Checkpoint* from = &earlier.checkpoints_[static_cast<std::size_t>(index)];
  const auto step = static_cast<std::size_t>(from->step);
  resumedFrom_ = from->step / kStepsPerSecond;
  stand_ = earlier.stand_;
  // Shared with `earlier` up to the checkpoint (SharedSeries): copies of pointers, not of the steps.
  steps_ = earlier.steps_;
  steps_.truncate(step);
  jumps_ = prefix(earlier.jumps_, from->jumps);
  leaps_ = prefix(earlier.leaps_, from->leaps);
  warnings_ = prefix(earlier.warnings_, from->warnings);
  footsteps_ = prefix(earlier.footsteps_, from->footsteps);
  for (int side = 0; side < 2; ++side)
    if (from->carry.openStep[side] >= 0) footsteps_[static_cast<std::size_t>(from->carry.openStep[side])] = from->open[side];
  // The checkpoint resumed from is taken again as the simulation passes it.
  checkpoints_ = earlier.checkpoints_;
  checkpoints_.truncate(static_cast<std::size_t>(index));
  reachNeed_ = earlier.reachNeed_, modelHeight_ = earlier.modelHeight_, contact_ = earlier.contact_;
  reachNeed_.truncate(step), modelHeight_.truncate(step), contact_.truncate(step);
  rootDrop_ = earlier.rootDrop_;
  flights_ = earlier.flights_;
  flightCorrection_ = earlier.flightCorrection_;
  simulate(from);
  measureSteps(step);
  planRootDrop(step);
  planFlights(step, rootDropKept(step));
}

}  // namespace hashire::motion
