// Wheel synchronisation for the built-in pure-pursuit controller: the share of the wanted wheel
// speeds both wheels can follow when one motor spins up slower than the other.
#pragma once

#include "robot/api/readings.hpp"

namespace ab {

// The least, over the wheels, of the progress each has made towards its set-point (a wheel still
// turning the wrong way has made none) plus `lead_rad_s`, relative to the set-point; at most 1.
// Scaling both set-points by it makes the faster wheel wait for the slower one, so the base keeps
// the wanted curvature instead of swinging about the slow wheel. Set-points within the lead of
// zero do not limit it.
double wheelSyncShare(const WheelSpeeds& wanted, const WheelSpeeds& measured, double lead_rad_s);

}  // namespace ab
