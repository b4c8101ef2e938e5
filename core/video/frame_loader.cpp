#include "core/video/frame_loader.h"

#include <algorithm>
#include <chrono>
#include <utility>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::video {

util::Status LoaderOptions::Check() const {
  return util::CheckFields({
      {"threads", threads >= 1, "must be at least 1", threads},
      {"prefetch_ahead", prefetch_ahead >= 0, "must not be negative", prefetch_ahead},
      {"prefetch_behind", prefetch_behind >= 0, "must not be negative", prefetch_behind},
  });
}

FrameLoader::FrameLoader(std::vector<std::unique_ptr<FrameSource>> sources, LoaderOptions options)
    : options_(std::move(options)), cache_(options_.cache_budget_bytes) {
  CHIRO_CHECK_OPTIONS(options_);
  CHIRO_CHECK(options_.frame_offsets.empty() || options_.frame_offsets.size() == sources.size(),
              "one frame offset per camera");
  for (auto& source : sources) {
    Camera camera;
    if (!options_.frame_offsets.empty()) camera.offset = options_.frame_offsets[cameras_.size()];
    camera.failed.assign(static_cast<size_t>(source->frame_count()), false);
    camera.source = std::move(source);
    cameras_.push_back(std::move(camera));
  }
  for (int t = 0; t < options_.threads; ++t) threads_.emplace_back([this] { Work(); });
}

FrameLoader::~FrameLoader() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void FrameLoader::on_ready(ReadyCallback callback) {
  std::lock_guard lock(mutex_);
  on_ready_ = std::move(callback);
}

void FrameLoader::SetCurrentFrame(int frame) {
  {
    std::lock_guard lock(mutex_);
    current_frame_ = frame;
    PlanLocked();
  }
  work_.notify_all();
}

void FrameLoader::PlanLocked() {
  const int frame = current_frame_;
  // The prefetch window of every camera must fit in half the cache, or its
  // frames would push each other (and the current frame) out.
  // Until a frame has been decoded its size is unknown: no prefetch yet.
  int ahead = 0, behind = 0;
  if (frame_bytes_ > 0) {
    ahead = options_.prefetch_ahead;
    behind = options_.prefetch_behind;
    const long window = static_cast<long>(cache_.budget() / (2 * frame_bytes_ * cameras_.size()));
    behind = static_cast<int>(std::clamp<long>(window - 1, 0, behind));
    ahead = static_cast<int>(std::clamp<long>(window - 1 - behind, 0, ahead));
  }
  for (Camera& camera : cameras_) {
    camera.pending.clear();  // stale requests go: the user has moved on
    auto want = [&](int f) {
      const int source_frame = SourceFrame(camera, f);
      if (source_frame >= 0 && !camera.failed[static_cast<size_t>(source_frame)]) camera.pending.push_back(f);
    };
    for (int f = frame; f <= frame + ahead; ++f) want(f);
    for (int f = frame - 1; f >= frame - behind; --f) want(f);
  }
}

std::optional<cv::Mat> FrameLoader::Get(int camera, int frame) { return cache_.Find(camera, frame); }

bool FrameLoader::IsSettled(int camera, int frame) const {
  std::lock_guard lock(mutex_);
  return Settled(camera, frame);
}

int FrameLoader::SourceFrame(const Camera& camera, int frame) {
  const int source_frame = frame + camera.offset;
  return source_frame >= 0 && source_frame < camera.source->frame_count() ? source_frame : -1;
}

bool FrameLoader::Settled(int camera, int frame) const {
  const Camera& c = cameras_[static_cast<size_t>(camera)];
  const int source_frame = SourceFrame(c, frame);
  if (source_frame < 0) return true;
  return c.failed[static_cast<size_t>(source_frame)] || cache_.Contains(camera, frame);
}

void FrameLoader::RequestUnsettledLocked(int frame) {
  for (int k = 0; k < num_cameras(); ++k) {
    Camera& camera = cameras_[static_cast<size_t>(k)];
    if (!Settled(k, frame) && !camera.busy && (camera.pending.empty() || camera.pending.front() != frame)) {
      camera.pending.push_front(frame);
    }
  }
  work_.notify_all();
}

void FrameLoader::RequestUnsettled(int frame) {
  std::lock_guard lock(mutex_);
  RequestUnsettledLocked(frame);
}

void FrameLoader::WaitForFrame(int frame) {
  SetCurrentFrame(frame);
  std::unique_lock lock(mutex_);
  auto settled = [&] {
    for (int k = 0; k < num_cameras(); ++k)
      if (!Settled(k, frame)) return false;
    return true;
  };
  while (!done_.wait_for(lock, std::chrono::milliseconds(100), settled)) RequestUnsettledLocked(frame);
}

std::vector<std::string> FrameLoader::errors() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Camera& camera : cameras_) out.push_back(camera.error);
  return out;
}

void FrameLoader::Work() {
#ifdef __linux__
  // On Linux, nice is per thread: this lowers only the calling worker.
  if (options_.worker_nice > 0)
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), getpriority(PRIO_PROCESS, 0) + options_.worker_nice);
#endif
  std::unique_lock lock(mutex_);
  while (true) {
    // First every camera's current frame, then the prefetch; round robin over
    // the cameras, so no camera's tile waits behind another's prefetch.
    int chosen = -1;
    work_.wait(lock, [&] {
      if (stopping_) return true;
      for (size_t i = 0; i < cameras_.size(); ++i) {
        const size_t k = (next_camera_ + i) % cameras_.size();
        if (!cameras_[k].busy && !cameras_[k].pending.empty() && cameras_[k].pending.front() == current_frame_) {
          chosen = static_cast<int>(k);
          next_camera_ = k + 1;
          return true;
        }
      }
      for (size_t i = 0; i < cameras_.size(); ++i) {
        const size_t k = (next_camera_ + i) % cameras_.size();
        if (!cameras_[k].busy && !cameras_[k].pending.empty()) {
          chosen = static_cast<int>(k);
          next_camera_ = k + 1;
          return true;
        }
      }
      return false;
    });
    if (stopping_) return;
    Camera& camera = cameras_[static_cast<size_t>(chosen)];
    const int frame = camera.pending.front();
    camera.pending.pop_front();
    if (cache_.Contains(chosen, frame)) continue;
    camera.busy = true;
    lock.unlock();
    cv::Mat buffer = cache_.TakeSpare();
    const int source_frame = SourceFrame(camera, frame);
    const util::Status image = camera.source->ReadInto(source_frame, buffer);  // only this thread uses this source now
    const size_t bytes = buffer.total() * buffer.elemSize();
    if (image) cache_.Insert(chosen, frame, std::move(buffer));
    lock.lock();
    if (image && frame_bytes_ == 0) {
      frame_bytes_ = bytes;
      PlanLocked();  // the frame size is known now: plan the prefetch the first plan left out
    }
    if (image) frame_bytes_ = std::max(frame_bytes_, bytes);
    camera.busy = false;
    if (!image) {
      camera.failed[static_cast<size_t>(source_frame)] = true;
      camera.error = image.error().message;
    }
    const ReadyCallback callback = on_ready_;
    lock.unlock();
    if (callback) callback(chosen, frame);  // decoded, or failed: settled either way
    done_.notify_all();
    work_.notify_all();
    lock.lock();
  }
}

}  // namespace chiro::video
