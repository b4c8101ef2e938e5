// Progress and stopping shared by the threads of one long job (util::ParallelFor over cameras, say): each thread
// counts its steps, the callback sees the share done over all threads, one call at a time, and every thread stops
// once one has failed or the job is cancelled.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "core/util/progress.h"

namespace chiro::util {

class ThreadProgress {
 public:
  // Calls progress every `every` steps and at the last one.
  ThreadProgress(const ProgressCallback& progress, const CancelToken* cancel, long total, std::string message,
                 long every = 32)
      : progress_(progress), cancel_(cancel), total_(total), every_(every), message_(std::move(message)) {}

  bool Stop() const { return failed_.load() || cancelled(); }
  bool cancelled() const { return cancel_ && cancel_->cancelled(); }
  void Fail() { failed_ = true; }
  void StepDone() {
    const long now = ++done_;
    if (!progress_ || (now % every_ != 0 && now != total_)) return;
    const std::lock_guard<std::mutex> lock(report_);
    progress_(static_cast<double>(now) / static_cast<double>(total_), message_);
  }

 private:
  const ProgressCallback& progress_;
  const CancelToken* cancel_;
  long total_;
  long every_;
  std::string message_;
  std::atomic<long> done_{0};
  std::atomic<bool> failed_{false};
  std::mutex report_;
};

}  // namespace chiro::util
