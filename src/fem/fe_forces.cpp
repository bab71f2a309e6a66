// FeBody, forces stage: element corner forces from the stress and the hourglass control
// [FB81], gathered per node in slot order (the same sums for any thread count). The geometry is
// rates()' (fem/fe_geometry_cache.hpp; kernels in fem/fe_kernels.hpp).
#include <cmath>

#include "fem/fe_body.hpp"
#include "fem/fe_body_detail.hpp"
#include "fem/fe_geometry_cache.hpp"

namespace bastion {

using fe::detail::cauchy;

template <int D>
void FeBody<D>::internal_forces(double time) {
  const double dt = last_dt_;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    FeBlock& b = blocks[bi];
    const FePart& part = parts[b.part];
    const size_t lo = own_begin(bi), hi = own_end(bi);  // this rank's elements
    const int* conn = b.conn.data();
    const double* const geom = b.geom.data();
    Vec<D>* fs = slot_force_.data() + b.slot_offset;
    double* hgp = hg_power_[bi].data();
    const bool stiff = part.hourglass.type == HourglassOptions::Type::Stiffness;
    const double Qh = part.hourglass.coefficient;
    if (b.type == ElementType::Quad4) {
      if constexpr (D == 2) {
        const bool axi = opt_.axisymmetric;
#pragma omp parallel for schedule(static)
        for (size_t e = lo; e < hi; ++e) {
          Vec<D>* f = fs + 4 * e;
          if (b.pt.status[e] & kEroded) {
            for (int c = 0; c < 4; ++c) f[c] = Vec<D>{};
            hgp[e] = 0.0;
            continue;
          }
          const double* const gc = geom + fe::kQuadGeomStride * e;  // rates()' geometry
          const double area = gc[0], rc = gc[13];
          const double* const bx = gc + 1;
          const double* const by = gc + 5;
          const double* const gamma = gc + 9;
          const Sym3 sg = cauchy(b.pt.s[e], b.pt.p[e] + b.q[e]);
          // f_iI = -V sigma_ij B_jI / A [FB81 Eq. 19]; planar V = A (r_c = 1); axisymmetric V = r_c A
          // per radian plus the hoop term -A sigma_tt / 4 on f_r (d/dv_rI of the power r_c A sigma_tt v_rc / r_c).
          const double sxx = sg[0], syy = sg[1], sxy = sg[Sym3::XY], stt = sg[2];
          for (int c = 0; c < 4; ++c) {
            f[c][0] = -rc * (sxx * bx[c] + sxy * by[c]);
            f[c][1] = -rc * (sxy * bx[c] + syy * by[c]);
            if (axi) f[c][0] -= 0.25 * area * stt;
          }
          // Hourglass [FB81 Eq. 42-45]: qdot_i = sum_I v_iI gamma_I, f_iI -= Q_i gamma_I with
          // viscous Q_i = Qh rho c sqrt(A) qdot_i (the 2D analogue of LS-DYNA's
          // Qh rho c V^(2/3)/4 at the same fraction of critical damping) or stiffness
          // Q_i += k qdot_i dt with k = Qh (rho c^2) / 2 (hourglass frequency^2 = 8 Qh c^2 / A);
          // both per radian (times r_c) axisymmetric.
          if (Qh > 0.0) {
            const double qx = gc[14], qy = gc[15];  // sum_I v_iI gamma_I
            const double rho = b.pt.rho[e], cs = b.pt.c[e];
            double Fx, Fy, P;
            if (!stiff) {
              const double ah = Qh * rho * cs * std::sqrt(area) * rc;
              Fx = ah * qx; Fy = ah * qy;
              P = Fx * qx + Fy * qy;
            } else {
              const double k = 0.5 * Qh * rho * cs * cs * rc;
              double* h = b.hg.data() + 2 * e;
              const double hx0 = h[0], hy0 = h[1];
              h[0] += k * qx * dt; h[1] += k * qy * dt;
              Fx = h[0]; Fy = h[1];
              P = 0.5 * ((hx0 + h[0]) * qx + (hy0 + h[1]) * qy);
            }
            for (int c = 0; c < 4; ++c) { f[c][0] -= Fx * gamma[c]; f[c][1] -= Fy * gamma[c]; }
            hgp[e] = P;
          } else {
            hgp[e] = 0.0;
          }
        }
      }
    } else if (b.type == ElementType::Hex8) {
      if constexpr (D == 3) {
#pragma omp parallel for schedule(static)
        for (size_t e = lo; e < hi; ++e) {
          Vec<D>* f = fs + 8 * e;
          if (b.pt.status[e] & kEroded) {
            for (int c = 0; c < 8; ++c) f[c] = Vec<D>{};
            hgp[e] = 0.0;
            continue;
          }
          const double* const gc = geom + fe::kHexGeomStride * e;  // rates()' geometry
          const double vol = gc[0];
          const double* const gb = gc + 1;    // B_jI at gb[8 j + I]
          const double* const ahg = gc + 25;  // a_(4+m), j at ahg[3 m + j]
          const bool hg = Qh > 0.0;
          const Sym3 sg = cauchy(b.pt.s[e], b.pt.p[e] + b.q[e]);
          double s[3][3] = {{sg[0], sg[Sym3::XY], sg[Sym3::ZX]},
                            {sg[Sym3::XY], sg[1], sg[Sym3::YZ]},
                            {sg[Sym3::ZX], sg[Sym3::YZ], sg[2]}};
          double F[3][4] = {};
          if (hg) {
            // Hourglass [FB81 Eq. 42-45] without forming gamma: with gamma_a = Gamma_a -
            // (8/V) (a_a . B) and sum_I v_iI B_jI = V L_ij (L from rates(), same x and v),
            //   qdot_ia = sum_I v_iI gamma_aI = sum_I v_iI Gamma_aI - 8 sum_j L_ij a_aj,
            //   -sum_a F_ia gamma_aI = -sum_a F_ia Gamma_aI + (8/V) sum_j M_ij B_jI,
            //   M_ij = sum_a F_ia a_aj,
            // so the hourglass forces are a correction -(8/V) M to the stress plus +-F_ia terms.
            // Viscous: F = Qh rho c V^(2/3) / 4 qdot (LS-DYNA IHQ=1 scaling); stiffness:
            // F += k qdot dt, k = Qh (rho c^2) V^(1/3) / 8 (hourglass frequency^2 = 8 Qh c^2 / V^(2/3)).
            const Mat3& L = b.L[e];
            const double* const hv = gc + 37;  // sum_I v_iI Gamma_aI at hv[4 i + a]
            double qd[3][4];
            for (int m = 0; m < 4; ++m) {
              const double* const am = ahg + 3 * m;
              for (int i = 0; i < 3; ++i)
                qd[i][m] = hv[4 * i + m] - 8.0 * (L(i, 0) * am[0] + L(i, 1) * am[1] + L(i, 2) * am[2]);
            }
            const double rho = b.pt.rho[e], cs = b.pt.c[e];
            const double l = std::cbrt(vol);
            double P = 0.0;
            if (!stiff) {
              const double ah = 0.25 * Qh * rho * cs * l * l;
              for (int i = 0; i < 3; ++i)
                for (int m = 0; m < 4; ++m) { F[i][m] = ah * qd[i][m]; P += F[i][m] * qd[i][m]; }
            } else {
              const double k = 0.125 * Qh * rho * cs * cs * l;
              double* h = b.hg.data() + 12 * e;
              for (int i = 0; i < 3; ++i)
                for (int m = 0; m < 4; ++m) {
                  const double h0 = h[4 * i + m];
                  h[4 * i + m] += k * qd[i][m] * dt;
                  F[i][m] = h[4 * i + m];
                  P += 0.5 * (h0 + h[4 * i + m]) * qd[i][m];
                }
            }
            const double w = 8.0 / vol;
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j)
                s[i][j] -= w * (F[i][0] * ahg[j] + F[i][1] * ahg[3 + j] + F[i][2] * ahg[6 + j] + F[i][3] * ahg[9 + j]);
            hgp[e] = P;
          } else {
            hgp[e] = 0.0;
          }
          // f_iI = -sigma_ij B_jI [FB81 Eq. 19] (sigma here with the hourglass correction), then the
          // Gamma part of the hourglass forces.
          for (int c = 0; c < 8; ++c)
            for (int i = 0; i < 3; ++i)
              f[c][i] = -(s[i][0] * gb[c] + s[i][1] * gb[8 + c] + s[i][2] * gb[16 + c]) -
                        (F[i][0] * fe::kHexHg[0][c] + F[i][1] * fe::kHexHg[1][c] + F[i][2] * fe::kHexHg[2][c] +
                         F[i][3] * fe::kHexHg[3][c]);
        }
      }
    } else {
      // Truss: tension N > 0 pulls the end nodes together: f_1 = N n, f_2 = -N n.
      // Axisymmetric: N is per metre of circumference, the force per radian N r_c (no hoop
      // stiffness: the bars run along the meridian).
#pragma omp parallel for schedule(static)
      for (size_t e = lo; e < hi; ++e) {
        const int n1 = conn[2 * e], n2 = conn[2 * e + 1];
        const Vec<D> dx = nodes.x[n2] - nodes.x[n1];
        const double l = norm(dx);
        const double N = (b.pt.status[e] & kEroded) ? 0.0 : b.axial[e] * truss_ring_radius(n1, n2);
        const Vec<D> fn = N != 0.0 ? (N / l) * dx : Vec<D>{};
        fs[2 * e] = fn;
        fs[2 * e + 1] = -fn;
        hgp[e] = 0.0;
      }
    }
  }
  share_element_forces();  // distributed: every element's corner forces and hourglass power here
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const FeBlock& b = blocks[bi];
    const size_t ne = b.size();
    const double* hgp = hg_power_[bi].data();
    const double Qh = parts[b.part].hourglass.coefficient;
    if (dt > 0.0 && Qh > 0.0 && b.type != ElementType::Truss2) {
      double sum = 0.0;
      for (size_t e = 0; e < ne; ++e) sum += hgp[e];
      hg_energy_[bi] += dt * sum;
    }
  }
  // Gather corner forces per node, in slot order.
  const size_t nn = nodes.size();
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < nn; ++i) {
    Vec<D> acc{};
    for (uint32_t k = node_slot_start_[i]; k < node_slot_start_[i + 1]; ++k) acc += slot_force_[node_slot_[k]];
    nodes.f[i] = acc;
  }
}

template void FeBody<1>::internal_forces(double);
template void FeBody<2>::internal_forces(double);
template void FeBody<3>::internal_forces(double);

}  // namespace bastion
