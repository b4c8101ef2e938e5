// chiro: the ChiroTrack command-line tool. It runs the core without a GUI, for
// batch work, scripting and reproducible experiments.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/cli/commands.h"
#include "app/cli/version.h"
#include "core/util/allocator.h"

int main(int argc, char** argv) {
  chiro::util::KeepLargeAllocationsInHeap();
  CLI::App app{"chiro: ChiroTrack on the command line (bat flight: cameras, skeleton, triangulation)", "chiro"};
  app.set_version_flag("--version", std::string("chiro ") + chiro::cli::kVersion);
  app.require_subcommand(1);
  chiro::cli::AddSkeletonCommand(app);
  chiro::cli::AddCalibCommand(app);
  chiro::cli::AddTriangulateCommand(app);
  chiro::cli::AddDemoCommand(app);
  chiro::cli::AddExperimentCommand(app);
  chiro::cli::AddSynthCommand(app);
  chiro::cli::AddTrackCommand(app);
  chiro::cli::AddGpdmCommand(app);
  chiro::cli::AddMocapCommand(app);
  chiro::cli::AddBenchCommand(app);
  chiro::cli::AddProjectCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const chiro::cli::CommandError& e) {
    std::fprintf(stderr, "chiro: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chiro: unexpected error: %s\n", e.what());
    return 2;
  }
  return 0;
}
