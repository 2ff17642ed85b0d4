// `airground calib intrinsics`: detect the pattern in every image, calibrate with ViSP's
// and/or OpenCV's model, report per view and globally, write the camera files.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>

#include "airground/core/input_file.h"
#include "airground/perception/image_file.h"

#include "calib_cli.h"

namespace airground::calib {

namespace {

struct IntrinsicsOptions {
  std::vector<std::string> images;
  PatternOptions pattern;
  std::string xml_path;
  std::string yaml_path;
  std::string model = "both";
  std::string camera_name = "camera";
  bool reject_outliers = false;
  std::string annotate_dir;
  std::string report_path;
  std::string truth_path;
};

struct DetectedImage {
  std::string name;
  bool found = false;
  std::string reason;
  size_t points = 0;
};

/// Calibrates one model, and again without its outlier views when asked.
Result<IntrinsicCalibration> calibrateModel(CameraModelKind model, const std::vector<CalibrationView>& views,
                                            cv::Size size, bool reject_outliers,
                                            std::vector<std::string>& rejected) {
  auto first = calibrateIntrinsics(model, views, size);
  if (!first || !reject_outliers) return first;
  const std::vector<CalibrationView> kept = withoutOutliers(views, *first);
  if (kept.size() == views.size()) return first;
  for (const ViewFit& fit : first->views) {
    if (fit.outlier) rejected.push_back(fit.name);
  }
  return calibrateIntrinsics(model, kept, size);
}

void printCalibration(const IntrinsicCalibration& c, const std::vector<std::string>& rejected) {
  std::cout << "\n" << cameraModelKindName(c.model) << " model: global RMS " << std::fixed << std::setprecision(4)
            << c.rms_px << " px over " << c.views.size() << " views\n";
  for (const ParameterDeviation& p : c.parameters) {
    std::cout << "  " << std::left << std::setw(4) << p.name << std::right << std::setw(14) << std::setprecision(6)
              << p.value;
    if (p.std_dev > 0.0) std::cout << "  ± " << std::setprecision(6) << p.std_dev;
    std::cout << "\n";
  }
  std::cout << "  per view RMS (px):";
  for (const ViewFit& fit : c.views) std::cout << " " << fit.name << "=" << std::setprecision(3) << fit.rms_px << (fit.outlier ? "(outlier)" : "");
  std::cout << "\n";
  for (const std::string& name : rejected) std::cout << "  rejected outlier view, calibrated again without it: " << name << "\n";
  bool any = false;
  for (const ViewFit& fit : c.views) any = any || fit.outlier;
  if (any) std::cout << "  outlier views remain (RMS above 2x the median); --reject-outliers drops them\n";
}

nlohmann::json calibrationJson(const IntrinsicCalibration& c, const std::vector<std::string>& rejected) {
  nlohmann::json j;
  j["model"] = cameraModelKindName(c.model);
  j["rms_px"] = c.rms_px;
  for (const ParameterDeviation& p : c.parameters) j["parameters"][p.name] = {{"value", p.value}, {"std_dev", p.std_dev}};
  for (const ViewFit& fit : c.views) j["views"].push_back({{"name", fit.name}, {"rms_px", fit.rms_px}, {"outlier", fit.outlier}});
  j["rejected_views"] = rejected;
  return j;
}

void printTruthComparison(const IntrinsicCalibration& c, const PinholeCamera& truth) {
  const double fx = 100.0 * (c.camera.K(0, 0) / truth.K(0, 0) - 1.0);
  const double fy = 100.0 * (c.camera.K(1, 1) / truth.K(1, 1) - 1.0);
  const double pp = std::hypot(c.camera.K(0, 2) - truth.K(0, 2), c.camera.K(1, 2) - truth.K(1, 2));
  std::cout << "  against truth: fx error " << std::setprecision(4) << fx << " %, fy error " << fy
            << " %, principal point error " << pp << " px\n";
}

int runIntrinsics(const IntrinsicsOptions& o) {
  auto spec = o.pattern.resolve();
  if (!spec) {
    std::cerr << "calib intrinsics: " << spec.error().message << "\n";
    return 2;
  }
  const bool want_visp = o.model == "visp" || o.model == "both";
  const bool want_opencv = o.model == "opencv" || o.model == "both";
  if (!want_visp && !want_opencv) {
    std::cerr << "calib intrinsics: --model: '" << o.model << "' is not one of visp, opencv, both\n";
    return 2;
  }
  if (want_visp && o.xml_path.empty()) {
    std::cerr << "calib intrinsics: -o: the ViSP camera XML path is needed with --model " << o.model << "\n";
    return 2;
  }
  std::string yaml_path = o.yaml_path;
  if (want_opencv && yaml_path.empty()) {
    if (o.xml_path.empty()) {
      std::cerr << "calib intrinsics: --yaml: the OpenCV YAML path is needed with --model opencv\n";
      return 2;
    }
    yaml_path = std::filesystem::path(o.xml_path).replace_extension(".yaml").string();
  }
  // The files the calibration will be written to, before it runs: a path that cannot be
  // written is refused now, not after every view has been detected and solved.
  if (const Status writable = checkOutputFiles({want_visp ? o.xml_path : "", want_opencv ? yaml_path : "", o.report_path});
      !writable) {
    std::cerr << "calib intrinsics: " << writable.error().message << "\n";
    return 2;
  }
  for (const std::string& image : o.images) {
    if (!std::filesystem::exists(image)) {
      std::cerr << "calib intrinsics: " << image << ": no such file\n";
      return 2;
    }
  }
  std::optional<PinholeCamera> truth;
  if (!o.truth_path.empty()) {
    auto t = readCamera(o.truth_path);
    if (!t) {
      std::cerr << "calib intrinsics: --truth: " << t.error().message << "\n";
      return 2;
    }
    truth = *t;
  }
  if (!o.annotate_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.annotate_dir, error);
    if (error) {
      std::cerr << "calib intrinsics: --annotate: " << o.annotate_dir << ": " << error.message() << "\n";
      return 2;
    }
  }

  std::vector<DetectedImage> detected;
  std::vector<CalibrationView> views;
  std::vector<std::pair<cv::Size, size_t>> view_sizes;  // per view: its image's size and its row in detected
  for (size_t i = 0; i < o.images.size(); ++i) {
    const std::string& path = o.images[i];
    showProgress(i, o.images.size(), "detecting " + path);
    DetectedImage d{path, false, "", 0};
    const Result<vpImage<unsigned char>> image = perception::readGreyImage(path);
    if (!image) {
      d.reason = image.error().message;
    } else {
      cv::Mat grey;
      vpImageConvert::convert(*image, grey);
      PatternObservation observation = detectPattern(grey, *spec);
      d.found = observation.found;
      d.reason = observation.reason;
      d.points = observation.image_points.size();
      if (!o.annotate_dir.empty()) {
        const std::string annotated =
            (std::filesystem::path(o.annotate_dir) / std::filesystem::path(path).filename()).string();
        bool written = false;
        try {
          written = cv::imwrite(annotated, annotatePattern(grey, *spec, observation));
        } catch (const cv::Exception&) {
          written = false;  // e.g. an extension OpenCV cannot encode
        }
        if (!written) std::cerr << "calib intrinsics: --annotate: " << annotated << ": cannot write\n";
      }
      if (observation.found) {
        views.push_back({path, std::move(observation)});
        view_sizes.emplace_back(grey.size(), detected.size());
      }
    }
    detected.push_back(d);
  }
  // The image size is that of most views where the pattern was found (the first on a tie), so
  // that an odd image (another size, no pattern) does not decide it; views of another size
  // are left out with their reason.
  cv::Size size;
  size_t most = 0;
  for (const auto& [candidate, row] : view_sizes) {
    const size_t n = static_cast<size_t>(std::count_if(view_sizes.begin(), view_sizes.end(),
                                                       [&](const auto& v) { return v.first == candidate; }));
    if (n > most) {
      most = n;
      size = candidate;
    }
  }
  std::vector<CalibrationView> same_size;
  for (size_t k = 0; k < views.size(); ++k) {
    const auto& [view_size, row] = view_sizes[k];
    if (view_size == size) {
      same_size.push_back(std::move(views[k]));
      continue;
    }
    detected[row].found = false;
    detected[row].reason = "image is " + std::to_string(view_size.width) + "x" + std::to_string(view_size.height) +
                           ", the other views with the pattern are " + std::to_string(size.width) + "x" +
                           std::to_string(size.height);
  }
  views = std::move(same_size);
  showProgress(o.images.size(), o.images.size(), "");

  std::cout << "view  found  points  reason\n";
  for (const DetectedImage& d : detected) {
    std::cout << d.name << "  " << (d.found ? "yes" : "no") << "  " << d.points << "  " << d.reason << "\n";
  }
  const std::vector<std::string> uncovered = uncoveredRegions(views, size);
  if (!uncovered.empty()) {
    std::cout << "coverage: no points were seen in the image's";
    for (const std::string& region : uncovered) std::cout << " " << region;
    std::cout << " region(s): add views with the target there\n";
  }

  nlohmann::json report;
  for (const DetectedImage& d : detected) {
    report["images"].push_back({{"name", d.name}, {"found", d.found}, {"points", d.points}, {"reason", d.reason}});
  }
  report["uncovered_regions"] = uncovered;
  int status = 0;
  for (CameraModelKind model : {CameraModelKind::visp, CameraModelKind::opencv}) {
    if ((model == CameraModelKind::visp && !want_visp) || (model == CameraModelKind::opencv && !want_opencv)) continue;
    std::cerr << (::isatty(STDERR_FILENO) ? "calibrating with the " + cameraModelKindName(model) + " model...\n" : "");
    std::vector<std::string> rejected;
    auto result = calibrateModel(model, views, size, o.reject_outliers, rejected);
    if (!result) {
      std::cerr << "calib intrinsics: " << cameraModelKindName(model) << " model: " << result.error().message << "\n";
      status = 1;
      continue;
    }
    printCalibration(*result, rejected);
    if (truth) printTruthComparison(*result, *truth);
    report["calibrations"].push_back(calibrationJson(*result, rejected));
    const Status written = model == CameraModelKind::visp
                               ? writeVispCamera(o.xml_path, result->visp, size, o.camera_name)
                               : writeOpenCvCamera(yaml_path, result->camera, result->rms_px);
    if (!written) {
      std::cerr << "calib intrinsics: " << written.error().message << "\n";
      status = 1;
      continue;
    }
    std::cout << "  wrote " << (model == CameraModelKind::visp ? o.xml_path : yaml_path) << "\n";
  }
  if (!o.report_path.empty()) {
    if (const Status written = writeFileAtomically(o.report_path, report.dump(2) + "\n"); !written) {
      std::cerr << "calib intrinsics: " << written.error().message << "\n";
      status = 1;
    }
  }
  return status;
}

}  // namespace

void addIntrinsicsCommand(CLI::App& calib, int& exit_code) {
  auto options = std::make_shared<IntrinsicsOptions>();
  CLI::App* cmd = calib.add_subcommand("intrinsics", "Intrinsic calibration from images of a planar target");
  cmd->add_option("images", options->images, "images of the target")->required();
  options->pattern.addTo(*cmd, true);
  cmd->add_option("-o,--output", options->xml_path, "ViSP camera XML to write (ViSP's one-coefficient model)");
  cmd->add_option("--yaml", options->yaml_path, "OpenCV YAML to write (five coefficients); default: -o with .yaml");
  cmd->add_option("--model", options->model, "visp | opencv | both")->capture_default_str();
  cmd->add_option("--camera-name", options->camera_name, "camera name in the ViSP XML")->capture_default_str();
  cmd->add_flag("--reject-outliers", options->reject_outliers, "drop outlier views and calibrate again");
  cmd->add_option("--annotate", options->annotate_dir, "folder for images with the detected pattern drawn");
  cmd->add_option("--report", options->report_path, "JSON report to write");
  cmd->add_option("--truth", options->truth_path, "camera file of the true camera (synthetic data): print the errors");
  cmd->callback([options, &exit_code] {
    exit_code = runGuarded("calib intrinsics", [&] { return runIntrinsics(*options); });
  });
}

}  // namespace airground::calib
