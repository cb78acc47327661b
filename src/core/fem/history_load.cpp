#include "vbi_monitor/core/fem/history_load.h"

#include <stdexcept>

namespace vbi {

namespace {
/// acc + sum_j A_ij x_j over row i of A (compressed, row-major), by ascending j.
template <class Matrix>
inline double addRow(const Matrix& a, int i, const double* x, double acc) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  for (int p = outer[i]; p < outer[i + 1]; ++p) acc += value[p] * x[inner[p]];
  return acc;
}
}  // namespace

HistoryLoad::HistoryLoad(const Eigen::SparseMatrix<double>& mass,
                         const Eigen::SparseMatrix<double>& damping,
                         const Eigen::SparseMatrix<double>& stiffness)
    : m_(mass), c_(damping), k_(stiffness) {
  const Eigen::Index n = mass.rows();
  for (const RowMajorMatrix* a : {&m_, &c_, &k_}) {
    if (a->rows() != n || a->cols() != n) {
      throw std::invalid_argument("HistoryLoad: M, C and K must be square and of one size");
    }
  }
  m_.makeCompressed();
  c_.makeCompressed();
  k_.makeCompressed();
}

void HistoryLoad::evaluate(const Eigen::VectorXd& h_m, const Eigen::VectorXd& h_c,
                           const Eigen::VectorXd& h_k, bool with_stiffness,
                           Eigen::VectorXd& r) const {
  const int n = static_cast<int>(m_.rows());
  r.resize(n);
  const double* xm = h_m.data();
  const double* xc = h_c.data();
  const double* xk = h_k.data();
  for (int i = 0; i < n; ++i) {
    double acc = addRow(m_, i, xm, 0.0);
    acc = addRow(c_, i, xc, acc);
    if (with_stiffness) acc = addRow(k_, i, xk, acc);
    r[i] = acc;
  }
}

}  // namespace vbi
