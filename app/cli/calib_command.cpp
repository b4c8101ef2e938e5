// chiro calib convert: read any supported calibration, write it in any (Anipose calibration.toml by default).
// chiro calib selfcal is in calib_selfcal_command.cpp.
#include <fmt/core.h>

#include <memory>

#include "app/cli/cli_support.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct ConvertOptions {
  CalibrationInput input;
  std::string origin;
  double scale = 1;
  std::string out, out_format = "auto";
};

}  // namespace

void AddCalibCommand(CLI::App& app) {
  CLI::App* calib = app.add_subcommand("calib", "Camera calibrations");
  calib->require_subcommand(1);
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* convert = calib->add_subcommand("convert", "Convert a calibration (to Anipose calibration.toml, ...)");
  AddCalibrationInputOptions(*convert, options->input, /*positional=*/true);
  convert
      ->add_option("--origin", options->origin,
                   "Image origin the DLT coefficients were computed in: top-left (DLTdv8) or bottom-left "
                   "(DLTdv 5-7, Argus); required for DLT input")
      ->check(CLI::IsMember({"top-left", "bottom-left"}));
  convert->add_option("--scale", options->scale, "Multiply world coordinates, e.g. 0.001 for mm to m")
      ->check(CLI::PositiveNumber);
  convert
      ->add_option("--out", options->out,
                   "Output: .toml (Anipose), .yaml/.xml (OpenCV), .csv (DLT), a folder (MultiCamSelfCal)")
      ->required();
  convert->add_option("--out-format", options->out_format, "The output's format instead of by --out's name")
      ->check(CLI::IsMember({"auto", "anipose", "opencv", "dlt", "mcsc"}));
  convert->callback([options] {
    camera::Calibration calibration = LoadCalibration(options->input);
    if (!options->origin.empty()) {
      OrThrow(
          camera::DeclareDltOrigin(calibration, *camera::ParsePixelOrigin(options->origin), /*require_height=*/true));
    }
    if (options->scale != 1) {
      for (camera::Camera& c : calibration.cameras) c = c.WithWorldScaled(options->scale);
    }
    std::vector<std::string> notes = calibration.notes;
    const auto written = OrThrow(camera::WriteCalibration(calibration, options->out,
                                                          *camera::ParseCalibrationFormat(options->out_format), notes));
    for (const std::string& note : notes) fmt::print(stderr, "note: {}\n", note);
    for (const std::string& path : written)
      fmt::print(stderr, "wrote {} cameras to {}\n", calibration.cameras.size(), path);
  });
  AddCalibSelfcalCommand(*calib);
}

}  // namespace chiro::cli
