#pragma once
// Which search direction the interior-point iterations take in the PSD blocks of K.
//
// All three are members of the Monteiro-Zhang family. For a PSD block with slack S (rows of s) and
// dual Z (rows of z), the linearised complementarity is eliminated as ds = t - H dz with
//   nesterov_todd  H(U) = V U V, V the NT scaling point (V Z V = S): self-dual, needs a matrix
//                  square root of a product of S and Z (an eigenproblem or an SVD per iteration);
//   hkm            H(U) = (S U Z^{-1} + Z^{-1} U S) / 2 (Helmberg-Rendl-Vanderbei-Wolkowicz,
//                  Kojima-Shindoh-Hara, Monteiro): needs S and Z^{-1} only, so no eigenproblem,
//                  and Z^{-1} keeps the structure of Z (a Toeplitz dual is inverted in O(N^2));
//   hkm_dual       the same with the roles of s and z exchanged: H^{-1}(U) = (Z U S^{-1} +
//                  S^{-1} U Z) / 2, so H^{-1} is explicit and H (a Lyapunov solve) is not. The
//                  reduced Schur complement uses H^{-1} alone: M_ij = trace(F_i Z F_j S^{-1}).
// The second-order and orthant blocks always take the NT direction.
//
// With the PSD variable as the slack s (a problem in the SDP primal standard form, X = S, as the
// ProblemBuilder makes it), hkm is the direction of SDPT3's HKM option; with it as z (SDPA files,
// X = Z, and s the dual slack) hkm_dual is: the direction of CSDP, whose Schur complement entry
// is trace(A_i X A_j Z_dual^{-1}).
#include <cstdint>
#include <string_view>

namespace qshape::solver {

// automatic: hkm_dual where the Schur backend runs and the largest PSD block has order >=
// kHkmDualMinOrder (its eigenproblems and GEMMs dominate there), nesterov_todd elsewhere
// (resolve_psd_direction, kkt_backend.hpp).
enum class PsdDirection : std::uint8_t { nesterov_todd, hkm, hkm_dual, automatic };

std::string_view to_string(PsdDirection direction);

}  // namespace qshape::solver
