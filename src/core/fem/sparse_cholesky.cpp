#include "vbi_monitor/core/fem/sparse_cholesky.h"

#include <Eigen/CholmodSupport>
#include <stdexcept>

namespace vbi {

struct SparseCholesky::Impl {
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::compute(const Eigen::SparseMatrix<double>& a) {
  rows_ = static_cast<int>(a.rows());
  impl_->llt.compute(a);
  if (impl_->llt.info() != Eigen::Success) {
    throw std::runtime_error(
        "CHOLMOD: matrix is not positive definite (is the structure supported against rigid-body "
        "motion?)");
  }
}

void SparseCholesky::refactor(const Eigen::SparseMatrix<double>& a) {
  impl_->llt.factorize(a);
  if (impl_->llt.info() != Eigen::Success) {
    throw std::runtime_error("CHOLMOD: refactorisation failed (matrix not positive definite)");
  }
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  return impl_->llt.solve(b);
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const {
  return impl_->llt.solve(b);
}

}  // namespace vbi
