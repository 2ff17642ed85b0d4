#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "airground/live/frame_source.h"
#include "process_temp_dir.h"

namespace airground::live {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) { return airground::test::uniqueTempDir("live_source_" + name); }

cv::Mat frameWithValue(int value) { return cv::Mat(48, 64, CV_8UC1, cv::Scalar(value)); }

TEST(ImageSequenceSource, ReadsAFolderInNameOrderAtTheGivenRate) {
  const fs::path dir = freshDir("folder");
  for (int i : {2, 0, 1}) cv::imwrite((dir / ("img_" + std::to_string(i) + ".png")).string(), frameWithValue(10 * i));
  std::ofstream(dir / "notes.txt") << "not an image\n";
  FrameSourceParams params;
  params.sequence_fps = 20.0;
  auto source = makeFrameSource(dir.string(), params);
  ASSERT_TRUE(source) << source.error().message;
  ASSERT_TRUE((*source)->open());
  for (int i = 0; i < 3; ++i) {
    auto f = (*source)->read();
    ASSERT_TRUE(f && f->has_value());
    EXPECT_EQ((*f)->image[0][0], 10 * i);
    EXPECT_DOUBLE_EQ((*f)->stamp_s, i / 20.0);
  }
  auto end = (*source)->read();
  ASSERT_TRUE(end);
  EXPECT_FALSE(end->has_value());
  EXPECT_FALSE((*source)->isLive());
}

TEST(ImageSequenceSource, ReadsAPrintfPatternFromIndexOne) {
  const fs::path dir = freshDir("pattern");
  for (int i = 1; i <= 2; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.png", i);
    cv::imwrite((dir / name).string(), frameWithValue(i));
  }
  auto source = makeFrameSource((dir / "f_%04d.png").string());
  ASSERT_TRUE(source);
  ASSERT_TRUE((*source)->open());
  EXPECT_EQ((*(*source)->read())->image[0][0], 1);
  EXPECT_EQ((*(*source)->read())->image[0][0], 2);
  EXPECT_FALSE((*source)->read()->has_value());
  ASSERT_TRUE((*source)->rewind());
  EXPECT_EQ((*(*source)->read())->image[0][0], 1);
}

TEST(ImageSequenceSource, RejectsAPatternWithoutOneIntegerConversion) {
  auto source = makeFrameSource("/tmp/img_%s_%d.png");
  ASSERT_TRUE(source);
  Status opened = (*source)->open();
  ASSERT_FALSE(opened);
  EXPECT_NE(opened.error().message.find("exactly one %d"), std::string::npos);
}

TEST(ImageSequenceSource, EmptyFolderIsAnError) {
  const fs::path dir = freshDir("empty");
  auto source = makeFrameSource(dir.string());
  ASSERT_TRUE(source);
  Status opened = (*source)->open();
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().message, "source '" + dir.string() + "': folder holds no image");
}

TEST(VideoFileSource, ReadsEveryFrameWithItsMediaTime) {
  const fs::path dir = freshDir("video");
  const std::string path = (dir / "clip.avi").string();
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(64, 48), false);
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 6; ++i) writer.write(frameWithValue(40 * i));
  }
  auto source = makeFrameSource(path);
  ASSERT_TRUE(source);
  ASSERT_TRUE((*source)->open());
  EXPECT_DOUBLE_EQ((*source)->nominalFps(), 25.0);
  int n = 0;
  while (true) {
    auto f = (*source)->read();
    ASSERT_TRUE(f);
    if (!f->has_value()) break;
    EXPECT_EQ((*f)->image.getWidth(), 64u);
    EXPECT_NEAR((*f)->image[24][32], 40 * n, 3);  // MJPG is lossy
    EXPECT_DOUBLE_EQ((*f)->stamp_s, n / 25.0);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

TEST(VideoFileSource, AFileThatIsNotAVideoIsAnErrorNamingIt) {
  const fs::path dir = freshDir("notvideo");
  const std::string path = (dir / "clip.mp4").string();
  std::ofstream(path) << "these are not the frames you are looking for\n";
  auto source = makeFrameSource(path);
  ASSERT_TRUE(source);
  Status opened = (*source)->open();
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().message, "source '" + path + "': not a video file FFmpeg can decode");
}

TEST(FrameSource, ColourFramesBecomeTheGreyOpenCvComputes) {
  cv::Mat bgr(7, 9, CV_8UC3);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::Mat expected;
  cv::cvtColor(bgr, expected, cv::COLOR_BGR2GRAY);
  vpImage<unsigned char> grey;
  toGreyImage(bgr, grey);
  ASSERT_EQ(grey.getRows(), 7u);
  ASSERT_EQ(grey.getCols(), 9u);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 9; ++c) EXPECT_EQ(grey[r][c], expected.at<unsigned char>(r, c)) << r << "," << c;
  cv::Mat bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  toGreyImage(bgra, grey);
  EXPECT_EQ(grey[3][4], expected.at<unsigned char>(3, 4));
}

TEST(FrameSource, GreyFramesAreCopiedAsTheyAre) {
  cv::Mat g(5, 6, CV_8UC1);
  cv::randu(g, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Mat roi = g(cv::Rect(1, 1, 4, 3));  // not continuous in memory
  vpImage<unsigned char> grey;
  toGreyImage(roi, grey);
  ASSERT_EQ(grey.getRows(), 3u);
  ASSERT_EQ(grey.getCols(), 4u);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(grey[r][c], roi.at<unsigned char>(r, c));
}

TEST(FrameSource, AMissingFileIsAnError) {
  auto source = makeFrameSource("/nonexistent/clip.mp4");
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().message, "source '/nonexistent/clip.mp4': no such file");
}

TEST(V4l2FrameSource, ADeviceThatDoesNotExistIsAnError) {
  auto source = makeFrameSource("/dev/video97");
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().message, "source '/dev/video97': no such device");
}

}  // namespace
}  // namespace airground::live
