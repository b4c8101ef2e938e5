// Runs the chiro executable the way a user does, for the CLI tests.
#pragma once

#include <string>
#include <vector>

namespace chiro::test {

struct CliRun {
  int exit_code;
  std::string out, err;
};

// `chiro <arguments>`, its output kept in dir/stdout.txt and dir/stderr.txt.
CliRun Chiro(const std::string& arguments, const std::string& dir);

// The numbers of a CSV file with a header line (NaN allowed).
std::vector<std::vector<double>> ReadCsvRows(const std::string& path);

// Small videos in dir, one per camera (cam1.mp4, ...), of `frames` frames.
std::vector<std::string> WriteVideos(const std::string& dir, int cameras, int frames);

}  // namespace chiro::test
