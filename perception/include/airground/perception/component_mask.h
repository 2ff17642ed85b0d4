#pragma once
// Stage 4 of the size-aware candidate pipeline (candidate_detector.h): each marker-sized
// dark component alone in its own ROI (so components never merge), its holes, the holes
// that may be filled (the code cells: small, walled off by the black border), and the
// morphology sized by the scale a (paper, section III.A.3: a closing with a disk of 2a/b,
// an opening with a disk of a/b; RobustCandidateParams says where the defaults differ).

#include <vector>

#include <opencv2/core.hpp>

#include "airground/perception/threshold_components.h"

namespace airground::perception {

/// Stage 4 output: a component's cleaned mask in its own ROI.
struct ComponentMask {
  cv::Mat mask;       ///< CV_8U, 255 inside
  cv::Point offset;   ///< image position of mask pixel (0,0)
};

/// Rounds a disk diameter in pixels to the odd kernel size OpenCV needs (≥ 1), so that the
/// structuring element is centred on its anchor and the result is not shifted.
int oddKernelSize(double diameter_px);

/// The disk structuring element of an odd diameter (oddKernelSize), for the closing and the
/// opening.
cv::Mat diskElement(int diameter_px);

/// Stage 4: one component alone (other labels in its box are ignored, so components never
/// merge), in its bounding box grown by margin_px on each side (background).
ComponentMask isolateComponent(const DarkComponents& components, int label, int margin_px);

/// Stage 4: the holes of a mask (background regions enclosed by it), as the contours of
/// cv::findContours(RETR_CCOMP) that have a parent, with the larger side of each hole's
/// bounding box in pixels.
struct MaskHoles {
  std::vector<std::vector<cv::Point>> outer;  ///< the outer outlines, found on the way
  std::vector<std::vector<cv::Point>> contours;
  std::vector<int> extent_px;
};
MaskHoles findHoles(const cv::Mat& mask);

/// Stage 4: removes from `holes` (found on `mask`) those no larger than max_extent_px (the
/// ones that may be filled) whose wall to the outside is thinner than min_wall_px
/// (holeWallThickness): they are open to the outside through a wall the opening removes,
/// not enclosed (RobustCandidateParams::min_hole_wall_modules). Nothing when min_wall_px ≤ 0.
/// With `dropped`, the holes removed are appended to it.
void dropThinWalledHoles(const cv::Mat& mask, MaskHoles& holes, double min_wall_px,
                         double max_extent_px, MaskHoles* dropped = nullptr);

/// Stage 4: per hole of `holes` (found on `mask`), the thickness in pixels of the mask's
/// thinnest wall between the hole and the outside: the smallest Euclidean distance to the
/// outside (other holes counted as inside) of the mask pixels that bound the hole; 1 for a
/// wall one pixel thick.
std::vector<double> holeWallThickness(const cv::Mat& mask, const MaskHoles& holes);

/// Sets `mask` to 255 inside the closed contour and on it, as
/// cv::drawContours(mask, contours, i, 255, cv::FILLED) does for contours[i], at a cost that
/// does not depend on the other contours of `contours`: OpenCV 4.6's drawContours readies a
/// structure for every contour of the array it is given on each call. Filling the holes of
/// a component one at a time through it grew with the square of their number: on a 362×362
/// uniform-noise image (components of 2 000–3 500 holes) the robust detector took 162 ms per
/// frame, 42 ms with this.
void fillContour(cv::Mat& mask, const std::vector<cv::Point>& contour);

/// Stage 4: sets the mask inside every hole whose extent is at most max_extent_px.
void fillHoles(cv::Mat& mask, const MaskHoles& holes, double max_extent_px);

/// Stage 4: isolateComponent with a margin that keeps the closing away from the ROI edge,
/// then a closing with a disk of closing_px (none when ≤ 1), filling of the holes no
/// larger than max_hole_extent_px (none when ≤ 0) and walled off by at least
/// min_hole_wall_px, and an opening with a disk of opening_px (none when ≤ 1). Diameters
/// are odd kernel sizes (oddKernelSize).
ComponentMask cleanComponentMask(const DarkComponents& components, int label, int closing_px,
                                 int opening_px, double max_hole_extent_px,
                                 double min_hole_wall_px = 0.0);

/// Stage 4's cheap bound on what an opening leaves: the largest city-block distance from a
/// mask pixel to the background, at least the radius of the largest disk the mask holds
/// (L1 ≥ L2); integer, two passes.
double inscribedRadius(const cv::Mat& mask);

}  // namespace airground::perception
