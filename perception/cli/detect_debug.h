#pragma once
// `airground detect --debug DIR`: the robust detector's stages of one image as pictures and
// numbers (as AprilTag's debug option writes its stages), to see why a marker was missed.
// One picture per stage and octave of the size-aware pass; the octave searched on the image
// reduced F times has the suffix _xF (none at full resolution):
//   01_threshold.png           dark pixels (black) of the adaptive threshold
//   02_components.png          the dark components, coloured by label; the marker-sized
//                              ones bright with their box, the others dimmed
//   03_contour_candidates.png  the classic pass's quads (full image): green decoded, orange
//                              did not decode, grey skipped (inside a marker, already read)
//   04_masks.png               the cleaned masks the search computed (union over scales),
//                              coloured by label; grey: a clean quad's component, taken as
//                              it is; dark grey: inside a marker read, not searched
//   05_quads.png               fitted quads: blue clean quad, green candidate of the search,
//                              red rejected with the reason, magenta an outline no quad fits
//   06_decoded.png             the detections (full image): green with id and a dot on the
//                              top-left corner; orange: candidates that did not decode
//   timings.json               milliseconds per stage, per octave, and counts
//   quads.json                 every quad with its reason, every decoded candidate with its
//                              outcome

#include <string>

#include <opencv2/core.hpp>

#include "airground/core/result.h"
#include "airground/perception/detection_debug.h"

namespace airground::perception {

/// Makes `dir` ready for debug output: an existing folder, or one created (with its
/// parents). The error names the path: not a folder, or why it cannot be created.
Status prepareDebugFolder(const std::string& dir);

/// Writes the pictures and files above into dir (created when missing); grey is the image
/// debug was recorded on. The error names the file that could not be written.
Status writeDetectionDebug(const std::string& dir, const cv::Mat& grey,
                           const RobustDetectionDebug& debug);

}  // namespace airground::perception
