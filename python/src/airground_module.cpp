// The Python module airground (README, "Use it as a library"):
// thin bindings over the project's own library functions — marker detection
// (perception::makeMarkerDetector, addMarkerPoses), camera files (perception/camera_file.h),
// the project's image reader, intrinsic calibration (calib::detectPattern,
// calib::calibrateIntrinsics) and the local planners (control::DwaPlanner, GdDwaPlanner).
//
// Errors are Python exceptions carrying the library's one-line message, the line the CLI
// prints after "airground <command>: ": ValueError for a bad argument or a malformed file,
// OSError for a file that cannot be read or written.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>

#include "airground/calib/calibration_pattern.h"
#include "airground/calib/intrinsic_calibration.h"
#include "airground/calib/pattern_detector.h"
#include "airground/calib/pinhole_camera.h"
#include "airground/control/planners/dwa_planner.h"
#include "airground/control/planners/gd_dwa_planner.h"
#include "airground/core/input_file.h"
#include "airground/core/result.h"
#include "airground/core/version.h"
#include "airground/perception/camera_file.h"
#include "airground/perception/camera_model.h"
#include "airground/perception/image_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/marker_pose.h"

namespace py = pybind11;

namespace airground::python {
namespace {

[[noreturn]] void raiseValueError(const std::string& message) { throw py::value_error(oneLine(message)); }

[[noreturn]] void raiseOSError(const std::string& message) {
  PyErr_SetString(PyExc_OSError, oneLine(message).c_str());
  throw py::error_already_set();
}

/// A path argument: str or os.PathLike.
std::string pathString(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

bool isPath(const py::handle& object) {
  return py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__");
}

void requirePositive(const char* name, const std::optional<double>& value) {
  if (value && !(std::isfinite(*value) && *value > 0.0))
    raiseValueError(std::string(name) + " must be positive and finite");
}

// --- images ---------------------------------------------------------------------------

std::string shapeText(const py::array& a) {
  std::string text;
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? "x" : "") + std::to_string(a.shape(k));
  return text;
}

/// A NumPy uint8 image, H×W grey or H×W×3 BGR (as cv2.imread gives), as the grey image the
/// detectors take; BGR goes through cv::cvtColor as OpenCV's own grey conversion.
vpImage<unsigned char> greyImage(const py::handle& object, const char* name = "image") {
  const py::array any = py::array::ensure(object);
  if (!any) raiseValueError(std::string(name) + ": expected a NumPy array of uint8");
  if (any.dtype().kind() != 'u' || any.dtype().itemsize() != 1)
    raiseValueError(std::string(name) + ": expected a uint8 array, got " +
                    std::string(py::str(any.dtype())));
  const bool bgr = any.ndim() == 3 && any.shape(2) == 3;
  const bool grey = any.ndim() == 2 || (any.ndim() == 3 && any.shape(2) == 1);
  if (!bgr && !grey)
    raiseValueError(std::string(name) + ": expected HxW (grey) or HxWx3 (BGR), got a " +
                    std::to_string(any.ndim()) + "-D array of shape " + shapeText(any));
  if (any.shape(0) == 0 || any.shape(1) == 0)
    raiseValueError(std::string(name) + ": empty image (" + shapeText(any) + ")");
  const Status size = perception::checkImageSize(name, static_cast<std::uint64_t>(any.shape(1)),
                                                 static_cast<std::uint64_t>(any.shape(0)));
  if (!size) raiseValueError(size.error().message);
  const auto pixels = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(any);
  const int rows = static_cast<int>(any.shape(0)), cols = static_cast<int>(any.shape(1));
  vpImage<unsigned char> I(static_cast<unsigned>(rows), static_cast<unsigned>(cols));
  if (bgr) {
    const cv::Mat colour(rows, cols, CV_8UC3, const_cast<std::uint8_t*>(pixels.data()));
    cv::Mat out(rows, cols, CV_8UC1, I.bitmap);
    cv::cvtColor(colour, out, cv::COLOR_BGR2GRAY);
  } else {
    std::memcpy(I.bitmap, pixels.data(), static_cast<size_t>(rows) * static_cast<size_t>(cols));
  }
  return I;
}

py::array_t<std::uint8_t> toArray(const vpImage<unsigned char>& I) {
  py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(I.getHeight()), static_cast<py::ssize_t>(I.getWidth())});
  std::memcpy(a.mutable_data(), I.bitmap, static_cast<size_t>(I.getSize()));
  return a;
}

py::array_t<std::uint8_t> readImage(const py::object& path_object) {
  const std::string path = pathString(path_object);
  if (const Status file = checkInputFile(path, perception::kMaxImageFileBytes); !file)
    raiseOSError(file.error().message);
  Result<vpImage<unsigned char>> image = [&] {
    py::gil_scoped_release release;
    return perception::readGreyImage(path);
  }();
  if (!image) raiseValueError(image.error().message);
  return toArray(*image);
}

// --- cameras --------------------------------------------------------------------------

using perception::CameraModel;

CameraModel makeCamera(double px, double py, double u0, double v0, unsigned width, unsigned height,
                       double kud, double kdu, const std::optional<std::array<double, 5>>& distortion) {
  for (const auto& [name, value] : {std::pair{"px", px}, std::pair{"py", py}})
    if (!(std::isfinite(value) && value > 0.0)) raiseValueError(std::string(name) + " must be positive and finite");
  for (const auto& [name, value] : {std::pair{"u0", u0}, std::pair{"v0", v0}, std::pair{"kud", kud}, std::pair{"kdu", kdu}})
    if (!std::isfinite(value)) raiseValueError(std::string(name) + " must be finite");
  if ((width == 0) != (height == 0)) raiseValueError("width and height: give both or neither");
  CameraModel camera = perception::pinholeCamera(px, py, u0, v0, width, height);
  if (distortion) {
    if (kud != 0.0 || kdu != 0.0) raiseValueError("distortion (OpenCV) and kud/kdu (ViSP): give one model, not both");
    for (double k : *distortion)
      if (!std::isfinite(k)) raiseValueError("distortion must be finite");
    camera.opencv_distortion = *distortion;
  } else if (kud != 0.0 || kdu != 0.0) {
    camera.intrinsics.initPersProjWithDistortion(px, py, u0, v0, kud, kdu);
  }
  return camera;
}

std::string modelName(const CameraModel& c) {
  if (c.opencv_distortion) return "opencv";
  switch (c.intrinsics.get_projModel()) {
    case vpCameraParameters::perspectiveProjWithoutDistortion: return "pinhole";
    case vpCameraParameters::perspectiveProjWithDistortion: return "visp";
    default: return "kannala-brandt";
  }
}

CameraModel readCamera(const py::object& path_object, const std::string& name) {
  const std::string path = pathString(path_object);
  if (const Status file = checkInputFile(path); !file) raiseOSError(file.error().message);
  Result<CameraModel> camera = perception::readCameraFile(path, name);
  if (!camera) raiseValueError(camera.error().message);
  return *camera;
}

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

void writeCamera(const py::object& path_object, const CameraModel& camera, const std::string& name) {
  const std::string path = pathString(path_object);
  Status written = okStatus();
  if (endsWith(path, ".xml")) {
    written = perception::writeVispCameraXml(path, camera, name);
  } else if (endsWith(path, ".yaml") || endsWith(path, ".yml")) {
    written = perception::writeOpenCvCameraYaml(path, camera);
  } else {
    raiseValueError(path + ": a camera file is .xml (ViSP) or .yaml/.yml (OpenCV)");
  }
  if (!written) {
    // The writers name the path; "cannot write" is the file system's refusal, the rest a
    // model the format cannot hold.
    if (written.error().message.find(": cannot write") != std::string::npos) raiseOSError(written.error().message);
    raiseValueError(written.error().message);
  }
}

/// camera= of detect(): a Camera, or a camera file's path.
CameraModel cameraArgument(const py::handle& camera) {
  if (py::isinstance<CameraModel>(camera)) return camera.cast<CameraModel>();
  if (isPath(camera)) return readCamera(py::reinterpret_borrow<py::object>(camera), "");
  raiseValueError("camera: expected an airground.Camera or a camera file's path, got " +
                  std::string(py::str(py::type::handle_of(camera).attr("__name__"))));
}

// --- detection ------------------------------------------------------------------------

struct Detections {
  py::array_t<std::int32_t> ids;
  py::array_t<double> corners;
  py::object poses = py::none();
  py::object reprojection_error_px = py::none();
  py::array_t<bool> ambiguous;
  py::array_t<std::int32_t> bit_errors;
  py::object corner_confidence = py::none();
};

Detections detect(const py::object& image, const std::string& dictionary, std::optional<double> marker_px,
                  const py::object& camera_argument, std::optional<double> marker_size,
                  const std::string& detector_name) {
  requirePositive("marker_px", marker_px);
  requirePositive("marker_size", marker_size);
  const vpImage<unsigned char> I = greyImage(image);
  std::optional<CameraModel> camera;
  if (!camera_argument.is_none()) camera = cameraArgument(camera_argument);
  if (camera.has_value() != marker_size.has_value())
    raiseValueError("camera and marker_size: a pose needs both (give both or neither)");
  if (camera && camera->width != 0 && (I.getWidth() != camera->width || I.getHeight() != camera->height))
    raiseValueError("image is " + std::to_string(I.getWidth()) + "x" + std::to_string(I.getHeight()) +
                    " but the camera is for " + std::to_string(camera->width) + "x" + std::to_string(camera->height));
  if (marker_px && *marker_px > std::hypot(I.getWidth(), I.getHeight()))
    raiseValueError("marker_px gives a marker side of " + std::to_string(*marker_px) +
                    " px, longer than the image's diagonal");

  perception::DetectorChoice choice;
  choice.detector = detector_name;
  choice.dictionary = dictionary;
  choice.expected_side_px = marker_px;
  auto detector = perception::makeMarkerDetector(choice);
  if (!detector) raiseValueError(detector.error().message);
  if (const Status takes = (*detector)->checkImage(I.getWidth(), I.getHeight()); !takes)
    raiseValueError(takes.error().message);

  std::vector<perception::MarkerDetection> found;
  std::string failure;
  {
    py::gil_scoped_release release;
    try {
      (*detector)->detect(I);
      found = (*detector)->detections();
      if (camera) perception::addMarkerPoses(found, *marker_size, *camera);
    } catch (const std::exception& e) {
      failure = e.what();
    }
  }
  if (!failure.empty()) throw std::runtime_error("detection failed: " + oneLine(failure));

  const auto n = static_cast<py::ssize_t>(found.size());
  Detections out;
  out.ids = py::array_t<std::int32_t>(n);
  out.corners = py::array_t<double>({n, py::ssize_t{4}, py::ssize_t{2}});
  out.ambiguous = py::array_t<bool>(n);
  out.bit_errors = py::array_t<std::int32_t>(n);
  auto ids = out.ids.mutable_unchecked<1>();
  auto corners = out.corners.mutable_unchecked<3>();
  auto ambiguous = out.ambiguous.mutable_unchecked<1>();
  auto bits = out.bit_errors.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const auto& d = found[static_cast<size_t>(k)];
    ids(k) = d.id;
    for (py::ssize_t c = 0; c < 4; ++c) {
      corners(k, c, 0) = d.corners[static_cast<size_t>(c)].get_u();
      corners(k, c, 1) = d.corners[static_cast<size_t>(c)].get_v();
    }
    ambiguous(k) = d.ambiguous;
    bits(k) = d.bit_errors;
  }
  // The robust detector's per-corner confidence; the baselines give none.
  if (std::all_of(found.begin(), found.end(), [](const auto& d) { return d.corner_confidence.has_value(); }) &&
      (n > 0 || detector_name == "robust")) {
    py::array_t<float> confidence({n, py::ssize_t{4}});
    auto C = confidence.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < n; ++k)
      for (py::ssize_t c = 0; c < 4; ++c)
        C(k, c) = (*found[static_cast<size_t>(k)].corner_confidence)[static_cast<size_t>(c)];
    out.corner_confidence = std::move(confidence);
  }
  if (camera) {
    py::array_t<double> poses({n, py::ssize_t{4}, py::ssize_t{4}});
    py::array_t<double> errors(n);
    auto P = poses.mutable_unchecked<3>();
    auto E = errors.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < n; ++k) {
      const auto& d = found[static_cast<size_t>(k)];
      for (py::ssize_t r = 0; r < 4; ++r)
        for (py::ssize_t c = 0; c < 4; ++c)
          P(k, r, c) = d.cMo ? (*d.cMo)[static_cast<unsigned>(r)][static_cast<unsigned>(c)] : NAN;
      E(k) = d.cMo ? d.reprojection_error_px : NAN;
    }
    out.poses = std::move(poses);
    out.reprojection_error_px = std::move(errors);
  }
  return out;
}

// --- calibration ----------------------------------------------------------------------

struct CalibrationResult {
  CameraModel camera;
  std::string model;
  double rms_px = 0.0;
  py::dict parameters;   // name -> (value, std_dev)
  py::list views;        // dicts: name, rms_px, outlier
  py::list not_found;    // (name, reason)
};

CalibrationResult calibrateIntrinsics(const py::sequence& images, const std::string& pattern, int cols, int rows,
                                      double square, double marker, const std::string& dictionary,
                                      const std::string& model, std::optional<std::vector<std::string>> names) {
  calib::PatternSpec spec;
  const Result<calib::PatternKind> kind = calib::parsePatternKind(pattern);
  if (!kind) raiseValueError(kind.error().message);
  spec.kind = *kind;
  spec.cols = cols;
  spec.rows = rows;
  spec.square_m = square;
  spec.marker_m = marker;
  spec.dictionary = dictionary;
  if (const Status valid = calib::validatePattern(spec); !valid) raiseValueError(valid.error().message);
  const Result<calib::CameraModelKind> model_kind = calib::parseCameraModelKind(model);
  if (!model_kind) raiseValueError(model_kind.error().message);
  const size_t n = py::len(images);
  if (names && names->size() != n)
    raiseValueError("names: " + std::to_string(names->size()) + " names for " + std::to_string(n) + " images");

  CalibrationResult result;
  std::vector<calib::CalibrationView> views;
  cv::Size size;
  for (size_t k = 0; k < n; ++k) {
    const py::object item = images[k];
    std::string name = names ? (*names)[k] : "image " + std::to_string(k);
    py::array_t<std::uint8_t> pixels;
    if (isPath(item)) {
      if (!names) name = pathString(item);
      pixels = readImage(item);
    } else {
      pixels = toArray(greyImage(item, ("images[" + std::to_string(k) + "]").c_str()));
    }
    const cv::Mat grey(static_cast<int>(pixels.shape(0)), static_cast<int>(pixels.shape(1)), CV_8UC1,
                       pixels.mutable_data());
    if (size.empty()) size = grey.size();
    if (grey.size() != size)
      raiseValueError(name + ": image is " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                      " but the first is " + std::to_string(size.width) + "x" + std::to_string(size.height));
    calib::PatternObservation observation;
    {
      py::gil_scoped_release release;
      observation = calib::detectPattern(grey, spec);
    }
    if (observation.found)
      views.push_back({name, std::move(observation)});
    else
      result.not_found.append(py::make_tuple(name, observation.reason));
  }
  Result<calib::IntrinsicCalibration> calibration = [&] {
    py::gil_scoped_release release;
    return calib::calibrateIntrinsics(*model_kind, views, size);
  }();
  if (!calibration) raiseValueError(calibration.error().message);
  const calib::IntrinsicCalibration& c = *calibration;
  if (c.model == calib::CameraModelKind::opencv) {
    result.camera = calib::cameraModelFromPinhole(c.camera);
  } else {
    result.camera.intrinsics = c.visp;
    result.camera.width = static_cast<unsigned>(size.width);
    result.camera.height = static_cast<unsigned>(size.height);
  }
  result.model = calib::cameraModelKindName(c.model);
  result.rms_px = c.rms_px;
  for (const auto& p : c.parameters) result.parameters[py::str(p.name)] = py::make_tuple(p.value, p.std_dev);
  for (const auto& v : c.views) {
    py::dict view;
    view["name"] = v.name;
    view["rms_px"] = v.rms_px;
    view["outlier"] = v.outlier;
    result.views.append(view);
  }
  return result;
}

// --- planners -------------------------------------------------------------------------

struct Command {
  double linear = 0.0;
  double angular = 0.0;
  std::string status;
  std::size_t cost_evaluations = 0;
};

template <size_t N>
std::array<double, N> vectorArgument(const char* name, const py::handle& value) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(N))
    raiseValueError(std::string(name) + ": expected " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (size_t k = 0; k < N; ++k) out[k] = a.at(static_cast<py::ssize_t>(k));
  return out;
}

Command computeVelocity(const py::object& scan_ranges, const py::object& pose, const py::object& goal,
                        const std::string& planner, const py::object& velocity, double angle_min,
                        std::optional<double> angle_increment, double range_min, double range_max) {
  const auto ranges = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(scan_ranges);
  if (!ranges || ranges.ndim() != 1) raiseValueError("scan: expected a 1-D array of ranges (m)");
  control::LidarScan scan;
  scan.ranges.assign(ranges.data(), ranges.data() + ranges.shape(0));
  scan.angle_min = angle_min;
  scan.angle_increment = angle_increment ? *angle_increment
                                         : (scan.ranges.empty() ? 0.0 : 2.0 * M_PI / static_cast<double>(scan.ranges.size()));
  scan.range_min = range_min;
  scan.range_max = range_max;
  const auto p = vectorArgument<3>("pose (x, y, heading)", pose);
  const auto g = vectorArgument<2>("goal (x, y)", goal);
  const auto v = vectorArgument<2>("velocity (v, omega)", velocity);
  control::PlannerInput input;
  input.pose.position = {p[0], p[1]};
  input.pose.heading = p[2];
  input.goal = {g[0], g[1]};
  input.velocity = {v[0], v[1]};
  input.scan = &scan;
  control::PlanResult plan;
  if (planner == "dwa") {
    auto dwa = control::DwaPlanner::create();
    if (!dwa) raiseValueError(dwa.error().message);
    plan = dwa->computeVelocity(input);
  } else if (planner == "gd-dwa") {
    auto gd = control::GdDwaPlanner::create();
    if (!gd) raiseValueError(gd.error().message);
    plan = gd->computeVelocity(input);
  } else {
    raiseValueError("unknown planner '" + planner + "' (expected dwa or gd-dwa)");
  }
  if (plan.status == control::PlanStatus::kInvalidInput) raiseValueError(plan.reason);
  return {plan.command.linear, plan.command.angular, control::toString(plan.status), plan.cost_evaluations};
}

}  // namespace
}  // namespace airground::python

PYBIND11_MODULE(_airground, m) {
  using namespace airground::python;
  using airground::perception::CameraModel;
  m.doc() = "airground: robust fiducial-marker detection, camera files, calibration and local planners";
  m.attr("__version__") = airground::kVersion;
  m.attr("dependency_versions") = airground::kDependencyVersions;

  py::class_<CameraModel>(m, "Camera", R"doc(A calibrated camera (perception's CameraModel).

Pinhole intrinsics px, py (focal lengths in pixels), u0, v0 (principal point); either ViSP's
one-coefficient radial model (kud, kdu) or OpenCV's five coefficients
distortion = (k1, k2, p1, p2, k3); width and height of the image it was calibrated for
(0: unknown).)doc")
      .def(py::init(&makeCamera), py::arg("px"), py::arg("py"), py::arg("u0"), py::arg("v0"),
           py::arg("width") = 0u, py::arg("height") = 0u, py::arg("kud") = 0.0, py::arg("kdu") = 0.0,
           py::arg("distortion") = py::none())
      .def_property_readonly("px", [](const CameraModel& c) { return c.intrinsics.get_px(); })
      .def_property_readonly("py", [](const CameraModel& c) { return c.intrinsics.get_py(); })
      .def_property_readonly("u0", [](const CameraModel& c) { return c.intrinsics.get_u0(); })
      .def_property_readonly("v0", [](const CameraModel& c) { return c.intrinsics.get_v0(); })
      .def_property_readonly("kud", [](const CameraModel& c) { return c.intrinsics.get_kud(); })
      .def_property_readonly("kdu", [](const CameraModel& c) { return c.intrinsics.get_kdu(); })
      .def_readonly("width", &CameraModel::width)
      .def_readonly("height", &CameraModel::height)
      .def_readonly("distortion", &CameraModel::opencv_distortion)
      .def_property_readonly("model", &modelName, "'pinhole', 'visp' (kud, kdu), 'opencv' or 'kannala-brandt'")
      .def_property_readonly(
          "matrix",
          [](const CameraModel& c) {
            py::array_t<double> K({3, 3});
            auto k = K.mutable_unchecked<2>();
            for (py::ssize_t r = 0; r < 3; ++r)
              for (py::ssize_t col = 0; col < 3; ++col) k(r, col) = 0.0;
            k(0, 0) = c.intrinsics.get_px();
            k(1, 1) = c.intrinsics.get_py();
            k(0, 2) = c.intrinsics.get_u0();
            k(1, 2) = c.intrinsics.get_v0();
            k(2, 2) = 1.0;
            return K;
          },
          "The 3x3 camera matrix K.")
      .def("__repr__", [](const CameraModel& c) {
        return "Camera(px=" + std::to_string(c.intrinsics.get_px()) + ", py=" + std::to_string(c.intrinsics.get_py()) +
               ", u0=" + std::to_string(c.intrinsics.get_u0()) + ", v0=" + std::to_string(c.intrinsics.get_v0()) +
               ", width=" + std::to_string(c.width) + ", height=" + std::to_string(c.height) + ", model='" +
               modelName(c) + "')";
      });

  py::class_<Detections>(m, "Detections", R"doc(The markers found in one image.

ids: (N,) int32; corners: (N, 4, 2) float64, pixels (u, v), in OpenCV's order TL, TR, BR, BL,
the centre of pixel (0, 0) at (0, 0); poses: (N, 4, 4) float64 cTm (marker in the camera
frame, metres; NaN where a pose could not be estimated) or None without camera and
marker_size; reprojection_error_px: (N,) or None; ambiguous: (N,) bool (the planar pose may
be the mirror tilt); bit_errors: (N,) int32; corner_confidence: (N, 4) float32 in [0, 1] from
the robust detector's corner refiner (how much of each corner's two edges it fitted clean; 0
where it kept the candidate's corners), None from the baseline detectors.)doc")
      .def_readonly("ids", &Detections::ids)
      .def_readonly("corners", &Detections::corners)
      .def_readonly("poses", &Detections::poses)
      .def_readonly("reprojection_error_px", &Detections::reprojection_error_px)
      .def_readonly("ambiguous", &Detections::ambiguous)
      .def_readonly("bit_errors", &Detections::bit_errors)
      .def_readonly("corner_confidence", &Detections::corner_confidence)
      .def("__len__", [](const Detections& d) { return d.ids.shape(0); })
      .def("__repr__", [](const Detections& d) {
        return "Detections(ids=" + std::string(py::str(py::list(d.ids))) + ")";
      });

  m.def("detect", &detect, py::arg("image"), py::arg("dictionary") = "4X4_50", py::arg("marker_px") = py::none(),
        py::arg("camera") = py::none(), py::arg("marker_size") = py::none(), py::arg("detector") = "robust",
        R"doc(Detects fiducial markers, as `airground detect` does.

image: NumPy uint8 array, HxW grey or HxWx3 BGR (as cv2.imread gives).
dictionary: ArUco dictionary name ("4X4_50", "6X6_250", "ARUCO_ORIGINAL", ...) or a dictionary
    file; for detector="apriltag", the family ("36h11").
marker_px: expected marker side in pixels, when known.
camera, marker_size: an airground.Camera (or a camera file's path) and the marker side in
    metres, to estimate each marker's pose.
detector: "robust" (the paper's pipeline), "opencv" or "apriltag" (the baselines).
Returns Detections. Raises ValueError on a bad argument, OSError on a camera file that
cannot be read.)doc");

  m.def("read_image", &readImage, py::arg("path"),
        R"doc(Reads an image file as the HxW uint8 grey image `airground detect` reads from it.

Raises OSError when the file cannot be read, ValueError when it is not a valid image.)doc");

  m.def("read_camera", &readCamera, py::arg("path"), py::arg("name") = "",
        R"doc(Reads a camera file: ViSP camera XML or OpenCV YAML (what `airground detect --camera` reads).

name selects a camera of a ViSP XML holding several (empty: the first). Raises OSError when
the file cannot be read, ValueError (naming the file and field) when it is malformed.)doc");

  m.def("write_camera", &writeCamera, py::arg("path"), py::arg("camera"), py::arg("name") = "camera",
        R"doc(Writes a camera file: ViSP camera XML for a .xml path, OpenCV YAML for .yaml/.yml.

Raises OSError when the file cannot be written, ValueError when the format cannot hold the
camera's model (OpenCV distortion in ViSP XML, Kannala-Brandt in OpenCV YAML).)doc");

  py::class_<CalibrationResult>(m, "Calibration", R"doc(An intrinsic calibration.

camera: the estimated airground.Camera; model: "visp" or "opencv"; rms_px: global RMS
reprojection error (pixels); parameters: {name: (value, std_dev)}; views: one dict per view
used (name, rms_px, outlier); not_found: (name, reason) of the images without the pattern.)doc")
      .def_readonly("camera", &CalibrationResult::camera)
      .def_readonly("model", &CalibrationResult::model)
      .def_readonly("rms_px", &CalibrationResult::rms_px)
      .def_readonly("parameters", &CalibrationResult::parameters)
      .def_readonly("views", &CalibrationResult::views)
      .def_readonly("not_found", &CalibrationResult::not_found);

  m.def("calibrate_intrinsics", &calibrateIntrinsics, py::arg("images"), py::arg("pattern") = "chessboard",
        py::arg("cols") = 9, py::arg("rows") = 6, py::arg("square") = 0.03, py::arg("marker") = 0.0,
        py::arg("dictionary") = "DICT_4X4_50", py::arg("model") = "opencv", py::arg("names") = py::none(),
        R"doc(Calibrates a camera's intrinsics from views of a planar target, as `airground calib intrinsics`.

images: image paths or NumPy uint8 images (HxW grey or HxWx3 BGR), all of one size.
pattern: "chessboard" (cols x rows inner corners), "circles" or "charuco" (cols x rows
    squares, markers of side `marker` from `dictionary`); square: square side or circle
    spacing in metres.
model: "opencv" (k1, k2, p1, p2, k3) or "visp" (kud, kdu).
names: a name per image for the report (default: the path, or "image K").
Returns Calibration. Raises ValueError on a bad argument or when calibration fails (too few
views with the pattern), OSError on an image file that cannot be read.)doc");

  py::class_<Command>(m, "Command", R"doc(A local planner's answer for one control cycle.

linear (m/s), angular (rad/s): the body velocity command; status: "moving", "goal_reached"
or "no_admissible"; cost_evaluations: objective evaluations spent.)doc")
      .def_readonly("linear", &Command::linear)
      .def_readonly("angular", &Command::angular)
      .def_readonly("status", &Command::status)
      .def_readonly("cost_evaluations", &Command::cost_evaluations)
      .def("__iter__", [](const Command& c) { return py::iter(py::make_tuple(c.linear, c.angular)); })
      .def("__repr__", [](const Command& c) {
        return "Command(linear=" + std::to_string(c.linear) + ", angular=" + std::to_string(c.angular) +
               ", status='" + c.status + "')";
      });

  m.def("compute_velocity", &computeVelocity, py::arg("scan"), py::arg("pose"), py::arg("goal"),
        py::arg("planner") = "gd-dwa", py::arg("velocity") = py::make_tuple(0.0, 0.0), py::arg("angle_min") = 0.0,
        py::arg("angle_increment") = py::none(), py::arg("range_min") = 0.12, py::arg("range_max") = 3.5,
        R"doc(One cycle of a local planner (DWA or GD-DWA, TurtleBot3 Burger limits at 10 Hz).

scan: 1-D array of LiDAR ranges (m) in the body frame, beam i at angle_min + i*angle_increment
    (default increment: a full turn over the beams), inf for no return.
pose: (x, y, heading) of the robot in the world frame; goal: (x, y) in the world frame;
velocity: the base's current (v, omega).
planner: "gd-dwa" (the paper's) or "dwa".
Returns Command (unpacks as (linear, angular)). Raises ValueError on invalid input, naming
the field.)doc");
}
