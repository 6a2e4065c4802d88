#include "core/sparse_rows.h"

#include <Eigen/IterativeLinearSolvers>

namespace shelter {

LinearSolve solve_bicgstab(const SparseRowMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                           double tolerance, int max_iterations) {
  LinearSolve out;
  if (A.rows() == 0) {
    out.converged = true;
    return out;
  }
  const double bnorm = b.norm();
  if (bnorm == 0) {  // the zero right-hand side has the zero solution
    x.setZero(b.size());
    out.converged = true;
    return out;
  }
  Eigen::BiCGSTAB<SparseRowMatrix, Eigen::DiagonalPreconditioner<double>> solver;
  solver.setTolerance(tolerance);
  solver.setMaxIterations(max_iterations);
  solver.compute(A);
  if (x.size() != b.size()) x.setZero(b.size());
  x = solver.solveWithGuess(b, x);
  out.iterations = static_cast<int>(solver.iterations());
  out.residual = (A * x - b).norm() / bnorm;
  out.converged = solver.info() == Eigen::Success && x.allFinite() && out.residual <= 10 * tolerance;
  return out;
}

}  // namespace shelter
