#include "core/calib/euclidean_upgrade.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>

#include "core/calib/projective_geometry.h"

namespace chiro::calib {
namespace {

using camera::Matrix34d;
using Row10 = Eigen::Matrix<double, 1, 10>;

// The coefficients of a^T Q b in Q's upper triangle (row-major order).
Row10 QuadricRow(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  Row10 row;
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) row(k++) = i == j ? a(i) * b(i) : a(i) * b(j) + a(j) * b(i);
  }
  return row;
}

Eigen::Matrix4d QuadricFromVector(const Eigen::Matrix<double, 10, 1>& q) {
  Eigen::Matrix4d Q;
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) Q(i, j) = Q(j, i) = q(k++);
  }
  return Q;
}

// Q's eigenvalues after fixing its sign so that most of its weight is positive (ascending).
Eigen::Vector4d SignedEigenvalues(Eigen::Matrix4d& Q) {
  Eigen::Vector4d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(Q).eigenvalues();
  if (e.sum() < 0) Q = -Q, e = -e.reverse();
  return e;
}

// The real t with det(Q0 + t Q1) = 0: the quartic interpolated at 5 points, solved by its companion matrix.
std::vector<double> RankThreeCombinations(const Eigen::Matrix4d& Q0, const Eigen::Matrix4d& Q1) {
  Eigen::Matrix<double, 5, 5> V;
  Eigen::Matrix<double, 5, 1> d;
  for (int i = 0; i < 5; ++i) {
    const double t = i - 2.0;
    for (int k = 0; k < 5; ++k) V(i, k) = std::pow(t, k);
    d(i) = (Q0 + t * Q1).determinant();
  }
  const Eigen::Matrix<double, 5, 1> c = V.partialPivLu().solve(d);  // c0 + c1 t + ... + c4 t^4
  if (!(std::abs(c(4)) > 1e-14 * c.cwiseAbs().maxCoeff())) return {};
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion.block<3, 3>(1, 0).setIdentity();
  companion.col(3) = -c.head<4>() / c(4);
  const Eigen::EigenSolver<Eigen::Matrix4d> roots(companion, false);
  std::vector<double> real;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> r = roots.eigenvalues()(i);
    if (std::abs(r.imag()) <= 1e-9 * std::max(1.0, std::abs(r.real()))) real.push_back(r.real());
  }
  return real;
}

// The linear equations (module header) on the cameras scaled to unit norm. When the rig's optical axes all meet
// in one point (cameras aimed at the centre of the volume, as the demo rig's are), Q + l X0 X0^T fits them too
// (X0 that point): the solution space is two-dimensional and only Q itself is rank 3. So the candidates are
// the smallest singular vector and the rank-3 combinations of the two smallest; the best-fitting one of those
// that is (close to) rank 3 positive semi-definite, and far from rank 1, wins.
std::optional<Eigen::Matrix4d> DualQuadric(const std::vector<Matrix34d>& cameras) {
  Eigen::Matrix<double, Eigen::Dynamic, 10> A(4 * cameras.size(), 10);
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Matrix34d P = cameras[i] / cameras[i].norm();
    const Eigen::Vector4d p1 = P.row(0), p2 = P.row(1), p3 = P.row(2);
    A.row(4 * i) = QuadricRow(p1, p2);
    A.row(4 * i + 1) = QuadricRow(p1, p3);
    A.row(4 * i + 2) = QuadricRow(p2, p3);
    A.row(4 * i + 3) = QuadricRow(p1, p1) - QuadricRow(p2, p2);
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 10>> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 10, 1> q0 = svd.matrixV().col(9), q1 = svd.matrixV().col(8);
  std::vector<Eigen::Matrix<double, 10, 1>> candidates = {q0};
  for (double t : RankThreeCombinations(QuadricFromVector(q0), QuadricFromVector(q1))) {
    candidates.push_back((q0 + t * q1).normalized());
  }
  std::optional<Eigen::Matrix4d> best;
  double best_residual = std::numeric_limits<double>::infinity();
  for (const auto& q : candidates) {
    Eigen::Matrix4d Q = QuadricFromVector(q);
    const Eigen::Vector4d e = SignedEigenvalues(Q);
    // Rank 3 and not nearly rank 1 (X0 X0^T, one of the combinations when the axes meet in a point).
    const bool rank_three = e(1) > 0.01 * e(3) && std::abs(e(0)) < 0.05 * e(1);
    const double residual = (A * q).norm();
    if (rank_three && residual < best_residual) best = Q, best_residual = residual;
  }
  return best;
}

// H = [A B]: A from Q's three largest eigenpairs, B the point projecting to each camera's light centroid.
std::optional<Eigen::Matrix4d> UpgradeHomography(const Eigen::Matrix4d& Q, const std::vector<Matrix34d>& cameras,
                                                 const std::vector<Eigen::Vector2d>& centroids) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(Q);  // ascending eigenvalues
  const Eigen::Vector4d s = eigen.eigenvalues();
  if (!(s(1) > 0) || !(std::abs(s(0)) < 0.1 * s(1))) return std::nullopt;
  Eigen::Matrix4d H;
  H.leftCols<3>() = eigen.eigenvectors().rightCols<3>() * s.tail<3>().cwiseSqrt().asDiagonal();
  Eigen::Matrix<double, Eigen::Dynamic, 4> rows(2 * cameras.size(), 4);
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Matrix34d P = cameras[i] / cameras[i].norm();
    rows.row(2 * i) = P.row(0) - centroids[i].x() * P.row(2);
    rows.row(2 * i + 1) = P.row(1) - centroids[i].y() * P.row(2);
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 4>> svd(rows, Eigen::ComputeFullV);
  H.col(3) = svd.matrixV().col(3);
  if (!(std::abs(H.determinant()) > 1e-12 * std::pow(H.norm(), 4))) return std::nullopt;
  return H;
}

// f, R and t of a Euclidean 3x4 camera (the camera module's RQ decomposition); nullopt if M is singular.
std::optional<EuclideanCamera> DecomposeEuclidean(const Matrix34d& P) {
  const std::optional<camera::PinholeParameters> pinhole = camera::Camera::Projective("", P, {}, {}).Decompose();
  if (!pinhole) return std::nullopt;
  return EuclideanCamera{(pinhole->K(0, 0) + pinhole->K(1, 1)) / 2, pinhole->cam_from_world};
}

}  // namespace

util::Expected<EuclideanReconstruction> UpgradeToEuclidean(const ProjectiveReconstruction& projective) {
  std::vector<int> registered;
  std::vector<Matrix34d> cameras;
  std::vector<Eigen::Vector2d> centroids;
  for (size_t c = 0; c < projective.cameras.size(); ++c) {
    if (!projective.cameras[c]) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (size_t f = 0; f < projective.points.size(); ++f) {
      if (!projective.points[f] || !projective.inlier(c, f)) continue;
      sum += ProjectHomogeneous(*projective.cameras[c], *projective.points[f]);
      ++count;
    }
    registered.push_back(static_cast<int>(c));
    cameras.push_back(*projective.cameras[c]);
    centroids.push_back(count > 0 ? Eigen::Vector2d(sum / count) : Eigen::Vector2d::Zero());
  }
  if (cameras.size() < 3) {
    return util::Error{"the Euclidean upgrade needs 3 cameras; the projective start registered " +
                       std::to_string(cameras.size())};
  }
  const std::optional<Eigen::Matrix4d> Q = DualQuadric(cameras);
  std::optional<Eigen::Matrix4d> H = Q ? UpgradeHomography(*Q, cameras, centroids) : std::nullopt;
  // Seen on synthetic recordings whose light covered only a thin curve of the volume (docs/calibration.md).
  if (!H) {
    return util::Error{
        "no Euclidean upgrade (the absolute dual quadric is not rank 3 positive semi-definite): the "
        "light's path may sweep too little of the volume; film it longer, through the whole volume"};
  }

  EuclideanReconstruction result;
  const auto build = [&](const Eigen::Matrix4d& h) {
    result.cameras.assign(projective.cameras.size(), std::nullopt);
    result.points.assign(projective.points.size(), std::nullopt);
    for (size_t i = 0; i < registered.size(); ++i) result.cameras[registered[i]] = DecomposeEuclidean(cameras[i] * h);
    const Eigen::Matrix4d h_inverse = h.inverse();
    for (size_t f = 0; f < projective.points.size(); ++f) {
      if (projective.points[f]) result.points[f] = (h_inverse * *projective.points[f]).hnormalized();
    }
    int in_front = 0, behind = 0;
    for (int c : registered) {
      for (size_t f = 0; f < projective.points.size(); ++f) {
        if (!result.cameras[c] || !result.points[f] || !projective.inlier(c, f)) continue;
        ((*result.cameras[c]).cam_from_world * *result.points[f]).z() > 0 ? ++in_front : ++behind;
      }
    }
    return in_front >= behind;
  };
  // The mirror image X -> -X fits the same Q; only one of the two has the light in front of the cameras.
  if (!build(*H)) build(*H * Eigen::Vector4d(-1, -1, -1, 1).asDiagonal());
  return result;
}

}  // namespace chiro::calib
