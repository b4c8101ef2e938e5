// chiro synth: a synthetic flight in a synthetic rig, written as a user's files; or the calibration light filmed by
// the rig (--calibration-video).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "core/calib/mcsc_points.h"
#include "core/io/dltdv_points.h"
#include "core/kinematics/skeleton_file.h"
#include "core/synth/calibration_video.h"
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
  std::string calibration_video;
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

// frame, time, the light's position.
std::string LightPathCsv(const Eigen::Matrix3Xd& path, double fps) {
  std::ostringstream out;
  out << "frame,time_s,x_m,y_m,z_m\n";
  for (Eigen::Index f = 0; f < path.cols(); ++f) {
    out << f << "," << util::FormatDouble(static_cast<double>(f) / fps);
    for (int i = 0; i < 3; ++i) out << "," << util::FormatDouble(path(i, f));
    out << "\n";
  }
  return out.str();
}

// The exact pixels of the light in every camera, as MultiCamSelfCal's point files (no lens files: the truth is in
// calibration.toml).
calib::McscPoints TruthPoints(const std::vector<camera::Camera>& cameras, const Eigen::Matrix3Xd& path) {
  calib::McscPoints truth{calib::LightPoints::Empty(static_cast<int>(cameras.size()), static_cast<int>(path.cols())),
                          {}};
  for (size_t c = 0; c < cameras.size(); ++c) {
    truth.points.cameras[c] = cameras[c].name();
    truth.points.sizes[c] = cameras[c].image_size();
  }
  synth::CalibrationLightPixels(cameras, path, truth.points.u, truth.points.v);
  return truth;
}

// DIR/videos/<camera>.mp4, and the truth: DIR/light_path.csv, DIR/calibration.toml, DIR/truth/ (the pixels).
void RunCalibrationVideo(const SynthOptions& o) {
  const std::string& dir = o.calibration_video;
  const synth::CalibrationVideoOptions video{
      .frames = static_cast<int>(std::lround(o.seconds * o.fps)), .fps = o.fps, .seed = o.seed};
  OrThrowFlags(video.Check(), {{"frames", "--seconds"}, {"fps", "--fps"}});
  const std::vector<camera::Camera> cameras = MakeCheckedRig({.num_cameras = o.cameras});
  const Eigen::Matrix3Xd path = synth::CalibrationLightPath(video);
  std::filesystem::create_directories(dir + "/videos");
  std::filesystem::create_directories(dir + "/truth");
  std::vector<std::string> notes;
  OrThrow(util::WriteTextFile(dir + "/calibration.toml", OrThrow(camera::FormatAniposeToml({cameras, {}}, notes))));
  OrThrow(util::WriteTextFile(dir + "/light_path.csv", LightPathCsv(path, o.fps)));
  const calib::McscPoints truth = TruthPoints(cameras, path);
  OrThrow(calib::WriteMcscPoints(truth, dir + "/truth"));
  OrThrow(synth::WriteCalibrationVideos(cameras, path, dir + "/videos", video, StderrProgress("calibration video")));
  const Eigen::Index seen = (truth.points.u.array() == truth.points.u.array()).count();
  fmt::print(stderr,
             "\n{} frames at {} fps, {} cameras: the light in view {} times of {}; wrote {}/videos, light_path.csv, "
             "calibration.toml, truth/\n",
             video.frames, o.fps, o.cameras, seen, truth.points.u.size(), dir);
}

void Run(const SynthOptions& o) {
  if (!o.calibration_video.empty()) RunCalibrationVideo(o);
  if (o.out.empty()) {
    if (o.calibration_video.empty()) throw CommandError("expected --out DIR (a flight) or --calibration-video DIR");
    return;
  }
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
  synth->add_option("--out", o->out, "Output folder of the flight");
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
  synth->add_option("--calibration-video", o->calibration_video,
                    "Film one light moving through the rig's volume: DIR/videos/<camera>.mp4, with the truth in "
                    "DIR/light_path.csv, DIR/calibration.toml and DIR/truth/ (MultiCamSelfCal point files)");
  synth->callback([o] { Run(*o); });
}

}  // namespace chiro::cli
