// Detects fiducial markers in an image and prints their ids, corners and, with a camera file
// and the marker size, their poses — the way ViSP's tutorial-detection-* programs do, with
// airground's robust detector (a vpDetectorBase).
//
//   detect_markers IMAGE [--dict 4X4_50] [--camera camera.xml --marker-size 0.1]

#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <airground/perception/camera_file.h>
#include <airground/perception/image_file.h>
#include <airground/perception/marker_detector_factory.h>

using namespace airground::perception;

int main(int argc, char** argv) {
  std::string image_path, camera_path, dictionary = "4X4_50";
  std::optional<double> marker_size;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--dict" && i + 1 < argc) dictionary = argv[++i];
    else if (arg == "--camera" && i + 1 < argc) camera_path = argv[++i];
    else if (arg == "--marker-size" && i + 1 < argc) marker_size = std::atof(argv[++i]);
    else if (image_path.empty() && arg.rfind("--", 0) != 0) image_path = arg;
    else {
      std::cerr << "usage: detect_markers IMAGE [--dict NAME] [--camera FILE --marker-size M]\n";
      return 2;
    }
  }
  if (image_path.empty() || camera_path.empty() != !marker_size) {
    std::cerr << "usage: detect_markers IMAGE [--dict NAME] [--camera FILE --marker-size M]\n";
    return 2;
  }

  // Every function that can fail on input returns a Result: a value, or a one-line error.
  const auto image = readGreyImage(image_path);  // vpImage<unsigned char>
  if (!image) {
    std::cerr << image.error().message << "\n";
    return 1;
  }
  DetectorChoice choice;  // "robust" (the default), "opencv" or "apriltag"
  choice.dictionary = dictionary;
  auto detector = makeMarkerDetector(choice);
  if (!detector) {
    std::cerr << detector.error().message << "\n";
    return 2;
  }
  if (!camera_path.empty()) {
    const auto camera = readCameraFile(camera_path);  // ViSP XML or OpenCV YAML
    if (!camera) {
      std::cerr << camera.error().message << "\n";
      return 2;
    }
    (*detector)->setPoseEstimation(*camera, *marker_size);
  }

  (*detector)->detect(*image);
  std::cout << (*detector)->getNbObjects() << " markers\n";
  for (const MarkerDetection& d : (*detector)->detections()) {
    std::printf("marker %d corners", d.id);
    for (const vpImagePoint& c : d.corners) std::printf(" %.7f %.7f", c.get_u(), c.get_v());  // (u, v)
    std::printf("\n");
    if (d.cMo) {
      const vpHomogeneousMatrix& M = *d.cMo;  // the marker's pose in the camera frame
      std::printf("marker %d pose t %.7f %.7f %.7f R", d.id, M[0][3], M[1][3], M[2][3]);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) std::printf(" %.7f", M[r][c]);
      std::printf(" reprojection_error_px %.7f\n", d.reprojection_error_px);
    }
  }
  return 0;
}
