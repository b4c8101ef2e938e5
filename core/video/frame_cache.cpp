#include "core/video/frame_cache.h"

namespace chiro::video {
namespace {

size_t Bytes(const cv::Mat& image) { return image.total() * image.elemSize(); }

}  // namespace

std::optional<cv::Mat> FrameCache::Find(int camera, int frame) {
  std::lock_guard lock(mutex_);
  const auto it = entries_.find({camera, frame});
  if (it == entries_.end()) return std::nullopt;
  recent_.splice(recent_.begin(), recent_, it->second.age);
  return it->second.image;
}

bool FrameCache::Contains(int camera, int frame) const {
  std::lock_guard lock(mutex_);
  return entries_.count({camera, frame}) > 0;
}

void FrameCache::Insert(int camera, int frame, cv::Mat image) {
  std::lock_guard lock(mutex_);
  const Key key{camera, frame};
  if (const auto it = entries_.find(key); it != entries_.end()) {
    bytes_ -= Bytes(it->second.image);
    recent_.erase(it->second.age);
    entries_.erase(it);
  }
  bytes_ += Bytes(image);
  recent_.push_front(key);
  entries_[key] = {std::move(image), recent_.begin()};
  while (bytes_ > budget_ && recent_.size() > 1) {  // the newest frame always stays
    const auto oldest = entries_.find(recent_.back());
    bytes_ -= Bytes(oldest->second.image);
    constexpr size_t kMaxSpares = 8;
    if (spares_.size() < kMaxSpares) spares_.push_back(std::move(oldest->second.image));
    entries_.erase(oldest);
    recent_.pop_back();
  }
}

cv::Mat FrameCache::TakeSpare() {
  std::lock_guard lock(mutex_);
  while (!spares_.empty()) {
    cv::Mat spare = std::move(spares_.back());
    spares_.pop_back();
    if (spare.u && spare.u->refcount == 1) return spare;  // the UI may still show a frame it got from Find
  }
  return {};
}

size_t FrameCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace chiro::video
