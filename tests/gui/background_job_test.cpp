// BackgroundJob on the GUI thread's event loop: a newer superseding job
// cancels an older one and only its own reports arrive; a job started by
// Start is never cut short; a cancelled job still finishes, an abandoned one
// reports nothing.
#include "app/gui/background_job.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/gui/gui_test_support.h"

namespace chiro::gui {
namespace {

struct Reports {
  std::vector<std::string> progress, finished;  // in the order the GUI thread got them
  BackgroundJob::Progress Recorder() {
    return [this](double, const std::string& message) { progress.push_back(message); };
  }
};

// What the test sees of a job on its worker: it has reported, whether it saw Cancel; and releases it.
struct Probe {
  std::atomic<bool> reported{false}, release{false}, saw_cancel{false};
  void WaitReported() const {
    while (!reported) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
};

// Reports its name, runs until cancelled or released, and finishes by recording its name.
BackgroundJob::Work Waiting(const std::string& name, Probe& probe, Reports& reports) {
  return [name, &probe, &reports](const util::ProgressCallback& progress, const util::CancelToken& cancel) {
    progress(0.5, name);
    probe.reported = true;
    while (!cancel.cancelled() && !probe.release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    probe.saw_cancel = cancel.cancelled();
    const std::string finished = name + (cancel.cancelled() ? " cancelled" : "");
    return std::function<void()>([finished, &reports] { reports.finished.push_back(finished); });
  };
}

BackgroundJob::Work Quick(const std::string& name, Reports& reports) {
  return [name, &reports](const util::ProgressCallback& progress, const util::CancelToken&) {
    progress(1, name);
    return std::function<void()>([name, &reports] { reports.finished.push_back(name); });
  };
}

TEST(BackgroundJob, ANewerSupersedingJobCancelsTheOlderAndOnlyItsReportsArrive) {
  Reports reports;
  Probe older;
  BackgroundJob job;  // last: it stops before what its jobs refer to goes
  ASSERT_TRUE(job.Supersede(Waiting("older", older, reports), reports.Recorder()));
  older.WaitReported();  // its progress is queued: the GUI thread has not run since
  EXPECT_TRUE(job.running_supersedable());
  EXPECT_FALSE(job.Start(Quick("stored", reports), reports.Recorder())) << "a stored job waits for the live one";
  ASSERT_TRUE(job.Supersede(Quick("newer", reports), reports.Recorder()));
  EXPECT_TRUE(older.saw_cancel) << "the older job was cancelled and waited for";
  ASSERT_TRUE(test::WaitUntil([&] { return !job.running(); }, 10000));
  EXPECT_EQ(reports.progress, std::vector<std::string>{"newer"});
  EXPECT_EQ(reports.finished, std::vector<std::string>{"newer"});
}

TEST(BackgroundJob, AJobStartedByStartIsNeverCutShortByASupersedingOne) {
  Reports reports;
  Probe stored;
  BackgroundJob job;
  ASSERT_TRUE(job.Start(Waiting("stored", stored, reports), reports.Recorder()));
  stored.WaitReported();
  EXPECT_FALSE(job.running_supersedable());
  EXPECT_FALSE(job.Supersede(Quick("live", reports), reports.Recorder()));
  EXPECT_FALSE(job.Start(Quick("another", reports), reports.Recorder()));
  stored.release = true;
  ASSERT_TRUE(test::WaitUntil([&] { return !job.running(); }, 10000));
  EXPECT_FALSE(stored.saw_cancel);
  EXPECT_EQ(reports.progress, std::vector<std::string>{"stored"});
  EXPECT_EQ(reports.finished, std::vector<std::string>{"stored"});
}

TEST(BackgroundJob, ACancelledJobStillFinishesAndAnAbandonedOneReportsNothing) {
  Reports reports;
  Probe cancelled, abandoned;
  BackgroundJob job;
  ASSERT_TRUE(job.Start(Waiting("first", cancelled, reports), reports.Recorder()));
  cancelled.WaitReported();
  job.Cancel();
  ASSERT_TRUE(test::WaitUntil([&] { return !job.running(); }, 10000));
  EXPECT_EQ(reports.finished, std::vector<std::string>{"first cancelled"}) << "the dock says it was cancelled";

  ASSERT_TRUE(job.Supersede(Waiting("second", abandoned, reports), reports.Recorder()));
  abandoned.WaitReported();
  job.Abandon();
  EXPECT_FALSE(job.running());
  QCoreApplication::sendPostedEvents();  // the abandoned job's queued reports are delivered, and dropped
  EXPECT_EQ(reports.progress, std::vector<std::string>{"first"});
  EXPECT_EQ(reports.finished, std::vector<std::string>{"first cancelled"});
}

}  // namespace
}  // namespace chiro::gui
