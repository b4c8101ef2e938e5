#include "core/video/frame_allocator.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <new>

namespace chiro::video {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;

size_t RoundUp(size_t bytes, size_t to) { return (bytes + to - 1) / to * to; }

size_t MappedBytes(size_t bytes) { return RoundUp(bytes, static_cast<size_t>(sysconf(_SC_PAGESIZE))); }

// A 2 MiB-aligned mapping of `bytes`: map one huge page more and trim both ends. Only its whole 2 MiB are advised
// for huge pages: the rest, in ordinary pages, keeps the frame's memory its own size (a 1280x720 frame in two huge
// pages would take 4 MiB for its 2.64).
void* MapFrame(size_t bytes) {
  const size_t used = MappedBytes(bytes), mapped = used + kHugePage;
  void* raw = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<uintptr_t>(raw);
  const uintptr_t aligned = RoundUp(start, kHugePage);
  if (aligned > start) munmap(raw, aligned - start);
  const uintptr_t end = start + mapped, used_end = aligned + used;
  if (end > used_end) munmap(reinterpret_cast<void*>(used_end), end - used_end);
  void* data = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  if (const size_t whole = bytes / kHugePage * kHugePage; whole > 0)
    madvise(data, whole, MADV_HUGEPAGE);  // advice only: refused, the pages are ordinary ones
#endif
  return data;
}

// OpenCV's StdMatAllocator, with the mapping above in place of fastMalloc.
class HugePageAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step, cv::AccessFlag,
                         cv::UMatUsageFlags) const override {
    size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step) {
        if (data0 && step[i] != cv::Mat::AUTO_STEP) {
          CV_Assert(total <= step[i]);
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= static_cast<size_t>(sizes[i]);
    }
    uchar* data = data0 ? static_cast<uchar*>(data0) : static_cast<uchar*>(MapFrame(total));  // before new: it throws
    auto* u = new cv::UMatData(this);
    u->size = total;
    u->data = u->origdata = data;
    if (data0) u->flags |= cv::UMatData::USER_ALLOCATED;
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    CV_Assert(u->urefcount == 0 && u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) munmap(u->origdata, MappedBytes(u->size));
    delete u;
  }
};

}  // namespace

cv::MatAllocator* HugePageFrameAllocator() {
  static HugePageAllocator* const allocator = new HugePageAllocator;  // never destroyed: frames may outlive statics
  return allocator;
}

}  // namespace chiro::video
