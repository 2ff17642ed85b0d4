#include "airground/perception/camera_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>
#include <sstream>

#include <unistd.h>

#include <opencv2/core.hpp>
#include <visp3/core/vpException.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <pugixml.hpp>

#include "airground/core/input_file.h"
#include "airground/core/yaml_reader.h"

namespace airground::perception {
namespace {

bool endsWithAny(std::string s, std::initializer_list<const char*> suffixes) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::any_of(suffixes.begin(), suffixes.end(), [&](const char* suffix) {
    const std::string x(suffix);
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  });
}

// vpXmlParserCamera reports problems on std::cout, which would corrupt the JSON a command
// prints there; this silences it for one call.
class SilencedStdout {
public:
  SilencedStdout() : saved_(std::cout.rdbuf(sink_.rdbuf())) {}
  ~SilencedStdout() { std::cout.rdbuf(saved_); }
  SilencedStdout(const SilencedStdout&) = delete;
  SilencedStdout& operator=(const SilencedStdout&) = delete;

private:
  std::ostringstream sink_;
  std::streambuf* saved_;
};

// The ranges of docs/perception.md ("Camera files"): a focal length from 1 px to 10^6 px,
// the principal point inside the image (or within [0, 10^5] px when the file gives no
// size), an image of at most 32767 px a side (the AprilTag decoder and cv::Mat index rows
// and columns with 16-bit and int arithmetic), distortion finite and bounded.
constexpr double kMinFocal = 1.0, kMaxFocal = 1e6;
constexpr unsigned kMaxImageSide = 32767;
constexpr double kMaxVispDistortion = 10.0, kMaxOpenCvDistortion = 1000.0;

/// 1-based line of a byte offset in text.
int lineOf(const std::string& text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text.size())), '\n'));
}

/// Reads one ViSP camera XML with pugixml (a real XML parser: vpXmlParserCamera crashed on
/// a long comment, and read "nan" as a focal length). Errors: "PATH:LINE: <field> ...".
class VispXmlReader {
public:
  VispXmlReader(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  Result<CameraModel> read(const std::string& camera_name, unsigned width, unsigned height) {
    const pugi::xml_parse_result parsed = doc_.load_buffer(text_.data(), text_.size());
    if (!parsed)
      return makeError(path_ + ":" + std::to_string(lineOf(text_, parsed.offset)) + ": not valid XML: " + parsed.description());
    const pugi::xml_node root = doc_.child("root");
    if (!root) return makeError(path_ + ": not a ViSP camera XML (no <root> element)");
    try {
      for (const pugi::xml_node camera : root.children("camera")) {
        const std::string name = trimmed(camera.child_value("name"));
        if (!camera_name.empty() && name != camera_name) continue;
        const unsigned w = size(camera, "image_width");
        const unsigned h = size(camera, "image_height");
        if ((width != 0 || height != 0) && w != 0 && (w != width || h != height)) continue;
        if (std::optional<CameraModel> model = richestModel(camera, w, h)) return *model;
        if (!camera_name.empty()) break;
      }
    } catch (const Error& e) {
      return e;
    }
    std::string which = camera_name.empty() ? "a <camera>" : "<camera> named " + quotedValue(camera_name);
    if (width != 0 || height != 0) which += " of size " + std::to_string(width) + "x" + std::to_string(height);
    return makeError(path_ + ": not a ViSP camera XML with " + which + " holding a <model> (type, px, py, u0, v0)");
  }

private:
  static std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
  }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& problem) const {
    throw makeError(path_ + ":" + std::to_string(lineOf(text_, node.offset_debug())) + ": <" + node.name() + "> " + problem);
  }
  std::string shown(const pugi::xml_node& node) const { return quotedValue(trimmed(node.child_value())); }

  double number(const pugi::xml_node& parent, const char* tag, double lo, double hi) const {
    const pugi::xml_node node = parent.child(tag);
    if (!node) fail(parent, std::string("has no <") + tag + ">");
    const std::string text = trimmed(node.child_value());
    char* end = nullptr;
    const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || text.find_first_of("xX") != std::string::npos)
      fail(node, "must be a number, got " + shown(node));
    if (!std::isfinite(v)) fail(node, "must be a finite number, got " + shown(node));
    if (!(v >= lo && v <= hi)) fail(node, "must be in [" + compact(lo) + ", " + compact(hi) + "], got " + shown(node));
    return v;
  }
  static std::string compact(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }
  /// An optional image dimension (0 when absent).
  unsigned size(const pugi::xml_node& camera, const char* tag) const {
    if (!camera.child(tag)) return 0;
    return static_cast<unsigned>(number(camera, tag, 1, kMaxImageSide));
  }

  /// The camera's model with distortion, else Kannala-Brandt, else without distortion.
  std::optional<CameraModel> richestModel(const pugi::xml_node& camera, unsigned w, unsigned h) const {
    const char* order[] = {"perspectiveProjWithDistortion", "ProjWithKannalaBrandtDistortion", "perspectiveProjWithoutDistortion"};
    for (const char* type : order) {
      for (const pugi::xml_node model : camera.children("model")) {
        if (trimmed(model.child_value("type")) != type) continue;
        // The principal point lies in the image (anywhere up to 10^5 px without a size).
        const double px = number(model, "px", kMinFocal, kMaxFocal), py = number(model, "py", kMinFocal, kMaxFocal);
        const double u0 = number(model, "u0", 0.0, w ? w : 1e5), v0 = number(model, "v0", 0.0, h ? h : 1e5);
        CameraModel result;
        result.width = w;
        result.height = h;
        if (std::string(type) == "perspectiveProjWithDistortion") {
          result.intrinsics.initPersProjWithDistortion(px, py, u0, v0, number(model, "kud", -kMaxVispDistortion, kMaxVispDistortion),
                                                       number(model, "kdu", -kMaxVispDistortion, kMaxVispDistortion));
        } else if (std::string(type) == "ProjWithKannalaBrandtDistortion") {
          std::vector<double> k;
          for (const char* tag : {"k1", "k2", "k3", "k4", "k5"})
            k.push_back(number(model, tag, -kMaxVispDistortion, kMaxVispDistortion));
          result.intrinsics.initProjWithKannalaBrandtDistortion(px, py, u0, v0, k);
        } else {
          result.intrinsics.initPersProjWithoutDistortion(px, py, u0, v0);
        }
        return result;
      }
    }
    return std::nullopt;
  }

  const std::string& path_;
  const std::string& text_;
  pugi::xml_document doc_;
};

/// An OpenCV matrix written by cv::FileStorage (`!!opencv-matrix` with rows, cols, dt and
/// data), each element finite and in [lo, hi]; row-major.
std::vector<double> openCvMatrix(const YamlNode& node, int rows, int cols, double lo, double hi) {
  YamlMap m(node);
  const long long r = m.integer("rows", 1, 64), c = m.integer("cols", 1, 64);
  const std::string dt = m.string("dt", 8);
  if (dt != "d" && dt != "f" && dt != "i" && dt != "u" && dt != "s" && dt != "c" && dt != "w")
    m.fail("dt", "must be an OpenCV element type (d, f, i ...), got " + quotedValue(dt));
  if (rows != 0 && (r * c != rows * cols || (r != rows && r != 1 && c != 1)))
    node.fail("must be a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix, got " + std::to_string(r) + "x" + std::to_string(c));
  return m.get("data").numbers(static_cast<std::size_t>(r * c), lo, hi);
}

CameraModel readOpenCvYamlDocument(const YamlNode& root) {
  YamlMap top(root);  // other fields (calibration_time, avg_reprojection_error ...) are OpenCV's
  CameraModel camera;
  if (auto w = top.optional("image_width")) camera.width = static_cast<unsigned>(w->integer(1, kMaxImageSide));
  if (auto h = top.optional("image_height")) camera.height = static_cast<unsigned>(h->integer(1, kMaxImageSide));
  const std::vector<double> k = openCvMatrix(top.get("camera_matrix"), 3, 3, -kMaxFocal, kMaxFocal);
  const YamlNode matrix = top.get("camera_matrix");
  if (!(k[0] >= kMinFocal && k[4] >= kMinFocal))
    matrix.fail("has a focal length below " + std::to_string(static_cast<int>(kMinFocal)) + " px (fx " + std::to_string(k[0]) + ", fy " + std::to_string(k[4]) + ")");
  const double u_max = camera.width ? camera.width : 1e5, v_max = camera.height ? camera.height : 1e5;
  if (!(k[2] >= 0.0 && k[2] <= u_max && k[5] >= 0.0 && k[5] <= v_max))
    matrix.fail("has its principal point outside the image");
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
    matrix.fail("must be [fx 0 cx; 0 fy cy; 0 0 1]");
  camera.intrinsics.initPersProjWithoutDistortion(k[0], k[4], k[2], k[5]);
  if (auto d = top.optional("distortion_coefficients")) {
    YamlMap dm(*d);
    const long long r = dm.integer("rows", 1, 64), c = dm.integer("cols", 1, 64);
    if (!((r == 1 || c == 1) && (r * c == 4 || r * c == 5)))
      d->fail("must hold 4 or 5 numbers (k1 k2 p1 p2 [k3])");
    const std::vector<double> values = openCvMatrix(*d, 0, 0, -kMaxOpenCvDistortion, kMaxOpenCvDistortion);
    std::array<double, 5> coefficients{};
    std::copy(values.begin(), values.end(), coefficients.begin());
    camera.opencv_distortion = coefficients;
  }
  return camera;
}

}  // namespace

Result<CameraModel> readCameraFile(const std::string& path, const std::string& camera_name,
                                   unsigned width, unsigned height) {
  Result<std::string> text = readInputFile(path);
  if (!text) return text.error();
  if (text->find_first_not_of(" \t\r\n") == std::string::npos)
    return makeError(path + ": empty camera file");
  const bool opencv_xml = text->find("<opencv_storage>") != std::string::npos;
  const bool opencv = text->rfind("%YAML", 0) == 0 || opencv_xml ||
                      endsWithAny(path, {".yml", ".yaml", ".yml.gz", ".yaml.gz"});
  if (!opencv) return VispXmlReader(path, *text).read(camera_name, width, height);
  if (opencv_xml || endsWithAny(path, {".gz"}))
    return makeError(path + ": OpenCV XML and compressed camera files are not read; write it as OpenCV YAML");
  YamlLimits opencv_limits;
  opencv_limits.merge_documents = true;  // cv::FileStorage's APPEND writes a second document
  Result<YamlDocument> document = YamlDocument::parse(*text, path, opencv_limits);
  if (!document) return document.error();
  Result<CameraModel> camera = readYaml<CameraModel>([&] { return readOpenCvYamlDocument(document->root()); });
  if (camera && width != 0 && camera->width != 0 && (camera->width != width || camera->height != height))
    return makeError(path + ": image size " + std::to_string(camera->width) + "x" + std::to_string(camera->height) +
                     " differs from the requested " + std::to_string(width) + "x" + std::to_string(height));
  return camera;
}


Status writeVispCameraXml(const std::string& path, const CameraModel& camera,
                          const std::string& camera_name) {
  if (camera.opencv_distortion &&
      std::any_of(camera.opencv_distortion->begin(), camera.opencv_distortion->end(),
                  [](double k) { return k != 0.0; }))
    return makeError(path + ": ViSP camera XML cannot hold OpenCV distortion coefficients");
  // Checked first: ViSP's XML writer reports success on a path it cannot write, and OpenCV's
  // FileStorage logs an error line of its own.
  if (Status writable = checkOutputFile(path); !writable) return writable;
  vpXmlParserCamera parser;
  int status = vpXmlParserCamera::SEQUENCE_ERROR;
  try {
    SilencedStdout silence;
    status = parser.save(camera.intrinsics, path, camera_name, camera.width, camera.height);
  } catch (const vpException&) {
    status = vpXmlParserCamera::SEQUENCE_ERROR;
  }
  std::error_code ec;
  if (status != vpXmlParserCamera::SEQUENCE_OK || std::filesystem::file_size(path, ec) == 0 || ec)
    return makeError(path + ": cannot write camera '" + camera_name + "'");
  return okStatus();
}

Status writeOpenCvCameraYaml(const std::string& path, const CameraModel& camera) {
  const vpCameraParameters& cam = camera.intrinsics;
  std::array<double, 5> distortion{};
  if (camera.opencv_distortion) {
    distortion = *camera.opencv_distortion;
  } else if (cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion) {
    distortion[0] = cam.get_kud();
  } else if (cam.get_projModel() == vpCameraParameters::ProjWithKannalaBrandtDistortion) {
    return makeError(path + ": OpenCV's pinhole YAML cannot hold a Kannala-Brandt model");
  }
  if (Status writable = checkOutputFile(path); !writable) return writable;
  const cv::Matx33d K(cam.get_px(), 0, cam.get_u0(), 0, cam.get_py(), cam.get_v0(), 0, 0, 1);
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return makeError(path + ": cannot write camera file");
    if (camera.width != 0) fs << "image_width" << static_cast<int>(camera.width);
    if (camera.height != 0) fs << "image_height" << static_cast<int>(camera.height);
    fs << "camera_matrix" << cv::Mat(K);
    fs << "distortion_coefficients" << cv::Mat(1, 5, CV_64F, distortion.data());
  } catch (const cv::Exception&) {
    return makeError(path + ": cannot write camera file");
  }
  return okStatus();
}

}  // namespace airground::perception
