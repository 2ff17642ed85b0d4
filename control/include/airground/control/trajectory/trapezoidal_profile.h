#pragma once
// Rest-to-rest trapezoidal speed profile along a straight segment (paper section III.A.2):
// accelerate at a_max, cruise at v_max, decelerate at a_max; a triangle when the segment
// is too short to reach v_max. Arrival at the segment's end is exact at duration().

#include "airground/core/result.h"

namespace airground::control {

/// Arc length, speed and acceleration along the segment at one time.
struct ProfileSample {
  double distance = 0.0;      ///< s(t) [m], in [0, length]
  double speed = 0.0;         ///< ṡ(t) [m/s], in [0, peakSpeed()]
  double acceleration = 0.0;  ///< s̈(t) [m/s²], in {−a_max, 0, a_max}
};

class TrapezoidalProfile {
public:
  /// length ≥ 0 [m]; max_speed and max_acceleration > 0. Fails naming the argument.
  static Result<TrapezoidalProfile> create(double length, double max_speed,
                                           double max_acceleration);

  double length() const { return length_; }
  double duration() const { return 2.0 * ramp_time_ + cruise_time_; }
  /// The highest speed reached: max_speed, or √(length·a_max) for a triangle.
  double peakSpeed() const { return peak_speed_; }
  /// Sample at time t [s]; t is clamped to [0, duration()].
  ProfileSample sample(double t) const;

private:
  TrapezoidalProfile() = default;
  double length_ = 0.0;
  double acceleration_ = 0.0;
  double peak_speed_ = 0.0;
  double ramp_time_ = 0.0;
  double cruise_time_ = 0.0;
};

}  // namespace airground::control
