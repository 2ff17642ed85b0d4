#pragma once
// Where the live pipeline's frames come from: a V4L2 camera, a video file or an image
// sequence, all behind one narrow interface so the pipeline (and its tests, with a scripted
// double) cannot tell them apart.
//
// Life cycle, all calls from the pipeline's capture thread:
//   open()  once before the first read, and again after any read() error (re-open with
//           back-off); an error from the very first open() is bad input and ends the run.
//   read()  returns within a bounded time (the source's stall timeout): a frame, the end of
//           a finite source (std::nullopt), or an error when the source failed or stalled.
//   rewind() restarts a finite source at its first frame (--loop); live sources refuse it.
//   close() releases the device or file; open() may follow.

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>
#include <visp3/core/vpImage.h>

#include "airground/core/result.h"

namespace airground::live {

/// One frame as a source delivers it.
struct SourceFrame {
  vpImage<unsigned char> image;  ///< grey, what the detectors see
  /// Time of the frame on the source's own clock, in seconds: the media time in a file or
  /// sequence (index / fps from 0), UNIX time for a camera (the driver's buffer time stamp
  /// when it gives one, else the dequeue time).
  double stamp_s = 0.0;
  /// How long before read() returned it the frame was stamped, seconds (a camera's frame
  /// waits in the driver's queue); 0 when stamped as it is read. The latency counts from
  /// the stamp: read time − age_s.
  double age_s = 0.0;
};

class FrameSource {
public:
  virtual ~FrameSource() = default;

  virtual Status open() = 0;
  virtual Result<std::optional<SourceFrame>> read() = 0;
  virtual Status rewind() = 0;
  virtual void close() = 0;

  /// Frames per second the source announces (file header, device mode); 0 when unknown.
  virtual double nominalFps() const = 0;
  /// True for a camera (frames come at its own pace), false for files (as fast as read).
  virtual bool isLive() const = 0;
  /// The source as the user named it, for messages.
  virtual std::string name() const = 0;
  /// Where the frames' stamps came from, for the summary ("frame stamps: ...").
  virtual std::string describeStamps() const { return "frame stamps: media time (index / fps)"; }
};

/// What the user can tune about sources made from a SOURCE argument.
struct FrameSourceParams {
  /// Frame rate of an image sequence (which has none of its own), frames per second.
  double sequence_fps = 30.0;
  /// Requested capture size of a V4L2 device; 0 keeps the driver's default.
  int device_width = 0;
  int device_height = 0;
  /// Seconds a V4L2 camera may stay silent before read() reports it stalled.
  int device_stall_timeout_s = 2;
  /// A V4L2 buffer time stamp more than this many seconds before its dequeue is not taken
  /// for a CLOCK_MONOTONIC stamp: the frame is stamped with its dequeue time instead. The
  /// driver's queue holds 4 frames (133 ms at 30 fps); a stamp older than this is a driver
  /// on another clock.
  double device_max_stamp_age_s = 1.0;
};

/// Converts a frame as OpenCV delivers it (BGR, BGRA or grey, 8 bits) to the grey image the
/// detectors take, on the calling thread with OpenCV (one thread in `airground live`).
/// Not vpImageConvert: its BGR-to-grey runs an OpenMP team whose idle workers spin, which
/// took 47% of the CPU of a live run in a profile and doubled the latency's tail.
void toGreyImage(const cv::Mat& frame, vpImage<unsigned char>& grey);

/// Makes the source SOURCE names: "/dev/videoN" (V4L2), a folder or a printf pattern such
/// as "img_%04d.png" (image sequence), anything else a video file. Checks that the thing
/// exists; opening (and the error for a file that is not a video) comes with open().
Result<std::unique_ptr<FrameSource>> makeFrameSource(const std::string& source,
                                                     const FrameSourceParams& params = {});

}  // namespace airground::live
