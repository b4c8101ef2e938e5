// Every options struct's Check(): the defaults pass, and each bad field is refused by its name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/camera/calibration.h"
#include "core/camera/epipolar.h"
#include "core/camera/triangulation.h"
#include "core/demo/demo_project.h"
#include "core/filter/estimator.h"
#include "core/gpdm/sampling.h"
#include "core/kinematics/skeleton_file.h"
#include "core/labelling/label_policy.h"
#include "core/labelling/labelling_session.h"
#include "core/labelling/simulated_annotator.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"
#include "core/synth/h264_writer.h"
#include "core/synth/observations.h"
#include "core/video/blob_centroid.h"
#include "core/video/blob_search.h"
#include "core/video/frame_loader.h"

namespace chiro {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The field a Check() refused (its message's first word); "passed" when it passed.
template <typename T>
std::string Refused(const util::Expected<T>& checked) {
  if (checked) return "passed";
  const std::string& message = checked.error().message;
  return message.substr(0, message.find(' '));
}

// The same for the defaults with one change (structs with members that designated initialisers cannot leave out).
template <typename Options, typename Change>
std::string RefusedWith(Change change) {
  Options options;
  change(options);
  return Refused(options.Check());
}

TEST(OptionsCheck, Triangulation) {
  EXPECT_EQ(Refused(camera::TriangulationOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(camera::TriangulationOptions{.max_iterations = 0}.Check()), "passed");  // linear only
  EXPECT_EQ(camera::TriangulationOptions{.max_iterations = -1}.Check().error().message,
            "max_iterations must not be negative (is -1)");
}

TEST(OptionsCheck, Epipolar) {
  EXPECT_EQ(Refused(camera::EpipolarOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(camera::EpipolarOptions{.near_m = 0}.Check()), "near_m");
  EXPECT_EQ(Refused(camera::EpipolarOptions{.near_m = 2, .far_m = 1}.Check()), "far_m");
  EXPECT_EQ(Refused(camera::EpipolarOptions{.far_m = kInf}.Check()), "far_m");
  EXPECT_EQ(Refused(camera::EpipolarOptions{.samples = 1}.Check()), "samples");
  EXPECT_EQ(Refused(camera::EpipolarOptions{.margin = -0.1}.Check()), "margin");
}

TEST(OptionsCheck, CalibrationRead) {
  EXPECT_EQ(Refused(camera::CalibrationReadOptions{}.Check()), "passed");
  using Read = camera::CalibrationReadOptions;
  EXPECT_EQ(RefusedWith<Read>([](Read& o) { o.image_size = {1280, 720}; }), "passed");
  EXPECT_EQ(RefusedWith<Read>([](Read& o) { o.image_size = {1280, 0}; }), "image_size");
  EXPECT_EQ(RefusedWith<Read>([](Read& o) { o.image_size = {-1, -1}; }), "image_size");
  Read bad;
  bad.image_size = {0, 720};
  EXPECT_EQ(Refused(camera::ReadCalibration({"missing.toml"}, bad)), "image_size");  // before any file is looked at
}

TEST(OptionsCheck, Flight) {
  EXPECT_EQ(Refused(synth::FlightOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(synth::FlightOptions{.wingbeat_hz = 0}.Check()), "passed");  // a glide
  EXPECT_EQ(synth::FlightOptions{.fps = 0}.Check().error().message, "fps must be finite and positive (is 0)");
  EXPECT_EQ(Refused(synth::FlightOptions{.fps = kInf}.Check()), "fps");
  EXPECT_EQ(Refused(synth::FlightOptions{.seconds = -1}.Check()), "seconds");
  EXPECT_EQ(Refused(synth::FlightOptions{.speed_m_per_s = kNan}.Check()), "speed_m_per_s");
  EXPECT_EQ(Refused(synth::FlightOptions{.wingbeat_hz = -8}.Check()), "wingbeat_hz");
  EXPECT_EQ(Refused(synth::FlightOptions{.altitude_m = kInf}.Check()), "altitude_m");
}

TEST(OptionsCheck, Observation) {
  EXPECT_EQ(Refused(synth::ObservationOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(synth::ObservationOptions{.noise_px = 0.5, .dropout = 0.99}.Check()), "passed");
  EXPECT_EQ(Refused(synth::ObservationOptions{.noise_px = -1}.Check()), "noise_px");
  EXPECT_EQ(Refused(synth::ObservationOptions{.noise_px = kNan}.Check()), "noise_px");
  EXPECT_EQ(Refused(synth::ObservationOptions{.dropout = 1}.Check()), "dropout");
  EXPECT_EQ(Refused(synth::ObservationOptions{.dropout = -0.1}.Check()), "dropout");
}

TEST(OptionsCheck, VideoRender) {
  EXPECT_EQ(Refused(synth::VideoRenderOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(synth::VideoRenderOptions{.background_grey = 256}.Check()), "background_grey");
  EXPECT_EQ(Refused(synth::VideoRenderOptions{.noise_grey = -1}.Check()), "noise_grey");
  EXPECT_EQ(Refused(synth::VideoRenderOptions{.marker_radius_px = 0}.Check()), "marker_radius_px");
  EXPECT_EQ(Refused(synth::VideoRenderOptions{.keyframe_interval = 0}.Check()), "keyframe_interval");
  EXPECT_EQ(Refused(synth::VideoRenderOptions::RealismOff().Check()), "passed");
  using Video = synth::VideoRenderOptions;
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.reference_depth_m = -1; }), "realism.reference_depth_m");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.dot_light_grey = 0; }), "realism.dot_light_grey");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.psf_sigma_px = 0; }), "realism.psf_sigma_px");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.exposure_s = kNan; }), "realism.exposure_s");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.additive_dots = false; }), "realism.exposure_s");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.shot_noise_gain = -0.1; }), "realism.shot_noise_gain");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.static_distractors = -1; }), "realism.static_distractors");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.moving_distractors = 1001; }), "realism.moving_distractors");
  EXPECT_EQ(RefusedWith<Video>([](Video& o) { o.realism.distractor_speed_px_per_s = kInf; }),
            "realism.distractor_speed_px_per_s");
}

TEST(OptionsCheck, H264) {
  EXPECT_EQ(Refused(synth::H264Options{}.Check()), "passed");
  EXPECT_EQ(Refused(synth::H264Options{.fps = -120}.Check()), "fps");
  EXPECT_EQ(Refused(synth::H264Options{.keyframe_interval = 0}.Check()), "keyframe_interval");
  EXPECT_EQ(Refused(synth::H264Options{.crf = 52}.Check()), "crf");
  EXPECT_EQ(Refused(synth::H264Options{.crf = -1}.Check()), "crf");
}

TEST(OptionsCheck, Hmc) {
  EXPECT_EQ(Refused(gpdm::HmcOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.length = -1}.Check()), "length");
  EXPECT_EQ(gpdm::HmcOptions{.samples = 0}.Check().error().message, "samples must be at least 1 (is 0)");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.burn_in = -1}.Check()), "burn_in");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.leapfrog_steps = 0}.Check()), "leapfrog_steps");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.step_size = 0}.Check()), "step_size");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.adaptation_block = 0}.Check()), "adaptation_block");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.max_adaptation_blocks = -1}.Check()), "max_adaptation_blocks");
  EXPECT_EQ(Refused(gpdm::HmcOptions{.max_adaptation_blocks = 0}.Check()), "passed");  // no warm-up
}

TEST(OptionsCheck, Snap) {
  EXPECT_EQ(Refused(video::SnapOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(video::SnapOptions{.fraction = 1}.Check()), "fraction");
  EXPECT_EQ(Refused(video::SnapOptions{.fraction = -0.5}.Check()), "fraction");
  EXPECT_EQ(Refused(video::SnapOptions{.min_contrast = 0}.Check()), "min_contrast");
}

TEST(OptionsCheck, Blob) {
  EXPECT_EQ(Refused(video::BlobOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(video::BlobOptions{.fraction = 1}.Check()), "fraction");
  EXPECT_EQ(Refused(video::BlobOptions{.min_contrast = 0}.Check()), "min_contrast");
  EXPECT_EQ(Refused(video::BlobOptions{.min_contrast = kInf}.Check()), "min_contrast");
  EXPECT_EQ(Refused(video::BlobOptions{.min_area_px = 0}.Check()), "min_area_px");
  EXPECT_EQ(Refused(video::BlobOptions{.min_area_px = 5, .max_area_px = 4}.Check()), "max_area_px");
  EXPECT_EQ(Refused(video::BlobOptions{.max_elongation = 0.9}.Check()), "max_elongation");
  EXPECT_EQ(Refused(video::BlobOptions{.max_elongation = kNan}.Check()), "max_elongation");
  EXPECT_EQ(Refused(video::BlobOptions{.threshold_levels = 0}.Check()), "threshold_levels");
  EXPECT_EQ(Refused(video::BlobOptions{.threshold_levels = 17}.Check()), "threshold_levels");
}

TEST(OptionsCheck, Loader) {
  EXPECT_EQ(Refused(video::LoaderOptions{}.Check()), "passed");
  using Loader = video::LoaderOptions;
  EXPECT_EQ(RefusedWith<Loader>([](Loader& o) { o.threads = 0; }), "threads");
  EXPECT_EQ(RefusedWith<Loader>([](Loader& o) { o.prefetch_ahead = -1; }), "prefetch_ahead");
  EXPECT_EQ(RefusedWith<Loader>([](Loader& o) { o.prefetch_behind = -1; }), "prefetch_behind");
}

TEST(OptionsCheck, Demo) {
  EXPECT_EQ(Refused(demo::DemoOptions{}.Check()), "passed");
  EXPECT_EQ(Refused(demo::DemoOptions{.cameras = 1}.Check()), "cameras");
  EXPECT_EQ(Refused(demo::DemoOptions{.seconds = 0}.Check()), "seconds");
  EXPECT_EQ(Refused(demo::DemoOptions{.fps = kNan}.Check()), "fps");
  EXPECT_EQ(Refused(demo::DemoOptions{.labelled_frames = -1}.Check()), "labelled_frames");
  // Refused before the folder is touched.
  EXPECT_EQ(Refused(demo::EnsureDemoProject("/nonexistent/demo", {.cameras = 0})), "cameras");
}

TEST(OptionsCheck, Labelling) {
  EXPECT_EQ(Refused(labelling::LabellingOptions{}.Check()), "passed");
  using Labelling = labelling::LabellingOptions;
  EXPECT_EQ(RefusedWith<Labelling>([](Labelling& o) { o.min_markers_to_start = 0; }), "min_markers_to_start");
  EXPECT_EQ(RefusedWith<Labelling>([](Labelling& o) { o.accepted_noise_scale = 0; }), "accepted_noise_scale");
  EXPECT_EQ(RefusedWith<Labelling>([](Labelling& o) { o.max_replay_frames = -1; }), "max_replay_frames");
}

TEST(OptionsCheck, LabelPolicyAndAnnotator) {
  EXPECT_EQ(Refused(labelling::LabelPolicy{}.Check()), "passed");
  EXPECT_EQ(Refused(labelling::LabelPolicy{.gate_probability = 1}.Check()), "gate_probability");
  EXPECT_EQ(Refused(labelling::LabelPolicy{.snap_probability = 0}.Check()), "snap_probability");
  EXPECT_EQ(Refused(labelling::LabelPolicy{.unguided_snap_radius_px = 0}.Check()), "unguided_snap_radius_px");

  using Annotator = labelling::AnnotatorOptions;
  EXPECT_EQ(Refused(Annotator{}.Check()), "passed");
  EXPECT_EQ(RefusedWith<Annotator>([](Annotator& o) { o.tolerance_px = 0; }), "tolerance_px");
  EXPECT_EQ(RefusedWith<Annotator>([](Annotator& o) { o.click_noise_px = -0.5; }), "click_noise_px");
  EXPECT_EQ(RefusedWith<Annotator>([](Annotator& o) { o.click_noise_px = 0; }), "passed");  // exact clicks
  Annotator annotator;
  annotator.policy.snap_probability = 1;
  EXPECT_EQ(annotator.Check().error().message, "policy.snap_probability must be in (0, 1) (is 1)");
}

TEST(OptionsCheck, SigmaPoints) {
  using Sigma = filter::SigmaPointOptions;
  EXPECT_EQ(Refused(Sigma{}.Check()), "passed");
  EXPECT_EQ(Refused(Sigma{.weights = filter::SigmaWeights::kMerwe, .alpha = 1e-3}.Check()), "passed");
  EXPECT_EQ(Refused(Sigma{.lambda = 0, .alpha = 1, .beta = 0, .kappa = 0}.Check()), "passed");  // the edges
  EXPECT_EQ(Refused(Sigma{.lambda = -1}.Check()), "lambda");
  EXPECT_EQ(Refused(Sigma{.lambda = kInf}.Check()), "lambda");
  EXPECT_EQ(Sigma{.alpha = 0}.Check().error().message, "alpha must be in (0, 1] (is 0)");
  EXPECT_EQ(Refused(Sigma{.alpha = 1.5}.Check()), "alpha");
  EXPECT_EQ(Refused(Sigma{.alpha = kNan}.Check()), "alpha");
  EXPECT_EQ(Refused(Sigma{.beta = -0.5}.Check()), "beta");
  EXPECT_EQ(Refused(Sigma{.beta = kNan}.Check()), "beta");
  EXPECT_EQ(Refused(Sigma{.kappa = -3}.Check()), "kappa");
  EXPECT_EQ(Refused(Sigma{.kappa = kInf}.Check()), "kappa");
}

TEST(OptionsCheck, ProcessNoise) {
  using Noise = filter::ProcessNoiseOptions;
  EXPECT_EQ(Refused(Noise{}.Check()), "passed");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.group_sigma_deg = {{1, 8}, {5, 0.5}}; }), "passed");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.translation_sigma_mm = 10; }), "passed");
  Noise zeroth;
  zeroth.group_sigma_deg[0] = 5;
  EXPECT_EQ(zeroth.Check().error().message, "group_sigma_deg must name groups counted from 1 (is 0)");
  Noise negative;
  negative.group_sigma_deg = {{1, 8}, {3, -2}};
  EXPECT_EQ(negative.Check().error().message, "group_sigma_deg must be finite and positive in group 3 (is -2)");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.group_sigma_deg[2] = 0; }), "group_sigma_deg");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.group_sigma_deg[2] = kInf; }), "group_sigma_deg");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.translation_sigma_mm = 0; }), "translation_sigma_mm");
  EXPECT_EQ(RefusedWith<Noise>([](Noise& o) { o.translation_sigma_mm = kNan; }), "translation_sigma_mm");
}

TEST(OptionsCheck, Estimator) {
  using Estimator = filter::EstimatorOptions;
  EXPECT_EQ(Refused(Estimator{}.Check()), "passed");
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.divergence_nis_per_row = kInf; }), "passed");  // never
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.pixel_noise_px = 0; }), "pixel_noise_px");
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.pixel_noise_px = kInf; }), "pixel_noise_px");
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.divergence_nis_per_row = 0; }), "divergence_nis_per_row");
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.divergence_nis_per_row = kNan; }), "divergence_nis_per_row");
  // The members' checks, under the member's name.
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.sigma.alpha = 2; }), "sigma.alpha");
  EXPECT_EQ(RefusedWith<Estimator>([](Estimator& o) { o.process.translation_sigma_mm = -1; }),
            "process.translation_sigma_mm");
  Estimator estimator;
  estimator.process.group_sigma_deg[-1] = 4;
  EXPECT_EQ(estimator.Check().error().message, "process.group_sigma_deg must name groups counted from 1 (is -1)");
  // The estimator's constructor is an entry point: bad options there are the caller's bug.
  Estimator bad;
  bad.sigma.lambda = -1;
  EXPECT_DEATH(filter::SkeletonEstimator(kinematics::BuiltinBat(), {}, bad), "sigma.lambda must be finite");
}

}  // namespace
}  // namespace chiro
