#include "tests/cli/cli_run.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <opencv2/videoio.hpp>

#include "core/util/text.h"
#include "tests/support/scene.h"

namespace chiro::test {

CliRun Chiro(const std::string& arguments, const std::string& dir) {
  const std::string command =
      std::string(CHIRO_CLI_PATH) + " " + arguments + " > " + dir + "/stdout.txt 2> " + dir + "/stderr.txt";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir + "/stdout.txt"), ReadFile(dir + "/stderr.txt")};
}

std::vector<std::vector<double>> ReadCsvRows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  const auto lines = util::SplitLines(ReadFile(path));
  for (size_t l = 1; l < lines.size(); ++l) {
    std::vector<double> row;
    for (const std::string& field : util::SplitFields(lines[l], ',')) row.push_back(*util::ParseDouble(field, true));
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::string> WriteVideos(const std::string& dir, int cameras, int frames) {
  std::vector<std::string> paths;
  for (int k = 0; k < cameras; ++k) {
    paths.push_back(dir + "/cam" + std::to_string(k + 1) + ".mp4");
    // MPEG-4 Part 2 in .mp4: small and quick to write.
    cv::VideoWriter writer(paths.back(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 120, cv::Size(64, 48));
    EXPECT_TRUE(writer.isOpened());
    for (int f = 0; f < frames; ++f) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(20 * f, 0, 0)));
  }
  return paths;
}

}  // namespace chiro::test
