#pragma once
// Body poses ITB for the live pipeline, so a marker seen in a frame can be placed in the
// inertial frame (ITM = ITB · BTC · CTM). Two sources: a file of time-stamped poses (a
// recorded flight replayed with its video) and a UDP stream from a motion-capture bridge.
//
// Pose line format "airground body poses v1", the same in the file and in each datagram:
//   t,x,y,z,qw,qx,qy,qz
// t in seconds on the frame source's clock (the media time of a video, UNIX time for a
// camera), (x, y, z) the body's position in I in metres, (qw, qx, qy, qz) its orientation
// as a Hamilton unit quaternion, scalar first. Lines starting with '#' and a header line
// starting with "t," are ignored.

#include <memory>
#include <optional>
#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "airground/core/result.h"

namespace airground::live {

struct TimedBodyPose {
  double t_s = 0.0;
  vpHomogeneousMatrix iTb;
};

/// Parses one pose line; the error names the field. `where` prefixes the message
/// ("poses.csv:12").
Result<TimedBodyPose> parseBodyPoseLine(const std::string& line, const std::string& where);

class BodyPoseSource {
public:
  virtual ~BodyPoseSource() = default;
  /// ITB at the frame time stamp_s (SourceFrame::stamp_s), or nothing when no pose is
  /// known for that time. Called from the processing thread.
  virtual std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) = 0;
  virtual std::string name() const = 0;
};

struct BodyPoseParams {
  /// A pose file answers for times at most this far outside its first and last sample (s).
  double file_max_extrapolation_s = 0.05;
  /// A UDP pose older than this (seconds since it was received) is not used.
  double udp_max_age_s = 0.2;
};

/// "udp://HOST:PORT" listens for datagrams on that address; anything else is a pose file.
Result<std::unique_ptr<BodyPoseSource>> makeBodyPoseSource(const std::string& spec,
                                                           const BodyPoseParams& params = {});

}  // namespace airground::live
