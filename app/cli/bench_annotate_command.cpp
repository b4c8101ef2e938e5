// chiro bench annotate: how many actions a careful annotator needs per frame,
// with no guidance, with reprojection (DLTdv / Label3D) and with the filter.
//
// A synthetic flight (as chiro synth) is labelled by the simulated annotator
// (core/labelling/simulated_annotator.h) through the workbench's own labelling
// controller. Prints a summary; --json writes every figure.
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/annotate_on_pixels.h"
#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "app/cli/track_support.h"
#include "core/filter/gpdm_prior.h"
#include "core/gpdm/model_file.h"
#include "core/labelling/simulated_annotator.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/observations.h"
#include "core/util/text.h"

namespace chiro::cli {
namespace {

struct AnnotateOptions {
  int cameras = 21;
  double fps = 120;
  double seconds = 1;
  std::string guidance = "filter";
  std::string method = "isc";
  double tolerance_px = 2;
  double click_noise_px = 0.5;
  double filter_pixel_noise_px = 1;
  double accepted_noise_scale = 3;
  std::string translation = "damped-velocity";
  std::string rotation = "constant-velocity";
  std::string gpdm_model;
  std::optional<int> prior_after_frames;
  int prior_every_frames = labelling::OnlinePriorOptions{}.refit_every_frames;
  int prior_validation_frames = labelling::OnlinePriorOptions{}.validation_frames;
  bool no_joint_limits = false;
  bool limits_before_prior = false;
  std::string process_noise;
  bool video = false;
  RenderFlags render;
  std::string click = "worst";
  unsigned seed = 1;
  std::string json;
};

nlohmann::json Effort(const std::vector<labelling::FrameEffort>& frames) {
  std::vector<double> all, first, rest, ms_per_action;
  int clicks = 0, absent = 0, accepts = 0, flagged = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const double actions = frames[f].actions();
    all.push_back(actions);
    (f < 5 ? first : rest).push_back(actions);
    if (actions > 0) ms_per_action.push_back(frames[f].guidance_ms / actions);
    clicks += frames[f].clicks;
    absent += frames[f].absent_marks;
    accepts += frames[f].accept_all;
    flagged += frames[f].flagged;
  }
  double rest_mean = 0;
  for (double a : rest) rest_mean += a / static_cast<double>(rest.size());
  return {{"median_actions_per_frame", Median(all)},
          {"first_five_frames", first},
          {"rest_median_actions_per_frame", rest.empty() ? 0.0 : Median(rest)},
          {"rest_mean_actions_per_frame", rest_mean},
          {"rest_max_actions_per_frame", rest.empty() ? 0.0 : *std::max_element(rest.begin(), rest.end())},
          {"clicks", clicks},
          {"absent_marks", absent},
          {"accept_all_actions", accepts},
          {"flagged_clicks", flagged},
          {"actions_per_frame", all},
          {"guidance_ms_per_action_median", ms_per_action.empty() ? 0.0 : Median(ms_per_action)}};
}

// Per estimation group: clicks, and how good the first look at each frame was.
nlohmann::json GroupFigures(const kinematics::Skeleton& bat, const labelling::AnnotationResult& result, int frames) {
  nlohmann::json groups = nlohmann::json::array();
  for (int g = 1; g <= bat.num_groups(); ++g) {
    const int clicks = result.clicks_per_group[static_cast<size_t>(g - 1)];
    const std::vector<double>& errors = result.first_look_error_px[static_cast<size_t>(g - 1)];
    const std::vector<double>& nees = result.first_look_nees[static_cast<size_t>(g - 1)];
    groups.push_back({{"group", g},
                      {"name", bat.group_names()[static_cast<size_t>(g - 1)]},
                      {"markers", bat.GroupMarkers(g).size()},
                      {"clicks", clicks},
                      {"clicks_per_frame", static_cast<double>(clicks) / frames},
                      {"first_look_median_error_px", errors.empty() ? 0.0 : Median(errors)},
                      {"first_look_median_nees", nees.empty() ? 0.0 : Median(nees)},
                      {"first_look_markers_right_share",
                       result.first_look_markers[static_cast<size_t>(g - 1)]
                           ? static_cast<double>(result.first_look_markers_right[static_cast<size_t>(g - 1)]) /
                                 result.first_look_markers[static_cast<size_t>(g - 1)]
                           : 0.0}});
  }
  return groups;
}

// When the given prior (--gpdm-model) failed its check (null: it did not, or none was given).
nlohmann::json GivenPriorDropped(const labelling::AnnotationResult& result) {
  if (!result.given_prior_dropped) return nullptr;
  return {{"labelled_frames", result.given_prior_dropped->labelled_frames},
          {"reason", result.given_prior_dropped->description}};
}

// The frames from the first prior fitted online on: the figures the prior is for (null: none was fitted).
nlohmann::json WithPrior(const labelling::AnnotationResult& result) {
  int from = -1;
  for (const labelling::OnlinePriorFit& fit : result.prior_fits) {
    if (fit.first_frame >= 0) {
      from = fit.first_frame;
      break;
    }
  }
  if (from < 0 || from >= static_cast<int>(result.frames.size())) return nullptr;
  std::vector<double> actions;
  for (size_t f = static_cast<size_t>(from); f < result.frames.size(); ++f)
    actions.push_back(result.frames[f].actions());
  std::vector<double> error_px;
  for (size_t g = 0; g < result.first_look_error_px.size(); ++g) {
    std::vector<double> later;
    for (size_t i = 0; i < result.first_look_error_px[g].size(); ++i)
      if (result.first_look_frame[g][i] >= from) later.push_back(result.first_look_error_px[g][i]);
    error_px.push_back(later.empty() ? 0.0 : Median(later));
  }
  return {{"from_frame", from},
          {"median_actions_per_frame", Median(actions)},
          {"first_look_median_error_px_per_group", error_px}};
}

void PrintAnnotation(const AnnotateOptions& o, bool filter_guidance, const labelling::AnnotationResult& result,
                     int frames, const nlohmann::json& effort, const nlohmann::json& groups) {
  fmt::print("guidance {} ({}), {} cameras, {} fps, {} frames, click order {}\n", o.guidance, o.method, o.cameras,
             o.fps, frames, o.click);
  fmt::print("actions per frame: median {}, after the first five: median {} mean {:.2f} max {}\n",
             effort["median_actions_per_frame"].get<double>(), effort["rest_median_actions_per_frame"].get<double>(),
             effort["rest_mean_actions_per_frame"].get<double>(), effort["rest_max_actions_per_frame"].get<double>());
  fmt::print("labels: RMS {:.3f} px against the truth, {:.4f} beyond {} px, {} missed, {} spurious\n",
             result.label_rmse_px, result.share_beyond_tolerance, o.tolerance_px, result.missed, result.spurious);
  for (const auto& g : groups) {
    fmt::print("  group {} {:<26} {:>6.2f} clicks per frame", g["group"].get<int>(), g["name"].get<std::string>(),
               g["clicks_per_frame"].get<double>());
    if (filter_guidance) {
      fmt::print("; first look: median error {:.2f} px, NEES {:.2f}, markers right in all cameras {:.0f}%",
                 g["first_look_median_error_px"].get<double>(), g["first_look_median_nees"].get<double>(),
                 100 * g["first_look_markers_right_share"].get<double>());
    }
    fmt::print("\n");
  }
  fmt::print("guidance time per action: median {:.2f} ms\n", effort["guidance_ms_per_action_median"].get<double>());
  if (const nlohmann::json with_prior = WithPrior(result); !with_prior.is_null()) {
    fmt::print("with the prior (frames {} on): actions per frame median {}; first look median error per group",
               with_prior["from_frame"].get<int>(), with_prior["median_actions_per_frame"].get<double>());
    for (double e : with_prior["first_look_median_error_px_per_group"]) fmt::print(" {:.2f}", e);
    fmt::print(" px\n");
  }
  if (const auto& dropped = result.given_prior_dropped)
    fmt::print("given prior dropped at {} labelled frames: {}\n", dropped->labelled_frames, dropped->description);
  for (const labelling::OnlinePriorFit& fit : result.prior_fits) {
    if (fit.first_frame < 0)
      fmt::print("prior refused at {} labelled frames: {}\n", fit.labelled_frames, fit.description);
    else
      fmt::print("prior fitted at {} labelled frames ({:.0f} ms), predicting from frame {}: {}\n", fit.labelled_frames,
                 fit.ms, fit.first_frame, fit.description);
  }
}

// A prior (periodic, gpdm) is learned online from the frames labelled so far, as in the workbench, or a GPDM
// is given (--gpdm-model) and predicts from the start until it fails its check on the labelled frames; before the
// first fit the joint angles are predicted by constant velocity, the guidance's default.
void SetRotationModel(const AnnotateOptions& o, const kinematics::Skeleton& bat, labelling::LabellingOptions& options,
                      labelling::AnnotatorOptions& annotator) {
  const filter::RotationModel model = OrThrow(tracking::ParseRotationModel(o.rotation));
  const bool prior = model == filter::RotationModel::kPeriodic || model == filter::RotationModel::kGpdm;
  if (!o.gpdm_model.empty() && model != filter::RotationModel::kGpdm)
    throw CommandError("--gpdm-model needs --rotation gpdm");
  options.estimator.process.rotation_model = prior ? filter::RotationModel::kConstantVelocity : model;
  if (!prior) return;
  if (!o.gpdm_model.empty())
    options.estimator.rotation_prior =
        OrThrow(filter::GpdmPrior::Create(bat, OrThrow(gpdm::ReadModelFile(o.gpdm_model))));
  labelling::OnlinePriorOptions online;
  online.model = model;
  online.fps = o.fps;
  online.first_fit_frames = o.prior_after_frames;
  online.refit_every_frames = o.prior_every_frames;
  online.validation_frames = o.prior_validation_frames;
  annotator.online_prior = online;
}

nlohmann::json PriorFits(const labelling::AnnotationResult& result) {
  nlohmann::json fits = nlohmann::json::array();
  for (const labelling::OnlinePriorFit& fit : result.prior_fits) {
    fits.push_back({{"labelled_frames", fit.labelled_frames},
                    {"first_frame", fit.first_frame},
                    {"description", fit.description},
                    {"ms", fit.ms}});
  }
  return fits;
}

void Run(const AnnotateOptions& o) {
  const auto guidance = labelling::ParseGuidance(o.guidance);
  if (!guidance) throw CommandError("--guidance '" + o.guidance + "': expected none, reproject or filter");
  const auto method = filter::ParseMethod(o.method);
  if (!method) throw CommandError("--method '" + o.method + "': expected isc, ci or std");
  const synth::FlightOptions flight_options{.fps = o.fps, .seconds = o.seconds, .seed = o.seed};
  OrThrowFlags(flight_options.Check(), {{"fps", "--fps"}, {"seconds", "--seconds"}});
  labelling::LabellingOptions options;  // the guidance defaults, then the options given
  options.guidance = *guidance;
  options.estimator.method = *method;
  options.estimator.pixel_noise_px = o.filter_pixel_noise_px;
  options.accepted_noise_scale = o.accepted_noise_scale;
  options.estimator.process.translation_model = OrThrow(tracking::ParseTranslationModel(o.translation));
  options.estimator.joint_limits = !o.no_joint_limits;
  options.limits_before_prior = o.limits_before_prior;
  if (!o.process_noise.empty()) OrThrow(filter::ParseProcessNoiseOverrides(o.process_noise, options.estimator.process));
  OrThrowFlags(options.Check(), {{"accepted_noise_scale", "--accepted-noise-scale"}});
  labelling::AnnotatorOptions annotator;
  annotator.tolerance_px = o.tolerance_px;
  annotator.click_noise_px = o.click_noise_px;
  annotator.seed = o.seed;
  annotator.click_order = *labelling::ParseClickOrder(o.click);  // the flag's IsMember check
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  SetRotationModel(o, bat, options, annotator);
  OrThrowFlags(annotator.Check(), {{"tolerance_px", "--tolerance-px"},
                                   {"click_noise_px", "--click-noise-px"},
                                   {"online_prior.first_fit_frames", "--prior-after-frames"},
                                   {"online_prior.refit_every_frames", "--prior-every-frames"},
                                   {"online_prior.validation_frames", "--prior-validation-frames"}});

  const std::vector<camera::Camera> cameras = MakeCheckedRig({.num_cameras = o.cameras});
  const synth::Flight flight = synth::SynthesiseFlight(bat, flight_options);
  // On pixels, the truth is what the frames show: markers hidden by a membrane are not there to label.
  const synth::VideoRenderOptions render = RenderOptionsFromFlags(o.render);
  // As a person would set it for their footage: whether the membranes hide the markers behind them.
  annotator.auto_label.wings_hide_markers = render.realism.occlusion;
  const camera::PointTracks2d truth =
      o.video ? synth::SeenMarkerPixels(bat, flight, cameras, render) : synth::ObserveFlight(bat, flight, cameras, {});
  labelling::LabellingSession session(bat, cameras, truth.num_frames(), options);
  if (o.video) annotator.frames = RenderedFrames(bat, flight, o.fps, cameras, render);
  const labelling::AnnotationResult result =
      labelling::SimulateAnnotator(session, bat, truth, annotator, StderrProgress("annotate"));
  fmt::print(stderr, "\n");

  const nlohmann::json groups = GroupFigures(bat, result, truth.num_frames());
  const nlohmann::json effort = Effort(result.frames);
  const nlohmann::json out = {{"cameras", o.cameras},
                              {"fps", o.fps},
                              {"seconds", o.seconds},
                              {"frames", truth.num_frames()},
                              {"guidance", o.guidance},
                              {"method", o.method},
                              {"tolerance_px", o.tolerance_px},
                              {"click_noise_px", o.click_noise_px},
                              {"filter_pixel_noise_px", o.filter_pixel_noise_px},
                              {"accepted_noise_scale", o.accepted_noise_scale},
                              {"translation", o.translation},
                              {"rotation", o.rotation},
                              {"gpdm_model", o.gpdm_model},
                              {"joint_limits", !o.no_joint_limits},
                              {"limits_before_prior", o.limits_before_prior},
                              {"prior_fits", PriorFits(result)},
                              {"given_prior_dropped", GivenPriorDropped(result)},
                              {"with_prior", WithPrior(result)},
                              {"process_noise", o.process_noise},
                              {"click", o.click},
                              {"seed", o.seed},
                              {"effort", effort},
                              {"accuracy",
                               {{"label_rmse_px", result.label_rmse_px},
                                {"share_beyond_tolerance", result.share_beyond_tolerance},
                                {"labels", result.labels},
                                {"missed", result.missed},
                                {"spurious", result.spurious}}},
                              {"clicks_per_group", groups},
                              {"video", o.video},
                              {"render",
                               {{"realism", o.render.realism},
                                {"blur_scale", o.render.blur_scale},
                                {"distractors", render.realism.static_distractors},
                                {"moving_distractors", render.realism.moving_distractors},
                                {"occlusion", render.realism.occlusion}}},
                              {"auto", o.video ? AutoFigures(result.auto_labels) : nlohmann::json(nullptr)},
                              {"divergence_events", session.events().size()}};
  PrintAnnotation(o, *guidance == labelling::Guidance::kFilter, result, truth.num_frames(), effort, groups);
  if (o.video) {
    const labelling::AutoLabelTally& tally = result.auto_labels;
    fmt::print(
        "auto labels: {} proposals, {} doubtful, {} hidden, {} wrong ({:.2f}%), {} wrong and not flagged ({} of them "
        "hidden but visible); {:.1f} ms a frame\n",
        tally.proposals, tally.doubtful, tally.hidden, tally.wrong, 100 * tally.wrong_share(), tally.wrong_unflagged,
        tally.wrong_hidden, tally.ms.empty() ? 0.0 : Median(tally.ms));
  }
  if (!o.json.empty()) {
    OrThrow(util::WriteTextFile(o.json, out.dump(2) + "\n"));
    fmt::print(stderr, "wrote {}\n", o.json);
  }
}

}  // namespace

void AddBenchAnnotateCommand(CLI::App& bench) {
  auto o = std::make_shared<AnnotateOptions>();
  CLI::App* annotate =
      bench.add_subcommand("annotate", "Simulated annotator: actions per frame with and without guidance");
  annotate->add_option("--cameras", o->cameras, "Number of cameras")->capture_default_str();
  annotate->add_option("--fps", o->fps, "Frame rate")->capture_default_str()->check(CLI::PositiveNumber);
  annotate->add_option("--seconds", o->seconds, "Flight duration")->capture_default_str()->check(CLI::PositiveNumber);
  annotate->add_option("--guidance", o->guidance, "none, reproject or filter")->capture_default_str();
  annotate->add_option("--method", o->method, "Filter for the guidance: isc, ci or std")->capture_default_str();
  annotate->add_option("--tolerance-px", o->tolerance_px, "A prediction this close to the truth is accepted")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  annotate->add_option("--click-noise-px", o->click_noise_px, "Click error, standard deviation per coordinate")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  annotate->add_option("--filter-pixel-noise-px", o->filter_pixel_noise_px, "The filter's measurement noise")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  annotate
      ->add_option("--accepted-noise-scale", o->accepted_noise_scale,
                   "An accepted prediction's noise in units of the filter's pixel noise")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  annotate->add_option("--translation", o->translation, "Body translation model: random-walk or damped-velocity")
      ->check(CLI::IsMember({"random-walk", "damped-velocity"}))
      ->capture_default_str();
  annotate
      ->add_option("--rotation", o->rotation,
                   "Joint angle model: random-walk, constant-velocity, or a prior learned while labelling: periodic "
                   "or gpdm (constant velocity until it is fitted)")
      ->check(CLI::IsMember({"random-walk", "constant-velocity", "periodic", "gpdm"}))
      ->capture_default_str();
  annotate
      ->add_option("--gpdm-model", o->gpdm_model,
                   "A trained GPDM (chiro gpdm train) as the prior from the start; dropped for learned ones "
                   "once it predicts the latest --prior-validation-frames worse than constant velocity, or "
                   "with errors beyond the variance it claims")
      ->check(CLI::ExistingFile);
  annotate->add_option("--prior-after-frames", o->prior_after_frames,
                       "Labelled frames before the prior's first fit (default: 0.25 s of frames to fit and the "
                       "validation frames; 38 at 120 fps, 23 at 60)");
  annotate->add_option("--prior-every-frames", o->prior_every_frames, "Labelled frames more before each refit")
      ->capture_default_str();
  annotate
      ->add_option("--prior-validation-frames", o->prior_validation_frames,
                   "Latest labelled frames a fit must predict, fitted without them, no worse than twice constant "
                   "velocity's error (0: no check)")
      ->capture_default_str();
  annotate->add_flag("--no-joint-limits", o->no_joint_limits, "Let the guidance filter ignore the joint limits");
  annotate->add_flag("--limits-before-prior", o->limits_before_prior,
                     "Apply the joint limits before a prior guides too (by default only while one does)");
  annotate->add_option("--process-noise", o->process_noise, "Overrides, e.g. 2=8,5=4,translation=10 (degrees; mm)");
  CLI::Option* video =
      annotate->add_flag("--video", o->video,
                         "Render every camera's frames and auto-label each frame from them before the annotator looks");
  AddRenderFlags(*annotate, o->render, video);
  annotate
      ->add_option("--click", o->click,
                   "In filter guidance, correct the worst prediction first, follow the next-best click suggestion, "
                   "or follow it past the suggestions already right (next-best-wrong)")
      ->check(CLI::IsMember({"worst", "next-best", "next-best-wrong"}))
      ->capture_default_str();
  annotate->add_option("--seed", o->seed, "Random seed (flight and clicks)")->capture_default_str();
  annotate->add_option("--json", o->json, "Write every figure as JSON");
  annotate->callback([o] { Run(*o); });
}

}  // namespace chiro::cli
