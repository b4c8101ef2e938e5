// Auto-labelling inside one camera, on drawn images: gates against blobs, contention settled by one assignment,
// and the doubt that contention leaves.
#include "core/labelling/camera_proposals.h"

#include <gtest/gtest.h>

#include <cmath>

namespace chiro::labelling {
namespace {

// A dark 720p frame (20 grey levels) with Gaussian dots (sigma 1.3 px, rising by rise[i] grey levels, 200 where
// not given) added.
cv::Mat Frame(const std::vector<Eigen::Vector2d>& dots, const std::vector<double>& rise = {}) {
  cv::Mat grey(720, 1280, CV_64F, cv::Scalar(20));
  for (size_t i = 0; i < dots.size(); ++i) {
    const Eigen::Vector2d& dot = dots[i];
    const double peak = i < rise.size() ? rise[i] : 200;
    for (int y = static_cast<int>(dot.y()) - 6; y <= static_cast<int>(dot.y()) + 6; ++y)
      for (int x = static_cast<int>(dot.x()) - 6; x <= static_cast<int>(dot.x()) + 6; ++x)
        grey.at<double>(y, x) += peak * std::exp(-(Eigen::Vector2d(x, y) - dot).squaredNorm() / (2 * 1.3 * 1.3));
  }
  cv::Mat grey8, bgr;
  grey.convertTo(grey8, CV_8U);
  cv::merge(std::vector<cv::Mat>{grey8, grey8, grey8}, bgr);
  return bgr;
}

ProposalGate Gate(int marker, const Eigen::Vector2d& centre, double sigma_px) {
  return {MarkerIndex(marker), centre, sigma_px * sigma_px * Eigen::Matrix2d::Identity()};
}

TEST(CameraProposals, ALoneBlobInItsGateIsLabelledAtItsCentroid) {
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{400.3, 300.6}}), CameraIndex(2), {Gate(7, {403, 299}, 3)}, {}, {}, 1);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, ProposalStatus::kLabelled);
  EXPECT_EQ(out[0].reason, ProposalReason::kClearBlob);
  EXPECT_EQ(out[0].marker.value, 7);
  EXPECT_EQ(out[0].camera.value, 2);
  EXPECT_LT((out[0].px - Eigen::Vector2d(400.3, 300.6)).norm(), 0.05);
  EXPECT_GT(out[0].confidence, 0.99);
}

TEST(CameraProposals, ALoneBlobFarOutInItsGateIsDoubtful) {
  // 2.5 standard deviations out (the 99% gate reaches 3.03): found and kept, but not trusted.
  const std::vector<Proposal> far =
      ProposeInCamera(Frame({{407.5, 300}}), CameraIndex(0), {Gate(0, {400, 300}, 3)}, {}, {}, 1);
  EXPECT_EQ(far[0].status, ProposalStatus::kDoubtful);
  EXPECT_EQ(far[0].reason, ProposalReason::kFarInGate);
  EXPECT_NEAR(far[0].mahalanobis, 2.5, 0.05);
  EXPECT_GT(far[0].confidence, 0.9) << "nothing else explains it: only its distance makes it doubtful";
  AutoLabelOptions wider;
  wider.max_confident_mahalanobis = 3;
  EXPECT_EQ(ProposeInCamera(Frame({{407.5, 300}}), CameraIndex(0), {Gate(0, {400, 300}, 3)}, {}, wider, 1)[0].status,
            ProposalStatus::kLabelled);
}

TEST(CameraProposals, AnEmptyGateIsDroppedAndSaysSo) {
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{800, 300}}), CameraIndex(0), {Gate(0, {400, 300}, 3)}, {}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[0].reason, ProposalReason::kNoBlob);
  EXPECT_FALSE(out[0].px.allFinite());
}

TEST(CameraProposals, TwoPredictionsSharingOneBlobGiveItToTheNearerAndDoubtIt) {
  // Both gates hold the one blob; marker 1's prediction is nearer.
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{500, 400}}), CameraIndex(0), {Gate(0, {506, 400}, 4), Gate(1, {501, 401}, 4)}, {}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[0].reason, ProposalReason::kBlobTaken);
  EXPECT_EQ(out[1].status, ProposalStatus::kDoubtful);
  EXPECT_EQ(out[1].reason, ProposalReason::kSharedBlob);
  EXPECT_LT((out[1].px - Eigen::Vector2d(500, 400)).norm(), 0.05);
}

TEST(CameraProposals, ANarrowGateWinsASharedBlobFromAWideOneNearerInMahalanobisTerms) {
  // Marker 0's prediction is sharp (0.7 px) and 1.7 sigma off; marker 1's is wide (10 px) and 1 sigma off. Per
  // pixel the blob is about 80 times likelier marker 0's (d^2 + ln|S|), so it is marker 0's without doubt.
  const std::vector<Proposal> out = ProposeInCamera(Frame({{500, 400}}), CameraIndex(0),
                                                    {Gate(0, {501.2, 400}, 0.7), Gate(1, {510, 400}, 10)}, {}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kLabelled);
  EXPECT_EQ(out[0].reason, ProposalReason::kClearBlob);
  EXPECT_NEAR(out[0].mahalanobis, 1.2 / 0.7, 0.05) << "the distance reported is the gate's own";
  EXPECT_EQ(out[1].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[1].reason, ProposalReason::kBlobTaken);
}

TEST(CameraProposals, OneGateHoldingTwoBlobsTakesTheLikelierAndDoubtsIt) {
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{500, 400}, {512, 400}}), CameraIndex(0), {Gate(0, {505, 400}, 5)}, {}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kDoubtful);
  EXPECT_EQ(out[0].reason, ProposalReason::kCrowdedGate);
  EXPECT_LT((out[0].px - Eigen::Vector2d(500, 400)).norm(), 0.05);
}

TEST(CameraProposals, TwoGatesOverThreeBlobsAreSettledTogether) {
  // Gate 0 (at 504) holds the blobs at 500 and 509, gate 1 (at 515) those at 509 and 518. Squared distances
  // (gate variance 16): 0-500 1.00, 0-509 1.56, 1-509 2.25, 1-518 0.56. The best pair of choices is
  // 500 and 518 (1.56 in total), though 509 is almost as likely for each: both are doubtful.
  const std::vector<Proposal> out = ProposeInCamera(Frame({{500, 400}, {509, 400}, {518, 400}}), CameraIndex(0),
                                                    {Gate(0, {504, 400}, 4), Gate(1, {515, 400}, 4)}, {}, {}, 1);
  EXPECT_LT((out[0].px - Eigen::Vector2d(500, 400)).norm(), 0.05);
  EXPECT_LT((out[1].px - Eigen::Vector2d(518, 400)).norm(), 0.05);
  for (const Proposal& p : out) {
    EXPECT_EQ(p.status, ProposalStatus::kDoubtful) << p.marker.value;
    EXPECT_EQ(p.reason, ProposalReason::kCrowdedGate) << p.marker.value;
  }
}

TEST(CameraProposals, NeighboursWithTheirOwnClearBlobsAreBothConfident) {
  // Gates overlap, but each prediction is on its own blob: the swap costs far more, so neither is in doubt.
  const std::vector<Proposal> out = ProposeInCamera(
      Frame({{500, 400}, {514, 400}}), CameraIndex(0), {Gate(0, {500.5, 400}, 3), Gate(1, {513.5, 400}, 3)},
      {{MarkerIndex(0), {500.5, 400}}, {MarkerIndex(1), {513.5, 400}}}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kLabelled);
  EXPECT_EQ(out[1].status, ProposalStatus::kLabelled);
  EXPECT_LT((out[0].px - Eigen::Vector2d(500, 400)).norm(), 0.05);
  EXPECT_LT((out[1].px - Eigen::Vector2d(514, 400)).norm(), 0.05);
}

TEST(CameraProposals, ABlobWithAnotherMarkerInsideIsMergedAndProposesNothing) {
  // Dots 3 px apart merge into one blob whose centroid lies between them; marker 1 is already labelled at its dot,
  // and marker 0's tight gate holds only the merged centroid.
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{500, 400}, {503, 400}}), CameraIndex(0), {Gate(0, {500.5, 400}, 1.5)},
                      {{MarkerIndex(0), {500.5, 400}}, {MarkerIndex(1), {503, 400}}}, {}, 1);
  EXPECT_EQ(out[0].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[0].reason, ProposalReason::kMergedBlob);
  EXPECT_FALSE(out[0].px.allFinite());
}

TEST(CameraProposals, ABlobMuchMoreElongatedThanTheOthersIsMerged) {
  // Five single dots, and a pair 3 px apart (2.3 sigma) whose blob has an elongation of 4.4; the pair's other
  // marker is unknown.
  const std::vector<Proposal> out = ProposeInCamera(
      Frame({{300, 300}, {350, 300}, {400, 300}, {450, 300}, {500, 300}, {600, 300}, {603, 300}}), CameraIndex(0),
      {Gate(0, {300, 300}, 2), Gate(1, {350, 300}, 2), Gate(2, {400, 300}, 2), Gate(3, {450, 300}, 2),
       Gate(4, {500, 300}, 2), Gate(5, {601.5, 300}, 2)},
      {}, {}, 1);
  for (int g = 0; g < 5; ++g) EXPECT_EQ(out[static_cast<size_t>(g)].status, ProposalStatus::kLabelled) << g;
  EXPECT_EQ(out[5].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[5].reason, ProposalReason::kMergedBlob);
}

TEST(CameraProposals, ABlobMuchFainterThanTheCamerasOthersIsDoubtful) {
  // Five dots peaking at 220 grey levels; a sixth at 140 (a bone crossing behind a membrane), and a seventh at 200,
  // within the spread of real dots.
  const std::vector<Eigen::Vector2d> dots = {{300, 300}, {350, 300}, {400, 300}, {450, 300},
                                             {500, 300}, {600, 300}, {700, 300}};
  std::vector<ProposalGate> gates;
  for (int g = 0; g < 7; ++g) gates.push_back(Gate(g, dots[static_cast<size_t>(g)] + Eigen::Vector2d(0.4, 0), 2));
  const std::vector<Proposal> out =
      ProposeInCamera(Frame(dots, {200, 200, 200, 200, 200, 120, 180}), CameraIndex(0), gates, {}, {}, 1);
  for (int g : {0, 1, 2, 3, 4, 6}) EXPECT_EQ(out[static_cast<size_t>(g)].status, ProposalStatus::kLabelled) << g;
  EXPECT_EQ(out[5].status, ProposalStatus::kDoubtful);
  EXPECT_EQ(out[5].reason, ProposalReason::kFaintBlob);
  EXPECT_LT((out[5].px - dots[5]).norm(), 0.05) << "still proposed where it is, for a person to judge";
}

TEST(CameraProposals, AFaintBlobAmongFewIsNotJudged) {
  // Too few blobs to know what a dot looks like in this camera.
  const std::vector<Proposal> out = ProposeInCamera(Frame({{300, 300}, {400, 300}}, {200, 120}), CameraIndex(0),
                                                    {Gate(0, {300, 300}, 2), Gate(1, {400, 300}, 2)}, {}, {}, 1);
  EXPECT_EQ(out[1].status, ProposalStatus::kLabelled);
}

TEST(CameraProposals, ALateRoundJudgesFaintnessByTheBlobsOfTheEarlierOnes) {
  // Round 1 finds five dots; round 2 searches one gate only, over a faint blob.
  const std::vector<Eigen::Vector2d> dots = {{300, 300}, {350, 300}, {400, 300}, {450, 300}, {500, 300}, {600, 300}};
  const cv::Mat image = Frame(dots, {200, 200, 200, 200, 200, 120});
  std::vector<ProposalGate> first;
  for (int g = 0; g < 5; ++g) first.push_back(Gate(g, dots[static_cast<size_t>(g)], 2));
  std::vector<SeenBlob> seen;
  ProposeInCamera(image, CameraIndex(0), first, {}, {}, 1, &seen);
  EXPECT_EQ(seen.size(), 5u);
  const std::vector<ProposalGate> late = {Gate(5, dots[5], 2)};
  EXPECT_EQ(ProposeInCamera(image, CameraIndex(0), late, {}, {}, 2, &seen)[0].reason, ProposalReason::kFaintBlob);
  EXPECT_EQ(seen.size(), 6u);
  ProposeInCamera(image, CameraIndex(0), first, {}, {}, 3, &seen);
  EXPECT_EQ(seen.size(), 6u) << "a blob found again is counted once";
  EXPECT_EQ(ProposeInCamera(image, CameraIndex(0), late, {}, {}, 2)[0].status, ProposalStatus::kLabelled)
      << "alone, one blob says nothing about what a dot looks like";
}

TEST(CameraProposals, ACompetitorClaimsTheBlobItFitsBetterAndGetsNoProposal) {
  // Marker 0 is searched; marker 1 (not searched this round) is predicted right on the one blob.
  ProposalGate competitor = Gate(1, {500, 400}, 2);
  competitor.searched = false;
  const std::vector<Proposal> out =
      ProposeInCamera(Frame({{500, 400}}), CameraIndex(0), {Gate(0, {506, 400}, 3), competitor}, {}, {}, 1);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].marker.value, 0);
  EXPECT_EQ(out[0].status, ProposalStatus::kDropped);
  EXPECT_EQ(out[0].reason, ProposalReason::kBlobTaken);
}

}  // namespace
}  // namespace chiro::labelling
