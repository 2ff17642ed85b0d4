#include "airground/perception/camera_file.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "temp_file.h"

namespace airground::perception {
namespace {

using test::tempPath;
using test::writeTempFile;

const char* kTwoCamerasXml = R"(<?xml version="1.0"?>
<root>
  <camera>
    <name>left</name>
    <image_width>640</image_width>
    <image_height>480</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>600.5</px><py>601.5</py><u0>320.25</u0><v0>240.75</v0>
    </model>
  </camera>
  <camera>
    <name>down</name>
    <image_width>320</image_width>
    <image_height>240</image_height>
    <model>
      <type>perspectiveProjWithDistortion</type>
      <px>256</px><py>257</py><u0>160</u0><v0>120</v0><kud>-0.1</kud><kdu>0.11</kdu>
    </model>
  </camera>
</root>
)";

TEST(CameraFile, ReadsTheOnlyCameraOfAVispXmlWithItsImageSize) {
  std::string one(kTwoCamerasXml);
  one.erase(one.find("  <camera>\n    <name>down"), one.find("</root>") - one.find("  <camera>\n    <name>down"));
  const auto camera = readCameraFile(writeTempFile("one.xml", one));
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_px(), 600.5);
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_v0(), 240.75);
  EXPECT_EQ(camera->width, 640u);
  EXPECT_EQ(camera->height, 480u);
  EXPECT_FALSE(camera->opencv_distortion);
}

TEST(CameraFile, ReadsANamedVispCameraWithDistortion) {
  const auto camera = readCameraFile(writeTempFile("two.xml", kTwoCamerasXml), "down");
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_EQ(camera->intrinsics.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_kud(), -0.1);
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_kdu(), 0.11);
  EXPECT_EQ(camera->width, 320u);
}

TEST(CameraFile, ReadsANamedCameraWithoutDistortion) {
  const auto camera = readCameraFile(writeTempFile("two.xml", kTwoCamerasXml), "left");
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_px(), 600.5);
  EXPECT_EQ(camera->width, 640u);
}

TEST(CameraFile, UnknownVispCameraNameIsAnErrorNamingFileAndCamera) {
  const std::string path = writeTempFile("two.xml", kTwoCamerasXml);
  const auto camera = readCameraFile(path, "right");
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find(path), std::string::npos);
  EXPECT_NE(camera.error().message.find("'right'"), std::string::npos);
}

TEST(CameraFile, ReadsOpenCvYamlAsFileStorageWritesIt) {
  const std::string path = tempPath("opencv_camera.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "image_width" << 320 << "image_height" << 240;
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(256, 0, 159.5, 0, 255, 119.5, 0, 0, 1));
    fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 5, 1>(-0.2, 0.05, 1e-3, -2e-3, 0.01));
  }
  const auto camera = readCameraFile(path);
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_px(), 256);
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_py(), 255);
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_u0(), 159.5);
  ASSERT_TRUE(camera->opencv_distortion);
  EXPECT_DOUBLE_EQ((*camera->opencv_distortion)[0], -0.2);
  EXPECT_DOUBLE_EQ((*camera->opencv_distortion)[4], 0.01);
  EXPECT_EQ(camera->width, 320u);
  EXPECT_EQ(camera->height, 240u);
}

TEST(CameraFile, OpenCvYamlRoundTrips) {
  CameraModel camera = pinholeCamera(300, 301, 161, 121, 320, 240);
  camera.opencv_distortion = std::array<double, 5>{0.1, -0.02, 0.0, 0.001, 0.0};
  const std::string path = tempPath("roundtrip.yaml");
  ASSERT_TRUE(writeOpenCvCameraYaml(path, camera));
  const auto read = readCameraFile(path);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_DOUBLE_EQ(read->intrinsics.get_px(), 300);
  EXPECT_DOUBLE_EQ(read->intrinsics.get_v0(), 121);
  EXPECT_EQ(*read->opencv_distortion, *camera.opencv_distortion);
  EXPECT_EQ(read->width, 320u);
}

TEST(CameraFile, VispXmlRoundTrips) {
  CameraModel camera;
  camera.intrinsics.initPersProjWithDistortion(500, 502, 319, 239, -0.05, 0.06);
  camera.width = 640;
  camera.height = 480;
  const std::string path = tempPath("roundtrip.xml");
  std::remove(path.c_str());  // vpXmlParserCamera appends to an existing file
  ASSERT_TRUE(writeVispCameraXml(path, camera, "down"));
  const auto read = readCameraFile(path, "down");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_NEAR(read->intrinsics.get_py(), 502, 1e-9);
  EXPECT_NEAR(read->intrinsics.get_kud(), -0.05, 1e-9);
  EXPECT_NEAR(read->intrinsics.get_kdu(), 0.06, 1e-9);
  EXPECT_EQ(read->width, 640u);
  EXPECT_EQ(read->height, 480u);
}

TEST(CameraFile, VispKudIsWrittenAsOpenCvK1) {
  CameraModel camera;
  camera.intrinsics.initPersProjWithDistortion(500, 500, 320, 240, -0.07, 0.08);
  const std::string path = tempPath("kud.yml");
  ASSERT_TRUE(writeOpenCvCameraYaml(path, camera));
  const auto read = readCameraFile(path);
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_TRUE(read->opencv_distortion);
  EXPECT_DOUBLE_EQ((*read->opencv_distortion)[0], -0.07);
  // Both models put a point at the same pixel: u = u0 + px·x·(1 + k·r²).
  const vpImagePoint a = normalizedToPixel(camera, 0.3, -0.2);
  const vpImagePoint b = normalizedToPixel(*read, 0.3, -0.2);
  EXPECT_NEAR(a.get_u(), b.get_u(), 1e-9);
  EXPECT_NEAR(a.get_v(), b.get_v(), 1e-9);
}

TEST(CameraFile, OpenCvDistortionIsNotSilentlyDroppedFromVispXml) {
  CameraModel camera = pinholeCamera(300, 300, 160, 120);
  camera.opencv_distortion = std::array<double, 5>{0.1, 0, 0, 0, 0};
  EXPECT_FALSE(writeVispCameraXml(tempPath("lossy.xml"), camera));
}

TEST(CameraFile, WritingIntoAMissingFolderIsAnErrorNamingTheFolder) {
  const CameraModel camera = pinholeCamera(300, 300, 160, 120);
  const std::string folder = tempPath("no_such_folder");
  for (const std::string name : {"camera.xml", "camera.yaml"}) {
    const std::string path = folder + "/" + name;
    const Status written = name == "camera.xml" ? writeVispCameraXml(path, camera) : writeOpenCvCameraYaml(path, camera);
    ASSERT_FALSE(written) << path;  // ViSP's writer alone says it wrote the XML
    EXPECT_NE(written.error().message.find(path + ": cannot write: folder '" + folder + "' does not exist"),
              std::string::npos)
        << written.error().message;
    EXPECT_FALSE(std::ifstream(path).good());
  }
}

TEST(CameraFile, WritingOverAFolderIsAnError) {
  const std::string folder = tempPath("a_folder.xml");
  std::filesystem::create_directories(folder);
  const Status written = writeVispCameraXml(folder, pinholeCamera(300, 300, 160, 120));
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("it is a folder"), std::string::npos) << written.error().message;
}

TEST(CameraFile, MalformedXmlIsAnErrorNamingTheFile) {
  const std::string path = writeTempFile("malformed.xml", "<root><camera><px>12</camera");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find(path), std::string::npos);
  EXPECT_EQ(camera.error().message.find('\n'), std::string::npos);
}

TEST(CameraFile, MalformedYamlIsAnErrorNamingTheFile) {
  const std::string path = writeTempFile("malformed.yml", "%YAML:1.0\ncamera_matrix: [1, 2\n  : :\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find(path), std::string::npos);
}

TEST(CameraFile, YamlWithoutCameraMatrixNamesTheField) {
  const std::string path = writeTempFile("nomatrix.yml", "%YAML:1.0\nimage_width: 320\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find("camera_matrix"), std::string::npos);
}

TEST(CameraFile, YamlWithWrongDistortionLengthNamesTheField) {
  const std::string path = tempPath("dist3.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(256, 0, 160, 0, 256, 120, 0, 0, 1));
    fs << "distortion_coefficients" << cv::Mat(cv::Matx31d(0.1, 0.2, 0.3));
  }
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find("distortion_coefficients"), std::string::npos);
}

TEST(CameraFile, EmptyAndMissingFilesAreErrorsNamingThem) {
  const std::string empty = writeTempFile("empty.xml", "");
  const auto a = readCameraFile(empty);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find(empty), std::string::npos);
  const auto b = readCameraFile("/nonexistent/camera.xml");
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("/nonexistent/camera.xml"), std::string::npos);
}

// Issue 16: camera files a careless or hostile user can give.
const char* kOneCameraXml = R"(<?xml version="1.0"?>
<root>
  <camera>
    <name>camera</name>
    <image_width>320</image_width>
    <image_height>240</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>PX</px>
      <py>256</py>
      <u0>159.5</u0>
      <v0>119.5</v0>
    </model>
  </camera>
</root>
)";

std::string cameraXml(const std::string& px) {
  std::string xml(kOneCameraXml);
  xml.replace(xml.find("PX"), 2, px);
  return xml;
}

TEST(CameraFile, ReadsAVispXmlWithALongCommentBeforeTheName) {  // F01: SIGSEGV in vpXmlParserCamera
  std::string xml = cameraXml("256");
  xml.insert(xml.find("<camera>") + 8, "<!--" + std::string(60000, 'c') + "-->");
  const auto camera = readCameraFile(writeTempFile("long_comment.xml", xml));
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_DOUBLE_EQ(camera->intrinsics.get_px(), 256);
  std::string spaces = cameraXml("256");  // F01b: the name padded with 60 KB of spaces
  spaces.replace(spaces.find("<name>camera"), 12, "<name>" + std::string(60000, ' ') + "camera");
  const auto padded = readCameraFile(writeTempFile("name_spaces.xml", spaces), "camera");
  ASSERT_TRUE(padded) << padded.error().message;
}

TEST(CameraFile, RefusesANonFiniteFocalLengthNamingTheLine) {  // F17: nan gave no poses, exit 0
  const std::string path = writeTempFile("px_nan.xml", cameraXml("nan"));
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":9: <px> must be a finite number, got 'nan'");
}

TEST(CameraFile, RefusesAFocalLengthOutsideItsRangeNamingTheLine) {  // F20: "Camera parameter px = 0"
  const std::string path = writeTempFile("px_tiny.xml", cameraXml("1e-300"));
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":9: <px> must be in [1, 1e+06], got '1e-300'");
}

TEST(CameraFile, RefusesAPrincipalPointOutsideTheImage) {
  std::string xml = cameraXml("256");
  xml.replace(xml.find("159.5"), 5, "1000");
  const std::string path = writeTempFile("u0_out.xml", xml);
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":11: <u0> must be in [0, 320], got '1000'");
}

TEST(CameraFile, RefusesAnImageLargerThanTheLimit) {
  std::string xml = cameraXml("256");
  xml.replace(xml.find("<image_width>320"), 16, "<image_width>40000");
  const std::string path = writeTempFile("wide.xml", xml);
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":5: <image_width> must be in [1, 32767], got '40000'");
}

TEST(CameraFile, RefusesDeeplyNestedOpenCvYamlBeforeParsing) {  // F02: SIGSEGV in cv::FileStorage
  const std::string path = writeTempFile("deep.yml", "%YAML:1.0\n---\na: " + std::string(100000, '[') + "\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":3: lists and maps nested deeper than 64 levels");
}

TEST(CameraFile, RefusesAnEmptyKeyInOpenCvYamlNamingTheLine) {  // F24: "basic_string::_M_create"
  const std::string path = writeTempFile("emptykey.yml",
                                         "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   : [ 1 ]\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":7: a key in 'camera_matrix' is empty or not a name");
}

TEST(CameraFile, RefusesNanInAnOpenCvMatrixNamingTheField) {
  const std::string path = writeTempFile("nan.yml",
                                         "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                                         "   data: [ .Nan, 0., 160., 0., 256., 120., 0., 0., 1. ]\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":7: field 'camera_matrix.data[0]' must be a finite number, got '.Nan'");
}

TEST(CameraFile, RefusesADuplicatedKeyInOpenCvYaml) {
  const std::string path = writeTempFile("dup.yml", "%YAML:1.0\n---\nimage_width: 320\nimage_width: 640\n");
  const auto camera = readCameraFile(path);
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message, path + ":4: field 'image_width' is given twice (first on line 3)");
}

TEST(CameraFile, QuotesAnUnknownCameraNameOnOneLine) {  // FINDINGS L6
  const std::string path = writeTempFile("two_names.xml", kTwoCamerasXml);
  const auto camera = readCameraFile(path, std::string("dow\n") + '\0' + "n");
  ASSERT_FALSE(camera);
  EXPECT_EQ(camera.error().message.find('\n'), std::string::npos) << camera.error().message;
  EXPECT_NE(camera.error().message.find("named 'dow\\n\\x00n'"), std::string::npos) << camera.error().message;
}

TEST(CameraFile, RefusesADeviceOrFolderNamingIt) {
  const auto device = readCameraFile("/dev/zero");
  ASSERT_FALSE(device);
  EXPECT_EQ(device.error().message, "/dev/zero: is not a regular file (a fifo, device or socket)");
}

}  // namespace
}  // namespace airground::perception
