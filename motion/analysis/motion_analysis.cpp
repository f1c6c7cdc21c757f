#include "motion/analysis/motion_analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace hashire::motion {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

double horizontalDistance(glm::dvec3 a, glm::dvec3 b) { return std::hypot(a.x - b.x, a.z - b.z); }

struct Clearance {
  double ankle = 0.0, ball = 0.0, tip = 0.0;
  double lowest() const { return std::min({ankle, ball, tip}); }
};

// Each foot's clearance per frame. An exact floor gives each point's planted height; a capture's
// floor is not level nor its joints rigid on it (104_06's floor falls 4 cm over its 5 m, and its
// balls sit 5 cm up standing but 3 cm running), so each point's floor there is the lowest it comes
// within kFloorWindowSeconds either side: the stance nearest in time.
std::vector<Clearance> clearances(const MotionFrames& m, int side) {
  const auto& f = m.frames;
  const int n = static_cast<int>(f.size());
  std::vector<Clearance> out(static_cast<std::size_t>(n));
  if (m.floor.exact) {
    for (int i = 0; i < n; ++i) {
      const FootPoints& p = f[static_cast<std::size_t>(i)].feet[side];
      out[static_cast<std::size_t>(i)] = {p.ankle.y - m.floor.ankleHeight, p.ball.y - m.floor.ballHeight, p.tip.y - m.floor.tipHeight};
    }
    return out;
  }
  const int w = std::max(1, static_cast<int>(std::lround(kFloorWindowSeconds / m.frameTime)));
  for (int i = 0; i < n; ++i) {
    Clearance low{1e30, 1e30, 1e30};
    for (int k = std::max(0, i - w); k <= std::min(n - 1, i + w); ++k) {
      const FootPoints& p = f[static_cast<std::size_t>(k)].feet[side];
      low = {std::min(low.ankle, p.ankle.y), std::min(low.ball, p.ball.y), std::min(low.tip, p.tip.y)};
    }
    const FootPoints& p = f[static_cast<std::size_t>(i)].feet[side];
    out[static_cast<std::size_t>(i)] = {p.ankle.y - low.ankle, p.ball.y - low.ball, p.tip.y - low.tip};
  }
  return out;
}

// For one point of one foot over a stance: where it touched (its first frame in contact) and how far
// it then moved horizontally while in contact.
struct PointSlide {
  bool touched = false;
  glm::dvec3 at{0.0};
  double slide = 0.0;
  void add(glm::dvec3 p, bool inContact) {
    if (!inContact) return;
    if (!touched) touched = true, at = p;
    slide = std::max(slide, horizontalDistance(p, at));
  }
};

// The rotation angle (degrees) between two rotations.
double angleBetween(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 r = glm::transpose(a) * b;
  const double c = std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * kDegrees;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

double gmdSkatingRatio(const MotionFrames& m) {
  constexpr double kFps = 20.0, kHeight = 0.05, kVelocity = 0.5;
  constexpr int kWindow = 5;
  const auto& f = m.frames;
  const double duration = m.frameTime * static_cast<double>(f.size() - 1);
  const int n = static_cast<int>(std::floor(duration * kFps + 1e-9)) + 1;
  if (n < 2) return 0.0;
  const Floor floor = calibratedFloor(f);
  // The balls at 20 fps, linearly interpolated.
  std::vector<std::array<glm::dvec3, 2>> balls(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double x = std::min(k / kFps / m.frameTime, static_cast<double>(f.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(x), f.size() - 2);
    const double w = x - static_cast<double>(i);
    for (int s = 0; s < 2; ++s) balls[static_cast<std::size_t>(k)][s] = (1.0 - w) * f[i].feet[s].ball + w * f[i + 1].feet[s].ball;
  }
  std::vector<bool> skating(static_cast<std::size_t>(n - 1), false);
  for (int s = 0; s < 2; ++s) {
    std::vector<double> velocity(static_cast<std::size_t>(n - 1));
    for (int k = 0; k + 1 < n; ++k)
      velocity[static_cast<std::size_t>(k)] =
          horizontalDistance(balls[static_cast<std::size_t>(k + 1)][s], balls[static_cast<std::size_t>(k)][s]) * kFps;
    for (int k = 0; k + 1 < n; ++k) {
      double sum = 0.0;  // scipy's uniform_filter1d(size 5, mode 'constant'): centred, zeros outside
      for (int d = -kWindow / 2; d <= kWindow / 2; ++d)
        if (k + d >= 0 && k + d < n - 1) sum += velocity[static_cast<std::size_t>(k + d)];
      const double average = sum / kWindow;
      const double h0 = balls[static_cast<std::size_t>(k)][s].y - floor.ballHeight,
                   h1 = balls[static_cast<std::size_t>(k + 1)][s].y - floor.ballHeight;
      const bool contact = h0 < kHeight && h1 < kHeight;
      if (contact && velocity[static_cast<std::size_t>(k)] > kVelocity && average > kVelocity) skating[static_cast<std::size_t>(k)] = true;
    }
  }
  return static_cast<double>(std::count(skating.begin(), skating.end(), true)) / static_cast<double>(n - 1);
}

MotionReport analyseMotion(const MotionFrames& m) {
  const auto& f = m.frames;
  const int n = static_cast<int>(f.size());
  const double dt = m.frameTime;
  MotionReport r;
  r.source = m.source;
  r.fps = 1.0 / dt;
  r.frames = n;
  r.duration = dt * (n - 1);
  r.floor = m.floor;

  // Contacts and stances.
  std::array<std::vector<Clearance>, 2> clearance;
  std::array<std::vector<bool>, 2> contact;
  const int bridge = static_cast<int>(std::lround(kMinLiftSeconds / dt));
  for (int s = 0; s < 2; ++s) {
    clearance[s] = clearances(m, s);
    for (const Clearance& c : clearance[s]) contact[s].push_back(c.lowest() < kTouchMetres);
    // A lift shorter than kMinLiftSeconds between two touches is noise on a planted foot.
    for (int i = 1; i < n; ++i) {
      if (contact[s][i] || !contact[s][i - 1]) continue;
      int j = i;
      while (j < n && !contact[s][j]) ++j;
      if (j < n && j - i < bridge)
        for (int k = i; k < j; ++k) contact[s][k] = true;
      i = j;
    }
  }
  std::vector<std::pair<int, int>> stanceFrames;  // first and last frame of each stance, as r.stances
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < n;) {
      if (!contact[s][i]) {
        ++i;
        continue;
      }
      int j = i;
      PointSlide ankle, ball;
      while (j < n && contact[s][j]) {
        ankle.add(f[j].feet[s].ankle, clearance[s][j].ankle < kContactMetres);
        ball.add(f[j].feet[s].ball, clearance[s][j].ball < kContactMetres);
        ++j;
      }
      StanceReport st;
      st.side = s;
      st.planted = ankle.touched || ball.touched;
      st.start = i * dt, st.end = (j - 1) * dt;
      st.whole = i > 0 && j < n;
      st.ankleSlide = ankle.slide, st.ballSlide = ball.slide, st.slide = std::max(ankle.slide, ball.slide);
      st.ballAtTouch = f[i].feet[s].ball;
      r.stances.push_back(st);
      stanceFrames.push_back({i, j - 1});
      i = j;
    }
  // In time order (right and left interleaved).
  std::vector<std::size_t> order(r.stances.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.stances[a].start < r.stances[b].start; });
  {
    std::vector<StanceReport> sorted;
    std::vector<std::pair<int, int>> sortedFrames;
    for (std::size_t i : order) sorted.push_back(r.stances[i]), sortedFrames.push_back(stanceFrames[i]);
    r.stances = std::move(sorted), stanceFrames = std::move(sortedFrames);
  }
  std::vector<double> slides, contacts;
  // Slides count over every stance (a jump's take-off and landing stances are cut by the clip),
  // contact times over whole ones.
  for (const StanceReport& st : r.stances) {
    slides.push_back(st.slide), r.slideMax = std::max(r.slideMax, st.slide);
    if (st.whole) contacts.push_back(st.end - st.start + dt);
    if (!st.planted) ++r.unplantedStances;
  }
  r.slideMean = mean(slides);
  r.contactSeconds = mean(contacts);
  r.skatingRatio = gmdSkatingRatio(m);
  if (m.floor.exact) {
    double deepest = 0.0;
    for (const AnalysisFrame& a : f)
      for (const FootPoints& foot : a.feet) {
        // hashire's foot is a capsule from the heel to the ball: its lowest point is one radius below
        // the lower end.
        double low = foot.ball.y - m.floor.soleRadius;
        if (foot.hasHeel) low = std::min(low, foot.heel.y - m.floor.soleRadius);
        deepest = std::max(deepest, -low);
      }
    r.penetration = deepest;
  }

  // Per-frame series: waist speed and vertical acceleration by central differences over ±h frames.
  const int h = std::max(1, static_cast<int>(std::lround(kDifferenceSeconds / dt)));
  r.series.resize(static_cast<std::size_t>(n));
  bool anyAcceleration = false;
  for (int i = 0; i < n; ++i) {
    SeriesPoint& p = r.series[static_cast<std::size_t>(i)];
    const AnalysisFrame& a = f[static_cast<std::size_t>(i)];
    p.time = i * dt;
    p.waistHeight = a.waist.y;
    const int lo = std::max(0, i - h), hi = std::min(n - 1, i + h);
    p.waistSpeed = hi > lo ? horizontalDistance(f[hi].waist, f[lo].waist) / ((hi - lo) * dt) : 0.0;
    if (i - h >= 0 && i + h < n) {
      p.waistVerticalAcceleration = (f[i + h].waist.y - 2.0 * a.waist.y + f[i - h].waist.y) / ((h * dt) * (h * dt));
      r.waistVerticalAccelerationMin =
          anyAcceleration ? std::min(r.waistVerticalAccelerationMin, p.waistVerticalAcceleration) : p.waistVerticalAcceleration;
      r.waistVerticalAccelerationMax =
          anyAcceleration ? std::max(r.waistVerticalAccelerationMax, p.waistVerticalAcceleration) : p.waistVerticalAcceleration;
      anyAcceleration = true;
    }
    for (int s = 0; s < 2; ++s) p.clearance[s] = clearance[s][i].lowest(), p.contact[s] = contact[s][i];
    // The trunk (waist to shoulder centre) against the vertical, in the pelvis's facing.
    glm::dvec3 right = a.rightHip - a.leftHip;
    right.y = 0.0;
    const double width = glm::length(right);
    right = width > 0.0 ? right / width : glm::dvec3(0, 0, 1);
    const glm::dvec3 forward = glm::cross(glm::dvec3(0, 1, 0), right);
    const glm::dvec3 trunk = a.shoulderCentre - a.waist;
    p.trunkForwardDeg = std::atan2(glm::dot(trunk, forward), trunk.y) * kDegrees;
    p.trunkLateralDeg = std::atan2(glm::dot(trunk, right), trunk.y) * kDegrees;
  }
  std::vector<double> forwardLean;
  for (const SeriesPoint& p : r.series) {
    forwardLean.push_back(p.trunkForwardDeg);
    r.trunkLateralMaxDeg = std::max(r.trunkLateralMaxDeg, std::abs(p.trunkLateralDeg));
  }
  r.trunkForwardMeanDeg = mean(forwardLean);
  r.trunkForwardMinDeg = *std::min_element(forwardLean.begin(), forwardLean.end());
  r.trunkForwardMaxDeg = *std::max_element(forwardLean.begin(), forwardLean.end());

  // Steps: from a strike to the other foot's next strike. Strikes are stance starts the clip saw.
  std::vector<std::pair<int, int>> strikes;  // (frame, side)
  for (std::size_t k = 0; k < r.stances.size(); ++k)
    if (stanceFrames[k].first > 0) strikes.push_back({stanceFrames[k].first, r.stances[k].side});
  std::vector<double> stepSeconds, flights, ranges, highest, flightMinusStance;
  for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
    const auto [i0, s0] = strikes[k];
    const auto [i1, s1] = strikes[k + 1];
    if (s0 == s1 || (i1 - i0) * dt > kMaxStepSeconds || (i1 - i0) * dt < kMinStepSeconds) continue;
    StepReport step;
    step.start = i0 * dt, step.seconds = (i1 - i0) * dt;
    double lowY = 1e30, highY = -1e30, flightSum = 0.0, contactSum = 0.0;
    int flightCount = 0, contactCount = 0, highAt = i0;
    for (int i = i0; i < i1; ++i) {
      const double y = f[i].waist.y;
      lowY = std::min(lowY, y);
      if (y > highY) highY = y, highAt = i;
      if (!contact[0][i] && !contact[1][i])
        flightSum += y, ++flightCount;
      else
        contactSum += y, ++contactCount;
    }
    step.flightSeconds = flightCount * dt;
    step.waistRange = highY - lowY;
    step.highestAt = static_cast<double>(highAt - i0) / (i1 - i0);
    if (flightCount > 0 && contactCount > 0) step.waistFlightMinusStance = flightSum / flightCount - contactSum / contactCount;
    r.steps.push_back(step);
    stepSeconds.push_back(step.seconds), flights.push_back(step.flightSeconds), ranges.push_back(step.waistRange);
    highest.push_back(step.highestAt);
    if (flightCount > 0) ++r.stepsWithFlight;
    if (step.waistFlightMinusStance) flightMinusStance.push_back(*step.waistFlightMinusStance);
  }
  if (!stepSeconds.empty()) r.cadence = 60.0 / mean(stepSeconds);
  r.flightSeconds = mean(flights);
  r.waistRange = mean(ranges);
  r.waistHighestAt = mean(highest);
  if (!flightMinusStance.empty()) r.waistFlightMinusStance = mean(flightMinusStance);

  // Strides: one foot's strike to its next, with the waist's horizontal speed within.
  std::vector<double> lengths;
  for (int s = 0; s < 2; ++s) {
    int previous = -1;
    glm::dvec3 previousBall{0.0};
    for (std::size_t k = 0; k < r.stances.size(); ++k) {
      if (r.stances[k].side != s || stanceFrames[k].first == 0) continue;
      const int i1 = stanceFrames[k].first;
      if (previous >= 0 && (i1 - previous) * dt <= kMaxStrideSeconds && (i1 - previous) * dt >= 2.0 * kMinStepSeconds) {
        StrideReport stride;
        stride.side = s;
        stride.start = previous * dt, stride.seconds = (i1 - previous) * dt;
        stride.length = horizontalDistance(r.stances[k].ballAtTouch, previousBall);
        std::vector<double> speeds;
        for (int i = std::max(previous, h); i <= std::min(i1, n - 1 - h); ++i) speeds.push_back(r.series[static_cast<std::size_t>(i)].waistSpeed);
        if (!speeds.empty()) {
          stride.meanSpeed = mean(speeds);
          stride.minSpeed = *std::min_element(speeds.begin(), speeds.end());
          stride.maxSpeed = *std::max_element(speeds.begin(), speeds.end());
          if (stride.meanSpeed > 0.0)
            r.waistSpeedDeviation =
                std::max({r.waistSpeedDeviation, stride.maxSpeed / stride.meanSpeed - 1.0, 1.0 - stride.minSpeed / stride.meanSpeed});
        }
        r.strides.push_back(stride);
        lengths.push_back(stride.length);
      }
      previous = i1;
      previousBall = r.stances[k].ballAtTouch;
    }
  }
  std::sort(r.strides.begin(), r.strides.end(), [](const StrideReport& a, const StrideReport& b) { return a.start < b.start; });
  r.strideLength = mean(lengths);

  // The largest change of any joint's rotation between consecutive frames.
  for (std::size_t i = 1; i < m.rotations.size(); ++i)
    for (std::size_t j = 0; j < m.rotations[i].size(); ++j) {
      const double a = angleBetween(m.rotations[i - 1][j], m.rotations[i][j]);
      if (a > r.largestJointChangeDeg)
        r.largestJointChangeDeg = a, r.largestJointChangeJoint = m.jointNames[j], r.largestJointChangeTime = static_cast<double>(i) * dt;
    }
  return r;
}

}  // namespace hashire::motion
