// FeBody, what it reports: per-part energies, momentum and mass (exact sums, the same bits for
// any split among ranks), element stress in the global frame, hourglass energy, and the fastest
// node for the energy stop's message.
#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <limits>

#include "core/exact_sum.hpp"
#include "core/parallel.hpp"
#include "fem/fe_body.hpp"
#include "fem/fe_body_detail.hpp"

namespace bastion {

using fe::detail::cauchy;

template <int D>
std::vector<typename FeBody<D>::PartSummary> FeBody<D>::part_summary() const {
  return summarize(true);
}

template <int D>
std::vector<typename FeBody<D>::PartSummary> FeBody<D>::summarize(bool masses) const {
  const double rf = ring_factor();
  std::vector<PartSummary> out(parts.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const int p = node_part_[i];
    if (p < 0) continue;
    const double k = 0.5 * nodes.m[i] * norm2(nodes.v[i]) * rf;
    if (node_live_[i] == 0) out[p].energy.eroded += k;
    else out[p].energy.kinetic += k;
    out[p].momentum += (nodes.m[i] * rf) * nodes.v[i];
  }
  // The elements' sums are exact (core/exact_sum.hpp), over this rank's elements and then over
  // the ranks: the same bits for any split. Per part: internal, eroded, mass, eroded count.
  std::vector<ExactSum> sums(4 * parts.size());
  const bool local = sums_local();
  // Each thread its own exact sums, merged after: exact, so the same bits for any thread count.
  const size_t ns = sums.size();
  std::vector<ExactSum> part_sums(ns * static_cast<size_t>(omp_get_max_threads()));
#pragma omp parallel if (element_count() >= kParallelLight)
  {
    ExactSum* const mine = part_sums.data() + ns * static_cast<size_t>(omp_get_thread_num());
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      const FeBlock& b = blocks[bi];
      ExactSum* ps = mine + 4 * b.part;
      const size_t lo = local ? 0 : own_begin(bi), hi = local ? b.size() : own_end(bi);
#pragma omp for schedule(static) nowait
      for (size_t e = lo; e < hi; ++e) {
        const double u = b.mass[e] * b.pt.e[e] * rf;
        if (masses) ps[2].add(b.mass[e] * rf);  // the energy check of every step leaves it out
        if (b.pt.status[e] & kEroded) {
          ps[1].add(u);
          ps[3].add(1.0);
        } else {
          ps[0].add(u);
        }
      }
    }
  }
  for (size_t t = 0; t < part_sums.size(); ++t) sums[t % ns] += part_sums[t];
  for (size_t bi = 0; bi < blocks.size(); ++bi) out[blocks[bi].part].energy.hourglass += hg_energy_[bi] * rf;
  if (!local) comm_->sum(sums);
  for (size_t p = 0; p < parts.size(); ++p) {
    out[p].energy.internal += sums[4 * p].value();
    out[p].energy.eroded += sums[4 * p + 1].value();
    out[p].mass += sums[4 * p + 2].value();
    out[p].eroded += static_cast<size_t>(sums[4 * p + 3].value());
  }
  return out;
}

template <int D>
EnergyReport FeBody<D>::energy() const {
  EnergyReport e;
  for (const auto& s : summarize(false)) e += s.energy;
  return e;
}

template <int D>
Sym3 FeBody<D>::element_stress(size_t block, size_t e) const {
  const FeBlock& b = blocks[block];
  if (b.pt.status[e] & kEroded) return Sym3{};
  Sym3 sg = cauchy(b.pt.s[e], b.pt.p[e]);
  if (b.type != ElementType::Truss2) return sg;
  // The truss state lives in the bar frame (axis = local x): rotate sigma_a n n.
  const double sa = sg[0];
  const Vec<D> d = nodes.x[b.conn[2 * e + 1]] - nodes.x[b.conn[2 * e]];
  const double l = norm(d);
  double n[3] = {0, 0, 0};
  for (int k = 0; k < D; ++k) n[k] = d[k] / l;
  Sym3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) out(i, j) = sa * n[i] * n[j];
  return out;
}

template <int D>
double FeBody<D>::hourglass_energy() const {
  double s = 0.0;
  for (double h : hg_energy_) s += h;
  return s * ring_factor();
}

template <int D>
std::string FeBody<D>::fastest(double& speed) const {
  // Every rank holds every node's velocity (distributed runs share the nodal forces), so the
  // answer is the same everywhere without a reduction.
  double best = -1.0;
  size_t who = nodes.size();
  for (size_t i = 0; i < nodes.size(); ++i) {
    const double v2 = norm2(nodes.v[i]);
    const double s = std::isnan(v2) ? std::numeric_limits<double>::infinity() : v2;
    if (s > best) { best = s; who = i; }
  }
  speed = who < nodes.size() ? std::sqrt(best) : 0.0;
  if (who == nodes.size()) return "";
  std::string at;
  for (int k = 0; k < D; ++k) at += fmt::format("{}{:.6g}", k ? ", " : "", nodes.x[who][k]);
  return fmt::format("{} at x = [{}]", describe_node(who), at);
}

template <int D>
Vec<D> FeBody<D>::momentum() const {
  Vec<D> mom{};
  for (size_t i = 0; i < nodes.size(); ++i) mom += nodes.m[i] * nodes.v[i];
  return ring_factor() * mom;
}

template std::vector<typename FeBody<1>::PartSummary> FeBody<1>::part_summary() const;
template std::vector<typename FeBody<2>::PartSummary> FeBody<2>::part_summary() const;
template std::vector<typename FeBody<3>::PartSummary> FeBody<3>::part_summary() const;
template EnergyReport FeBody<1>::energy() const;
template EnergyReport FeBody<2>::energy() const;
template EnergyReport FeBody<3>::energy() const;
template Sym3 FeBody<1>::element_stress(size_t, size_t) const;
template Sym3 FeBody<2>::element_stress(size_t, size_t) const;
template Sym3 FeBody<3>::element_stress(size_t, size_t) const;
template double FeBody<1>::hourglass_energy() const;
template double FeBody<2>::hourglass_energy() const;
template double FeBody<3>::hourglass_energy() const;
template std::string FeBody<1>::fastest(double&) const;
template std::string FeBody<2>::fastest(double&) const;
template std::string FeBody<3>::fastest(double&) const;
template Vec<1> FeBody<1>::momentum() const;
template Vec<2> FeBody<2>::momentum() const;
template Vec<3> FeBody<3>::momentum() const;

}  // namespace bastion
