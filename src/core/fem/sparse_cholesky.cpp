#include "vbi_monitor/core/fem/sparse_cholesky.h"

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vbi {

namespace {
/// Eigen's CHOLMOD wrapper with access to its factor, for cholmod_solve2 (same system and
/// arithmetic as the wrapper's solve, but with workspace kept between calls).
class Llt : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  cholmod_factor* factor() const { return m_cholmodFactor; }
  /// This decomposition becomes a copy of `other`'s factor (cholmod_copy_factor), with its own
  /// CHOLMOD common (hence work space): no analysis, no numeric factorisation.
  void copyFactorOf(const Llt& other) {
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
    m_cholmodFactor =
        other.m_cholmodFactor ? cholmod_copy_factor(other.m_cholmodFactor, &cholmod()) : nullptr;
    if (other.m_cholmodFactor && !m_cholmodFactor) {
      throw std::runtime_error("CHOLMOD: copying a factor failed (out of memory?)");
    }
    m_isInitialized = other.m_isInitialized;
    m_info = other.m_info;
    m_analysisIsOk = other.m_analysisIsOk;
    m_factorizationIsOk = other.m_factorizationIsOk;
    m_shiftOffset[0] = other.m_shiftOffset[0];
    m_shiftOffset[1] = other.m_shiftOffset[1];
  }
};
}  // namespace

struct SparseCholesky::Impl {
  /// cholmod_solve2's solution and work space, reused while their sizes fit.
  struct Workspace {
    cholmod_dense* x = nullptr;
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
    void free(cholmod_common& c) {
      if (x) cholmod_free_dense(&x, &c);
      if (y) cholmod_free_dense(&y, &c);
      if (e) cholmod_free_dense(&e, &c);
    }
  };
  Llt llt;
  Workspace vector_ws, matrix_ws;  // one each, so alternating shapes do not reallocate

  ~Impl() { freeWorkspace(); }
  void freeWorkspace() {
    vector_ws.free(llt.cholmod());
    matrix_ws.free(llt.cholmod());
  }
  // The permuted right-hand sides of own solves: one, and several (kept apart, so alternating
  // counts do not reallocate).
  Eigen::VectorXd work_one, work_many;
  // The simplicial factor's elimination tree (parent of each pivot, -1 for a root), the length
  // of each pivot's path to its root, and the pivot of each DOF; built after each
  // factorisation.
  std::vector<int> parent, path_length, pivot_of;

  void buildTree() {
    parent.clear();
    path_length.clear();
    pivot_of.clear();
    if (!ownSolvable()) return;
    const cholmod_factor* f = llt.factor();
    const int n = static_cast<int>(f->n);
    const int* perm = static_cast<const int*>(f->Perm);
    const int* lp = static_cast<const int*>(f->p);
    const int* li = static_cast<const int*>(f->i);
    const int* lnz = static_cast<const int*>(f->nz);
    parent.assign(n, -1);
    path_length.assign(n, 1);
    pivot_of.assign(n, 0);
    // A column's first entry below the diagonal is its parent (rows sorted, as CHOLMOD keeps a
    // simplicial factor's pattern).
    for (int j = 0; j < n; ++j) {
      if (lnz[j] > 1) parent[j] = li[lp[j] + 1];
      pivot_of[perm[j]] = j;
    }
    for (int j = n - 1; j >= 0; --j) {
      if (parent[j] >= 0) path_length[j] = path_length[parent[j]] + 1;
    }
  }
  /// True if column j and j + 1 are eliminated together (the same pattern below j + 1:
  /// consecutive columns of a band, mostly), as CHOLMOD does.
  static bool paired(int j, int n, const int* lp, const int* li, const int* lnz) {
    return j + 1 < n && lnz[j + 1] == lnz[j] - 1 && lnz[j] > 1 && li[lp[j] + 1] == j + 1;
  }
  /// L z = y in place (unit L: the diagonal entries, which hold D, are not used).
  void forwardInPlace(double* y) const {
    const cholmod_factor* f = llt.factor();
    const int n = static_cast<int>(f->n);
    const int* lp = static_cast<const int*>(f->p);
    const int* li = static_cast<const int*>(f->i);
    const int* lnz = static_cast<const int*>(f->nz);
    const double* lx = static_cast<const double*>(f->x);
    for (int j = 0; j < n;) {
      if (paired(j, n, lp, li, lnz)) {
        const double y0 = y[j];
        const double y1 = y[j + 1] - lx[lp[j] + 1] * y0;
        y[j + 1] = y1;
        const int len = lnz[j + 1] - 1;
        const int* rows = li + lp[j + 1] + 1;
        const double* l0 = lx + lp[j] + 2;
        const double* l1 = lx + lp[j + 1] + 1;
        for (int q = 0; q < len; ++q) y[rows[q]] -= l0[q] * y0 + l1[q] * y1;
        j += 2;
      } else {
        const double yj = y[j];
        const int end = lp[j] + lnz[j];
        for (int p = lp[j] + 1; p < end; ++p) y[li[p]] -= lx[p] * yj;
        j += 1;
      }
    }
  }
  /// w = D^-1 z, then L^T x = w in place.
  void backwardInPlace(double* y) const {
    const cholmod_factor* f = llt.factor();
    const int n = static_cast<int>(f->n);
    const int* lp = static_cast<const int*>(f->p);
    const int* li = static_cast<const int*>(f->i);
    const int* lnz = static_cast<const int*>(f->nz);
    const double* lx = static_cast<const double*>(f->x);
    for (int j = 0; j < n; ++j) y[j] /= lx[lp[j]];
    for (int j = n - 1; j >= 0;) {
      if (j >= 1 && paired(j - 1, n, lp, li, lnz)) {
        const int j0 = j - 1;
        const int len = lnz[j] - 1;
        const int* rows = li + lp[j] + 1;
        const double* l0 = lx + lp[j0] + 2;
        const double* l1 = lx + lp[j] + 1;
        double s0 = 0.0, s1 = 0.0;
        for (int q = 0; q < len; ++q) {
          const double yi = y[rows[q]];
          s0 += l0[q] * yi;
          s1 += l1[q] * yi;
        }
        const double y1 = y[j] - s1;
        y[j] = y1;
        y[j0] = y[j0] - s0 - lx[lp[j0] + 1] * y1;
        j -= 2;
      } else {
        double yj = y[j];
        const int end = lp[j] + lnz[j];
        for (int p = lp[j] + 1; p < end; ++p) yj -= lx[p] * y[li[p]];
        y[j] = yj;
        j -= 1;
      }
    }
  }

  /// True if the factor is a real simplicial LDL^T, solved by ownSolve().
  bool ownSolvable() const {
    const cholmod_factor* f = llt.factor();
    return f && !f->is_super && !f->is_ll && f->xtype == CHOLMOD_REAL && f->itype == CHOLMOD_INT;
  }
  /// X = A^-1 B for nc right-hand sides (column-major, leading dimension n) with the simplicial
  /// factor P A P^T = L D L^T (L unit lower triangular, stored by columns with the diagonal,
  /// which holds D, first): CHOLMOD's solves, without work space allocated per call. The
  /// right-hand sides are interleaved so each entry of L is loaded once for all of them.
  void ownSolve(const double* b, double* x, int nc) {
    // A compile-time count for the common cases, so the inner loops unroll.
    if (nc == 1) return ownSolveOne(b, x);
    if (nc == 8) return ownSolveN<8>(b, x, 8);
    // Wider blocks in slices of kMaxBlock columns.
    for (int c0 = 0; c0 < nc; c0 += kMaxBlock) {
      const int m = std::min(kMaxBlock, nc - c0);
      const size_t n = llt.factor()->n;
      ownSolveN<0>(b + c0 * n, x + c0 * n, m);
    }
  }
  /// One right-hand side: the forward half, then D^-1 and the backward half (each value of
  /// z divided once by its pivot, before the backward half reads it, as CHOLMOD's solve does).
  void ownSolveOne(const double* b, double* x) {
    const cholmod_factor* f = llt.factor();
    const int n = static_cast<int>(f->n);
    const int* perm = static_cast<const int*>(f->Perm);
    work_one.resize(n);
    double* y = work_one.data();
    for (int k = 0; k < n; ++k) y[k] = b[perm[k]];
    forwardInPlace(y);
    backwardInPlace(y);
    for (int k = 0; k < n; ++k) x[perm[k]] = y[k];
  }

  static constexpr int kMaxBlock = 64;  ///< right-hand sides solved together at most
  /// interleaved: X is written row by row, x[i * nc + c] (the right-hand sides of one row
  /// together), instead of column by column.
  template <int kFixed>
  void ownSolveN(const double* b, double* x, int nc_runtime, bool interleaved = false) {
    const int nc = kFixed > 0 ? kFixed : nc_runtime;
    constexpr int kLocal = kFixed > 0 ? kFixed : kMaxBlock;
    const cholmod_factor* f = llt.factor();
    const int n = static_cast<int>(f->n);
    const int* perm = static_cast<const int*>(f->Perm);
    const int* lp = static_cast<const int*>(f->p);
    const int* li = static_cast<const int*>(f->i);
    const int* lnz = static_cast<const int*>(f->nz);
    const double* lx = static_cast<const double*>(f->x);
    Eigen::VectorXd& work = nc == 1 ? work_one : work_many;
    work.resize(static_cast<Eigen::Index>(n) * nc);
    double* y = work.data();  // y[k * nc + c]
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < n; ++k) y[k * nc + c] = b[static_cast<size_t>(c) * n + perm[k]];
    // Columns of A^-1 (unit right-hand sides) are sparse in the forward solve: only the
    // elimination-tree ancestors of their DOFs fill in. A column of L whose right-hand-side
    // entries are all zero changes nothing and is skipped (exactly: it would subtract zeros).
    for (int j = 0; j < n; ++j) {  // L D z = y
      double* yj = y + j * nc;
      bool zero = true;
      for (int c = 0; c < nc; ++c) zero = zero && yj[c] == 0.0;
      if (zero) continue;
      // The right-hand sides of column j in a local copy: the compiler then knows the rows
      // updated do not alias it and vectorises over the right-hand sides (same operations,
      // same bits).
      double t[kLocal];
      for (int c = 0; c < nc; ++c) t[c] = yj[c];
      const int end = lp[j] + lnz[j];
      for (int p = lp[j] + 1; p < end; ++p) {
        double* yi = y + li[p] * nc;
        const double l = lx[p];
        for (int c = 0; c < nc; ++c) yi[c] -= l * t[c];
      }
      for (int c = 0; c < nc; ++c) yj[c] = t[c] / lx[lp[j]];
    }
    for (int j = n - 1; j >= 0; --j) {  // L^T w = z
      double* yj = y + j * nc;
      double t[kLocal];
      for (int c = 0; c < nc; ++c) t[c] = yj[c];
      const int end = lp[j] + lnz[j];
      for (int p = lp[j] + 1; p < end; ++p) {
        const double* yi = y + li[p] * nc;
        const double l = lx[p];
        for (int c = 0; c < nc; ++c) t[c] -= l * yi[c];
      }
      for (int c = 0; c < nc; ++c) yj[c] = t[c];
    }
    if (interleaved) {
      for (int k = 0; k < n; ++k)
        for (int c = 0; c < nc; ++c) x[static_cast<size_t>(perm[k]) * nc + c] = y[k * nc + c];
      return;
    }
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < n; ++k) x[static_cast<size_t>(c) * n + perm[k]] = y[k * nc + c];
  }

  /// Solves A X = B for column-major B (rows x cols at data); returns X (owned by ws).
  const double* solve(const double* data, Eigen::Index rows, Eigen::Index cols, Workspace& ws) {
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(rows);
    b.ncol = static_cast<size_t>(cols);
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(data);  // read only
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, llt.factor(), &b, nullptr, &ws.x, nullptr, &ws.y, &ws.e,
                        &llt.cholmod())) {
      throw std::runtime_error("CHOLMOD: solve failed");
    }
    return static_cast<const double*>(ws.x->x);
  }
};

SparseCholesky::SparseCholesky(Kind kind) : impl_(std::make_unique<Impl>()), kind_(kind) {
  if (kind != Kind::kAuto) impl_->llt.setMode(Eigen::CholmodLDLt);
}
SparseCholesky::SparseCholesky(const SparseCholesky& other) : SparseCholesky(other.kind_) {
  impl_->llt.copyFactorOf(other.impl_->llt);
  impl_->parent = other.impl_->parent;
  impl_->path_length = other.impl_->path_length;
  impl_->pivot_of = other.impl_->pivot_of;
  rows_ = other.rows_;
}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::compute(const Eigen::SparseMatrix<double>& a) {
  analyzePattern(a);
  refactor(a);
}

void SparseCholesky::analyzePattern(const Eigen::SparseMatrix<double>& a) {
  rows_ = static_cast<int>(a.rows());
  impl_->freeWorkspace();
  if (kind_ == Kind::kSimplicialNestedDissection) {
    cholmod_common& c = impl_->llt.cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_METIS;
    c.postorder = 1;
    impl_->llt.analyzePattern(a);
    if (impl_->llt.info() == Eigen::Success) return;
    c.nmethods = 0;  // no METIS in this CHOLMOD: its default choice
  }
  impl_->llt.analyzePattern(a);
}

void SparseCholesky::refactor(const Eigen::SparseMatrix<double>& a) {
  impl_->llt.factorize(a);
  if (impl_->llt.info() != Eigen::Success) {
    throw std::runtime_error(
        "CHOLMOD: matrix is not positive definite (is the structure supported against rigid-body "
        "motion?)");
  }
  impl_->buildTree();
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x(b.size());
  solveInto(b, x);
  return x;
}

namespace {
void checkRows(Eigen::Index b_rows, int rows) {
  if (b_rows != rows) {
    throw std::invalid_argument("SparseCholesky: right-hand side of " + std::to_string(b_rows) +
                                " rows for a factor of " + std::to_string(rows));
  }
}
}  // namespace

void SparseCholesky::solveInto(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  checkRows(b.size(), rows_);
  x.resize(b.size());
  if (impl_->ownSolvable()) {
    impl_->ownSolve(b.data(), x.data(), 1);
    return;
  }
  const double* r = impl_->solve(b.data(), b.size(), 1, impl_->vector_ws);
  std::memcpy(x.data(), r, sizeof(double) * static_cast<size_t>(b.size()));
}

void SparseCholesky::solveInto(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const {
  checkRows(b.rows(), rows_);
  x.resize(b.rows(), b.cols());
  if (impl_->ownSolvable()) {
    impl_->ownSolve(b.data(), x.data(), static_cast<int>(b.cols()));
    return;
  }
  const double* r = impl_->solve(b.data(), b.rows(), b.cols(), impl_->matrix_ws);
  std::memcpy(x.data(), r, sizeof(double) * static_cast<size_t>(b.size()));
}

void SparseCholesky::solveInterleavedInto(const Eigen::MatrixXd& b, double* x) const {
  const int nc = static_cast<int>(b.cols());
  const size_t n = static_cast<size_t>(b.rows());
  if (impl_->ownSolvable() && nc == 8) {
    impl_->ownSolveN<8>(b.data(), x, 8, true);
    return;
  }
  const Eigen::MatrixXd cols = solve(b);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < nc; ++c) x[i * nc + c] = cols(static_cast<Eigen::Index>(i), c);
}

namespace {
void requireTree(const std::vector<int>& parent) {
  if (parent.empty()) {
    throw std::logic_error("SparseCholesky: the solve's halves need a simplicial LDL^T factor");
  }
}
}  // namespace

void SparseCholesky::forwardInto(const Eigen::VectorXd& b, Eigen::VectorXd& z) const {
  requireTree(impl_->parent);
  checkRows(b.size(), rows_);
  z.resize(rows_);
  const int* perm = static_cast<const int*>(impl_->llt.factor()->Perm);
  for (int k = 0; k < rows_; ++k) z[k] = b[perm[k]];
  impl_->forwardInPlace(z.data());
}

void SparseCholesky::backwardInto(Eigen::VectorXd& z, Eigen::VectorXd& x) const {
  requireTree(impl_->parent);
  checkRows(z.size(), rows_);
  x.resize(rows_);
  impl_->backwardInPlace(z.data());
  const int* perm = static_cast<const int*>(impl_->llt.factor()->Perm);
  for (int k = 0; k < rows_; ++k) x[perm[k]] = z[k];
}

int SparseCholesky::pivotOf(int dof) const {
  requireTree(impl_->parent);
  return impl_->pivot_of[dof];
}

const std::vector<int>& SparseCholesky::eliminationParent() const { return impl_->parent; }

int SparseCholesky::pathLength(int k) const {
  requireTree(impl_->parent);
  return impl_->path_length[k];
}

double SparseCholesky::pivot(int k) const {
  requireTree(impl_->parent);
  const cholmod_factor* f = impl_->llt.factor();
  return static_cast<const double*>(f->x)[static_cast<const int*>(f->p)[k]];
}

int SparseCholesky::forwardUnit(int k, double* values, double* work) const {
  requireTree(impl_->parent);
  const cholmod_factor* f = impl_->llt.factor();
  const int* lp = static_cast<const int*>(f->p);
  const int* li = static_cast<const int*>(f->i);
  const int* lnz = static_cast<const int*>(f->nz);
  const double* lx = static_cast<const double*>(f->x);
  // Only the pivots on the path from k receive updates (a column's rows are its ancestors), so
  // the forward solve of e_k visits them alone, in ascending order.
  work[k] = 1.0;
  int t = 0;
  for (int j = k; j >= 0; j = impl_->parent[j]) {
    const double xj = work[j];
    work[j] = 0.0;
    values[t++] = xj;
    if (xj == 0.0) continue;
    const int end = lp[j] + lnz[j];
    for (int p = lp[j] + 1; p < end; ++p) work[li[p]] -= lx[p] * xj;
  }
  return t;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x;
  solveInto(b, x);
  return x;
}

}  // namespace vbi
