#include "airground/perception/camera_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <regex>
#include <sstream>

#include <unistd.h>

#include <opencv2/core.hpp>
#include <visp3/core/vpException.h>
#include <visp3/core/vpXmlParserCamera.h>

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

// vpXmlParserCamera matches camera names exactly (an empty name matches only a camera
// without one), so "the first camera" needs that camera's name from the text.
std::string firstCameraName(const std::string& text) {
  static const std::regex name(R"(<camera>\s*(?:<!--[\s\S]*?-->\s*)*<name>\s*([^<]*?)\s*</name>)");
  std::smatch m;
  return std::regex_search(text, m, name) ? m[1].str() : std::string();
}

Result<CameraModel> readVispXml(const std::string& path, const std::string& camera_name,
                                unsigned width, unsigned height) {
  // ViSP's parser only matches a requested model type; try them from the richest down.
  const vpCameraParameters::vpCameraParametersProjType models[] = {
      vpCameraParameters::perspectiveProjWithDistortion,
      vpCameraParameters::ProjWithKannalaBrandtDistortion,
      vpCameraParameters::perspectiveProjWithoutDistortion};
  for (const auto model : models) {
    vpXmlParserCamera parser;
    vpCameraParameters cam;
    int status = vpXmlParserCamera::SEQUENCE_ERROR;
    try {
      SilencedStdout silence;
      status = parser.parse(cam, path, camera_name, model, width, height);
    } catch (const vpException&) {
      status = vpXmlParserCamera::SEQUENCE_ERROR;
    }
    if (status != vpXmlParserCamera::SEQUENCE_OK) continue;
    if (cam.get_px() <= 0.0 || cam.get_py() <= 0.0)
      return makeError(path + ": field 'px'/'py' must be positive");
    CameraModel camera;
    camera.intrinsics = cam;
    camera.width = parser.getWidth();
    camera.height = parser.getHeight();
    return camera;
  }
  std::string which = camera_name.empty() ? "a <camera>" : "<camera> named '" + camera_name + "'";
  if (width != 0 || height != 0)
    which += " of size " + std::to_string(width) + "x" + std::to_string(height);
  return makeError(path + ": not a ViSP camera XML with " + which +
                   " holding a <model> (type, px, py, u0, v0)");
}

Result<cv::Mat> readMatrix(const cv::FileStorage& fs, const std::string& path,
                           const std::string& field) {
  const cv::FileNode node = fs[field];
  if (node.empty()) return makeError(path + ": missing field '" + field + "'");
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    return makeError(path + ": field '" + field + "' is not an OpenCV matrix");
  }
  if (m.empty()) return makeError(path + ": field '" + field + "' is not an OpenCV matrix");
  m.convertTo(m, CV_64F);
  return m;
}

Result<unsigned> readSize(const cv::FileStorage& fs, const std::string& path,
                          const std::string& field) {
  const cv::FileNode node = fs[field];
  if (node.empty()) return 0u;  // the size is optional in OpenCV's files
  if (!node.isInt() || static_cast<int>(node) <= 0)
    return makeError(path + ": field '" + field + "' is not a positive integer");
  return static_cast<unsigned>(static_cast<int>(node));
}

Result<CameraModel> readOpenCvYaml(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ))
      return makeError(path + ": not a readable OpenCV camera file");
  } catch (const cv::Exception&) {
    return makeError(path + ": malformed OpenCV camera file (syntax)");
  }
  const Result<cv::Mat> K = readMatrix(fs, path, "camera_matrix");
  if (!K) return K.error();
  if (K->rows != 3 || K->cols != 3)
    return makeError(path + ": field 'camera_matrix' must be 3x3");
  const cv::Mat& k = *K;
  if (k.at<double>(0, 0) <= 0.0 || k.at<double>(1, 1) <= 0.0)
    return makeError(path + ": field 'camera_matrix' has a non-positive focal length");

  CameraModel camera;
  camera.intrinsics.initPersProjWithoutDistortion(k.at<double>(0, 0), k.at<double>(1, 1),
                                                  k.at<double>(0, 2), k.at<double>(1, 2));
  if (!fs["distortion_coefficients"].empty()) {
    const Result<cv::Mat> D = readMatrix(fs, path, "distortion_coefficients");
    if (!D) return D.error();
    const cv::Mat d = D->reshape(1, 1);
    if (d.cols != 4 && d.cols != 5)
      return makeError(path + ": field 'distortion_coefficients' must hold 4 or 5 numbers "
                       "(k1 k2 p1 p2 [k3])");
    std::array<double, 5> coefficients{};
    for (int i = 0; i < d.cols; ++i) coefficients[static_cast<size_t>(i)] = d.at<double>(0, i);
    camera.opencv_distortion = coefficients;
  }
  const Result<unsigned> w = readSize(fs, path, "image_width");
  if (!w) return w.error();
  const Result<unsigned> h = readSize(fs, path, "image_height");
  if (!h) return h.error();
  camera.width = *w;
  camera.height = *h;
  return camera;
}

}  // namespace

Result<CameraModel> readCameraFile(const std::string& path, const std::string& camera_name,
                                   unsigned width, unsigned height) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open camera file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    return makeError(path + ": empty camera file");
  const bool opencv = text.rfind("%YAML", 0) == 0 ||
                      text.find("<opencv_storage>") != std::string::npos ||
                      endsWithAny(path, {".yml", ".yaml", ".yml.gz", ".yaml.gz"});
  if (opencv) {
    Result<CameraModel> camera = readOpenCvYaml(path);
    if (camera && width != 0 && camera->width != 0 &&
        (camera->width != width || camera->height != height))
      return makeError(path + ": image size " + std::to_string(camera->width) + "x" +
                       std::to_string(camera->height) + " differs from the requested " +
                       std::to_string(width) + "x" + std::to_string(height));
    return camera;
  }
  return readVispXml(path, camera_name.empty() ? firstCameraName(text) : camera_name, width,
                     height);
}

namespace {

/// A file can be written at path: its folder exists and is writable, and path is no folder.
/// Checked first because ViSP's XML writer reports success on a path it cannot write, and
/// OpenCV's FileStorage logs an error line of its own.
Status checkWritable(const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path folder = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    return makeError(path + ": cannot write: folder '" + folder.string() + "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    return makeError(path + ": cannot write: folder '" + folder.string() + "' is not writable");
  if (std::filesystem::is_directory(p, ec)) return makeError(path + ": cannot write: it is a folder");
  return okStatus();
}

}  // namespace

Status writeVispCameraXml(const std::string& path, const CameraModel& camera,
                          const std::string& camera_name) {
  if (camera.opencv_distortion &&
      std::any_of(camera.opencv_distortion->begin(), camera.opencv_distortion->end(),
                  [](double k) { return k != 0.0; }))
    return makeError(path + ": ViSP camera XML cannot hold OpenCV distortion coefficients");
  if (Status writable = checkWritable(path); !writable) return writable;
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
  if (Status writable = checkWritable(path); !writable) return writable;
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
