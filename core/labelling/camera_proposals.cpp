#include "core/labelling/camera_proposals.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/math/assignment.h"
#include "core/math/confidence_ellipse.h"
#include "core/util/statistics.h"

namespace chiro::labelling {
namespace {

// A blob found from two gates has two slightly different centroids (each gate thresholds its own window).
constexpr double kSameBlobPx = 1.0;
// "This gate has no blob" against a blob at its edge: log 100, a visible marker rarely makes no blob.
constexpr double kMissPenalty = 4.6;

// Of the pixels of a marker to count as inside a blob, beyond the blob's own radius.
constexpr double kMergeMarginPx = 1.0;
// Two dots closer than about 3 sigma make one blob of about one dot's area (the threshold follows the higher peak)
// but elongated: 2.6 at 2 sigma, 4.4 at 2.3 sigma, against 1.0 for a still dot and 1.4 at 1.5 sigma (where the
// centroid is within a pixel of either). A blob more elongated than kMergedElongation and than twice the camera's
// median blob (motion blur stretches every fast dot alike) is two dots; the median needs kMinBlobsForMedian blobs.
constexpr double kMergedElongation = 2.0;
constexpr size_t kMinBlobsForMedian = 5;
// Painted dots all clip, or nearly, however blurred; where the other wing's bones cross behind a membrane they make
// blobs of 145-175 grey levels. A blob dimmer than this share of the camera's median blob peak is doubtful. On the
// default rendering the right blobs' peaks were at least 244 (blur x2: 223), the median 255 ("Faint blobs" in
// docs/labelling.md).
constexpr double kFaintShare = 0.8;

struct Hit {
  int blob = 0;
  double d2 = 0;
};

struct Blob {
  Eigen::Vector2d px;
  int area_px = 0;
  double elongation = 1;
  double peak_grey = 0;
};

struct CameraEvidence {
  std::vector<Blob> blobs;
  std::vector<std::vector<Hit>> hits;               // per gate: the accepted blobs inside it
  std::vector<video::BlobVerdict> nearest_refused;  // per gate without hits: the nearest candidate's verdict
  std::vector<bool> saw_candidate;
};

int BlobIndex(std::vector<Blob>& blobs, const video::BlobCandidate& candidate) {
  for (size_t i = 0; i < blobs.size(); ++i)
    if ((blobs[i].px - candidate.centroid_px).norm() <= kSameBlobPx) return static_cast<int>(i);
  blobs.push_back({candidate.centroid_px, candidate.area_px, candidate.elongation, candidate.peak_grey});
  return static_cast<int>(blobs.size()) - 1;
}

CameraEvidence Search(const cv::Mat& bgr, const std::vector<ProposalGate>& gates, double chi2,
                      const video::BlobOptions& blob_options) {
  CameraEvidence evidence;
  evidence.hits.resize(gates.size());
  evidence.nearest_refused.assign(gates.size(), video::BlobVerdict::kAccepted);
  evidence.saw_candidate.assign(gates.size(), false);
  for (size_t g = 0; g < gates.size(); ++g) {
    if (!gates[g].searched) continue;
    for (const video::BlobCandidate& c :
         video::FindBlobs(bgr, gates[g].centre_px, gates[g].cov_px2, chi2, blob_options)) {
      if (c.verdict != video::BlobVerdict::kAccepted) {
        if (!evidence.saw_candidate[g]) evidence.nearest_refused[g] = c.verdict;
        evidence.saw_candidate[g] = true;
        continue;
      }
      evidence.hits[g].push_back({BlobIndex(evidence.blobs, c), c.mahalanobis * c.mahalanobis});
    }
  }
  // Competitors claim the blobs found inside their gates.
  for (size_t g = 0; g < gates.size(); ++g) {
    if (gates[g].searched) continue;
    for (size_t b = 0; b < evidence.blobs.size(); ++b) {
      const double d2 = math::MahalanobisSquared(evidence.blobs[b].px - gates[g].centre_px, gates[g].cov_px2);
      if (d2 <= chi2) evidence.hits[g].push_back({static_cast<int>(b), d2});
    }
  }
  return evidence;
}

// What one dot looks like in this camera: the median blob's elongation (this round's blobs) and the least grey of
// its brightest pixel (PaintGrey, from the frame's blobs); an elongation of 1 and a grey of 0 (nothing is faint)
// when too few blobs to tell. The elongation stays per round: taken from the frame's blobs too, it changed which
// blobs were merged and cost the clean drawing 0.3 actions a frame (docs/labelling.md, "Faint blobs").
struct TypicalDot {
  double elongation = 1;
  double paint_grey = 0;
};

// Adds this round's blobs to the camera's seen ones (a blob found again is counted once).
TypicalDot MedianDot(const CameraEvidence& evidence, std::vector<SeenBlob>& seen) {
  for (const Blob& blob : evidence.blobs) {
    const bool again = std::any_of(seen.begin(), seen.end(),
                                   [&](const SeenBlob& s) { return (s.px - blob.px).norm() <= kSameBlobPx; });
    if (!again) seen.push_back({blob.px, blob.peak_grey});
  }
  TypicalDot dot;
  if (evidence.blobs.size() >= kMinBlobsForMedian) {
    std::vector<double> elongations;
    for (const Blob& blob : evidence.blobs) elongations.push_back(blob.elongation);
    dot.elongation = util::Median(std::move(elongations));
  }
  dot.paint_grey = PaintGrey(seen).value_or(0);
  return dot;
}

// Gates linked through shared blobs (union-find); the group of every gate.
std::vector<int> Groups(const CameraEvidence& evidence) {
  std::vector<int> parent(evidence.hits.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](int g) {
    while (parent[static_cast<size_t>(g)] != g) g = parent[static_cast<size_t>(g)];
    return g;
  };
  std::vector<int> gate_of_blob(evidence.blobs.size(), -1);
  for (size_t g = 0; g < evidence.hits.size(); ++g) {
    for (const Hit& hit : evidence.hits[g]) {
      int& first = gate_of_blob[static_cast<size_t>(hit.blob)];
      if (first < 0) first = static_cast<int>(g);
      else parent[static_cast<size_t>(root(static_cast<int>(g)))] = root(first);
    }
  }
  std::vector<int> group(evidence.hits.size());
  for (size_t g = 0; g < group.size(); ++g) group[g] = root(static_cast<int>(g));
  return group;
}

double Logistic(double x) { return 1 / (1 + std::exp(-x)); }

bool Merged(const Blob& blob, MarkerIndex own, const std::vector<MarkerInView>& markers, const TypicalDot& dot) {
  if (blob.elongation > std::max(kMergedElongation, 2 * dot.elongation)) return true;
  const double radius = std::sqrt(blob.area_px / M_PI) + kMergeMarginPx;
  for (const MarkerInView& m : markers)
    if (m.marker.value != own.value && (m.px - blob.px).norm() <= radius) return true;
  return false;
}

// How much worse the group's best assignment without pair (r, c) is, and whether another gate takes blob c then.
double PenaltyOfLosing(const math::AssignmentAlternatives& solved, size_t r, int c, bool& blob_taken_by_other) {
  const math::Assignment& alternative = solved.without_pair[r];
  blob_taken_by_other = std::find(alternative.column_of_row.begin(), alternative.column_of_row.end(), c) !=
                        alternative.column_of_row.end();
  return alternative.total_cost - solved.best.total_cost;
}

// Per row: half the log of its gate's area over the group's narrowest gate's. Between gates claiming the same blobs
// the likelihood's normalisation counts (the global-nearest-neighbour cost d^2 + ln|S|): at the same Mahalanobis
// distance a blob is far likelier the narrow gate's marker, and a wide gate then gives up a blob sooner (its miss
// is cheaper). A lone gate is its own narrowest: a visible marker rarely makes no blob, however wide its gate.
std::vector<double> WiderThanNarrowest(const std::vector<int>& rows, const std::vector<ProposalGate>& gates) {
  std::vector<double> log_det;
  for (int g : rows) log_det.push_back(std::log(gates[static_cast<size_t>(g)].cov_px2.determinant()));
  const double narrowest = *std::min_element(log_det.begin(), log_det.end());
  for (double& l : log_det) l = 0.5 * (l - narrowest);
  return log_det;
}

// One group's gates (rows) against its blobs (columns): assign, then score every kept pair.
void SettleGroup(const std::vector<int>& rows, const std::vector<ProposalGate>& gates, const CameraEvidence& evidence,
                 double chi2, const std::vector<MarkerInView>& markers, const TypicalDot& dot,
                 const AutoLabelOptions& options, std::vector<Proposal>& out) {
  std::vector<int> columns;
  for (int g : rows)
    for (const Hit& hit : evidence.hits[static_cast<size_t>(g)])
      if (std::find(columns.begin(), columns.end(), hit.blob) == columns.end()) columns.push_back(hit.blob);
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(rows.size()),
                                                   static_cast<Eigen::Index>(columns.size()), math::kForbidden);
  const std::vector<double> wider = WiderThanNarrowest(rows, gates);
  for (size_t r = 0; r < rows.size(); ++r) {
    for (const Hit& hit : evidence.hits[static_cast<size_t>(rows[r])]) {
      const auto c = std::find(columns.begin(), columns.end(), hit.blob) - columns.begin();
      cost(static_cast<Eigen::Index>(r), c) = 0.5 * (hit.d2 - chi2) + wider[r];
    }
  }
  const math::AssignmentAlternatives solved = math::SolveAssignmentWithAlternatives(cost, kMissPenalty);
  for (size_t r = 0; r < rows.size(); ++r) {
    Proposal& p = out[static_cast<size_t>(rows[r])];
    const int c = solved.best.column_of_row[r];
    if (c < 0) {
      p.reason = evidence.hits[static_cast<size_t>(rows[r])].empty() ? p.reason : ProposalReason::kBlobTaken;
      continue;
    }
    const Blob& blob = evidence.blobs[static_cast<size_t>(columns[static_cast<size_t>(c)])];
    p.mahalanobis = std::sqrt(std::max(0.0, 2 * (cost(static_cast<Eigen::Index>(r), c) - wider[r]) + chi2));
    if (Merged(blob, p.marker, markers, dot)) {
      p.reason = ProposalReason::kMergedBlob;
      continue;
    }
    bool blob_taken_by_other = false;
    p.px = blob.px;
    p.confidence = Logistic(PenaltyOfLosing(solved, r, c, blob_taken_by_other));
    const bool likely = p.confidence >= options.min_confidence;
    const bool near = p.mahalanobis <= options.max_confident_mahalanobis;
    const bool faint = blob.peak_grey < dot.paint_grey;
    p.status = likely && near && !faint ? ProposalStatus::kLabelled : ProposalStatus::kDoubtful;
    p.reason = !likely ? (blob_taken_by_other ? ProposalReason::kSharedBlob : ProposalReason::kCrowdedGate)
               : !near ? ProposalReason::kFarInGate
               : faint ? ProposalReason::kFaintBlob
                       : ProposalReason::kClearBlob;
  }
}

}  // namespace

std::optional<double> PaintGrey(const std::vector<SeenBlob>& seen) {
  if (seen.size() < kMinBlobsForMedian) return std::nullopt;
  std::vector<double> peaks;
  for (const SeenBlob& blob : seen) peaks.push_back(blob.peak_grey);
  return kFaintShare * util::Median(std::move(peaks));
}

std::vector<Proposal> ProposeInCamera(const cv::Mat& bgr, CameraIndex camera, const std::vector<ProposalGate>& gates,
                                      const std::vector<MarkerInView>& markers, const AutoLabelOptions& options,
                                      int round, std::vector<SeenBlob>* seen) {
  const double chi2 = math::ChiSquareTwoDof(options.gate_probability);
  const CameraEvidence evidence = Search(bgr, gates, chi2, options.blobs);
  std::vector<Proposal> out(gates.size());
  for (size_t g = 0; g < gates.size(); ++g) {
    Proposal& p = out[g];
    p.marker = gates[g].marker;
    p.camera = camera;
    p.predicted_px = gates[g].centre_px;
    p.round = round;
    p.status = ProposalStatus::kDropped;
    p.reason = evidence.saw_candidate[g] ? ProposalReason::kBlobRejected : ProposalReason::kNoBlob;
    p.blob_verdict = evidence.nearest_refused[g];
  }
  const std::vector<int> group = Groups(evidence);
  std::vector<SeenBlob> this_round;
  const TypicalDot dot = MedianDot(evidence, seen ? *seen : this_round);
  for (size_t g = 0; g < gates.size(); ++g) {
    if (group[g] != static_cast<int>(g) || evidence.hits[g].empty()) continue;  // each group once, from its root
    std::vector<int> rows;
    for (size_t h = 0; h < gates.size(); ++h)
      if (group[h] == static_cast<int>(g)) rows.push_back(static_cast<int>(h));
    SettleGroup(rows, gates, evidence, chi2, markers, dot, options, out);
  }
  std::vector<Proposal> searched;
  for (size_t g = 0; g < gates.size(); ++g)
    if (gates[g].searched) searched.push_back(out[g]);
  return searched;
}

}  // namespace chiro::labelling
