// chiro mocap convert: motion capture (Acclaim ASF/AMC, BVH) to a pose table for the GPDM.
#include <fmt/core.h>

#include <memory>

#include "app/cli/cli_support.h"
#include "core/io/csv_matrix.h"
#include "core/io/motion_capture.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct MocapOptions {
  std::string input, asf, frames, exclude, out;
  bool root_differences = false;
};

void Run(const MocapOptions& o) {
  const bool bvh = util::EndsWith(o.input, ".bvh") || util::EndsWith(o.input, ".BVH");
  if (!bvh && !util::EndsWith(o.input, ".amc") && !util::EndsWith(o.input, ".AMC")) {
    throw CommandError(o.input + ": expected an Acclaim .amc motion or a .bvh file");
  }
  if (!bvh && o.asf.empty()) throw CommandError("an .amc motion needs its skeleton: pass --asf SKELETON.asf");
  const io::MotionChannels motion =
      bvh ? OrThrow(io::ReadBvh(o.input)) : OrThrow(io::ReadAmc(o.input, OrThrow(io::ReadAsf(o.asf))));
  io::MotionSelection selection;
  if (!o.frames.empty()) OrThrow(io::ParseFrameRange(o.frames, selection));
  for (const std::string& e : util::SplitFields(o.exclude, ','))
    if (!e.empty()) selection.exclude.push_back(e);
  selection.root_differences = o.root_differences;
  const io::MotionChannels selected = OrThrow(io::SelectMotion(motion, selection));
  OrThrow(io::WriteCsvMatrix(o.out, {selected.names, selected.values}));
  fmt::print(stderr, "{} frames x {} channels (of {} x {}); wrote {}\n", selected.values.rows(), selected.values.cols(),
             motion.values.rows(), motion.values.cols(), o.out);
}

}  // namespace

void AddMocapCommand(CLI::App& app) {
  CLI::App* mocap = app.add_subcommand("mocap", "Motion capture data");
  mocap->require_subcommand(1);
  auto o = std::make_shared<MocapOptions>();
  CLI::App* convert = mocap->add_subcommand("convert", "Convert an ASF/AMC or BVH motion to a CSV of channels");
  convert->add_option("input", o->input, "IN.amc or IN.bvh")->required();
  convert->add_option("--asf", o->asf, "The AMC motion's ASF skeleton");
  convert->add_option("--frames", o->frames, "START:END or START:STEP:END (1-based, inclusive), e.g. 1:2:260");
  convert->add_option("--exclude", o->exclude, "Bones or channels to drop, comma-separated");
  convert->add_flag("--root-differences", o->root_differences, "Replace the root translation by frame differences");
  convert->add_option("--out", o->out, "POSES.csv")->required();
  convert->callback([o] { Run(*o); });
}

}  // namespace chiro::cli
