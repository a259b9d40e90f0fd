#pragma once
// Products with the scaling H_X of one PSD block of a diagonal-sum problem, for the structured
// backends: H_X(U) = V U V (NT, V = R R' the scaling point) or (S U V + V U S) / 2 (HKM,
// V = Z^{-1}), cone_scaling.hpp.
#include <Eigen/Core>

#include "qshape/solver/cone_scaling.hpp"

namespace qshape::solver::detail {

class PsdBlockProducts {
 public:
  // The block's scaling at a new iterate; forgets the remembered product.
  void set(const PsdScaling& scaling);
  bool hkm() const { return s_.size() > 0; }
  const Eigen::MatrixXd& v() const { return v_; }
  const Eigen::MatrixXd& s() const { return s_; }  // empty for NT
  Index order() const { return v_.rows(); }

  // H_X(U).
  Eigen::MatrixXd apply(const Eigen::MatrixXd& u) const;
  // H_X(U)_ij alone: v_i' U v_j, or (s_i' U v_j + v_i' U s_j) / 2 (O(n^2)).
  double entry(const Eigen::MatrixXd& u, Index i, Index j) const;
  // H_X R for R = smat(rx~): by rank-one terms when R has few entries, as a multiple of the
  // remembered product when rx~ is a multiple of its right side, else by GEMMs (remembered when
  // rx~ is the largest yet at this scaling).
  Eigen::MatrixXd rx_congruence(const Vector& rx_scaled, const Eigen::MatrixXd& rx_matrix);

 private:
  Eigen::MatrixXd v_;  // NT scaling point, or Z^{-1} for HKM
  Eigen::MatrixXd s_;  // HKM: the block's S; empty for NT
  Vector remembered_rx_;
  Eigen::MatrixXd remembered_congruence_;
};

// Right sides with at most this many entries are applied entry by entry (rank-one terms, 4 n^2
// flops each) instead of through the 4 n^3 flops of a congruence; the margin below n covers the
// lower speed of rank-one updates.
bool has_few_entries(const Vector& v, Index order);

}  // namespace qshape::solver::detail
