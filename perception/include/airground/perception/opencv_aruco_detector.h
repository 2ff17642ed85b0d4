#pragma once
// The baseline: OpenCV's own ArUco detector (cv::aruco::detectMarkers) with its default
// parameters and no corner refinement, the classic pipeline the paper improves on. Wrapped
// as a MarkerDetector so that every comparison runs in one binary on the same images.

#include <opencv2/aruco.hpp>

#include "airground/perception/marker_detector.h"

namespace airground::perception {

/// The paper's baseline [9] (Garrido-Jurado et al. 2014) as the ArUco library of its time
/// ran it: one adaptive threshold, a 7-pixel mean window with C = 7 (ArUco 1.x's
/// MarkerDetector defaults: ADPT_THRES, thresParam1 = thresParam2 = 7, no window range),
/// where OpenCV 4.6 tries the windows 3, 13 and 23; every other parameter is OpenCV's
/// default. The detector "aruco2014" of makeMarkerDetector.
cv::Ptr<cv::aruco::DetectorParameters> aruco2014Parameters();

class OpenCvArucoDetector : public MarkerDetector {
public:
  /// OpenCV's default DetectorParameters (cornerRefinementMethod = CORNER_REFINE_NONE).
  explicit OpenCvArucoDetector(cv::Ptr<cv::aruco::Dictionary> dictionary);
  OpenCvArucoDetector(cv::Ptr<cv::aruco::Dictionary> dictionary,
                      cv::Ptr<cv::aruco::DetectorParameters> parameters);

protected:
  /// Corners come in OpenCV's order (TL, TR, BR, BL), ours. OpenCV does not report the bits
  /// it corrected, so bit_errors stays 0.
  std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) override;

private:
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
};

}  // namespace airground::perception
