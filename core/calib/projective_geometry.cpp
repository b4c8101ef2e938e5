#include "core/calib/projective_geometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <limits>

#include "core/util/check.h"

namespace chiro::calib {
namespace {

// The unit vector minimising |A x| for A of any row count: the smallest eigenvector of A^T A.
template <int N>
Eigen::Matrix<double, N, 1> NullVector(const Eigen::Matrix<double, Eigen::Dynamic, N>& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> solver(A.transpose() * A);
  return solver.eigenvectors().col(0);
}

Eigen::Matrix3d Cross(const Eigen::Vector3d& e) {
  Eigen::Matrix3d m;
  m << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
  return m;
}

}  // namespace

Eigen::Matrix3d FundamentalEightPoint(const Points2& x1, const Points2& x2) {
  CHIRO_CHECK(x1.size() == x2.size() && x1.size() >= 8, "the 8-point algorithm needs 8 correspondences");
  Eigen::Matrix<double, Eigen::Dynamic, 9> A(x1.size(), 9);
  for (size_t i = 0; i < x1.size(); ++i) {
    const Eigen::Vector2d& a = x1[i];
    const Eigen::Vector2d& b = x2[i];
    A.row(i) << b.x() * a.x(), b.x() * a.y(), b.x(), b.y() * a.x(), b.y() * a.y(), b.y(), a.x(), a.y(), 1;
  }
  const Eigen::Matrix<double, 9, 1> f = NullVector<9>(A);
  const Eigen::Matrix3d F = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.data());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d s = svd.singularValues();
  s(2) = 0;
  const Eigen::Matrix3d rank2 = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  return rank2 / rank2.norm();
}

double SampsonDistanceSquared(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2) {
  const Eigen::Vector3d a = x1.homogeneous();
  const Eigen::Vector3d b = x2.homogeneous();
  const Eigen::Vector3d Fa = F * a;
  const Eigen::Vector3d Ftb = F.transpose() * b;
  const double e = b.dot(Fa);
  const double norm = Fa.head<2>().squaredNorm() + Ftb.head<2>().squaredNorm();
  return norm > 0 ? e * e / norm : std::numeric_limits<double>::infinity();
}

std::pair<camera::Matrix34d, camera::Matrix34d> CamerasFromFundamental(const Eigen::Matrix3d& F) {
  // e' spans the left null space of F: F^T e' = 0.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU);
  const Eigen::Vector3d e2 = svd.matrixU().col(2);
  camera::Matrix34d P1 = camera::Matrix34d::Zero();
  P1.leftCols<3>().setIdentity();
  camera::Matrix34d P2;
  P2.leftCols<3>() = Cross(e2) * F;
  P2.col(3) = e2;
  return {P1, P2 / P2.norm()};
}

Eigen::Vector4d TriangulateLinear(const std::vector<camera::Matrix34d>& cameras, const Points2& x) {
  CHIRO_CHECK(cameras.size() == x.size() && cameras.size() >= 2, "triangulation needs two views");
  Eigen::Matrix<double, Eigen::Dynamic, 4> A(2 * cameras.size(), 4);
  for (size_t i = 0; i < cameras.size(); ++i) {
    const camera::Matrix34d& P = cameras[i];
    A.row(2 * i) = x[i].x() * P.row(2) - P.row(0);
    A.row(2 * i + 1) = x[i].y() * P.row(2) - P.row(1);
    A.row(2 * i).normalize();
    A.row(2 * i + 1).normalize();
  }
  return NullVector<4>(A);
}

camera::Matrix34d ResectLinear(const std::vector<Eigen::Vector4d>& points, const Points2& x) {
  CHIRO_CHECK(points.size() == x.size() && points.size() >= 6, "resection needs 6 points");
  Eigen::Matrix<double, Eigen::Dynamic, 12> A = Eigen::Matrix<double, Eigen::Dynamic, 12>::Zero(2 * points.size(), 12);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::RowVector4d X = points[i].transpose();
    A.block<1, 4>(2 * i, 0) = X;
    A.block<1, 4>(2 * i, 8) = -x[i].x() * X;
    A.block<1, 4>(2 * i + 1, 4) = X;
    A.block<1, 4>(2 * i + 1, 8) = -x[i].y() * X;
  }
  const Eigen::Matrix<double, 12, 1> p = NullVector<12>(A);
  return Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(p.data());
}

Eigen::Vector2d ProjectHomogeneous(const camera::Matrix34d& P, const Eigen::Vector4d& X) {
  const Eigen::Vector3d x = P * X;
  if (x.z() == 0) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return x.head<2>() / x.z();
}

}  // namespace chiro::calib
