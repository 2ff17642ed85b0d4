#include "airground/live/detection_display.h"

#include <cstdlib>
#include <vector>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

namespace airground::live {

DetectionDisplay::DetectionDisplay(std::string window_name) : window_(std::move(window_name)) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  available_ = (x11 && *x11) || (wayland && *wayland);
  if (!available_) why_ = "--display: no display (DISPLAY and WAYLAND_DISPLAY unset), not showing frames";
}

DetectionDisplay::~DetectionDisplay() {
  if (opened_) cv::destroyWindow(window_);
}

void DetectionDisplay::show(const Frame& frame, const FrameReport& report) {
  if (!available_) return;
  cv::Mat grey, bgr;
  vpImageConvert::convert(frame.image, grey);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  for (const MarkerReport& m : report.markers) {
    std::vector<cv::Point> outline;
    for (const vpImagePoint& c : m.detection.corners)
      outline.emplace_back(cvRound(c.get_u()), cvRound(c.get_v()));
    cv::polylines(bgr, outline, true, cv::Scalar(0, 255, 0), 2);
    cv::circle(bgr, outline.front(), 4, cv::Scalar(0, 0, 255), cv::FILLED);  // top-left corner
    cv::putText(bgr, std::to_string(m.detection.id), outline.front() + cv::Point(6, -6),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 255, 255), 2);
  }
  cv::imshow(window_, bgr);
  opened_ = true;
  cv::waitKey(1);  // lets HighGUI draw
}

}  // namespace airground::live
