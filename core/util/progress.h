// Progress reporting and cancellation for long work (filter runs, training).
// The core calls the callback; the CLI prints it, the GUI shows a progress bar.
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace chiro::util {

// fraction in [0, 1]; message says what is being done.
using ProgressCallback = std::function<void(double fraction, const std::string& message)>;

// Set from any thread; long work polls it between steps and stops early.
class CancelToken {
 public:
  void Cancel() { cancelled_.store(true); }
  bool cancelled() const { return cancelled_.load(); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace chiro::util
