#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "airground/live/live_pipeline.h"
#include "live_test_doubles.h"

namespace airground::live {
namespace {

using testing::ScriptedFrameSource;

struct PipelineRun {
  std::vector<std::int64_t> indices;
  std::vector<int> first_pixels;
  std::vector<std::string> log;
  std::mutex mutex;
  LiveTotals totals;
  Status status = okStatus();
};

LivePipelineParams fastParams() {
  LivePipelineParams p;
  p.queue_capacity = 2;
  p.reopen_backoff_initial_s = 0.001;
  p.reopen_backoff_max_s = 0.004;
  p.stats_period_s = 0.0;
  return p;
}

void runPipeline(FrameSource& source, LivePipelineParams params, PipelineRun& run,
                 std::function<Result<double>(const Frame&)> extra = {}) {
  std::atomic<bool> stop{false};
  LivePipeline pipeline(
      source,
      [&](const Frame& f) -> Result<double> {
        run.indices.push_back(f.index);
        run.first_pixels.push_back(f.image[0][0]);
        if (extra) return extra(f);
        return 0.001;
      },
      [&](const std::string& line) {
        std::lock_guard<std::mutex> lock(run.mutex);
        run.log.push_back(line);
      },
      params);
  run.status = pipeline.run(stop);
  run.totals = pipeline.totals();
}

bool logHas(const PipelineRun& run, const std::string& text) {
  for (const std::string& l : run.log)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(LivePipeline, AccountsForEveryCapturedFrameAsProcessedOrDropped) {
  ScriptedFrameSource source;
  source.frames = 40;
  PipelineRun run;
  runPipeline(source, fastParams(), run, [](const Frame&) -> Result<double> {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // slower than the source
    return 0.001;
  });
  ASSERT_TRUE(run.status.ok()) << run.status.error().message;
  EXPECT_EQ(run.totals.captured, 40u);
  EXPECT_EQ(run.totals.processed + run.totals.dropped, run.totals.captured);
  EXPECT_EQ(run.totals.processed, run.indices.size());
}

TEST(LivePipeline, FileReadAsFastAsPossibleLosesNoFrame) {
  ScriptedFrameSource source;
  source.frames = 40;
  source.live = false;
  PipelineRun run;
  runPipeline(source, fastParams(), run, [](const Frame&) -> Result<double> {
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // slower than the reads
    return 0.001;
  });
  ASSERT_TRUE(run.status.ok());
  EXPECT_EQ(run.totals.dropped, 0u);
  ASSERT_EQ(run.indices.size(), 40u);
  EXPECT_EQ(run.indices.back(), 39);
}

TEST(LivePipeline, RealtimeFileKeepsFrameIndicesEqualToFileFramesWhenDropping) {
  ScriptedFrameSource source;
  source.frames = 60;
  source.live = false;
  source.fps = 1000.0;  // faster than the handler below
  LivePipelineParams params = fastParams();
  params.realtime = true;
  PipelineRun run;
  runPipeline(source, params, run, [](const Frame&) -> Result<double> {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return 0.001;
  });
  ASSERT_TRUE(run.status.ok());
  EXPECT_EQ(run.totals.captured, 60u);
  EXPECT_EQ(run.totals.processed + run.totals.dropped, 60u);
  for (std::size_t i = 0; i < run.indices.size(); ++i) EXPECT_EQ(run.first_pixels[i], run.indices[i] % 256);
}

TEST(LivePipeline, ProcessesFramesInCaptureOrder) {
  ScriptedFrameSource source;
  source.frames = 30;
  PipelineRun run;
  runPipeline(source, fastParams(), run);
  ASSERT_FALSE(run.indices.empty());
  for (std::size_t i = 1; i < run.indices.size(); ++i) EXPECT_LT(run.indices[i - 1], run.indices[i]);
}

TEST(LivePipeline, StalledSourceIsReportedReopenedAndTheRunGoesOn) {
  ScriptedFrameSource source;
  source.frames = 12;
  source.stall_before = {5};
  PipelineRun run;
  runPipeline(source, fastParams(), run);
  ASSERT_TRUE(run.status.ok()) << run.status.error().message;
  EXPECT_TRUE(logHas(run, "stalled"));
  EXPECT_TRUE(logHas(run, "re-opened"));
  EXPECT_EQ(run.totals.source_failures, 1u);
  EXPECT_EQ(run.totals.reopens, 1u);
  EXPECT_EQ(run.totals.captured, 12u);  // the frames after the stall came through
  EXPECT_EQ(source.opens, 2);
}

TEST(LivePipeline, SourceThatFailsThenComesBackIsReopenedWithBackOff) {
  ScriptedFrameSource source;
  source.frames = 10;
  source.fail_before = {3};
  source.refused_reopens = 3;
  PipelineRun run;
  runPipeline(source, fastParams(), run);
  ASSERT_TRUE(run.status.ok()) << run.status.error().message;
  EXPECT_TRUE(logHas(run, "disconnected"));
  EXPECT_TRUE(logHas(run, "attempt 4"));
  EXPECT_TRUE(logHas(run, "still gone"));
  EXPECT_EQ(run.totals.reopens, 1u);
  EXPECT_EQ(source.opens, 1 + 4);
  EXPECT_EQ(run.totals.captured, 10u);
}

TEST(LivePipeline, GivesUpAfterMaxReopenAttemptsKeepingWhatWasProcessed) {
  ScriptedFrameSource source;
  source.frames = 10;
  source.fail_before = {4};
  source.refused_reopens = 100;
  LivePipelineParams params = fastParams();
  params.max_reopen_attempts = 3;
  PipelineRun run;
  runPipeline(source, params, run);
  ASSERT_FALSE(run.status.ok());
  EXPECT_NE(run.status.error().message.find("gave up after 3"), std::string::npos);
  EXPECT_EQ(run.totals.captured, 4u);
  EXPECT_EQ(run.totals.processed + run.totals.dropped, 4u);
}

TEST(LivePipeline, FirstOpenFailureIsAnErrorWithoutRetrying) {
  ScriptedFrameSource source;
  source.refuse_first_open = true;
  PipelineRun run;
  runPipeline(source, fastParams(), run);
  ASSERT_FALSE(run.status.ok());
  EXPECT_EQ(run.status.error().message, "source 'scripted': no such device");
  EXPECT_EQ(source.opens, 1);
}

TEST(LivePipeline, HandlerErrorEndsTheRunWithThatError) {
  ScriptedFrameSource source;
  source.frames = 1000;
  PipelineRun run;
  runPipeline(source, fastParams(), run, [](const Frame& f) -> Result<double> {
    if (f.index >= 2) return makeError("camera file 'c.xml' does not match");
    return 0.001;
  });
  ASSERT_FALSE(run.status.ok());
  EXPECT_EQ(run.status.error().message, "camera file 'c.xml' does not match");
  // the failing frame is the last one handed to the handler
  ASSERT_FALSE(run.indices.empty());
  EXPECT_GE(run.indices.back(), 2);
  for (std::size_t i = 0; i + 1 < run.indices.size(); ++i) EXPECT_LT(run.indices[i], 2);
}

TEST(LivePipeline, StopEndsTheRunAfterTheFramesInHand) {
  ScriptedFrameSource source;
  source.frames = std::numeric_limits<int>::max();  // only stop ends this run
  std::atomic<bool> stop{false};
  int handled = 0;
  LivePipeline pipeline(
      source,
      [&](const Frame&) -> Result<double> {
        if (++handled == 5) stop = true;
        return 0.0;
      },
      [](const std::string&) {}, fastParams());
  ASSERT_TRUE(pipeline.run(stop).ok());
  const LiveTotals t = pipeline.totals();
  EXPECT_GE(t.processed, 5u);
  EXPECT_EQ(t.processed + t.dropped, t.captured);
}

TEST(LivePipeline, LoopStartsAFileAgainAndKeepsCountingFrames) {
  ScriptedFrameSource source;
  source.frames = 3;
  source.live = false;
  LivePipelineParams params = fastParams();
  params.loop = true;
  params.max_frames = 10;
  PipelineRun run;
  runPipeline(source, params, run, [](const Frame&) -> Result<double> {
    std::this_thread::sleep_for(std::chrono::microseconds(1));
    return 0.0;
  });
  ASSERT_TRUE(run.status.ok());
  EXPECT_EQ(run.totals.captured, 10u);
  ASSERT_FALSE(run.indices.empty());
  EXPECT_EQ(run.indices.back(), 9);
  // the pixel carries the file's own frame number, which restarts at each loop
  EXPECT_EQ(run.first_pixels.back(), 9 % 3);
}

TEST(LivePipeline, LoopOnALiveSourceIsAnError) {
  ScriptedFrameSource source;
  source.frames = 2;
  LivePipelineParams params = fastParams();
  params.loop = true;
  PipelineRun run;
  runPipeline(source, params, run);
  ASSERT_FALSE(run.status.ok());
  EXPECT_NE(run.status.error().message.find("cannot rewind"), std::string::npos);
}

TEST(FrameQueue, DropsTheOldestFrameWhenFull) {
  FrameQueue queue(1);
  Frame a, b, c;
  a.index = 0;
  b.index = 1;
  c.index = 2;
  EXPECT_FALSE(queue.push(std::move(a)));
  EXPECT_TRUE(queue.push(std::move(b)));
  EXPECT_TRUE(queue.push(std::move(c)));
  std::optional<Frame> got = queue.pop(std::chrono::milliseconds(0));
  ASSERT_TRUE(got);
  EXPECT_EQ(got->index, 2);
}

TEST(FrameQueue, HandsOutWaitingFramesAfterClose) {
  FrameQueue queue(2);
  Frame a, b;
  a.index = 7;
  b.index = 8;
  queue.push(std::move(a));
  queue.push(std::move(b));
  queue.close();
  EXPECT_FALSE(queue.drained());
  EXPECT_EQ(queue.pop(std::chrono::milliseconds(0))->index, 7);
  EXPECT_EQ(queue.pop(std::chrono::milliseconds(0))->index, 8);
  EXPECT_FALSE(queue.pop(std::chrono::milliseconds(0)));
  EXPECT_TRUE(queue.drained());
}

TEST(LivePipeline, LatencyCountsFromTheFramesStampNotFromWhenTheSourceReturnedIt) {
  ScriptedFrameSource source;
  source.frames = 3;
  source.age_s = 1000.0;  // stamped by the driver long before read() returned it
  source.live = false;    // waits for room: every frame reaches the handler
  PipelineRun run;
  std::vector<double> ages_at_handler;
  runPipeline(source, fastParams(), run, [&](const Frame& f) -> Result<double> {
    ages_at_handler.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - f.captured).count());
    return 0.001;
  });
  ASSERT_EQ(ages_at_handler.size(), 3u);
  for (double age : ages_at_handler) EXPECT_GE(age, 1000.0);
}

TEST(LivePipeline, PeriodicStatisticsLineCarriesTheNote) {
  ScriptedFrameSource source;
  source.frames = 3;
  source.live = false;
  LivePipelineParams params = fastParams();
  params.stats_period_s = 1e-9;  // a line after every frame
  std::vector<std::string> log;
  std::atomic<bool> stop{false};
  LivePipeline pipeline(source, [](const Frame&) -> Result<double> { return 0.001; },
                        [&](const std::string& line) { log.push_back(line); }, params);
  pipeline.setStatisticsNote([] { return "poses from 'x': 3 found"; });
  ASSERT_TRUE(pipeline.run(stop));
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.front().find(" fps in, "), std::string::npos) << log.front();
  EXPECT_NE(log.front().find("; poses from 'x': 3 found"), std::string::npos) << log.front();
}

}  // namespace
}  // namespace airground::live
