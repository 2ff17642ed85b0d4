// Images a user can give (issue 16): refused by name before decoding when they are not
// files, too large or corrupt; images a detector cannot take never reach its library.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

#include "airground/perception/apriltag_detector.h"
#include "airground/perception/image_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "process_temp_dir.h"

namespace airground::perception {
namespace {

namespace fs = std::filesystem;

void putBigEndian(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xFF));
}

/// A PNG whose header says width × height, with no pixel data: a few bytes that would
/// decode to width × height pixels.
std::string pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr = "IHDR";
  putBigEndian(ihdr, width);
  putBigEndian(ihdr, height);
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8-bit grey, deflate, no filter, no interlace
  putBigEndian(png, 13);
  png += ihdr;
  putBigEndian(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(ihdr.data()), 17)));
  const std::string iend = "IEND";
  putBigEndian(png, 0);
  png += iend;
  putBigEndian(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(iend.data()), 4)));
  return png;
}

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = (test::processTempDir() / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(ReliabilityImage, ImageLargerThanTheLimitIsRefusedBeforeDecoding) {
  const std::string path = writeFile("huge.png", pngHeaderOnly(30000, 30000));
  const auto header = readImageHeader(path);
  ASSERT_TRUE(header) << header.error().message;
  EXPECT_EQ(header->width, 30000u);
  const auto image = readGreyImage(path);
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().message, path + ": image of 30000x30000 pixels, more than the limit of 67108864 pixels");
}

TEST(ReliabilityImage, DevZeroAndAFifoAreRefusedByNameWithoutReading) {
  const auto zero = readGreyImage("/dev/zero");
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "/dev/zero: is not a regular file (a fifo, device or socket)");
  const std::string fifo = (test::processTempDir() / "fifo.png").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto from_fifo = readGreyImage(fifo);  // opening it would wait for a writer for ever
  ASSERT_FALSE(from_fifo);
  EXPECT_EQ(from_fifo.error().message, fifo + ": is not a regular file (a fifo, device or socket)");
}

TEST(ReliabilityImage, TruncatedJpegIsRefusedWithLibjpegsWarning) {
  cv::Mat pattern(240, 320, CV_8UC1);
  for (int r = 0; r < pattern.rows; ++r)
    for (int c = 0; c < pattern.cols; ++c) pattern.at<unsigned char>(r, c) = static_cast<unsigned char>((r * 7 + c * 13) % 256);
  std::vector<unsigned char> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", pattern, jpeg));
  const std::string whole = writeFile("whole.jpg", std::string(jpeg.begin(), jpeg.end()));
  const auto read = readGreyImage(whole);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->getWidth(), 320u);
  // The same pixels as OpenCV's decoder gives (the same libjpeg, the same grey output).
  const cv::Mat by_opencv = cv::imread(whole, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(by_opencv.empty());
  EXPECT_EQ((*read)[100][200], by_opencv.at<unsigned char>(100, 200));
  const std::string cut = writeFile("cut.jpg", std::string(jpeg.begin(), jpeg.begin() + jpeg.size() / 2));
  const auto half = readGreyImage(cut);
  ASSERT_FALSE(half);
  EXPECT_EQ(half.error().message, cut + ": corrupt JPEG (libjpeg: Premature end of JPEG file)");
}

TEST(ReliabilityImage, TextFileNamedPngIsNotAReadableImage) {
  const std::string path = writeFile("text.png", "not an image\n");
  const auto image = readGreyImage(path);
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find(path + ": not a readable image"), std::string::npos);
}

/// Every detector on images 1-4 px high or wide: no crash; the AprilTag detector refuses
/// those its library cannot take (it crashed on images 2 px high, aborted at 32768 wide).
TEST(ReliabilityImage, DetectorsTakeTinyAndVeryWideImagesWithoutCrashing) {
  for (const char* name : {"robust", "opencv", "apriltag"}) {
    DetectorChoice choice;
    choice.detector = name;
    choice.dictionary = std::string(name) == "apriltag" ? "" : "4X4_50";
    auto detector = makeMarkerDetector(choice);
    ASSERT_TRUE(detector) << detector.error().message;
    for (unsigned side = 1; side <= 4; ++side) {
      for (const auto& [w, h] : {std::pair<unsigned, unsigned>{320, side}, {side, 320}, {side, side}}) {
        vpImage<unsigned char> I(h, w, 255);
        EXPECT_FALSE((*detector)->detect(I)) << name << " " << w << "x" << h;
        const bool refused = !(*detector)->checkImage(w, h);
        EXPECT_EQ(refused, std::string(name) == "apriltag" && side < kAprilTagMinSide) << name << " " << w << "x" << h;
      }
    }
    vpImage<unsigned char> wide(8, 40000, 255);
    EXPECT_FALSE((*detector)->detect(wide)) << name;
  }
  AprilTagMarkerDetector april(vpDetectorAprilTag::TAG_36h11);
  // The largest and smallest sides it takes do reach the library, and it copes.
  for (const auto& [w, h] : {std::pair<unsigned, unsigned>{kAprilTagMaxSide, kAprilTagMinSide},
                             {kAprilTagMinSide, kAprilTagMaxSide}}) {
    ASSERT_TRUE(april.checkImage(w, h));
    vpImage<unsigned char> I(h, w, 255);
    EXPECT_FALSE(april.detect(I));
  }
  const Status wide = april.checkImage(40000, 8);
  ASSERT_FALSE(wide);
  EXPECT_EQ(wide.error().message, "the AprilTag detector takes images of 3 to 32767 pixels a side (this one is 40000x8)");
}


/// PNGs are decoded with libpng as OpenCV decodes them for IMREAD_GRAYSCALE: the same pixels.
TEST(ReliabilityImage, PngDecodesToTheSamePixelsAsOpenCvAndPrintsNothing) {
  cv::Mat grey(37, 53, CV_8UC1), colour(37, 53, CV_8UC3), alpha(37, 53, CV_8UC4), deep(37, 53, CV_16UC1);
  cv::RNG rng(7);
  rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
  rng.fill(colour, cv::RNG::UNIFORM, 0, 256);
  rng.fill(alpha, cv::RNG::UNIFORM, 0, 256);
  rng.fill(deep, cv::RNG::UNIFORM, 0, 65536);
  int k = 0;
  for (const cv::Mat& m : {grey, colour, alpha, deep}) {
    const std::string path = (test::processTempDir() / ("p" + std::to_string(k++) + ".png")).string();
    ASSERT_TRUE(cv::imwrite(path, m));
    const cv::Mat expected = cv::imread(path, cv::IMREAD_GRAYSCALE);
    const auto read = readGreyImage(path, /*quiet_decoder=*/false);
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->getRows(), static_cast<unsigned>(expected.rows));
    for (int r = 0; r < expected.rows; ++r)
      for (int c = 0; c < expected.cols; ++c)
        ASSERT_EQ((*read)[r][c], expected.at<unsigned char>(r, c)) << path << " at " << r << "," << c;
  }
  // A fuzzed PNG on which libpng warns ("IDAT: Too much image data"): read, nothing printed.
  testing::internal::CaptureStderr();
  const auto fuzzed = readGreyImage(AIRGROUND_RELIABILITY_CASES "/image_F25_fuzz_7x1.png", /*quiet_decoder=*/false);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(fuzzed) << fuzzed.error().message;
  EXPECT_EQ(fuzzed->getHeight(), 1u);
  // A PNG cut short: libpng's error, in our one line.
  std::ifstream in(AIRGROUND_RELIABILITY_CASES "/image_black320.png", std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = writeFile("cut.png", whole.substr(0, whole.size() - 30));
  testing::internal::CaptureStderr();
  const auto half = readGreyImage(cut, /*quiet_decoder=*/false);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(half);
  EXPECT_EQ(half.error().message.rfind(cut + ": corrupt PNG (libpng: ", 0), 0u) << half.error().message;
}

}  // namespace
}  // namespace airground::perception
