// Decoded frames of every camera within a memory budget, least recently used out first.
// Thread-safe: the loader's threads insert while the UI thread looks up.
#pragma once

#include <cstddef>
#include <list>
#include <map>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace chiro::video {

class FrameCache {
 public:
  static constexpr size_t kDefaultBudgetBytes = size_t{2} << 30;  // 2 GiB
  explicit FrameCache(size_t budget_bytes = kDefaultBudgetBytes) : budget_(budget_bytes) {}

  std::optional<cv::Mat> Find(int camera, int frame);  // and marks it recently used
  bool Contains(int camera, int frame) const;
  void Insert(int camera, int frame, cv::Mat image);
  // An evicted frame's buffer that nobody else holds, to decode into (or an empty image).
  cv::Mat TakeSpare();
  size_t bytes() const;
  size_t budget() const { return budget_; }

 private:
  using Key = std::pair<int, int>;  // camera, frame
  struct Entry {
    cv::Mat image;
    std::list<Key>::iterator age;
  };
  mutable std::mutex mutex_;
  size_t budget_;
  size_t bytes_ = 0;
  std::list<Key> recent_;  // most recent first
  std::map<Key, Entry> entries_;
  std::vector<cv::Mat> spares_;
};

}  // namespace chiro::video
