// FeBody, forces stage: element corner forces from the stress and the hourglass control
// [FB81] (fem/fe_element_stages.hpp), gathered per node in slot order (the same sums for any
// thread count). The geometry is rates()' (fem/fe_geometry_cache.hpp).
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"
#include "fem/fe_body.hpp"
#include "fem/fe_element_stages.hpp"

namespace bastion {

using fe::detail::ForceOptions;

template <int D>
void FeBody<D>::forces_stage(bool one_pass) {
  const double dt = last_dt_;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    FeBlock& b = blocks[bi];
    if (b.type != ElementType::Truss2 && one_pass) continue;  // element_pass has done them
    const FePart& part = parts[b.part];
    const size_t lo = own_begin(bi), hi = own_end(bi);  // this rank's elements
    const int* conn = b.conn.data();
    const double* const geom = b.geom.data();
    Vec<D>* fs = slot_force_.data() + b.slot_offset;
    double* hgp = hg_power_[bi].data();
    const ForceOptions fo = fe::detail::force_options(part, opt_.axisymmetric, dt);
    const size_t stride = b.type == ElementType::Quad4 ? fe::kQuadGeomStride : fe::kHexGeomStride;
    if (b.type != ElementType::Truss2 && b.geom.size() != stride * b.size())
      throw std::logic_error("FeBody::internal_forces: no geometry of a staged rates() to reuse (call rates first)");
    if (b.type == ElementType::Quad4) {
      if constexpr (D == 2) {
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
        for (size_t e = lo; e < hi; ++e) {
          if (b.pt.status[e] & kEroded) fe::detail::no_forces(fs + 4 * e, 4, hgp[e]);
          else fe::detail::quad_forces(b, e, fe::quad_force_geom(geom + fe::kQuadGeomStride * e), fe::detail::force_state(b, e), fo, fs + 4 * e, hgp[e]);
        }
      }
    } else if (b.type == ElementType::Hex8) {
      if constexpr (D == 3) {
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
        for (size_t e = lo; e < hi; ++e) {
          if (b.pt.status[e] & kEroded) fe::detail::no_forces(fs + 8 * e, 8, hgp[e]);
          else fe::detail::hex_forces(b, e, fe::hex_force_geom(geom + fe::kHexGeomStride * e), fe::detail::force_state(b, e), fo, fs + 8 * e, hgp[e]);
        }
      }
    } else {
      // Truss: tension N > 0 pulls the end nodes together: f_1 = N n, f_2 = -N n.
      // Axisymmetric: N is per metre of circumference, the force per radian N r_c (no hoop
      // stiffness: the bars run along the meridian).
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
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
#pragma omp parallel for schedule(static) if (nn >= kParallelLight)
  for (size_t i = 0; i < nn; ++i) {
    Vec<D> acc{};
    for (uint32_t k = node_slot_start_[i]; k < node_slot_start_[i + 1]; ++k) acc += slot_force_[node_slot_[k]];
    nodes.f[i] = acc;
  }
}

template void FeBody<1>::forces_stage(bool);
template void FeBody<2>::forces_stage(bool);
template void FeBody<3>::forces_stage(bool);

}  // namespace bastion
