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

#include <cstdint>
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

/// Where a frame's time stamp falls against the poses a source holds, named as tf2 names
/// its lookup errors ("extrapolation into the future / past").
enum class PoseLookup {
  kFound,         ///< bracketed by two poses (or within a file's hold of its first or last)
  kNoPose,        ///< no pose received yet
  kIntoThePast,   ///< older than the oldest pose held: it has left the buffer, or never was in it
  kIntoTheFuture  ///< newer than the newest pose (for UDP, still so after the bounded wait)
};

/// How the frames' pose look-ups went, for the statistics.
struct BodyPoseCounts {
  std::uint64_t found = 0;
  std::uint64_t waited = 0;  ///< of the found, those that waited for a newer UDP pose
  std::uint64_t no_pose = 0;
  std::uint64_t into_the_past = 0;
  std::uint64_t into_the_future = 0;
  void add(PoseLookup where);
};

/// "poses from 'udp://0.0.0.0:5601': 1790 found (12 after waiting), 3 into the future,
/// 0 into the past, 5 before the first pose"
std::string describe(const BodyPoseCounts& c, const std::string& source_name);

class BodyPoseSource {
public:
  virtual ~BodyPoseSource() = default;
  /// ITB at the frame time stamp_s (SourceFrame::stamp_s), or nothing when no pose is
  /// known for that time; either way counted in counts(). Called from the processing thread.
  virtual std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) = 0;
  virtual BodyPoseCounts counts() const = 0;
  virtual std::string name() const = 0;
};

struct BodyPoseParams {
  /// A pose file answers for times at most this far outside its first and last sample (s),
  /// with that sample unchanged.
  double file_max_extrapolation_s = 0.05;
  /// Poses the UDP receiver keeps, newest first (2 s of a 240 Hz motion-capture stream):
  /// frames older than the oldest are "into the past".
  std::size_t udp_buffer_poses = 512;
  /// Longest wait (s) of a frame newer than the newest UDP pose for the pose that brackets
  /// it, as tf2's lookupTransform timeout; then the frame gets no pose ("into the
  /// future"). Never extrapolated, never the stale newest pose.
  double udp_max_wait_s = 0.05;
};

/// "udp://HOST:PORT" listens for datagrams on that address; anything else is a pose file.
Result<std::unique_ptr<BodyPoseSource>> makeBodyPoseSource(const std::string& spec,
                                                           const BodyPoseParams& params = {});

}  // namespace airground::live
