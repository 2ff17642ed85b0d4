#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include <opencv2/videoio.hpp>

#include "airground/live/frame_stamp.h"
#include "airground/live/v4l2_frame_source.h"
#include "process_temp_dir.h"

namespace airground::live {
namespace {

TEST(FrameStamp, DriverStampIsConvertedFromTheMonotonicClockToUnixTime) {
  // CLOCK_MONOTONIC 5000 s at the frame, UNIX = monotonic + 1.7e9 s, dequeued 0.1 s later.
  const FrameStamp s = frameStampFromDriver(5000.0e3, 1.7e9 + 5000.1, ClockOffset{1.7e9}, 1.0);
  EXPECT_EQ(s.origin, FrameStampOrigin::kDriver);
  EXPECT_NEAR(s.unix_s, 1.7e9 + 5000.0, 1e-6);
  EXPECT_NEAR(s.age_s, 0.1, 1e-6);
}

TEST(FrameStamp, NoDriverStampFallsBackToTheDequeueTime) {
  const FrameStamp s = frameStampFromDriver(0.0, 1.7e9 + 5000.1, ClockOffset{1.7e9}, 1.0);
  EXPECT_EQ(s.origin, FrameStampOrigin::kDequeue);
  EXPECT_DOUBLE_EQ(s.unix_s, 1.7e9 + 5000.1);
  EXPECT_DOUBLE_EQ(s.age_s, 0.0);
}

TEST(FrameStamp, StampOnAnotherClockFallsBackToTheDequeueTime) {
  const ClockOffset offset{1.7e9};
  const double dequeue = 1.7e9 + 5000.1;
  // a driver stamping on CLOCK_REALTIME: converted, it lies 54 years after the dequeue
  EXPECT_EQ(frameStampFromDriver(dequeue * 1e3, dequeue, offset, 1.0).origin, FrameStampOrigin::kDequeue);
  // a stamp from before boot-time zero, or 3 s before the dequeue: not a queued frame
  EXPECT_EQ(frameStampFromDriver(4997.0e3, dequeue, offset, 1.0).origin, FrameStampOrigin::kDequeue);
  EXPECT_EQ(frameStampFromDriver(4999.2e3, dequeue, offset, 1.0).origin, FrameStampOrigin::kDriver);
}

TEST(ClockOffset, PairsTheUnixReadingWithTheMeanOfTheTwoMonotonicReadings) {
  std::vector<double> monotonic = {10.000, 10.002};
  std::size_t next = 0;
  SourceClocks clocks{[&] { return monotonic.at(next++); }, [] { return 1000.0; }};
  EXPECT_NEAR(measureClockOffset(clocks).unix_minus_monotonic_s, 1000.0 - 10.001, 1e-12);
  EXPECT_EQ(next, 2u);
}

/// The V4L2 source with a video file behind it (FFmpeg's back-end): its
/// CAP_PROP_POS_MSEC is the media time, 0 for the first frame, which stands in for the
/// driver's buffer stamps.
class FileBehindV4l2Source : public V4l2FrameSource {
public:
  FileBehindV4l2Source(std::string path, const FrameSourceParams& params, SourceClocks clocks)
      : V4l2FrameSource("/dev/video-test", params, std::move(clocks)), path_(std::move(path)) {}

protected:
  Status openCapture(cv::VideoCapture& capture) override {
    if (!capture.open(path_, cv::CAP_FFMPEG)) return makeError("cannot open " + path_);
    return okStatus();
  }

private:
  std::string path_;
};

std::string writeClip(const std::string& name, int frames) {
  const std::string path = (airground::test::uniqueTempDir("live_stamp_" + name) / "clip.avi").string();
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(32, 24), false);
  for (int i = 0; i < frames; ++i) writer.write(cv::Mat(24, 32, CV_8UC1, cv::Scalar(10 * i)));
  return path;
}

std::vector<double> posMsecOf(const std::string& path) {
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  std::vector<double> ms;
  cv::Mat m;
  while (capture.read(m)) ms.push_back(capture.get(cv::CAP_PROP_POS_MSEC));
  return ms;
}

// Fixed clocks: CLOCK_MONOTONIC reads 1 s, UNIX 2000 s, so the offset is 1999 s.
SourceClocks fixedClocks() { return {[] { return 1.0; }, [] { return 2000.0; }}; }

TEST(V4l2FrameSource, StampsEachFrameWithTheBackEndsBufferStampOrItsDequeueTime) {
  const std::string path = writeClip("driver", 5);
  const std::vector<double> pos_ms = posMsecOf(path);
  ASSERT_EQ(pos_ms.size(), 5u);
  ASSERT_EQ(pos_ms[0], 0.0);  // no stamp: the fallback
  FileBehindV4l2Source source(path, FrameSourceParams{}, fixedClocks());
  ASSERT_TRUE(source.open());
  for (std::size_t i = 0; i < pos_ms.size(); ++i) {
    auto f = source.read();
    ASSERT_TRUE(f && f->has_value());
    if (i == 0) {
      EXPECT_DOUBLE_EQ((*f)->stamp_s, 2000.0);
      EXPECT_DOUBLE_EQ((*f)->age_s, 0.0);
    } else {
      EXPECT_NEAR((*f)->stamp_s, 1999.0 + 1e-3 * pos_ms[i], 1e-9) << i;
      EXPECT_NEAR((*f)->age_s, 1.0 - 1e-3 * pos_ms[i], 1e-9) << i;
    }
  }
  EXPECT_EQ(source.driverStamps(), 4u);
  EXPECT_EQ(source.dequeueStamps(), 1u);
  EXPECT_EQ(source.describeStamps(),
            "frame stamps: 4 from the driver's buffers (latency from the frame's time), 1 at dequeue (latency from dequeue)");
}

TEST(V4l2FrameSource, StampsTooOldForTheDriversQueueFallBackToTheDequeueTime) {
  const std::string path = writeClip("fallback", 3);
  FrameSourceParams params;
  params.device_max_stamp_age_s = 0.5;  // every media time lies ~1 s before the fixed "now"
  FileBehindV4l2Source source(path, params, fixedClocks());
  ASSERT_TRUE(source.open());
  for (int i = 0; i < 3; ++i) {
    auto f = source.read();
    ASSERT_TRUE(f && f->has_value());
    EXPECT_DOUBLE_EQ((*f)->stamp_s, 2000.0);
    EXPECT_DOUBLE_EQ((*f)->age_s, 0.0);
  }
  EXPECT_EQ(source.driverStamps(), 0u);
  EXPECT_EQ(source.dequeueStamps(), 3u);
}

}  // namespace
}  // namespace airground::live
