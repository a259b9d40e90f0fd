// Sparse quasi-definite backend on SuiteSparse: the regularised KKT matrix K_reg in compressed
// columns (both triangles, as LDL reads columns of P K P'), an AMD ordering and LDL's symbolic
// analysis once in analyze(), and LDL's up-looking numeric factorisation P K P' = L D L' in
// every factor(). The (z, z) block -H is diagonal for the orthant and a dense block for every
// second-order and PSD cone. Dynamic regularisation: a pivot of the wrong sign for its row
// (quasi-definite: + for x rows, - for y and z rows) or with |d| below the threshold enlarges
// the regularisation and refactors.
#include <limits>
#include <stdexcept>
#include <vector>

extern "C" {
#include <amd.h>
#include <ldl.h>
}

#include "backends/kkt_assembly.hpp"

namespace qshape::solver {
namespace {

using Triplet = Eigen::Triplet<double, int>;

class SparseLdlBackend final : public KktBackend {
 public:
  std::string_view name() const override { return "sparse_ldl"; }
  // The KKT matrix holds H = W'W only.
  InverseFactor inverse_factor() const override { return InverseFactor::omitted; }

  void analyze(const ConicProblem& problem) override {
    n_ = problem.num_variables();
    p_ = problem.num_equalities();
    m_ = problem.num_cone_rows();
    const Index N = n_ + p_ + m_;
    if (N >= std::numeric_limits<int>::max())
      throw std::invalid_argument("problem: too large for the sparse_ldl backend");
    assemble_pattern(problem);
    order_and_analyze();
  }

  // Same pattern: the same K pattern, so the AMD ordering and LDL's symbolic analysis stand;
  // only the values of K are assembled again.
  void update_values(const ConicProblem& problem) override { assemble_pattern(problem); }

  FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) override {
    used_ = reg;
    fill_scaling_values(scaling);
    const int N = static_cast<int>(n_ + p_ + m_);
    for (int attempt = 0; attempt <= (reg.dynamic ? reg.max_retries : 0); ++attempt) {
      Vector values = scaled_values_;
      for (Index i = 0; i < N; ++i) values(diagonal_[i]) += i < n_ ? used_.primal : -used_.dual;
      const int done =
          ldl_numeric(N, Kp_.data(), Ki_.data(), values.data(), Lp_.data(), parent_.data(),
                      lnz_.data(), Li_.data(), Lx_.data(), D_.data(), work_.data(), pattern_.data(),
                      flag_.data(), perm_.data(), perm_inv_.data());
      if (done == N && pivots_ok(reg.threshold))
        return attempt == 0 ? FactorStatus::ok : FactorStatus::regularized;
      used_.grow();
    }
    return FactorStatus::failed;
  }

  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override {
    const int N = static_cast<int>(n_ + p_ + m_);
    Vector b(N), y(N), x(N);
    b << rx, ry, rz;
    ldl_perm(N, y.data(), b.data(), perm_.data());
    ldl_lsolve(N, y.data(), Lp_.data(), Li_.data(), Lx_.data());
    ldl_dsolve(N, y.data(), D_.data());
    ldl_ltsolve(N, y.data(), Lp_.data(), Li_.data(), Lx_.data());
    ldl_permt(N, x.data(), y.data(), perm_.data());
    dx = x.head(n_);
    dy = x.segment(n_, p_);
    dz = x.tail(m_);
  }

  Regularization used_regularization() const override { return used_; }

 private:
  struct DenseBlock {
    std::size_t cone = 0;
    std::vector<int> positions;  // value index of entry (r, c) of the block, column major
  };

  void assemble_pattern(const ConicProblem& problem) {
    const int N = static_cast<int>(n_ + p_ + m_);
    std::vector<Triplet> triplets;
    triplets.reserve(N + 2 * (problem.A.nonZeros() + problem.G.nonZeros()));
    for (int i = 0; i < N; ++i) triplets.emplace_back(i, i, 0.0);
    auto add_off_diagonal = [&](const SparseMatrix& M, int row_offset) {
      for (int j = 0; j < M.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(M, j); it; ++it) {
          triplets.emplace_back(row_offset + it.row(), j, it.value());
          triplets.emplace_back(j, row_offset + it.row(), it.value());
        }
    };
    if (p_ > 0) add_off_diagonal(problem.A, static_cast<int>(n_));
    if (m_ > 0) add_off_diagonal(problem.G, static_cast<int>(n_ + p_));
    const std::vector<Index> offsets = cone_offsets(problem.cones);
    for (std::size_t k = 0; k < problem.cones.size(); ++k) {
      if (problem.cones[k].kind == ConeKind::nonnegative) continue;
      const int first = static_cast<int>(n_ + p_ + offsets[k]);
      const int size = static_cast<int>(problem.cones[k].size());
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r) triplets.emplace_back(first + r, first + c, 0.0);
    }
    SparseMatrix K(N, N);
    K.setFromTriplets(triplets.begin(), triplets.end());
    K.makeCompressed();
    Kp_.assign(K.outerIndexPtr(), K.outerIndexPtr() + N + 1);
    Ki_.assign(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros());
    base_values_ = Eigen::Map<const Vector>(K.valuePtr(), K.nonZeros());

    diagonal_.resize(N);
    for (int i = 0; i < N; ++i) diagonal_[i] = position(i, i);
    blocks_.clear();
    nonnegative_.clear();
    for (std::size_t k = 0; k < problem.cones.size(); ++k) {
      const int first = static_cast<int>(n_ + p_ + offsets[k]);
      const int size = static_cast<int>(problem.cones[k].size());
      if (problem.cones[k].kind == ConeKind::nonnegative) {
        nonnegative_.push_back({k, first});
        continue;
      }
      DenseBlock block;
      block.cone = k;
      block.positions.reserve(static_cast<std::size_t>(size) * size);
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r) block.positions.push_back(position(first + r, first + c));
      blocks_.push_back(std::move(block));
    }
  }

  int position(int row, int col) const {
    const auto begin = Ki_.begin() + Kp_[col], end = Ki_.begin() + Kp_[col + 1];
    const auto it = std::lower_bound(begin, end, row);
    return static_cast<int>(it - Ki_.begin());
  }

  void order_and_analyze() {
    const int N = static_cast<int>(n_ + p_ + m_);
    perm_.resize(N);
    perm_inv_.resize(N);
    double control[AMD_CONTROL], info[AMD_INFO];
    amd_defaults(control);
    if (N > 0 && amd_order(N, Kp_.data(), Ki_.data(), perm_.data(), control, info) < AMD_OK)
      throw std::runtime_error("sparse_ldl: AMD ordering failed");
    Lp_.resize(N + 1);
    parent_.resize(N);
    lnz_.resize(N);
    flag_.resize(N);
    ldl_symbolic(N, Kp_.data(), Ki_.data(), Lp_.data(), parent_.data(), lnz_.data(), flag_.data(),
                 perm_.data(), perm_inv_.data());
    Li_.resize(std::max(1, Lp_[N]));
    Lx_.resize(std::max(1, Lp_[N]));
    D_.resize(N);
    work_.resize(N);
    pattern_.resize(N);
  }

  // K values without regularisation: A, G and -H.
  void fill_scaling_values(const ConeScaling& scaling) {
    scaled_values_ = base_values_;
    for (const auto& [cone, first] : nonnegative_) {
      const Vector& w = scaling.nonnegative(cone).w;
      for (Index i = 0; i < w.size(); ++i) scaled_values_(diagonal_[first + i]) -= w(i) * w(i);
    }
    for (const DenseBlock& block : blocks_) {
      const Eigen::MatrixXd H = scaling.dense_block(block.cone, ScalingOperator::H);
      const Index size = H.rows();
      for (Index c = 0; c < size; ++c)
        for (Index r = 0; r < size; ++r) scaled_values_(block.positions[c * size + r]) -= H(r, c);
    }
  }

  bool pivots_ok(double threshold) const {
    for (Index k = 0; k < static_cast<Index>(D_.size()); ++k) {
      if (!std::isfinite(D_[k])) return false;
      if (!detail::pivot_ok(D_[k], perm_[k] < n_, threshold)) return false;
    }
    return true;
  }

  Index n_ = 0, p_ = 0, m_ = 0;
  std::vector<int> Kp_, Ki_;
  Vector base_values_, scaled_values_;
  std::vector<int> diagonal_;
  std::vector<std::pair<std::size_t, int>> nonnegative_;  // (cone, first row in K)
  std::vector<DenseBlock> blocks_;
  std::vector<int> perm_, perm_inv_, Lp_, parent_, lnz_, flag_, Li_, pattern_;
  std::vector<double> Lx_, D_, work_;
  Regularization used_;
};

}  // namespace

std::unique_ptr<KktBackend> make_sparse_ldl_backend(const Options& /*options*/) {
  return std::make_unique<SparseLdlBackend>();
}

}  // namespace qshape::solver
