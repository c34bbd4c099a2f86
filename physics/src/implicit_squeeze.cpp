#include "thicket/physics/implicit_squeeze.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>  // the 3x3 inverses
#include <Eigen/SparseCore>
#include <cstddef>
#include <stdexcept>

namespace thicket::physics::squeeze_system {

// A = M + dt R as an operator for Eigen's iterative solvers, without forming the matrix: the
// product is one pass over the pairs (Eigen's "matrix-free solvers" pattern).
class SqueezeOperator;

}  // namespace thicket::physics::squeeze_system

namespace Eigen::internal {
template <>
struct traits<thicket::physics::squeeze_system::SqueezeOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace thicket::physics::squeeze_system {

class SqueezeOperator : public Eigen::EigenBase<SqueezeOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  SqueezeOperator(std::span<const SqueezedPair> pairs, std::span<const double> mass, double dt)
      : pairs_(pairs), mass_(mass), dt_(dt) {}

  [[nodiscard]] Eigen::Index rows() const { return 3 * static_cast<Eigen::Index>(mass_.size()); }
  [[nodiscard]] Eigen::Index cols() const { return rows(); }

  template <class Rhs>
  Eigen::Product<SqueezeOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<SqueezeOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  // y += alpha A x.
  void add_product(const double* x, double* y, double alpha) const {
    for (std::size_t k = 0; k < mass_.size(); ++k) {
      const double scale = alpha * mass_[k];
      for (std::size_t c = 0; c < 3; ++c) y[3 * k + c] += scale * x[3 * k + c];
    }
    for (const SqueezedPair& pair : pairs_) {
      const double* x_i = x + 3 * static_cast<std::size_t>(pair.i);
      const double* x_j = x + 3 * static_cast<std::size_t>(pair.j);
      const Vec3& n = pair.normal;
      const double approach = n.x() * (x_i[0] - x_j[0]) + n.y() * (x_i[1] - x_j[1]) + n.z() * (x_i[2] - x_j[2]);
      const double g = alpha * dt_ * pair.resistance * approach;
      double* y_i = y + 3 * static_cast<std::size_t>(pair.i);
      double* y_j = y + 3 * static_cast<std::size_t>(pair.j);
      for (Eigen::Index c = 0; c < 3; ++c) {
        y_i[c] += g * n[c];
        y_j[c] -= g * n[c];
      }
    }
  }

  [[nodiscard]] std::span<const SqueezedPair> pairs() const { return pairs_; }
  [[nodiscard]] std::span<const double> mass() const { return mass_; }
  [[nodiscard]] double timestep() const { return dt_; }

 private:
  std::span<const SqueezedPair> pairs_;
  std::span<const double> mass_;
  double dt_;
};

// The inverses of A's 3x3 diagonal blocks, M_k I + dt sum_pairs c nn^T, in the interface Eigen's
// iterative solvers expect of a preconditioner.
class BlockJacobiPreconditioner {
 public:
  BlockJacobiPreconditioner() = default;
  template <class Matrix>
  BlockJacobiPreconditioner& analyzePattern(const Matrix&) {
    return *this;
  }
  BlockJacobiPreconditioner& factorize(const SqueezeOperator& a) { return compute(a); }
  BlockJacobiPreconditioner& compute(const SqueezeOperator& a) {
    const std::size_t n = a.mass().size();
    inverse_.assign(n, Eigen::Matrix3d::Zero());
    for (std::size_t k = 0; k < n; ++k) inverse_[k].diagonal().setConstant(a.mass()[k]);
    for (const SqueezedPair& pair : a.pairs()) {
      const Eigen::Matrix3d block = (a.timestep() * pair.resistance) * (pair.normal * pair.normal.transpose());
      inverse_[pair.i] += block;
      inverse_[pair.j] += block;
    }
    for (Eigen::Matrix3d& block : inverse_) block = block.inverse().eval();
    return *this;
  }
  template <class Rhs>
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& b) const {
    Eigen::VectorXd z(b.size());
    for (std::size_t k = 0; k < inverse_.size(); ++k) {
      const auto at = static_cast<Eigen::Index>(3 * k);
      z.segment<3>(at).noalias() = inverse_[k] * b.template segment<3>(at);
    }
    return z;
  }
  [[nodiscard]] Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  std::vector<Eigen::Matrix3d> inverse_;
};

}  // namespace thicket::physics::squeeze_system

namespace Eigen::internal {
template <class Rhs>
struct generic_product_impl<thicket::physics::squeeze_system::SqueezeOperator, Rhs, SparseShape, DenseShape,
                            GemvProduct>
    : generic_product_impl_base<thicket::physics::squeeze_system::SqueezeOperator, Rhs,
                                generic_product_impl<thicket::physics::squeeze_system::SqueezeOperator, Rhs>> {
  using Scalar = typename Product<thicket::physics::squeeze_system::SqueezeOperator, Rhs>::Scalar;
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const thicket::physics::squeeze_system::SqueezeOperator& lhs, const Rhs& rhs,
                            const Scalar& alpha) {
    // The solver's vectors are contiguous: no copies (an expression is evaluated once by Ref).
    const Eigen::Ref<const Eigen::VectorXd> x(rhs);
    Eigen::Ref<Eigen::VectorXd> y(dst);
    lhs.add_product(x.data(), y.data(), alpha);
  }
};
}  // namespace Eigen::internal

namespace thicket::physics {

SqueezeSolve solve_squeeze(std::span<const SqueezedPair> pairs, std::span<const double> mass,
                           std::span<const Vec3> velocity, std::span<const Vec3> force, double dt, double tolerance,
                           std::int64_t max_iterations, std::vector<Vec3>& solution, std::span<const Vec3> guess) {
  const std::size_t n = mass.size();
  if (velocity.size() != n || force.size() != n || (!guess.empty() && guess.size() != n)) {
    throw std::invalid_argument("solve_squeeze: arrays of different sizes");
  }
  if (!(dt > 0.0) || !(tolerance > 0.0) || max_iterations < 1) {
    throw std::invalid_argument("solve_squeeze: need dt > 0, tolerance > 0 and max_iterations >= 1");
  }
  solution.assign(velocity.begin(), velocity.end());
  SqueezeSolve result;
  if (pairs.empty()) return result;
  // rhs = dt (F + F_sq(v)): the impulse of the step if the squeeze were taken at v.
  Eigen::VectorXd rhs(3 * static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) rhs.segment<3>(3 * static_cast<Eigen::Index>(k)) = dt * force[k];
  for (const SqueezedPair& pair : pairs) {
    const Vec3 impulse = dt * squeeze_force_on_i(pair, velocity);
    rhs.segment<3>(3 * static_cast<Eigen::Index>(pair.i)) += impulse;
    rhs.segment<3>(3 * static_cast<Eigen::Index>(pair.j)) -= impulse;
  }
  const squeeze_system::SqueezeOperator a(pairs, mass, dt);
  Eigen::ConjugateGradient<squeeze_system::SqueezeOperator, Eigen::Lower | Eigen::Upper,
                           squeeze_system::BlockJacobiPreconditioner>
      solver;
  solver.setTolerance(tolerance);
  solver.setMaxIterations(static_cast<Eigen::Index>(max_iterations));
  solver.compute(a);
  Eigen::VectorXd start = Eigen::VectorXd::Zero(rhs.size());
  for (std::size_t k = 0; k < guess.size(); ++k) start.segment<3>(3 * static_cast<Eigen::Index>(k)) = guess[k];
  const Eigen::VectorXd change = solver.solveWithGuess(rhs, start);
  result.iterations = static_cast<std::int64_t>(solver.iterations());
  result.residual = solver.error();
  result.converged = solver.info() == Eigen::Success;
  for (std::size_t k = 0; k < n; ++k) solution[k] += change.segment<3>(3 * static_cast<Eigen::Index>(k));
  return result;
}

}  // namespace thicket::physics
