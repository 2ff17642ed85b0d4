#include "airground/control/trajectory/trapezoidal_profile.h"

#include <algorithm>
#include <cmath>

#include "../validation.h"

namespace airground::control {

Result<TrapezoidalProfile> TrapezoidalProfile::create(double length, double max_speed,
                                                      double max_acceleration) {
  for (Status s : {detail::requireNonNegative("length", length),
                   detail::requirePositive("max_speed", max_speed),
                   detail::requirePositive("max_acceleration", max_acceleration)})
    if (!s) return s.error();
  TrapezoidalProfile p;
  p.length_ = length;
  p.acceleration_ = max_acceleration;
  // A triangle when the two ramps to max_speed would be longer than the segment.
  p.peak_speed_ = std::min(max_speed, std::sqrt(length * max_acceleration));
  p.ramp_time_ = p.peak_speed_ / max_acceleration;
  const double ramp_length = 0.5 * p.peak_speed_ * p.ramp_time_;
  p.cruise_time_ = p.peak_speed_ > 0.0 ? std::max(0.0, (length - 2.0 * ramp_length) / p.peak_speed_) : 0.0;
  return p;
}

ProfileSample TrapezoidalProfile::sample(double t) const {
  const double T = duration();
  t = std::clamp(t, 0.0, T);
  const double a = acceleration_;
  const double ramp_length = 0.5 * peak_speed_ * ramp_time_;
  ProfileSample s;
  if (t >= T) {
    s.distance = length_;  // exact arrival
  } else if (t < ramp_time_) {
    s = {0.5 * a * t * t, a * t, a};
  } else if (t < ramp_time_ + cruise_time_) {
    s = {ramp_length + peak_speed_ * (t - ramp_time_), peak_speed_, 0.0};
  } else {
    const double r = T - t;  // time left: the braking ramp mirrored
    s = {length_ - 0.5 * a * r * r, a * r, -a};
  }
  return s;
}

}  // namespace airground::control
