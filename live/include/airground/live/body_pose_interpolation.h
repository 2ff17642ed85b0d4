#pragma once
// Body pose ITB at a time stamp from a run of time-stamped poses sorted by time: the one
// interpolation shared by the pose file and the UDP receiver's buffer. Position is
// interpolated linearly, orientation by spherical linear interpolation (slerp).

#include <algorithm>
#include <iterator>
#include <optional>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/live/body_pose_source.h"

namespace airground::live {

/// ITB at t, a.t_s <= t <= b.t_s, a.t_s < b.t_s: translation linear, rotation slerp.
vpHomogeneousMatrix interpolateBodyPose(const TimedBodyPose& a, const TimedBodyPose& b, double t);

struct BodyPoseLookup {
  PoseLookup where = PoseLookup::kNoPose;
  std::optional<vpHomogeneousMatrix> iTb;  ///< set when where == kFound
};

/// ITB at t from the poses [first, last) sorted by increasing t_s. A time at most hold_s
/// before the first or after the last pose gets that pose unchanged (never extrapolated).
template <class PoseIt>
BodyPoseLookup lookupBodyPose(PoseIt first, PoseIt last, double t, double hold_s) {
  if (first == last) return {PoseLookup::kNoPose, std::nullopt};
  const TimedBodyPose& front = *first;
  const TimedBodyPose& back = *std::prev(last);
  if (t < front.t_s - hold_s) return {PoseLookup::kIntoThePast, std::nullopt};
  if (t > back.t_s + hold_s) return {PoseLookup::kIntoTheFuture, std::nullopt};
  if (t <= front.t_s) return {PoseLookup::kFound, front.iTb};
  if (t >= back.t_s) return {PoseLookup::kFound, back.iTb};
  const PoseIt after =
      std::upper_bound(first, last, t, [](double s, const TimedBodyPose& p) { return s < p.t_s; });
  return {PoseLookup::kFound, interpolateBodyPose(*std::prev(after), *after, t)};
}

}  // namespace airground::live
