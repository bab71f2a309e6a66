// FeBody::advance_points: the step's three element stages with each quad or hex taken through
// all three at once (fem/fe_element_stages.hpp: the kernels, and why).
#include <algorithm>

#include "core/batch.hpp"
#include "core/parallel.hpp"
#include "fem/fe_body.hpp"
#include "fem/fe_element_stages.hpp"

namespace bastion {

using fe::detail::ForceOptions;

template <int D>
bool FeBody<D>::advance_points(double dt, double time) {
  if (!one_pass_) return false;
  time_ = time;
  rates_stage(dt, true);
  materials_stage(dt, time, true);
  forces_stage(true);
  return true;
}

template <int D>
void FeBody<D>::element_pass(size_t bi, double dt, BadPoints& bad) {
  FeBlock& b = blocks[bi];
  const FePart& part = parts[b.part];
  const Material& mat = *part.material;
  const size_t lo = own_begin(bi), hi = own_end(bi), g0 = b.global_offset;
  const bool hourglass = part.hourglass.coefficient > 0.0;
  const ForceOptions fo = fe::detail::force_options(part, opt_.axisymmetric, dt);
  Vec<D>* fs = slot_force_.data() + b.slot_offset;
  double* hgp = hg_power_[bi].data();
  std::vector<uint8_t>& eroded = eroded_in_pass_[bi];
  eroded.assign(b.size(), 0);
  std::vector<double>().swap(b.geom);  // no staged geometry (freed): each element's is local below
  if (b.type == ElementType::Quad4) {
    if constexpr (D == 2) {
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
      for (size_t e = lo; e < hi; ++e) {
        Vec<D>* f = fs + 4 * e;
        if (b.pt.status[e] & kEroded) { fe::detail::no_forces(f, 4, hgp[e]); continue; }
        fe::QuadGeom g;
        double rc, q[2];
        if (!fe::detail::quad_rates(b, e, nodes, fo.axisymmetric, hourglass, g, rc, q, g0, bad)) continue;
        const PointState st = fe::detail::update_point(b, part, mat, e, dt);
        if (st.status & kEroded) {
          eroded[e] = 1;
          fe::detail::no_forces(f, 4, hgp[e]);
          continue;
        }
        fe::detail::quad_forces(b, e, fe::quad_force_geom(g, rc, q), fe::detail::force_state(st, b.q[e]), fo, f, hgp[e]);
      }
    }
  } else if (b.type == ElementType::Hex8) {
    if constexpr (D == 3) {
      // Four hexes at a time (fe::detail::hex_pass_batch), and one at a time where a batch
      // holds an eroded or inverted hex and for the last n mod 4: the same bits either way.
      const size_t batches = (hi - lo) / kBatch;
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
      for (size_t k = 0; k <= batches; ++k) {
        const size_t e0 = lo + k * kBatch, e1 = std::min(e0 + kBatch, hi);
        if (e1 - e0 == kBatch &&
            fe::detail::hex_pass_batch(b, part, mat, e0, dt, nodes, hourglass, fo, fs, hgp, eroded.data()))
          continue;
        for (size_t e = e0; e < e1; ++e) {
          Vec<D>* f = fs + 8 * e;
          if (b.pt.status[e] & kEroded) { fe::detail::no_forces(f, 8, hgp[e]); continue; }
          fe::HexGeom g;
          double hv[12];
          if (!fe::detail::hex_rates(b, e, nodes, hourglass, g, hv, g0, bad)) continue;
          const PointState st = fe::detail::update_point(b, part, mat, e, dt);
          if (st.status & kEroded) {
            eroded[e] = 1;
            fe::detail::no_forces(f, 8, hgp[e]);
            continue;
          }
          fe::detail::hex_forces(b, e, fe::hex_force_geom(g, hv), fe::detail::force_state(st, b.q[e]), fo, f, hgp[e]);
        }
      }
    }
  }
}

template bool FeBody<1>::advance_points(double, double);
template bool FeBody<2>::advance_points(double, double);
template bool FeBody<3>::advance_points(double, double);
template void FeBody<1>::element_pass(size_t, double, BadPoints&);
template void FeBody<2>::element_pass(size_t, double, BadPoints&);
template void FeBody<3>::element_pass(size_t, double, BadPoints&);

}  // namespace bastion
