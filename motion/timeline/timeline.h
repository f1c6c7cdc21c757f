#pragma once
// Turns a command script into motion, in the way film and game locomotion does: the root's path from
// the commands and the captured dynamics, footprints planned along it, and the legs placed on them by
// inverse kinematics, while the fitted models drive everything else (docs/motion.md, "Locomotion").
//
// A state machine (standing, running, turning, stopping, jumping) is simulated at kStepsPerSecond:
// - speed follows its target as fast as bounded acceleration and jerk allow (kMaxAccelerationMs2,
//   kMaxBrakingMs2, kMaxJerkMs3); the trunk leans by tan φ = a/g; the stride phase is ∫ω(v)dt, so
//   cadence rises with speed as the model says;
// - a start pushes off from standing: the left foot steps first while the right stays planted, with
//   a walk's double support at low speed (kWalkingStanceFraction); the posture blends from standing
//   to running over kStartBlendSeconds;
// - a stop brakes over several steps, then plants the next foot that lands and brings the other beside
//   it while the waist glides to rest above them;
// - heading turns at a rate that keeps the lateral acceleration within kMaxLateralAccelerationMs2 (a
//   faster runner turns on a wider arc), the body leaning by tan φ = v·ψ̇/g with its roll rate at most
//   kMaxRollDegPerS; a turn eases out (kTurnEasingRadPerS2), so a small one leans less;
// - a jump from standing is the fitted standing jump; asked for while running, it is a leap out of
//   the run (LeapInstance), and the runner runs on; commands during a jump or a stop's last steps
//   wait for them to finish.
// Each foot touches down where the model puts it at that instant and stays there (a footprint) until
// the model lifts it, or the leg can no longer reach it; between footprints it swings as the model
// swings it, corrected smoothly from the last footprint to the next. Wherever no foot is planted the
// waist flies on a parabola (timeline_flights.cpp).
// Conventions: heading 0 = +X, counter-clockwise seen from above; the body's right is +Z at heading 0.

#include <array>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "motion/body/leg_ik.h"
#include "motion/body/model_poses.h"
#include "motion/script/script.h"
#include "motion/timeline/shared_series.h"

namespace hashire::motion {

constexpr double kStepsPerSecond = 240.0;
constexpr double kGravity = 9.81;
// Speed changes: the start of 104_06 reaches 9.5 km/h at 3.5 m/s² (hashire fit's report), leaning its
// trunk up to 18° (tan⁻¹(3.5/9.81) = 19.6°).
constexpr double kMaxAccelerationMs2 = 3.5;
constexpr double kMaxBrakingMs2 = 3.0;
// Without a duration, a film lasts until the motion is at rest: at most this long after the last command.
constexpr double kMaxUnsettledSeconds = 600.0;
constexpr double kGentleBrakingMs2 = 0.5 * kMaxBrakingMs2;
constexpr double kMaxJerkMs3 = 10.0;  // the trunk's lean a/g then changes at most ≈ 58°/s
// A stop plants the next foot that lands once the speed is below this, and gathers the other to it.
constexpr double kGatherSpeedMs = 1.2;
constexpr double kJumpBlendSeconds = 0.3;
// A jump out of a run (a leap): its distance is the waist's travel in the air, its flight between
// kMinLeapFlightFactor × the run's own and kMaxLeapFlightSeconds; the take-off and landing stances
// last as long as the legs need to keep the waist's acceleration within kMaxLegThrustMs2, up to
// kMaxLeapStanceFactor × the run's, which bounds the flight a slower run can launch.
constexpr double kMinLeapFlightFactor = 1.5, kMaxLeapFlightSeconds = 0.6;
constexpr double kMaxLegThrustMs2 = 25.0;
constexpr double kMaxLeapStanceFactor = 2.0, kMaxLeapStanceTravel = 1.5;
// The take-off leg leaves the ground extended: the waist takes off this much higher than it landed
// on that stance, and lands at the run's height.
constexpr double kLeapTakeOffRiseMetres = 0.06;
// A jump's waist meets its parabola over this long before take-off, and after landing (which the
// legs absorb over a longer time than they push).
constexpr double kJumpTakeOffMatchSeconds = 0.3, kJumpLandingMatchSeconds = 0.45;
// Turning.
constexpr double kMaxYawDegPerS = 120.0;
constexpr double kMaxLateralAccelerationMs2 = 4.5;
constexpr double kMaxRollDegPerS = 60.0;
constexpr double kTurnEasingRadPerS2 = 1.0;  // how fast a turn's yaw rate may slow towards its end
// The swing foot's lowest point stays at least this far above the ground through the middle of the
// swing, rising to it over the first eighth (and coming down over the last) at about 2.5 m/s.
constexpr double kSwingClearanceMetres = 0.08;
// A walk's stance fraction (double support); a start's first steps take it from standing.
constexpr double kWalkingStanceFraction = 0.6;
// A start blends the posture from standing to running over this long: 104_06 takes 0.76 s from
// setting off to steady running (hashire fit's report).
constexpr double kStartBlendSeconds = 0.8;
constexpr double kForever = std::numeric_limits<double>::infinity();
// The deepest push-off the leg's reach may ask of a planted foot (sole pitch from flat); a foot the
// leg cannot reach even so lifts off (the stance ends at full extension).
constexpr double kDeepestPushOffDeg = -75.0;
constexpr double kLiftReachFraction = 0.99;
// A command that waits (for a jump to land, a stop's last steps) longer than this is warned of, with
// the time it takes effect.
constexpr double kReportedWaitSeconds = 0.05;

struct TimelineWarning {
  int line = 0;
  std::string message;
};

// What the runner is doing, with its names: English (`plan`, EXR metadata) and Japanese (the
// burn-in, as the paper's screen).
enum class Activity { kStanding, kRunning, kTurning, kStopping, kJumping };
const char* englishName(Activity activity);   // "standing", "running", "turning", "stopping", "jumping"
const char* japaneseName(Activity activity);  // 停止中, 走行中, 旋回中, 減速中, 跳躍中

// The simulation's state at one instant.
struct MotionState {
  double time = 0.0;
  Activity state = Activity::kStanding;
  double speedKmh = 0.0;             // the waist's speed along its path
  double runWeight = 0.0;            // the posture: 0 standing … 1 running
  double phase = 0.0;                // stride phase, radians (0 = right foot touch-down)
  bool stepping = false;             // the feet follow the stride phase
  double heading = 0.0;              // radians
  double yawRate = 0.0;              // radians per second
  double lean = 0.0;                 // into the turn, radians (positive = to the left)
  double forwardAcceleration = 0.0;  // m/s², along the heading
  glm::dvec3 position{0.0};          // the path: the waist's ground point before the lean (y = 0)
  int jump = -1;                     // index into jumps() while jumping from standing
  int leap = -1;                     // index into leaps while jumping out of a run
  int event = -1;                    // the script event most recently applied
};

struct JumpInstance {
  double start = 0.0, distance = 1.0;
  glm::dvec3 from{0.0};
  double heading = 0.0;
};

// A jump out of a run: the take-off stance (the run's stance, lengthened for the launch), a flight
// in which the stride phase slows so that the swinging leg reaches forward for the landing, and the
// landing stance; the waist's height follows contactHeight / the parabola over them.
struct LeapInstance {
  int side = -1;                                             // the take-off foot
  double takeOff = 0.0;                                      // its touch-down (s)
  double phase = 0.0;                                        // the stride phase then
  double stanceFraction = 0.0, runContact = 0.0;             // the run's
  double contact = 0.0, flight = 0.0, landingContact = 0.0;  // s
  double vIn = 0.0, vOut = 0.0;                              // vertical speeds (m/s) into the take-off and out of it
  double vLand = 0.0;                                        // downwards, into the landing
  double landingRise = 0.0;                                  // the waist's lift-off above its touch-down on the landing stance
  double speedKmh = 0.0;
};

// One foot's contact with the ground: planted on `print` from `down` to `up` (seconds).
struct Footstep {
  int side = 0;  // 0 right, 1 left
  double down = 0.0, up = kForever;
  Footprint print;
  // The planted ankle less the model's, at touch-down and at lift-off: how far the swings into and
  // out of this footstep are corrected.
  glm::dvec3 landCorrection{0.0}, liftCorrection{0.0};
  // The planted foot's pitch less the model's at lift-off (push-off lifting the heel further for the
  // leg's reach): the swing hands it back to the model.
  double liftPitchCorrection = 0.0;
};

class Timeline {
 public:
  // The timeline keeps its own copies of the script and the models (a few kilobytes): it never refers
  // to its caller's.
  Timeline(Script script, RunningModel running, JumpingModel jumping);
  // The timeline of `script` with `earlier`'s models: bit for bit what the constructor above builds,
  // but resuming `earlier`'s simulation from its last checkpoint before the two scripts part (the
  // first command that differs, or the end of the shorter duration). The live session rebuilds its
  // timeline this way at every command, so that a command typed an hour in costs the seconds after
  // it, not the hour. A script whose settings (other than its duration) differ, or whose commands
  // stand on other lines from the first (a `duration` line added above them), starts from 0.
  Timeline(const Timeline& earlier, Script script);

  double duration() const { return duration_; }
  // Frames at the script's fps from 0 to the duration, both ends included.
  int frameCount() const;
  const std::vector<TimelineWarning>& warnings() const { return warnings_; }
  const Script& script() const { return script_; }
  const RunningModel& runningModel() const { return running_; }
  const JumpingModel& jumpingModel() const { return jumping_; }
  const BodyDimensions& body() const { return body_; }
  // Every footstep, in order of touch-down.
  const std::vector<Footstep>& footsteps() const { return footsteps_; }
  const std::vector<JumpInstance>& jumps() const { return jumps_; }  // standing jumps, in order
  const std::vector<LeapInstance>& leaps() const { return leaps_; }  // jumps out of a run, in order
  // Where this timeline's simulation began (s): 0, or the checkpoint it resumed an earlier one's from.
  double resumedFrom() const { return resumedFrom_; }

  // The state at time t (clamped to [0, duration]), interpolated between simulation steps.
  MotionState stateAt(double t) const;
  // The whole body at time t, in the world, legs on their footprints.
  BodyPose poseAt(double t) const;
  // The body as the models alone put it (legs from their angles, no footprints, no root drop).
  BodyPose modelPoseAt(double t) const { return modelPose(stateAt(t)); }

 private:
  // A stop's last steps: the waist glides from where it was when the first foot planted to rest
  // above both feet.
  struct Glide {
    bool active = false;
    double start = 0.0, seconds = 0.0, fromWeight = 0.0;
    glm::dvec3 from{0.0}, to{0.0}, velocity{0.0}, acceleration{0.0};
    int planted = -1;  // the footstep that planted first
    bool gathered = false;
  };
  enum class Wait : char { kJump, kLeap, kStop };
  // What the simulation carries from one step to the next besides the MotionState: the targets the
  // commands set, what waits for its moment, and the feet.
  struct Carry {
    double targetSpeed = 0.0, targetHeading = 0.0;
    bool wantRunning = false, resumeAfterJump = false;
    double pendingJump = -1.0;  // distance of a jump waiting for the stop to finish
    double pendingLeap = -1.0;  // distance of a jump out of a run waiting for the next touch-down
    int pendingLeapLine = 0;
    Manner pendingLeapManner = Manner::kPlain;  // gentle/forceful: the shortest/longest leap, unwarned
    double brakingMs2 = kMaxBrakingMs2;         // a gentle stop (そっと止まって) brakes at half the rate
    double startedAt = 0.0;                     // when the current run began (its posture blend)
    Glide glide;
    std::array<int, 2> openStep{-1, -1};            // each foot's footstep while it is planted
    std::array<bool, 2> liftedEarly{false, false};  // out of reach before its stance was over
    Wait waitingFor = Wait::kJump;                  // what the commands waiting now wait for
  };
  // Everything the simulation had at the start of one step: resuming from it continues exactly as
  // the first run did. The vectors it had are kept by their lengths (what is pushed is not changed
  // after), except the planted feet's footsteps, which lift-off completes: those are copied.
  struct Checkpoint {
    int step = 0;
    MotionState state;
    Carry carry;
    std::size_t nextEvent = 0;
    std::vector<int> waiting;  // events that arrived while busy, in order
    std::size_t footsteps = 0, jumps = 0, leaps = 0, warnings = 0;
    std::array<Footstep, 2> open;
  };
  // One flight of the feet made ballistic (timeline_flights.cpp): steps a…b in the air, the parabola
  // from the contact step before (at ta, height ha, rising at vUp), and the changes of speed its ends
  // hand to the contacts over `before` and `after` seconds.
  struct Flight {
    std::size_t a = 0, b = 0;
    double ta = 0.0, tb = 0.0, ha = 0.0, vUp = 0.0, dvOut = 0.0, dvIn = 0.0, before = 0.0, after = 0.0;
  };

  static constexpr int kCheckpointSteps = 240;  // a second: resuming costs at most a second more
  // The duration before the simulation runs: the script's, or 3 s after its last command (then
  // lengthened until the motion settles).
  static double initialDuration(const Script& script);
  void buildFromStart();  // the simulation and its post passes, from step 0
  void begin();           // the initial targets, and the warning for a speed setting out of the model's range
  // From the start, or from `from` (its vectors' prefixes already copied into this timeline).
  void simulate(const Checkpoint* from);
  // The index of the checkpoint a timeline of `script` can resume from, or -1.
  int checkpointFor(const Script& script) const;
  Checkpoint checkpoint(int step, const MotionState& s, std::size_t next, const std::deque<int>& waiting) const;
  void apply(const ScriptEvent& event, MotionState& s, int index);
  void stepGait(MotionState& s);
  void beginJump(MotionState& s);
  void stepJump(MotionState& s);
  // reachNeed_, modelHeight_ and contact_ for steps `from` on (those before are kept).
  void measureSteps(std::size_t from);
  // The waist's drop for reach, step by step, for the steps whose smoothing window reaches `from`
  // (the first step whose reach need may differ from the one rootDrop_ was smoothed from).
  void planRootDrop(std::size_t from);
  static std::size_t rootDropKept(std::size_t sameNeed);  // how many steps' drops a change from step sameNeed on leaves
  // timeline_flights.cpp: every flight of the feet ballistic. Contacts are as flights_ was planned
  // from before step sameContact, and heights before sameHeight: the flights that depend on no
  // later step are kept.
  void planFlights(std::size_t sameContact, std::size_t sameHeight);
  void applyFlight(const Flight& flight, std::size_t from);                             // its corrections at steps `from` on
  double carriedHeight(std::size_t k) const { return modelHeight_[k] - rootDrop_[k]; }  // before planFlights
  BodyPose modelPose(const MotionState& s) const;
  Angles blendedAngles(const MotionState& s, int side) const;
  double modelSpeed(double speedKmh) const;
  double stanceFraction(double speedKmh) const;
  double jumpHeight(double distance, double secondsIntoJump) const;
  void beginLeap(MotionState& s, int side);
  double leapPhaseRate(const MotionState& s, double runRate) const;
  double leapHeight(const LeapInstance& leap, double t, double touchDownHeight) const;
  // Where the model puts a foot at this state, as a footprint facing `yaw` (the rocker's pitch taken
  // off, so that the planted foot is where the model's is).
  Footprint modelFootprint(const MotionState& s, int side, double yaw) const;
  Footstep& plant(const MotionState& s, int side, const Footprint* print = nullptr);
  void lift(const MotionState& s, Footstep& step);
  // The foot on its footprint at the model's pitch, or pitched further onto its ball where the leg
  // could not reach it otherwise; `pitch` (optional) receives the pitch used.
  LegPose plantedFoot(const Footstep& step, const BodyPose& model, double* pitch = nullptr) const;
  bool outOfReach(const Footstep& step, const BodyPose& model) const;
  LegPose swingingFoot(int side, double t, const BodyPose& model, const PelvisFrame& pelvis) const;
  double rootDropAt(double t) const;

  Script script_;
  RunningModel running_;
  JumpingModel jumping_;
  BodyDimensions body_;
  BodyPose stand_;  // the jumping model's first instant (the capture's quiet stance)
  double duration_ = 0.0, resumedFrom_ = 0.0;
  SharedSeries<MotionState> steps_;  // one per simulation step (shared with the timelines resumed from this one)
  std::vector<JumpInstance> jumps_;
  std::vector<LeapInstance> leaps_;
  std::vector<Footstep> footsteps_;
  std::vector<TimelineWarning> warnings_;
  Carry carry_;
  // Every kCheckpointSteps, what the simulation carried into that step: a timeline of a script that
  // differs only later resumes from one (Timeline(earlier, script)).
  SharedSeries<Checkpoint, 64> checkpoints_;
  // The post passes' per-step inputs that depend only on that step and the footsteps planted then
  // (so a resumed timeline keeps them up to its checkpoint): what the planted feet need the waist
  // lowered by, the model's waist height, and whether a foot is on the ground (2: a standing jump).
  SharedSeries<double> reachNeed_, modelHeight_;
  SharedSeries<char> contact_;
  std::vector<Flight> flights_;            // planFlights' parabolas, in order
  SharedSeries<double> flightCorrection_;  // per simulation step (m), added
  SharedSeries<double> rootDrop_;          // per simulation step (m), taken off
};

}  // namespace hashire::motion
