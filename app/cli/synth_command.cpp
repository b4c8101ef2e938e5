// chiro synth: a synthetic flight in a synthetic rig, written as a user's files.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <sstream>

#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "core/io/dltdv_points.h"
#include "core/kinematics/skeleton_file.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"
#include "core/synth/observations.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct SynthOptions {
  std::string out;
  double fps = 120;
  int cameras = 21;
  double seconds = 1;
  double noise_px = 0;
  double dropout = 0;
  double speed = 2.5;
  double wingbeat = 8;
  unsigned seed = 1;
  bool video = false;
  RenderFlags render;
};

// frame, time, then every DOF with its unit in the column name.
std::string TruthCsv(const kinematics::Skeleton& s, const synth::Flight& flight) {
  std::ostringstream out;
  out << "frame,time_s";
  for (int d = 0; d < s.num_dof(); ++d) {
    out << "," << s.dof_name(d) << (s.dof_row(d).type == kinematics::JointType::kPrismatic ? "_m" : "_rad");
  }
  out << "\n";
  for (int f = 0; f < flight.num_frames(); ++f) {
    out << f << "," << util::FormatDouble(flight.times_s[static_cast<size_t>(f)]);
    for (int d = 0; d < s.num_dof(); ++d) out << "," << util::FormatDouble(flight.q(f, d));
    out << "\n";
  }
  return out.str();
}

void Run(const SynthOptions& o) {
  const synth::FlightOptions flight_options{
      .fps = o.fps, .seconds = o.seconds, .speed_m_per_s = o.speed, .wingbeat_hz = o.wingbeat, .seed = o.seed};
  OrThrowFlags(
      flight_options.Check(),
      {{"fps", "--fps"}, {"seconds", "--seconds"}, {"speed_m_per_s", "--speed"}, {"wingbeat_hz", "--wingbeat-hz"}});
  const synth::ObservationOptions observe{.noise_px = o.noise_px, .dropout = o.dropout, .seed = o.seed};
  OrThrowFlags(observe.Check(), {{"noise_px", "--noise-px"}, {"dropout", "--dropout"}});
  synth::VideoRenderOptions render = RenderOptionsFromFlags(o.render);
  render.seed = o.seed;  // the videos' noise and distractors
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = MakeCheckedRig({.num_cameras = o.cameras});
  const synth::Flight flight = synth::SynthesiseFlight(bat, flight_options);
  const camera::PointTracks2d tracks = synth::ObserveFlight(bat, flight, cameras, observe);

  std::filesystem::create_directories(o.out);
  std::vector<std::string> notes;
  OrThrow(util::WriteTextFile(o.out + "/calibration.toml", OrThrow(camera::FormatAniposeToml({cameras, {}}, notes))));
  OrThrow(io::WriteXypts(o.out + "/xypts.csv", tracks));
  OrThrow(util::WriteTextFile(o.out + "/truth.csv", TruthCsv(bat, flight)));
  OrThrow(util::WriteTextFile(o.out + "/skeleton.json", kinematics::FormatSkeletonJson(bat)));
  if (o.video) {
    std::filesystem::create_directories(o.out + "/videos");
    for (size_t k = 0; k < cameras.size(); ++k) {
      fmt::print(stderr, "\rrendering videos: {} ({}/{})   ", cameras[k].name(), k + 1, cameras.size());
      const std::string video = o.out + "/videos/" + cameras[k].name() + ".mp4";
      OrThrow(synth::WriteFlightVideo(bat, flight, cameras[k], o.fps, video, render));
    }
    fmt::print(stderr, "\n");
  }
  const Eigen::Index labels = (tracks.values.array() == tracks.values.array()).count() / 2;
  fmt::print(stderr,
             "{} frames at {} fps, {} cameras: {} labels of {} possible; wrote {}/calibration.toml, xypts.csv, "
             "truth.csv, skeleton.json\n",
             flight.num_frames(), o.fps, o.cameras, labels, tracks.values.size() / 2, o.out);
}

}  // namespace

void AddSynthCommand(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  CLI::App* synth = app.add_subcommand("synth", "Synthesise a bat flight filmed by a camera rig");
  synth->add_option("--out", o->out, "Output folder")->required();
  synth->add_option("--fps", o->fps, "Frame rate")->capture_default_str()->check(CLI::PositiveNumber);
  synth->add_option("--cameras", o->cameras, "Number of cameras")->capture_default_str();
  synth->add_option("--seconds", o->seconds, "Duration")->capture_default_str()->check(CLI::PositiveNumber);
  synth->add_option("--noise-px", o->noise_px, "Gaussian pixel noise (standard deviation)")->capture_default_str();
  synth->add_option("--dropout", o->dropout, "Probability that a label is missing")->capture_default_str();
  synth->add_option("--speed", o->speed, "Flight speed, m/s (the flight is centred on the rig)")->capture_default_str();
  synth->add_option("--wingbeat-hz", o->wingbeat, "Wingbeat frequency")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  synth->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  CLI::Option* video =
      synth->add_flag("--video", o->video, "Also render one H.264 video per camera to OUT/videos/<camera>.mp4");
  AddRenderFlags(*synth, o->render, video);
  synth->callback([o] { Run(*o); });
}

}  // namespace chiro::cli
