// SphSystem: the artificial stress of Monaghan (2000) / Gray, Monaghan & Swift (2001) per
// particle, from its principal stresses (the pair term is in sph/pair_physics.hpp).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "core/store.hpp"
#include "sph/sph_system.hpp"

namespace bastion {

template <int D>
void SphSystem<D>::compute_artificial_stress() {
  // Gray, Monaghan & Swift 2001, Eq. 4.8-4.10: R' = -eps sigma' for tensile principal
  // stresses sigma' > 0, rotated back (Pa; r-scaled axisymmetric). The pair term divides by
  // eta_i eta_j like the stress it joins.
  const size_t n = p.n_real;
  const double eps = opt_.art_stress;
  const bool axi = opt_.axisymmetric;
  art_stress_.resize(p.size());
  as_on_.resize(p.size());
#pragma omp parallel for schedule(dynamic, 1024) if (p.n_real >= kParallelHeavy)
  for (size_t i = 0; i < n; ++i) {
    Sym3 R{};
    if (strength_[p.material[i]] && !(p.pt.status[i] & kEroded)) {
      const Sym3& s = p.pt.s[i];
      const double pr = p.pt.p[i];
      Eigen::Matrix<double, D, D> sig;
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) sig(a, b) = s(a, b) - (a == b ? pr : 0.0);
      // No tensile principal stress, so R = 0, without the eigen-decomposition: by Gershgorin
      // every eigenvalue is <= max_a (sig_aa + sum_b!=a |sig_ab|); the margin (far above the
      // solver's round-off) leaves the near-zero cases to the solver, so R is what it gives.
      double upper = -INFINITY, size = 0.0;
      for (int a = 0; a < D; ++a) {
        double r = sig(a, a);
        for (int b = 0; b < D; ++b) {
          size += std::abs(sig(a, b));
          if (b != a) r += std::abs(sig(a, b));
        }
        upper = std::max(upper, r);
      }
      if (upper < -1e-9 * size || size == 0.0) { store_if_changed(art_stress_[i], Sym3{}); store_if_changed(as_on_[i], uint8_t{0}); continue; }
      // Closed-form eigen-decomposition (1x1, 2x2 analytic; 3x3 Eigen's computeDirect).
      Eigen::Matrix<double, D, 1> ev;
      Eigen::Matrix<double, D, D> Q;
      if constexpr (D == 1) {
        ev(0) = sig(0, 0);
        Q(0, 0) = 1.0;
      } else if constexpr (D == 2) {
        const double m = 0.5 * (sig(0, 0) + sig(1, 1)), d = 0.5 * (sig(0, 0) - sig(1, 1));
        const double rad = std::hypot(d, sig(0, 1));
        ev(0) = m + rad;
        ev(1) = m - rad;
        const double th = 0.5 * std::atan2(sig(0, 1), d);  // principal direction of ev(0)
        Q << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
      } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
        es.computeDirect(sig);
        ev = es.eigenvalues();
        Q = es.eigenvectors();
      }
      if (ev.maxCoeff() <= 0.0) { store_if_changed(art_stress_[i], Sym3{}); store_if_changed(as_on_[i], uint8_t{0}); continue; }
      const double scale = axi ? std::abs(p.x[i][0]) : 1.0;  // S = r sigma in the axisymmetric sums
      Eigen::Matrix<double, D, D> Rp = Eigen::Matrix<double, D, D>::Zero();
      for (int k = 0; k < D; ++k) Rp(k, k) = ev(k) > 0.0 ? -eps * ev(k) * scale : 0.0;
      const Eigen::Matrix<double, D, D> Rm = Q * Rp * Q.transpose();
      for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b) R(a, b) = Rm(a, b);
    }
    store_if_changed(art_stress_[i], R);
    store_if_changed(as_on_[i], uint8_t(R[0] != 0.0 || R[1] != 0.0 || R[2] != 0.0 || R[3] != 0.0 || R[4] != 0.0 || R[5] != 0.0));
  }
}

template void SphSystem<1>::compute_artificial_stress();
template void SphSystem<2>::compute_artificial_stress();
template void SphSystem<3>::compute_artificial_stress();

}  // namespace bastion
