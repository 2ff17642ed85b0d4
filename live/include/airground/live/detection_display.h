#pragma once
// --display: the frame with its detections drawn (outline, first corner, id) in an OpenCV
// window. Only when a display exists (DISPLAY or WAYLAND_DISPLAY set); otherwise the
// display is unavailable and the run goes on without it.

#include <string>

#include "airground/live/frame_queue.h"
#include "airground/live/marker_frame_processor.h"

namespace airground::live {

class DetectionDisplay {
public:
  explicit DetectionDisplay(std::string window_name = "airground live");
  ~DetectionDisplay();

  /// False when no display exists; why() says so in one line.
  bool available() const { return available_; }
  const std::string& why() const { return why_; }

  /// Draws and shows the frame (a no-op when unavailable).
  void show(const Frame& frame, const FrameReport& report);

private:
  std::string window_;
  bool available_ = false;
  bool opened_ = false;
  std::string why_;
};

}  // namespace airground::live
