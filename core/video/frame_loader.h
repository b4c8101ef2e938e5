// Background decoding for the camera grid: the UI asks, never waits.
//
// SetCurrentFrame(f) queues, for every camera, frame f first, then the frames
// ahead of it and a few behind (prefetch); worker threads decode them into the
// shared FrameCache, one camera per thread at a time (a decoder is sequential).
// Get() returns a cached frame or nothing; on_ready() tells the UI to repaint.
// The prefetch shrinks so every camera's window fits in half the cache budget.
// Decode errors are kept per camera and reported, never thrown.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/util/expected.h"
#include "core/video/frame_cache.h"
#include "core/video/frame_source.h"

namespace chiro::video {

struct LoaderOptions {
  size_t cache_budget_bytes = FrameCache::kDefaultBudgetBytes;
  int threads = 2;
  int prefetch_ahead = 8;
  int prefetch_behind = 2;
  // Added to the decoding threads' nice value (Linux), so that when both want
  // the CPU the thread that paints wins over the one that prefetches.
  int worker_nice = 5;
  // Per camera (empty: all 0): its frame i shows project frame i - offset.
  // The loader's frames are project frames.
  std::vector<int> frame_offsets;

  util::Status Check() const;  // at least one thread, prefetch counts >= 0
};

class FrameLoader {
 public:
  using ReadyCallback = std::function<void(int camera, int frame)>;

  FrameLoader(std::vector<std::unique_ptr<FrameSource>> sources, LoaderOptions options = {});
  ~FrameLoader();
  FrameLoader(const FrameLoader&) = delete;
  FrameLoader& operator=(const FrameLoader&) = delete;

  int num_cameras() const { return static_cast<int>(cameras_.size()); }
  // Called from a worker thread after each frame decoded or failed (settled).
  void on_ready(ReadyCallback callback);

  void SetCurrentFrame(int frame);
  std::optional<cv::Mat> Get(int camera, int frame);
  // Decoded, failed, or outside the camera's video: nothing more will come for it.
  bool IsSettled(int camera, int frame) const;
  // Asks again for the frame of every camera that neither has it nor is
  // decoding it: a frame decoded and pushed out of the cache again before every
  // camera had its own (the cameras' windows filling the cache) is not asked
  // for again by itself. For whoever waits on IsSettled; never blocks.
  void RequestUnsettled(int frame);
  // Makes the frame current and blocks until every camera has it (or failed
  // on it); for scripted screenshots and benchmarks, not for the UI thread.
  void WaitForFrame(int frame);
  // The last decode error of each camera (empty: none).
  std::vector<std::string> errors() const;
  const FrameCache& cache() const { return cache_; }

 private:
  struct Camera {
    std::unique_ptr<FrameSource> source;
    int offset = 0;
    std::deque<int> pending;
    bool busy = false;
    std::string error;
    std::vector<bool> failed;  // frames that could not be decoded
  };
  void Work();
  bool Settled(int camera, int frame) const;  // decoded, failed or not filmed; mutex_ held
  void PlanLocked();                          // the current frame and its prefetch window, per camera; mutex_ held
  void RequestUnsettledLocked(int frame);     // mutex_ held
  // The camera's own frame index of a project frame, or -1 when it did not film it.
  static int SourceFrame(const Camera& camera, int frame);

  LoaderOptions options_;
  FrameCache cache_;
  mutable std::mutex mutex_;
  std::condition_variable work_, done_;
  std::vector<Camera> cameras_;
  ReadyCallback on_ready_;
  size_t next_camera_ = 0;  // round robin over cameras
  int current_frame_ = 0;
  size_t frame_bytes_ = 0;  // the largest decoded frame, to fit the prefetch in the cache
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace chiro::video
