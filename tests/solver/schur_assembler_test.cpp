// The reduced Schur complement assembler against the naive dense product G' H G, where H is the
// dense (W'W)^{-1} built column by column from its definition on each cone: V F V, or
// (V F R + R F V) / 2 for the two-sided scaling of the hkm_dual direction.
#include <random>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "../../solver/src/schur/schur_assembler.hpp"

using namespace qshape::solver;
using namespace qshape::solver::schur;

namespace {

struct RandomSchurCase {
  SparseMatrix G;
  std::vector<ConeSpec> cones;
  std::vector<ConeInverseScaling> scalings;
};

Eigen::MatrixXd random_matrix(std::mt19937& rng, Index rows, Index cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd out(rows, cols);
  for (Index j = 0; j < cols; ++j)
    for (Index i = 0; i < rows; ++i) out(i, j) = normal(rng);
  return out;
}

// Columns get a per-block density drawn from {empty, one entry, sparse, dense} so that all three
// formulas and the skipped block/column pairs occur.
RandomSchurCase make_case(unsigned seed, Index columns, const std::vector<ConeSpec>& cones,
                          bool two_sided = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal;
  RandomSchurCase out;
  out.cones = cones;
  const std::vector<Index> offsets = cone_offsets(cones);
  std::vector<Eigen::Triplet<double>> triplets;
  for (Index j = 0; j < columns; ++j) {
    for (std::size_t k = 0; k < cones.size(); ++k) {
      const Index size = cones[k].size();
      const double kind = uniform(rng);
      if (kind < 0.2) continue;
      if (kind < 0.5) {
        const Index row = static_cast<Index>(uniform(rng) * static_cast<double>(size)) % size;
        triplets.emplace_back(offsets[k] + row, j, normal(rng));
        continue;
      }
      const double density = kind < 0.8 ? 0.15 : 0.9;
      for (Index r = 0; r < size; ++r)
        if (uniform(rng) < density) triplets.emplace_back(offsets[k] + r, j, normal(rng));
    }
  }
  out.G.resize(offsets.back(), columns);
  out.G.setFromTriplets(triplets.begin(), triplets.end());
  for (const ConeSpec& cone : cones) {
    ConeInverseScaling s;
    const Index n = cone.dim;
    if (cone.kind == ConeKind::psd) {
      const Eigen::MatrixXd b = random_matrix(rng, n, n);
      s.congruence =
          b * b.transpose() / static_cast<double>(n) + 0.5 * Eigen::MatrixXd::Identity(n, n);
      if (two_sided) {
        const Eigen::MatrixXd c = random_matrix(rng, n, n);
        s.congruence_right =
            c * c.transpose() / static_cast<double>(n) + 0.25 * Eigen::MatrixXd::Identity(n, n);
      }
    } else {
      s.diagonal = (random_matrix(rng, n, 1).array().abs() + 0.1).matrix();
      if (cone.kind == ConeKind::second_order) {
        s.low_rank = random_matrix(rng, n, 2);
        const Eigen::MatrixXd c = random_matrix(rng, 2, 2);
        s.core = c + c.transpose();  // indefinite in general, as in the NT scaling of Q^n
      }
    }
    out.scalings.push_back(s);
  }
  return out;
}

// H = (W'W)^{-1} as a dense matrix, one column per unit vector of the cone's rows.
Eigen::MatrixXd dense_inverse_scaling(const RandomSchurCase& c) {
  const std::vector<Index> offsets = cone_offsets(c.cones);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(offsets.back(), offsets.back());
  for (std::size_t k = 0; k < c.cones.size(); ++k) {
    const ConeSpec& cone = c.cones[k];
    const ConeInverseScaling& s = c.scalings[k];
    const Index size = cone.size();
    auto block = h.block(offsets[k], offsets[k], size, size);
    if (cone.kind == ConeKind::psd) {
      for (Index e = 0; e < size; ++e) {
        const Eigen::MatrixXd f = smat(Vector::Unit(size, e), cone.dim);
        if (s.congruence_right.size() == 0) {
          block.col(e) = svec(s.congruence * f * s.congruence);
        } else {
          const Eigen::MatrixXd vfr = s.congruence * f * s.congruence_right;
          block.col(e) = svec(Eigen::MatrixXd(0.5 * (vfr + vfr.transpose())));
        }
      }
    } else {
      block = s.diagonal.asDiagonal();
      if (cone.kind == ConeKind::second_order)
        block += s.low_rank * s.core * s.low_rank.transpose();
    }
  }
  return h;
}

double lower_relative_error(const Eigen::MatrixXd& m, const Eigen::MatrixXd& reference) {
  const Eigen::MatrixXd ref_lower = reference.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd m_lower = m.triangularView<Eigen::Lower>();
  return (m_lower - ref_lower).norm() / ref_lower.norm();
}

const std::vector<ConeSpec> kMixedCones = {{ConeKind::nonnegative, 5},
                                           {ConeKind::psd, 7},
                                           {ConeKind::second_order, 4},
                                           {ConeKind::psd, 3},
                                           {ConeKind::psd, 1}};

}  // namespace

TEST_CASE("Schur assembler matches G'(W'W)^-1 G for every formula", "[schur]") {
  const bool two_sided = GENERATE(false, true);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const RandomSchurCase c = make_case(seed, 23, kMixedCones, two_sided);
    const Eigen::MatrixXd dense_g = Eigen::MatrixXd(c.G);
    const Eigen::MatrixXd reference = dense_g.transpose() * dense_inverse_scaling(c) * dense_g;
    for (const auto forced :
         {std::optional<SchurFormula>{}, std::optional{SchurFormula::full_product},
          std::optional{SchurFormula::entry_product}, std::optional{SchurFormula::direct}}) {
      FormulaCostModel model;
      model.forced = forced;
      SchurAssembler assembler(c.G, c.cones, model);
      Eigen::MatrixXd m;
      assembler.assemble(c.scalings, m);
      INFO("seed " << seed << " formula " << (forced ? static_cast<int>(*forced) : -1)
                   << " two-sided " << two_sided);
      REQUIRE(m.rows() == 23);
      CHECK(lower_relative_error(m, reference) < 1e-12);
      // The strict upper triangle is left at zero.
      CHECK(Eigen::MatrixXd(m.triangularView<Eigen::StrictlyUpper>()).norm() == 0.0);
    }
  }
}

TEST_CASE("Schur assembler reuses its analysis over new scalings", "[schur]") {
  RandomSchurCase c = make_case(11, 17, kMixedCones);
  SchurAssembler assembler(c.G, c.cones);
  Eigen::MatrixXd m;
  for (unsigned round = 0; round < 3; ++round) {
    c.scalings = make_case(100 + round, 17, kMixedCones).scalings;
    assembler.assemble(c.scalings, m);
    const Eigen::MatrixXd dense_g = Eigen::MatrixXd(c.G);
    const Eigen::MatrixXd reference = dense_g.transpose() * dense_inverse_scaling(c) * dense_g;
    CHECK(lower_relative_error(m, reference) < 1e-12);
  }
}

TEST_CASE("Schur formula choice follows the constraint density", "[schur]") {
  // One order-30 block: two dense constraints, then 500 with a single entry (SDPLIB's max-cut and
  // theta pattern). The later nonzeros (S = 2 * 465 + 500) outnumber n^2 = 900, so forming the
  // whole V F V (F1) pays off for the dense rows, and the single entries take F3.
  const Index n = 30;
  const Index size = svec_size(n);
  const Index singles = 500;
  std::vector<Eigen::Triplet<double>> triplets;
  for (Index r = 0; r < size; ++r) {
    triplets.emplace_back(r, 0, 1.0 + 0.01 * static_cast<double>(r));
    triplets.emplace_back(r, 1, 2.0 - 0.01 * static_cast<double>(r));
  }
  for (Index j = 2; j < 2 + singles; ++j) triplets.emplace_back((j * 37) % size, j, 1.0);
  SparseMatrix G(size, 2 + singles);
  G.setFromTriplets(triplets.begin(), triplets.end());
  SchurAssembler assembler(G, {{ConeKind::psd, n}});
  const PsdBlockPlan& block = assembler.structure().psd.front();
  REQUIRE(block.constraints.size() == static_cast<std::size_t>(2 + singles));
  CHECK(block.constraints.front() == 0);
  CHECK(block.formulas.front() == SchurFormula::full_product);
  CHECK(block.formulas.back() == SchurFormula::direct);
  const FormulaCounts counts = assembler.formula_counts();
  CHECK(counts.full_product + counts.entry_product + counts.direct == 2 + singles);
  // Single entries take F3 or, when many nonzeros follow, the equivalent length-1 F2 products.
  CHECK(counts.direct + counts.entry_product >= singles);
  CHECK(counts.direct > 0);
}

TEST_CASE("Schur assembler rejects data that does not fit the cones", "[schur]") {
  const RandomSchurCase c = make_case(3, 6, kMixedCones);
  REQUIRE_THROWS_WITH(SchurAssembler(c.G, {{ConeKind::psd, 7}}), Catch::Contains("G"));
  FormulaCostModel bad_model;
  bad_model.indirect_access_cost = -1.0;
  REQUIRE_THROWS_WITH(SchurAssembler(c.G, c.cones, bad_model),
                      Catch::Contains("indirect_access_cost"));
  SchurAssembler assembler(c.G, c.cones);
  Eigen::MatrixXd m;
  std::vector<ConeInverseScaling> scalings = c.scalings;
  scalings[3].congruence = Eigen::MatrixXd::Identity(2, 2);
  REQUIRE_THROWS_WITH(assembler.assemble(scalings, m), Catch::Contains("scalings[3].congruence"));
  scalings = c.scalings;
  scalings[0].diagonal.resize(4);
  REQUIRE_THROWS_WITH(assembler.assemble(scalings, m), Catch::Contains("scalings[0].diagonal"));
  scalings = c.scalings;
  scalings[2].core.resize(1, 1);
  REQUIRE_THROWS_WITH(assembler.assemble(scalings, m), Catch::Contains("scalings[2].core"));
  scalings.pop_back();
  REQUIRE_THROWS_WITH(assembler.assemble(scalings, m), Catch::Contains("scalings"));
}
