#pragma once
// Small helpers shared by the FeBody sources (fe_body.cpp, fe_forces.cpp); not a public API.
#include <cstddef>
#include <limits>

#include "core/tensor.hpp"
#include "fem/fe_body.hpp"

namespace bastion::fe::detail {

inline constexpr size_t kNone = std::numeric_limits<size_t>::max();

/// Cauchy stress sigma = s - (p + q) I of a point (q: bulk viscosity).
inline Sym3 cauchy(const Sym3& s, double p) {
  Sym3 sg = s;
  sg[0] -= p; sg[1] -= p; sg[2] -= p;
  return sg;
}

/// Bulk viscosity pressure [LSD "Bulk viscosity"]: q = rho l (Q2 l D_kk^2 - Q1 c D_kk) in
/// compression (D_kk < 0), 0 in expansion, Pa; l is the element's characteristic length.
inline double bulk_q(const BulkViscosity& bv, double rho, double l, double c, double dkk) {
  if (dkk >= 0.0) return 0.0;
  return rho * l * (bv.quadratic * l * dkk * dkk - bv.linear * c * dkk);
}

/// Smallest-index reduction of an error found inside a parallel loop.
struct FirstBad {
  size_t index = kNone;
  const char* what = "";
  void offer(size_t i, const char* w) {
#pragma omp critical(fe_first_bad)
    if (i < index) { index = i; what = w; }
  }
};

}  // namespace bastion::fe::detail
