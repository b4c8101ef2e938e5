// chirotrack as a process: the scripted screenshot, the benchmark on a scratch
// copy, and a SIGKILL in the middle of labelling that must lose no committed
// label.
#include <gtest/gtest.h>
#include <signal.h>

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/session/project.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/label_key.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

TEST(ChirotrackProcess, ScreenshotWaitsForTheFramesAndSavesTheWindow) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo");
  const QString png = QString::fromStdString(dir + "/shot.png");
  QProcess app;
  app.start(CHIROTRACK_PATH, {QString::fromStdString(project), "--frame", "3", "--screenshot", png});
  ASSERT_TRUE(app.waitForFinished(120000)) << "chirotrack did not exit";
  EXPECT_EQ(app.exitCode(), 0) << app.readAllStandardError().toStdString();
  const QImage shot(png);
  ASSERT_FALSE(shot.isNull());
  EXPECT_GT(shot.width(), 800);
  // The frames are decoded, so the bright marker dots are in the picture.
  int bright = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) bright += qGray(shot.pixel(x, y)) > 230 && qRed(shot.pixel(x, y)) > 230;
  EXPECT_GT(bright, 20);
}

TEST(ChirotrackProcess, ABadProjectExitsWithAMessageInsteadOfACrash) {
  QProcess app;
  app.start(CHIROTRACK_PATH, {"/nonexistent/folder/p.chiro", "--screenshot", "/tmp/never.png"});
  ASSERT_TRUE(app.waitForFinished(60000));
  EXPECT_EQ(app.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(app.exitCode(), 2);
  EXPECT_TRUE(app.readAllStandardError().contains("p.chiro"));
}

TEST(ChirotrackProcess, TheBenchmarkTracksAScratchCopyAndLeavesTheProjectAsItWas) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo");
  const int labels_before = *session::Project::Open(project)->CountLabels();
  QProcess app;
  app.start(CHIROTRACK_PATH, {QString::fromStdString(project), "--benchmark", "--track-only", "4"});
  ASSERT_TRUE(app.waitForFinished(120000)) << "chirotrack did not exit";
  ASSERT_EQ(app.exitCode(), 0) << app.readAllStandardError().toStdString();
  const nlohmann::json out = nlohmann::json::parse(app.readAllStandardOutput().toStdString());
  const nlohmann::json& track = out.at("track_forward");
  EXPECT_FALSE(out.contains("step")) << "--track-only times Track forward alone";
  EXPECT_EQ(track.at("frames"), 4);
  ASSERT_EQ(track.at("labelled_per_frame").size(), 4u);
  EXPECT_GT(track.at("labelled_per_frame").back().get<int>(), 0) << track.dump();
  EXPECT_EQ(track.at("doubtful_per_frame").size(), 4u);

  EXPECT_EQ(*session::Project::Open(project)->CountLabels(), labels_before);
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/demo"))
    if (entry.path().filename().string().find("scratch") != std::string::npos) left.push_back(entry.path());
  EXPECT_TRUE(left.empty()) << left.front();
}

TEST(ChirotrackProcess, ABadTrackOnlyCountExitsWithAMessage) {
  QProcess app;
  app.start(CHIROTRACK_PATH, {"--demo", "--benchmark", "--track-only", "many"});
  ASSERT_TRUE(app.waitForFinished(60000));
  EXPECT_EQ(app.exitCode(), 2);
  EXPECT_TRUE(app.readAllStandardError().contains("--track-only wants a number of frames"));
}

TEST(ChirotrackProcess, SigkillWhileLabellingLosesNoCommittedLabel) {
  const std::string dir = test::MakeTempDir();
  const std::string project = test::MakeSmallDemo(dir + "/demo");
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("CHIRO_CRASH_PROJECT", QString::fromStdString(project));
  child.setProcessEnvironment(env);
  child.start(QCoreApplication::applicationFilePath(), {});  // test::LabelUntilKilled (gui_test_main.cpp)
  ASSERT_TRUE(child.waitForStarted());
  QByteArray out;
  const QRegularExpression committed("committed (\\d+) (\\d+) (\\d+) (\\S+) (\\S+)\n");
  while (out.count("committed") < 40 && child.state() == QProcess::Running) {
    child.waitForReadyRead(30000);
    out += child.readAllStandardOutput();
  }
  ASSERT_EQ(child.state(), QProcess::Running) << out.toStdString() << child.readAllStandardError().toStdString();
  ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
  ASSERT_TRUE(child.waitForFinished(10000));
  out += child.readAllStandardOutput();
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  auto reopened = session::Project::Open(project);
  ASSERT_TRUE(reopened) << reopened.error().message;
  int checked = 0;
  for (auto match = committed.globalMatch(QString::fromUtf8(out)); match.hasNext();) {
    const auto m = match.next();
    const int f = m.captured(1).toInt(), k = m.captured(2).toInt(), marker = m.captured(3).toInt();
    const auto labels = reopened->LabelsInFrame(f);
    ASSERT_TRUE(labels);
    const auto found =
        std::find_if(labels->begin(), labels->end(), [&](const auto& l) { return l.key == test::Key(f, marker, k); });
    ASSERT_NE(found, labels->end()) << "lost: frame " << f << " camera " << k << " marker " << marker;
    EXPECT_EQ(found->px.x(), m.captured(4).toDouble());
    EXPECT_EQ(found->px.y(), m.captured(5).toDouble());
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

}  // namespace
}  // namespace chiro::gui
