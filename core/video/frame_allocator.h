// Memory for decoded frames that the kernel may back with 2 MiB pages.
//
// Until the frame cache is full, every decoded frame lands in memory the
// process touches for the first time. With 4 KiB pages a 1280x720 frame costs
// 675 page faults, and on virtual machines those faults cost more than the
// decoding (docs/video.md). Each frame here is its own mapping, aligned to
// 2 MiB, whose whole 2 MiB are advised for transparent huge pages: a 1280x720
// frame costs one fault for its first 2 MiB and 163 for the rest, where the
// kernel grants huge pages, and where it does not (THP "never") ordinary pages
// as before. The memory is the frame's size, rounded up to 4 KiB.
#pragma once

#include <opencv2/core/mat.hpp>

namespace chiro::video {

// Shared and thread-safe; it lives as long as the program.
cv::MatAllocator* HugePageFrameAllocator();

}  // namespace chiro::video
