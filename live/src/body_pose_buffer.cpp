#include "airground/live/body_pose_buffer.h"

#include <algorithm>

namespace airground::live {

BodyPoseBuffer::BodyPoseBuffer(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 2)) {}

bool BodyPoseBuffer::insert(TimedBodyPose pose) {
  if (poses_.empty() || pose.t_s > poses_.back().t_s) {
    poses_.push_back(std::move(pose));
  } else {
    if (poses_.size() >= capacity_ && pose.t_s < poses_.front().t_s) return false;
    const auto at = std::lower_bound(poses_.begin(), poses_.end(), pose.t_s,
                                     [](const TimedBodyPose& p, double s) { return p.t_s < s; });
    if (at != poses_.end() && at->t_s == pose.t_s) return false;
    poses_.insert(at, std::move(pose));
  }
  if (poses_.size() > capacity_) poses_.pop_front();
  return true;
}

BodyPoseLookup BodyPoseBuffer::at(double t) const { return lookupBodyPose(poses_.begin(), poses_.end(), t, 0.0); }

std::optional<double> BodyPoseBuffer::newestStamp() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.back().t_s;
}

}  // namespace airground::live
