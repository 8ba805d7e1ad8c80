#include "klr_solver.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace grasp::internal {
namespace {

// Relative diagonal jitter added to the Newton matrix before factorising it. It keeps the
// factorisation defined when K_mm is numerically singular (duplicate import points, wide
// kernels); it changes the step, not the minimiser (the gradient is unchanged).
constexpr double kRelativeJitter = 1e-12;
// Absolute floor of that jitter, for the (theoretical) all-zero Newton matrix.
constexpr double kMinimumJitter = 1e-300;
// Armijo sufficient-decrease constant and the most halvings tried in one line search.
constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 40;

double Objective(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& K_mm, const Eigen::VectorXd& y,
                 double lambda, const Eigen::VectorXd& theta) {
  const Eigen::VectorXd f = Phi * theta;
  double loss = 0.0;
  for (Eigen::Index i = 0; i < f.size(); ++i) loss += Softplus(f[i]) - y[i] * f[i];
  const auto alpha = theta.tail(theta.size() - 1);
  return loss / static_cast<double>(f.size()) + 0.5 * lambda * alpha.dot(K_mm * alpha);
}

// Gradient g and Newton matrix H (lower triangle valid) of J at theta.
void GradientAndHessian(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& K_mm,
                        const Eigen::VectorXd& y, double lambda, const Eigen::VectorXd& theta,
                        Eigen::VectorXd& g, Eigen::MatrixXd& H) {
  const Eigen::Index n = Phi.rows(), m = K_mm.rows();
  const double inv_n = 1.0 / static_cast<double>(n);
  const Eigen::VectorXd f = Phi * theta;
  Eigen::VectorXd residual(n), sqrt_w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = Sigmoid(f[i]);
    residual[i] = p - y[i];
    sqrt_w[i] = std::sqrt(p * (1.0 - p));
  }
  const Eigen::VectorXd Ka = K_mm * theta.tail(m);
  g = inv_n * (Phi.transpose() * residual);
  g.tail(m) += lambda * Ka;
  const Eigen::MatrixXd Phi_w = sqrt_w.asDiagonal() * Phi;
  H.setZero(m + 1, m + 1);
  H.selfadjointView<Eigen::Lower>().rankUpdate(Phi_w.transpose(), inv_n);
  H.bottomRightCorner(m, m) += lambda * K_mm;
  const double jitter = kRelativeJitter * (H.diagonal().sum() / static_cast<double>(m + 1));
  H.diagonal().array() += std::max(jitter, kMinimumJitter);
}

}  // namespace

double Softplus(double f) {
  return f > 0.0 ? f + std::log1p(std::exp(-f)) : std::log1p(std::exp(f));
}

double Sigmoid(double f) {
  if (f >= 0.0) return 1.0 / (1.0 + std::exp(-f));
  const double e = std::exp(f);
  return e / (1.0 + e);
}

Eigen::MatrixXd SquaredDistances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::VectorXd a2 = A.rowwise().squaredNorm();
  const Eigen::VectorXd b2 = B.rowwise().squaredNorm();
  Eigen::MatrixXd D = -2.0 * (A * B.transpose());
  D.colwise() += a2;
  D.rowwise() += b2.transpose();
  return D.cwiseMax(0.0);
}

IrlsResult SolveKlrIrls(const Eigen::MatrixXd& K_nm, const Eigen::MatrixXd& K_mm,
                        const Eigen::VectorXd& y, double lambda, int max_iterations,
                        double tolerance) {
  const Eigen::Index n = K_nm.rows(), m = K_nm.cols();
  Eigen::MatrixXd Phi(n, m + 1);
  Phi.col(0).setOnes();
  Phi.rightCols(m) = K_nm;
  // Start from the constant model at the (smoothed) class prior.
  const double prior = (y.sum() + 0.5) / (static_cast<double>(n) + 1.0);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(m + 1);
  theta[0] = std::log(prior / (1.0 - prior));
  double J = Objective(Phi, K_mm, y, lambda, theta);
  IrlsResult result;
  Eigen::VectorXd g;
  Eigen::MatrixXd H;
  for (int it = 1; it <= max_iterations; ++it) {
    result.iterations = it;
    GradientAndHessian(Phi, K_mm, y, lambda, theta, g, H);
    const Eigen::VectorXd delta = -H.ldlt().solve(g);
    const double slope = g.dot(delta);  // <= 0; -slope is the Newton decrement
    if (-slope <= tolerance * J) {      // converged: take the last (tiny) full step and stop
      theta += delta;
      J = Objective(Phi, K_mm, y, lambda, theta);
      result.converged = true;
      break;
    }
    double step = 1.0;
    double J_new = Objective(Phi, K_mm, y, lambda, theta + delta);
    int halvings = 0;
    while (!(J_new <= J + kArmijo * step * slope) && halvings < kMaxHalvings) {
      step *= 0.5;
      ++halvings;
      J_new = Objective(Phi, K_mm, y, lambda, theta + step * delta);
    }
    if (halvings == kMaxHalvings) break;  // no descent possible in floating point: give up
    theta += step * delta;
    J = J_new;
  }
  result.bias = theta[0];
  result.alpha = theta.tail(m);
  result.objective = J;
  return result;
}

}  // namespace grasp::internal
