// The chiro subcommands. Each Add*Command registers its options and a callback;
// callbacks report failures by throwing CommandError, which main() prints.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace chiro::cli {

// A failure the user can act on: printed as "chiro: error: <message>", exit code 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void AddSkeletonCommand(CLI::App& app);
void AddCalibCommand(CLI::App& app);
void AddCalibSelfcalCommand(CLI::App& calib);  // under chiro calib
void AddTriangulateCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddExperimentCommand(CLI::App& app);
void AddSynthCommand(CLI::App& app);
void AddTrackCommand(CLI::App& app);
void AddGpdmCommand(CLI::App& app);
void AddMocapCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddBenchAnnotateCommand(CLI::App& bench);  // under chiro bench
void AddProjectCommand(CLI::App& app);
void AddProjectExportCommand(CLI::App& project);  // under chiro project

}  // namespace chiro::cli
