#include "airground/perception/opencv_aruco_detector.h"

#include <utility>

namespace airground::perception {

cv::Ptr<cv::aruco::DetectorParameters> aruco2014Parameters() {
  auto p = cv::aruco::DetectorParameters::create();
  p->adaptiveThreshWinSizeMin = p->adaptiveThreshWinSizeMax = 7;  // one window: (max − min)/step + 1
  p->adaptiveThreshConstant = 7.0;
  return p;
}

OpenCvArucoDetector::OpenCvArucoDetector(cv::Ptr<cv::aruco::Dictionary> dictionary)
    : OpenCvArucoDetector(std::move(dictionary), cv::aruco::DetectorParameters::create()) {}

OpenCvArucoDetector::OpenCvArucoDetector(cv::Ptr<cv::aruco::Dictionary> dictionary,
                                         cv::Ptr<cv::aruco::DetectorParameters> parameters)
    : dictionary_(std::move(dictionary)), parameters_(std::move(parameters)) {}

std::vector<MarkerDetection> OpenCvArucoDetector::detectMarkers(const vpImage<unsigned char>& I) {
  // A header over ViSP's buffer: OpenCV only reads it.
  const cv::Mat image(static_cast<int>(I.getRows()), static_cast<int>(I.getCols()), CV_8UC1,
                      const_cast<unsigned char*>(I.bitmap));
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, dictionary_, corners, ids, parameters_);

  std::vector<MarkerDetection> detections(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    detections[k].id = ids[k];
    for (size_t c = 0; c < 4; ++c)
      detections[k].corners[c] = vpImagePoint(corners[k][c].y, corners[k][c].x);
  }
  return detections;
}

}  // namespace airground::perception
