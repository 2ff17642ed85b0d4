#pragma once
// Test doubles behind the live pipeline's interfaces: a scripted frame source (frames,
// stalls, failures, refused re-opens) and a detector that reports one marker whose id is
// the frame's first pixel.

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "airground/live/frame_source.h"
#include "airground/perception/marker_detector.h"

namespace airground::live::testing {

/// A finite source of `frames` frames, 8×6 pixels, whose pixel (0,0) holds the frame's
/// number modulo 256. Before frame k in stall_before it blocks stall_s then reports a
/// stall; before frame k in fail_before it reports a disconnection; after either, the next
/// `refused_reopens` calls of open() fail.
class ScriptedFrameSource : public FrameSource {
public:
  int frames = 10;
  double fps = 100.0;
  bool live = true;
  std::set<int> stall_before;
  std::set<int> fail_before;
  double stall_s = 0.01;
  int refused_reopens = 0;
  bool refuse_first_open = false;
  unsigned width = 8, height = 6;
  /// SourceFrame::age_s of every frame (a camera's frame waiting in the driver's queue).
  double age_s = 0.0;

  int opens = 0;
  int closes = 0;

  Status open() override {
    ++opens;
    if (opens == 1 && refuse_first_open) return makeError("source 'scripted': no such device");
    if (refusals_left_ > 0) {
      --refusals_left_;
      return makeError("source 'scripted': still gone");
    }
    return okStatus();
  }
  Result<std::optional<SourceFrame>> read() override {
    if (next_ >= frames) return std::optional<SourceFrame>();
    if (stall_before.count(next_) && !reported_.count(next_)) {
      reported_.insert(next_);
      refusals_left_ = refused_reopens;
      std::this_thread::sleep_for(std::chrono::duration<double>(stall_s));
      return makeError("source 'scripted': no frame for " + std::to_string(stall_s) + " s (stalled)");
    }
    if (fail_before.count(next_) && !reported_.count(next_)) {
      reported_.insert(next_);
      refusals_left_ = refused_reopens;
      return makeError("source 'scripted': disconnected");
    }
    SourceFrame f;
    f.image.resize(height, width, 0);
    f.image[0][0] = static_cast<unsigned char>(next_ % 256);
    f.stamp_s = next_ / fps;
    f.age_s = age_s;
    ++next_;
    return std::optional<SourceFrame>(std::move(f));
  }
  Status rewind() override {
    if (live) return makeError("source 'scripted': cannot rewind");
    next_ = 0;
    return okStatus();
  }
  void close() override { ++closes; }
  double nominalFps() const override { return fps; }
  bool isLive() const override { return live; }
  std::string name() const override { return "scripted"; }

private:
  int next_ = 0;
  int refusals_left_ = 0;
  std::set<int> reported_;
};

/// Reports one marker per frame, id = pixel (0,0), corners on a 4-pixel square at (1,1),
/// and, when pose_z_m > 0, a pose straight ahead at that distance.
class PixelIdDetector : public perception::MarkerDetector {
public:
  double pose_z_m = 0.0;

protected:
  std::vector<perception::MarkerDetection> detectMarkers(const vpImage<unsigned char>& I) override {
    perception::MarkerDetection d;
    d.id = I[0][0];
    d.corners = {vpImagePoint(1, 1), vpImagePoint(1, 5), vpImagePoint(5, 5), vpImagePoint(5, 1)};
    if (pose_z_m > 0.0) d.cMo = vpHomogeneousMatrix(0, 0, pose_z_m, 0, 0, 0);
    return {d};
  }
};

}  // namespace airground::live::testing
