#include "detect_debug.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace airground::perception {
namespace {

const cv::Scalar kGreen(60, 200, 60), kOrange(0, 150, 255), kGrey(150, 150, 150),
    kBlue(255, 140, 40), kRed(40, 40, 230), kMagenta(230, 60, 230), kYellow(0, 230, 255);

// A bright colour per label, the same in every picture.
cv::Vec3b labelColour(int label) {
  const unsigned h = static_cast<unsigned>(label) * 2654435761u;
  return cv::Vec3b(static_cast<unsigned char>(80 + (h >> 8) % 176),
                   static_cast<unsigned char>(80 + (h >> 16) % 176),
                   static_cast<unsigned char>(80 + (h >> 24) % 176));
}

// Pictures of small images are enlarged (nearest pixel) this many times, so that their
// quads and labels can be read: 3 for 320×240, 1 from 512 px up.
int pictureZoom(cv::Size size) { return std::max(1, 1024 / std::max({size.width, size.height, 1})); }

// A picture of the searched image (reduced `factor` times) at the input's size, times zoom.
cv::Mat atPictureSize(const cv::Mat& level, int factor, cv::Size size, int zoom) {
  cv::Mat up;
  const int times = factor * zoom;
  if (times == 1) up = level;
  else cv::resize(level, up, cv::Size(), times, times, cv::INTER_NEAREST);
  cv::Mat out(size * zoom, level.type(), cv::Scalar::all(0));
  const cv::Rect common(0, 0, std::min(out.cols, up.cols), std::min(out.rows, up.rows));
  up(common).copyTo(out(common));
  return out;
}

cv::Mat colourOf(const cv::Mat& grey, int zoom) {
  cv::Mat colour;
  cv::cvtColor(atPictureSize(grey, 1, grey.size(), zoom), colour, cv::COLOR_GRAY2BGR);
  return colour;
}

// Where a point of the searched image (reduced `factor` times: full-resolution x = factor·x)
// falls in a picture enlarged `zoom` times, whose pixel k covers input pixel k / zoom. As
// fixed-point coordinates with kShift fractional bits, for cv::polylines' sub-pixel drawing.
constexpr int kShift = 4;
cv::Point fixedPoint(const cv::Point2f& p, int factor, int zoom) {
  const auto at = [&](float v) { return cvRound(((v * factor + 0.5f) * zoom - 0.5f) * (1 << kShift)); };
  return {at(p.x), at(p.y)};
}

template <class Points>
void drawPolygon(cv::Mat& picture, const Points& corners, int factor, int zoom,
                 const cv::Scalar& colour, int thickness = 1) {
  std::vector<cv::Point> fixed;
  for (const auto& p : corners) fixed.push_back(fixedPoint(cv::Point2f(p), factor, zoom));
  cv::polylines(picture, fixed, true, colour, thickness, cv::LINE_AA, kShift);
}

void drawLabel(cv::Mat& picture, const std::string& text, const cv::Point2f& at, int factor, int zoom,
               const cv::Scalar& colour) {
  const cv::Point fixed = fixedPoint(at, factor, zoom);
  const cv::Point p(fixed.x >> kShift, fixed.y >> kShift);
  // Outlined in black, so that it reads on a marker's black border as on the floor.
  cv::putText(picture, text, p, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(picture, text, p, cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
}

using Json = nlohmann::ordered_json;  // keys in the order written: the stages' order

Json cornersJson(const std::vector<cv::Point2f>& corners, float scale) {
  Json j = Json::array();
  for (const cv::Point2f& p : corners) j.push_back({p.x * scale, p.y * scale});
  return j;
}

std::string suffix(int factor) { return factor == 1 ? "" : "_x" + std::to_string(factor); }

Status writePicture(const std::filesystem::path& path, const cv::Mat& picture) {
  try {
    if (cv::imwrite(path.string(), picture)) return okStatus();
  } catch (const cv::Exception& e) {
    return makeError(path.string() + ": cannot write (" + oneLine(e.what()) + ")");
  }
  return makeError(path.string() + ": cannot write");
}

Status writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) return makeError(path.string() + ": cannot write");
  return okStatus();
}

// Painted labels of a searched image: `paint` gives each label's colour, or nothing.
template <class Paint>
cv::Mat paintLabels(const DarkComponents& components, Paint paint) {
  std::vector<cv::Vec3b> lut(static_cast<size_t>(std::max(components.count(), 1)), cv::Vec3b(0, 0, 0));
  for (int label = 1; label < components.count(); ++label) lut[label] = paint(label);
  cv::Mat out(components.labels.size(), CV_8UC3);
  for (int r = 0; r < out.rows; ++r) {
    const int* lab = components.labels.ptr<int>(r);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < out.cols; ++c) o[c] = lut[lab[c]];
  }
  return out;
}

}  // namespace

Status prepareDebugFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return makeError(dir + " is not a folder");
    return okStatus();
  }
  fs::create_directories(dir, ec);
  if (ec) return makeError("cannot create " + dir + " (" + oneLine(ec.message()) + ")");
  return okStatus();
}

Status writeDetectionDebug(const std::string& dir, const cv::Mat& grey,
                           const RobustDetectionDebug& debug) {
  namespace fs = std::filesystem;
  if (const Status ready = prepareDebugFolder(dir); !ready) return ready;
  const fs::path folder(dir);
  const cv::Size size = grey.size();
  const int zoom = pictureZoom(size);
  Json timings;
  Json quads_json;
  timings["image_size"] = {size.width, size.height};
  timings["picture_zoom"] = zoom;
  timings["total_ms"] = debug.total_ms;
  timings["contour_pass"] = {{"candidates", debug.contour_candidates.size()},
                             {"candidates_ms", debug.contour_ms},
                             {"decode_ms", debug.contour_decode_ms}};
  timings["octaves"] = Json::array();
  quads_json["octaves"] = Json::array();

  for (const OctaveDebug& octave : debug.octaves) {
    const CandidateDebug& stages = octave.candidates;
    const int factor = octave.factor;
    const std::string tail = suffix(factor) + ".png";
    size_t clean = 0, candidates = 0;
    for (const QuadRecord& q : stages.quads) {
      if (q.rejected.empty()) ++(q.clean ? clean : candidates);
    }
    timings["octaves"].push_back({{"factor", factor},
                                  {"sides_px", {octave.sides_px.min_px, octave.sides_px.max_px}},
                                  {"scales_px", stages.scales_px},
                                  {"components", std::max(stages.components.count() - 1, 0)},
                                  {"selected", stages.selected.size()},
                                  {"clean_quads", clean},
                                  {"candidates", candidates},
                                  {"thin_walled_retried", stages.thin_walled_retried},
                                  {"pyramid_ms", octave.pyramid_ms},
                                  {"threshold_ms", stages.threshold_ms},
                                  {"components_ms", stages.components_ms},
                                  {"isolate_ms", stages.isolate_ms},
                                  {"decode_clean_ms", octave.decode_clean_ms},
                                  {"masks_ms", stages.masks_ms},
                                  {"quads_ms", stages.quads_ms},
                                  {"decode_ms", octave.decode_ms}});
    Json quads = Json::array();
    for (const QuadRecord& q : stages.quads) {
      quads.push_back({{"label", q.label},
                       {"scale_px", q.scale_px * factor},
                       {"clean", q.clean},
                       {"outcome", q.rejected.empty() ? std::string("candidate") : q.rejected},
                       {"corners", cornersJson(q.corners, static_cast<float>(factor))}});
    }
    quads_json["octaves"].push_back({{"factor", factor}, {"quads", quads}});
    if (stages.dark.empty()) continue;  // no scale fits the image: nothing searched

    // 01: the dark pixels, black on white.
    cv::Mat threshold;
    cv::bitwise_not(stages.dark, threshold);
    if (Status s = writePicture(folder / ("01_threshold" + tail), atPictureSize(threshold, factor, size, zoom)); !s) {
      return s;
    }

    // 02: every component in its colour, the marker-sized ones bright with their box.
    std::vector<bool> selected(static_cast<size_t>(stages.components.count()), false);
    for (const int label : stages.selected) selected[label] = true;
    cv::Mat components = paintLabels(stages.components, [&](int label) {
      const cv::Vec3b c = labelColour(label);
      return selected[label] ? c : cv::Vec3b(c[0] / 3, c[1] / 3, c[2] / 3);
    });
    components = atPictureSize(components, factor, size, zoom);
    const int times = factor * zoom;
    for (const int label : stages.selected) {
      const cv::Rect box = stages.components.box(label);
      cv::rectangle(components, cv::Rect(box.x * times, box.y * times, box.width * times, box.height * times),
                    kYellow, 1);
    }
    if (Status s = writePicture(folder / ("02_components" + tail), components); !s) return s;

    // 04: the cleaned masks, over the components taken as they are and those not searched.
    std::vector<bool> is_clean(selected.size(), false), is_inside(selected.size(), false);
    for (const QuadRecord& q : stages.quads)
      if (q.clean) is_clean[q.label] = true;
    for (const int label : stages.inside_marker) is_inside[label] = true;
    cv::Mat masks = paintLabels(stages.components, [&](int label) {
      return is_clean[label] ? cv::Vec3b(150, 150, 150) : is_inside[label] ? cv::Vec3b(60, 60, 60) : cv::Vec3b(0, 0, 0);
    });
    const cv::Rect level_rect(cv::Point(0, 0), masks.size());
    for (const MaskRecord& m : stages.masks) {
      const cv::Rect roi = cv::Rect(m.mask.offset, m.mask.mask.size()) & level_rect;
      if (roi.empty()) continue;
      masks(roi).setTo(cv::Scalar(labelColour(m.label)), m.mask.mask(roi - m.mask.offset));
    }
    if (Status s = writePicture(folder / ("04_masks" + tail), atPictureSize(masks, factor, size, zoom)); !s) return s;

    // 05: the quads, on the input.
    cv::Mat picture = colourOf(grey, zoom);
    for (const QuadRecord& q : stages.quads) {
      if (q.corners.empty()) {
        drawPolygon(picture, q.outline, factor, zoom, kMagenta);
        continue;
      }
      const cv::Scalar colour = !q.rejected.empty() ? kRed : q.clean ? kBlue : kGreen;
      drawPolygon(picture, q.corners, factor, zoom, colour);
      if (!q.rejected.empty()) drawLabel(picture, q.rejected, q.corners[0], factor, zoom, kRed);
    }
    if (Status s = writePicture(folder / ("05_quads" + tail), picture); !s) return s;
  }

  // 03: the classic pass's candidates, with what decoding made of each.
  cv::Mat contours = colourOf(grey, zoom);
  std::vector<const DecodeRecord*> contour_reads;
  for (const DecodeRecord& d : debug.decodes)
    if (d.pass == "contour") contour_reads.push_back(&d);
  for (size_t i = 0; i < debug.contour_candidates.size(); ++i) {
    const std::string outcome = i < contour_reads.size() ? contour_reads[i]->outcome : "";
    const cv::Scalar colour = outcome == "decoded" ? kGreen : outcome == "did not decode" ? kOrange : kGrey;
    drawPolygon(contours, debug.contour_candidates[i].corners, 1, zoom, colour);
  }
  if (Status s = writePicture(folder / "03_contour_candidates.png", contours); !s) return s;

  // 06: the detections, and the candidates that did not decode.
  cv::Mat decoded = colourOf(grey, zoom);
  for (const DecodeRecord& d : debug.decodes)
    if (d.outcome == "did not decode") drawPolygon(decoded, d.corners, 1, zoom, kOrange);
  for (const MarkerDetection& m : debug.detections) {
    std::vector<cv::Point2f> corners;
    for (const vpImagePoint& p : m.corners) {
      corners.emplace_back(static_cast<float>(p.get_u()), static_cast<float>(p.get_v()));
    }
    drawPolygon(decoded, corners, 1, zoom, kGreen, 2);
    cv::circle(decoded, fixedPoint(corners[0], 1, zoom), (2 + zoom) << kShift, kBlue, cv::FILLED, cv::LINE_AA, kShift);
    drawLabel(decoded, std::to_string(m.id), 0.25f * (corners[0] + corners[1] + corners[2] + corners[3]), 1, zoom,
              kGreen);
  }
  if (Status s = writePicture(folder / "06_decoded.png", decoded); !s) return s;

  timings["duplicates_ms"] = debug.duplicates_ms;
  timings["detections"] = debug.detections.size();
  Json decodes = Json::array();
  for (const DecodeRecord& d : debug.decodes) {
    Json j = {{"pass", d.pass}};
    if (d.octave >= 0) j["octave"] = d.octave;
    j["outcome"] = d.outcome;
    if (d.id >= 0) j["id"] = d.id, j["bit_errors"] = d.bit_errors;
    j["corners"] = cornersJson({d.corners.begin(), d.corners.end()}, 1.0f);
    decodes.push_back(j);
  }
  quads_json["decodes"] = decodes;
  if (Status s = writeText(folder / "timings.json", timings.dump(2) + "\n"); !s) return s;
  return writeText(folder / "quads.json", quads_json.dump(2) + "\n");
}

}  // namespace airground::perception
