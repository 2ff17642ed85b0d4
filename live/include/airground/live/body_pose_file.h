#pragma once
// A file of time-stamped body poses (format in body_pose_source.h), interpolated at the
// frame times: position linearly, orientation by spherical linear interpolation.

#include <string>
#include <vector>

#include "airground/live/body_pose_source.h"

namespace airground::live {

class BodyPoseFile : public BodyPoseSource {
public:
  /// Reads the file; fails naming the file and line of the first bad one, or when the
  /// time stamps do not increase.
  static Result<BodyPoseFile> read(const std::string& path, double max_extrapolation_s);

  std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) override;
  BodyPoseCounts counts() const override { return counts_; }
  std::string name() const override { return path_; }
  std::size_t size() const { return poses_.size(); }

private:
  std::string path_;
  std::vector<TimedBodyPose> poses_;
  double max_extrapolation_s_ = 0.0;
  BodyPoseCounts counts_;
};

}  // namespace airground::live
