#include "airground/live/body_pose_file.h"

#include <algorithm>
#include <fstream>

#include <Eigen/Geometry>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>

namespace airground::live {

namespace {

Eigen::Quaterniond eigenRotation(const vpHomogeneousMatrix& T) {
  vpQuaternionVector q;
  T.extract(q);
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

}  // namespace

Result<BodyPoseFile> BodyPoseFile::read(const std::string& path, double max_extrapolation_s) {
  std::ifstream in(path);
  if (!in) return makeError("pose file '" + path + "': cannot open");
  BodyPoseFile file;
  file.path_ = path;
  file.max_extrapolation_s_ = max_extrapolation_s;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line.compare(first, 2, "t,") == 0) continue;
    Result<TimedBodyPose> pose = parseBodyPoseLine(line, path + ":" + std::to_string(n));
    if (!pose) return pose.error();
    if (!file.poses_.empty() && pose->t_s <= file.poses_.back().t_s)
      return makeError(path + ":" + std::to_string(n) + ": field 't' does not increase");
    file.poses_.push_back(std::move(*pose));
  }
  if (file.poses_.empty()) return makeError("pose file '" + path + "': holds no pose");
  return file;
}

std::optional<vpHomogeneousMatrix> BodyPoseFile::poseAt(double t) {
  if (t < poses_.front().t_s - max_extrapolation_s_ || t > poses_.back().t_s + max_extrapolation_s_)
    return std::nullopt;
  if (t <= poses_.front().t_s) return poses_.front().iTb;
  if (t >= poses_.back().t_s) return poses_.back().iTb;
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), t,
                                      [](double s, const TimedBodyPose& p) { return s < p.t_s; });
  const TimedBodyPose& b = *after;
  const TimedBodyPose& a = *(after - 1);
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  const vpTranslationVector ta = a.iTb.getTranslationVector();
  const vpTranslationVector tb = b.iTb.getTranslationVector();
  const Eigen::Quaterniond q = eigenRotation(a.iTb).slerp(w, eigenRotation(b.iTb));
  vpHomogeneousMatrix iTb;
  iTb.buildFrom(vpTranslationVector((1 - w) * ta[0] + w * tb[0], (1 - w) * ta[1] + w * tb[1],
                                    (1 - w) * ta[2] + w * tb[2]),
                vpQuaternionVector(q.x(), q.y(), q.z(), q.w()));
  return iTb;
}

}  // namespace airground::live
