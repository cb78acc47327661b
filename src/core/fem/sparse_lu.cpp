#include "vbi_monitor/core/fem/sparse_lu.h"

#include <Eigen/UmfPackSupport>
#include <stdexcept>

namespace vbi {

struct SparseLu::Impl {
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
};

SparseLu::SparseLu() : impl_(std::make_unique<Impl>()) {}
SparseLu::~SparseLu() = default;
SparseLu::SparseLu(SparseLu&&) noexcept = default;
SparseLu& SparseLu::operator=(SparseLu&&) noexcept = default;

void SparseLu::analyzePattern(const Eigen::SparseMatrix<double>& a) {
  impl_->lu.analyzePattern(a);
  if (impl_->lu.info() != Eigen::Success) {
    throw std::runtime_error("SparseLu: UMFPACK symbolic analysis failed");
  }
}

void SparseLu::refactor(const Eigen::SparseMatrix<double>& a) {
  impl_->lu.factorize(a);
  if (impl_->lu.info() != Eigen::Success) {
    throw std::runtime_error("SparseLu: UMFPACK numeric factorisation failed (singular matrix)");
  }
}

void SparseLu::solveInto(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  x = impl_->lu.solve(b);
}

}  // namespace vbi
