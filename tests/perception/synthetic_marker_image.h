#pragma once
// Test images: ArUco markers drawn head-on with cv::aruco::drawMarker on a white page, with
// their true corners (outer corners of the black border, pixel-centre convention).

#include <map>
#include <vector>

#include <opencv2/aruco.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>

namespace airground::perception::test {

struct DrawnMarkers {
  vpImage<unsigned char> image;
  std::map<int, std::array<vpImagePoint, 4>> corners;  ///< TL, TR, BR, BL per id
};

inline DrawnMarkers drawMarkerGrid(const cv::aruco::Dictionary& dictionary,
                                   const std::vector<int>& ids, int side_px, int width,
                                   int height) {
  cv::Mat page(height, width, CV_8UC1, cv::Scalar(255));
  const int pitch = side_px * 3 / 2;
  DrawnMarkers out;
  int x = side_px / 4;
  int y = (height - side_px) / 2;
  for (int id : ids) {
    cv::Mat marker;
    cv::Ptr<cv::aruco::Dictionary> d = cv::makePtr<cv::aruco::Dictionary>(dictionary);
    cv::aruco::drawMarker(d, id, side_px, marker, 1);
    marker.copyTo(page(cv::Rect(x, y, side_px, side_px)));
    // The border's outer edge lies half a pixel outside the first/last black pixel centres.
    const double l = x - 0.5, t = y - 0.5, r = x + side_px - 0.5, b = y + side_px - 0.5;
    out.corners[id] = {vpImagePoint(t, l), vpImagePoint(t, r), vpImagePoint(b, r),
                       vpImagePoint(b, l)};
    x += pitch;
  }
  out.image.resize(static_cast<unsigned>(height), static_cast<unsigned>(width));
  for (int r = 0; r < height; ++r)
    std::copy(page.ptr<unsigned char>(r), page.ptr<unsigned char>(r) + width,
              out.image[static_cast<unsigned>(r)]);
  return out;
}

}  // namespace airground::perception::test
