#pragma once
// Camera files: ViSP's camera XML (vpXmlParserCamera) and OpenCV's YAML (as cv::FileStorage
// and OpenCV's calibration sample write it: image_width, image_height, camera_matrix,
// distortion_coefficients). The format is chosen by the content (an OpenCV file starts with
// "%YAML" or holds <opencv_storage>), else by the extension (.yml/.yaml → OpenCV).

#include <string>

#include "airground/core/result.h"
#include "airground/perception/camera_model.h"

namespace airground::perception {

/// Reads a camera file. `camera_name` selects a camera of a ViSP XML holding several (empty:
/// the first one); when the model's image size is given (non-zero) the XML entry must match it.
/// Errors name the file and, where the format allows, the field.
Result<CameraModel> readCameraFile(const std::string& path, const std::string& camera_name = "",
                                   unsigned width = 0, unsigned height = 0);

/// Writes ViSP camera XML. Refuses an OpenCV distortion other than zero, which the ViSP
/// format cannot express.
Status writeVispCameraXml(const std::string& path, const CameraModel& camera,
                          const std::string& camera_name = "camera");

/// Writes OpenCV YAML. ViSP's kud maps exactly onto OpenCV's k1 (both distort
/// u = u0 + px·x·(1 + k·r²)); a Kannala-Brandt model is refused.
Status writeOpenCvCameraYaml(const std::string& path, const CameraModel& camera);

}  // namespace airground::perception
