#pragma once
// Internal to libgrasp: the numerical core of KlrClassifier (kernel matrices and the Newton / IRLS
// solver of the penalised objective J documented in grasp/stability/klr_classifier.h).

#include <Eigen/Core>

namespace grasp::internal {

/// Solution of one KLR fit.
struct IrlsResult {
  double bias = 0.0;
  Eigen::VectorXd alpha;   // one per import point
  double objective = 0.0;  // J at the solution
  int iterations = 0;
  bool converged = false;
};

/// Minimises J(b, alpha) = mean_i [softplus(f_i) - y_i f_i] + lambda/2 alpha^T K_mm alpha with
/// f = b + K_nm alpha, y in {0, 1}. Newton steps with Armijo step halving; stops after the step
/// whose Newton decrement was <= tolerance * J (see the header of KlrClassifier).
IrlsResult SolveKlrIrls(const Eigen::MatrixXd& K_nm, const Eigen::MatrixXd& K_mm,
                        const Eigen::VectorXd& y, double lambda, int max_iterations,
                        double tolerance);

/// Squared Euclidean distances between the rows of A (n x d) and of B (m x d): n x m, >= 0.
Eigen::MatrixXd SquaredDistances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// log(1 + exp(f)) without overflow.
double Softplus(double f);
/// 1 / (1 + exp(-f)) without overflow.
double Sigmoid(double f);

}  // namespace grasp::internal
