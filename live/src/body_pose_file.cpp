#include "airground/live/body_pose_file.h"

#include <algorithm>
#include <sstream>

#include "airground/core/input_file.h"

#include "airground/live/body_pose_interpolation.h"

namespace airground::live {

Result<BodyPoseFile> BodyPoseFile::read(const std::string& path, double max_extrapolation_s) {
  Result<std::string> content = readInputFile(path);  // refuses a folder, a fifo, /dev/zero
  if (!content) return makeError("argument --pose-source: " + content.error().message);
  std::istringstream in(*content);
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
  BodyPoseLookup found = lookupBodyPose(poses_.begin(), poses_.end(), t, max_extrapolation_s_);
  counts_.add(found.where);
  return found.iTb;
}

}  // namespace airground::live
