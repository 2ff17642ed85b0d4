#include "airground/perception/component_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace airground::perception {

int oddKernelSize(double diameter_px) {
  // Nearest odd integer: 2·round((d-1)/2) + 1.
  return std::max(1, 2 * static_cast<int>(std::lround((diameter_px - 1.0) / 2.0)) + 1);
}

cv::Mat diskElement(int diameter_px) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(diameter_px, diameter_px));
}

ComponentMask isolateComponent(const DarkComponents& components, int label, int margin_px) {
  const cv::Rect box = components.box(label);
  ComponentMask out;
  out.offset = box.tl() - cv::Point(margin_px, margin_px);
  out.mask = cv::Mat::zeros(box.height + 2 * margin_px, box.width + 2 * margin_px, CV_8U);
  for (int r = 0; r < box.height; ++r) {
    const int* lab = components.labels.ptr<int>(box.y + r) + box.x;
    unsigned char* m = out.mask.ptr<unsigned char>(margin_px + r) + margin_px;
    for (int c = 0; c < box.width; ++c) m[c] = lab[c] == label ? 255 : 0;
  }
  return out;
}

MaskHoles findHoles(const cv::Mat& mask) {
  MaskHoles holes;
  std::vector<cv::Vec4i> hierarchy;
  std::vector<std::vector<cv::Point>> contours;
  // Two levels: outer outlines, and the holes inside them (each with its parent).
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) {
      holes.outer.push_back(std::move(contours[i]));
      continue;
    }
    const cv::Rect box = cv::boundingRect(contours[i]);
    // The hole's contour runs on the mask pixels around it: one pixel each side.
    holes.extent_px.push_back(std::max(box.width, box.height) - 2);
    holes.contours.push_back(std::move(contours[i]));
  }
  return holes;
}

void dropThinWalledHoles(const cv::Mat& mask, MaskHoles& holes, double min_wall_px,
                         double max_extent_px, MaskHoles* dropped) {
  if (!(min_wall_px > 0.0)) return;
  // Only holes that may be filled matter; without one, no distance transform is needed.
  if (std::none_of(holes.extent_px.begin(), holes.extent_px.end(),
                   [&](int extent) { return extent <= max_extent_px; })) {
    return;
  }
  const std::vector<double> wall = holeWallThickness(mask, holes);
  size_t kept = 0;
  for (size_t h = 0; h < wall.size(); ++h) {
    if (holes.extent_px[h] <= max_extent_px && wall[h] < min_wall_px) {
      if (dropped) {
        dropped->contours.push_back(std::move(holes.contours[h]));
        dropped->extent_px.push_back(holes.extent_px[h]);
      }
      continue;
    }
    if (kept != h) {
      holes.contours[kept] = std::move(holes.contours[h]);
      holes.extent_px[kept] = holes.extent_px[h];
    }
    ++kept;
  }
  holes.contours.resize(kept);
  holes.extent_px.resize(kept);
}

std::vector<double> holeWallThickness(const cv::Mat& mask, const MaskHoles& holes) {
  // Distance to the outside only: the holes count as inside.
  cv::Mat solid = mask.clone();
  // One hole at a time: drawContours on all of them at once took 17-63 ms on a noise
  // component of 2 000-3 500 holes, against 2-3 ms hole by hole.
  for (const std::vector<cv::Point>& hole : holes.contours) fillContour(solid, hole);
  cv::Mat distance;
  cv::distanceTransform(solid, distance, cv::DIST_L2, cv::DIST_MASK_5, CV_32F);
  std::vector<double> wall;
  wall.reserve(holes.contours.size());
  // A hole's contour runs on the mask pixels that bound it, the inner side of its wall.
  for (const std::vector<cv::Point>& hole : holes.contours) {
    float thinnest = std::numeric_limits<float>::max();
    for (const cv::Point& p : hole) thinnest = std::min(thinnest, distance.at<float>(p));
    wall.push_back(thinnest);
  }
  return wall;
}

void fillContour(cv::Mat& mask, const std::vector<cv::Point>& contour) {
  if (contour.empty()) return;
  const std::vector<cv::Mat> one{cv::Mat(contour)};  // a header on the points, no copy
  cv::drawContours(mask, one, 0, cv::Scalar(255), cv::FILLED);
}

void fillHoles(cv::Mat& mask, const MaskHoles& holes, double max_extent_px) {
  for (size_t i = 0; i < holes.contours.size(); ++i) {
    if (holes.extent_px[i] <= max_extent_px) fillContour(mask, holes.contours[i]);
  }
}

ComponentMask cleanComponentMask(const DarkComponents& components, int label, int closing_px,
                                 int opening_px, double max_hole_extent_px,
                                 double min_hole_wall_px) {
  // The closing grows the shape by up to its radius before shrinking it back; a margin one
  // pixel wider keeps the ROI edge background, as findHoles needs.
  ComponentMask out = isolateComponent(components, label, closing_px / 2 + 1);
  if (closing_px > 1) cv::morphologyEx(out.mask, out.mask, cv::MORPH_CLOSE, diskElement(closing_px));
  if (max_hole_extent_px > 0.0) {
    MaskHoles holes = findHoles(out.mask);
    dropThinWalledHoles(out.mask, holes, min_hole_wall_px, max_hole_extent_px);
    fillHoles(out.mask, holes, max_hole_extent_px);
  }
  if (opening_px > 1) cv::morphologyEx(out.mask, out.mask, cv::MORPH_OPEN, diskElement(opening_px));
  return out;
}

double inscribedRadius(const cv::Mat& mask) {
  cv::Mat distance;
  cv::distanceTransform(mask, distance, cv::DIST_L1, 3, CV_8U);
  double max_distance = 0.0;
  cv::minMaxLoc(distance, nullptr, &max_distance);
  return max_distance;
}

}  // namespace airground::perception
