#pragma once
// The waist's vertical motion within one running step, as a spring–mass runner makes it: ballistic in
// flight (falling at exactly g), and in contact pushed up by a ground force that rises and falls as a
// half sine, as force plates show. The step's contact and flight times set everything: the take-off
// speed g·T_f/2 and the peak force π·g·(T_f + T_c)/(2·T_c). The waist is highest mid-flight and lowest
// mid-stance, and its acceleration stays within [−g, π·g·(T_f + T_c)/(2·T_c) − g].
//
// A sine at twice the stride frequency fitted to a capture has the same phase and a similar range, but
// it accelerates the falling waist faster than gravity at the top of every flight.

namespace hashire::motion {

// The vertical offset (m, zero mean over the step) a fraction `stepFraction` ∈ [0, 1) into a step
// that touches down at 0, with contact lasting `contactSeconds` of its `stepSeconds` (a contact as
// long as the step or longer has no flight).
double bounceOffset(double stepFraction, double contactSeconds, double stepSeconds);
// Its second derivative in time (m/s²).
double bounceAcceleration(double stepFraction, double contactSeconds, double stepSeconds);

}  // namespace hashire::motion

namespace hashire::motion {

// One contact that lands at −vIn (m/s, vIn ≥ 0 downwards) and takes off at +vOut after
// `contactSeconds`, `rise` metres above the height it landed at: the ground force a half sine with a
// skew (sin 2πτ/T) that makes the displacement come out right. Symmetric (vIn = vOut, rise 0) it is
// the bounce above. Height relative to the touch-down (m) and acceleration (m/s²) τ seconds in.
double contactHeight(double tau, double contactSeconds, double vIn, double vOut, double rise = 0.0);
double contactAcceleration(double tau, double contactSeconds, double vIn, double vOut, double rise = 0.0);
// The rise nearest `rise` for which the ground only pushes (the force c·sin πs + e·sin 2πs ≥ 0
// throughout: |e| ≤ c/2): a contact that lands fast and leaves slowly cannot also end where it began.
double nearestPushingRise(double contactSeconds, double vIn, double vOut, double rise);
// The largest acceleration of such a contact.
double peakContactAcceleration(double contactSeconds, double vIn, double vOut, double rise = 0.0);

}  // namespace hashire::motion
