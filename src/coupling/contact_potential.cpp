#include "coupling/contact_potential.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <type_traits>

#include <omp.h>

#include "coupling/contact_pair.hpp"
#include "coupling/contact_ring.hpp"
#include "core/cell_index.hpp"
#include "core/exact_sum.hpp"
#include "parallel/comm.hpp"
#include "solver/simulation.hpp"

namespace bastion {

namespace {

/// Every rank's items, concatenated in rank order, on every rank (trivially copyable items).
template <class T>
void merge_ranks(const Comm& comm, std::vector<T>& items) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<uint8_t> mine(items.size() * sizeof(T));
  if (!items.empty()) std::memcpy(mine.data(), items.data(), mine.size());
  const auto all = comm.allgather(mine);
  items.clear();
  for (const auto& b : all) {
    const size_t at = items.size(), n = b.size() / sizeof(T);
    items.resize(at + n);
    if (n) std::memcpy(static_cast<void*>(items.data() + at), b.data(), n * sizeof(T));
  }
}

}  // namespace

template <int D>
ContactPotential<D>::ContactPotential(Options opt, FeNodes<D>& nodes, std::vector<int> node_ids, bool node_dt)
    : opt_(std::move(opt)), nodes_(&nodes), ids_(std::move(node_ids)), node_dt_(node_dt) {}

template <int D>
void ContactPotential<D>::setup(Simulation<D>& sim) {
  if constexpr (D == 1) {
    throw InputError(opt_.where, "body", "contacts need dimension = 2 or 3");
  } else {
    axisym_ = sim.axisymmetric;
    if (axisym_ && node_dt_)
      throw InputError(opt_.where, "body", fmt::format("found FE part \"{}\": in axisymmetric runs a contact takes a [[rigid_bodies]] body (of revolution) only", opt_.body));
    if (!sim.sph) throw InputError(opt_.where, "sph_body", fmt::format("found \"{}\", but the run has no [[bodies]] (SPH)", opt_.sph_body));
    const auto& names = sim.sph->body_names();
    const auto it = std::find(names.begin(), names.end(), opt_.sph_body);
    if (it == names.end())
      throw InputError(opt_.where, "sph_body", fmt::format("found \"{}\", expected an SPH body defined under [[bodies]]", opt_.sph_body));
    body_ = static_cast<uint16_t>(it - names.begin());
    sim.sph->evaluate_every_step(body_);  // individual steps: the contact's forces are every step's
    const auto& sph = *sim.sph;
    const auto& p = sph.p;
    h_factor_ = sph.options().h_factor;
    // The body's means as exact sums over the owned particles: the same on any number of ranks.
    ExactSum srho, src2, svol;
    uint64_t n = 0;
    for (size_t i = sph.own_begin(); i < sph.own_end(); ++i) {
      if (p.body[i] != body_) continue;
      srho.add(p.pt.rho[i]);
      src2.add(p.pt.rho[i] * p.pt.c[i] * p.pt.c[i]);
      // Axisymmetric: the planar area m / (rho 2 pi r) (dp^2), not the ring volume.
      svol.add(p.m[i] / p.pt.rho[i] / (axisym_ ? 2.0 * std::numbers::pi * std::abs(p.x[i][0]) : 1.0));
      h0max_ = std::max(h0max_, p.h0[i]);
      ++n;
    }
    if (sph.distributed()) {
      const Comm& comm = *sph.comm();
      comm.sum(srho);
      comm.sum(src2);
      comm.sum(svol);
      n = comm.sum(n);
      h0max_ = comm.max(h0max_);
    }
    if (n == 0) throw InputError(opt_.where, "sph_body", fmt::format("SPH body \"{}\" has no particles", opt_.sph_body));
    rho0_ = srho.value() / static_cast<double>(n);
    V0_ = svol.value() / static_cast<double>(n);
    K_ = opt_.stiffness > 0.0 ? opt_.stiffness
                              : opt_.stiffness_factor * (src2.value() / static_cast<double>(n)) / (opt_.exponent * V0_);
    if (!(K_ > 0.0)) throw InputError(opt_.where, "stiffness", "the default contact stiffness is 0 (SPH body with zero sound speed): give stiffness = K");
    cell_ = Kernel<D>::kSupport * h0max_;
    // Node smoothing lengths for smoothing = "average": h_factor times the nearest-node
    // distance, capped at h0max, so only neighbours closer than h0max matter: a sweep along x
    // over the nodes sorted by x stops there (once at set-up).
    hn_.assign(ids_.size(), h0max_);
    if (opt_.average_smoothing && ids_.size() > 1) {
      const auto& X = nodes_->x;
      std::vector<size_t> order(ids_.size());
      for (size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return X[ids_[a]][0] < X[ids_[b]][0]; });
      std::vector<double> best(ids_.size(), std::numeric_limits<double>::infinity());
      for (size_t u = 0; u < order.size(); ++u)
        for (size_t w = u + 1; w < order.size(); ++w) {
          const Vec<D>& a = X[ids_[order[u]]];
          const Vec<D>& b = X[ids_[order[w]]];
          if (b[0] - a[0] >= h0max_) break;
          const double d = norm(a - b);
          if (d <= 0.0) continue;
          best[order[u]] = std::min(best[order[u]], d);
          best[order[w]] = std::min(best[order[w]], d);
        }
      for (size_t k = 0; k < ids_.size(); ++k)
        hn_[k] = std::isfinite(best[k]) ? std::min(h0max_, h_factor_ * best[k]) : h0max_;
      if (axisym_) {
        // Copies of node j round its circle at its own spacing (a node on the axis is one point).
        wn_.assign(ids_.size(), 1.0);
        for (size_t k = 0; k < ids_.size(); ++k) {
          const double d = std::isfinite(best[k]) ? best[k] : h0max_ / h_factor_;
          wn_[k] = std::max(1.0, 2.0 * std::numbers::pi * std::abs(X[ids_[k]][0]) / d);
        }
      }
    }
    if (axisym_ && wn_.size() != ids_.size()) {  // one node, or smoothing = "particle"
      const auto& X = nodes_->x;
      std::vector<double> best(ids_.size(), std::numeric_limits<double>::infinity());
      for (size_t u = 0; u < ids_.size(); ++u)
        for (size_t w = u + 1; w < ids_.size(); ++w) {
          const double d = norm(X[ids_[u]] - X[ids_[w]]);
          if (d > 0.0) best[u] = std::min(best[u], d), best[w] = std::min(best[w], d);
        }
      wn_.assign(ids_.size(), 1.0);
      for (size_t k = 0; k < ids_.size(); ++k) {
        const double d = std::isfinite(best[k]) ? best[k] : h0max_ / h_factor_;
        wn_[k] = std::max(1.0, 2.0 * std::numbers::pi * std::abs(X[ids_[k]][0]) / d);
      }
    }
  }
}

template <int D>
void ContactPotential<D>::forces(Simulation<D>& sim, double time) {
  if constexpr (D > 1) {
    auto& sph = *sim.sph;
    auto& p = sph.p;
    auto& X = nodes_->x;
    const auto& kern = sph.kernel();
    const size_t own0 = sph.own_begin(), own1 = sph.own_end();
    potential_ = 0.0;
    pairs_ = 0;
    kp_.assign(p.n_real, 0.0);
    kn_.assign(ids_.size(), 0.0);
    if (ids_.empty()) return;
    // Cell grid over the nodes.
    Vec<D> lo = X[ids_[0]], hi = X[ids_[0]];
    for (int j : ids_)
      for (int a = 0; a < D; ++a) lo[a] = std::min(lo[a], X[j][a]), hi[a] = std::max(hi[a], X[j][a]);
    // Cells per axis in floating point first: nodes flung far out (a corrupt loaded state, found
    // by fuzz_checkpoint: 6.7e276 m) must coarsen the grid, not overflow the conversion.
    double cell = cell_;
    std::array<long, D> nc{};
    const double cap = 8.0 * static_cast<double>(ids_.size()) + 64.0;
    for (;;) {
      double total = 1.0;
      for (int a = 0; a < D; ++a) total *= std::floor((hi[a] - lo[a]) / cell) + 1.0;
      if (!(total > cap)) break;  // a NaN extent stops here too, with one cell (clamped below)
      cell *= 2.0;
    }
    for (int a = 0; a < D; ++a) nc[a] = clamped_cell((hi[a] - lo[a]) / cell, 0, static_cast<long>(cap)) + 1;
    long total = 1;
    for (int a = 0; a < D; ++a) total *= nc[a];
    head_.assign(total, -1);
    next_.assign(ids_.size(), -1);
    auto flat = [&](const std::array<long, D>& c) {
      long k = 0;
      for (int a = D - 1; a >= 0; --a) k = k * nc[a] + c[a];
      return k;
    };
    for (size_t s = 0; s < ids_.size(); ++s) {
      std::array<long, D> c;
      for (int a = 0; a < D; ++a) c[a] = clamped_cell((X[ids_[s]][a] - lo[a]) / cell, 0L, nc[a] - 1);
      const long k = flat(c);
      next_[s] = head_[k];
      head_[k] = static_cast<int>(s);
    }
    const double nexp = opt_.exponent;
    // A particle that erodes leaves the contact with the potential of its pairs: book that as
    // eroded energy (as the particle's kinetic and internal energy are), once per particle, so
    // the energy balance closes (at 10 mm in the axisymmetric Forrestal run this was -9e-3).
    // Distributed, each rank books its own particles, in order, and the ranks' bookings are
    // then added in rank order: the global order, so the sum has a single rank's bits.
    std::vector<double> booked_terms;
    std::vector<uint32_t> booked_ids;
    for (size_t i = own0; i < own1; ++i) {
      if (p.body[i] != body_ || !(p.pt.status[i] & kEroded)) continue;
      const uint32_t id = p.id[i];
      if (id >= booked_.size()) booked_.resize(id + 1, 0);
      if (booked_[id]) continue;
      booked_[id] = 1;
      booked_ids.push_back(id);
      const double hp = p.h0[i], pref = (p.m[i] / rho0_) * V0_ * K_, off = opt_.offset * hp / h_factor_;
      for (size_t s = 0; s < ids_.size(); ++s) {  // rare (once per eroded particle): no grid
        const int j = ids_[s];
        const double r = norm(p.x[i] - X[j]);
        const double h = opt_.average_smoothing ? 0.5 * (hp + hn_[s]) : hp;
        if (r + off >= Kernel<D>::kSupport * h) continue;
        const double W0 = kern.value(h / h_factor_, h);
        if constexpr (D == 2) {
          if (axisym_) {
            booked_terms.push_back(pref * contact::ring_pair(kern, p.x[i], X[j], wn_[s], h, W0, nexp, off).e);
            continue;
          }
        }
        booked_terms.push_back(pref * std::pow(kern.value(r + off, h) / W0, nexp));
      }
    }
    if (sph.distributed()) {
      merge_ranks(*sph.comm(), booked_terms);
      merge_ranks(*sph.comm(), booked_ids);
      for (uint32_t id : booked_ids) {  // a particle may later move to another rank
        if (id >= booked_.size()) booked_.resize(id + 1, 0);
        booked_[id] = 1;
      }
    }
    for (double e : booked_terms) eroded_potential_ += e;
    // Particles in parallel (each gathers its own force and stiffness); the node reactions, the
    // node stiffnesses and the potential are then summed serially in ascending particle order,
    // the order of a serial loop, so the result is the same bit for bit for any thread count.
    const int nthreads = omp_get_max_threads();
    if (static_cast<int>(thread_pairs_.size()) < nthreads) thread_pairs_.resize(nthreads);
    const long first = static_cast<long>(own0), last = static_cast<long>(own1);
    int used_threads = 1;
#pragma omp parallel
    {
      const int tid = omp_get_thread_num();
#pragma omp single
      used_threads = omp_get_num_threads();
      auto& recs = thread_pairs_[tid];
      recs.clear();
#pragma omp for schedule(static)
      for (long ii = first; ii < last; ++ii) {
        const size_t i = static_cast<size_t>(ii);
        // Eroded particles are out of the calculation: they fly on with their momentum (and body
        // forces) and meet nothing, neither particles nor surfaces.
        if (p.body[i] != body_ || (p.pt.status[i] & kEroded)) continue;
        const double hp = p.h0[i], rs = Kernel<D>::kSupport * hp;  // search reach (the largest pair h)
        std::array<long, D> c0, c1;
        bool out = false;
        for (int a = 0; a < D; ++a) {
          const double u = (p.x[i][a] - lo[a]) / cell;
          // Tested in floating point: a coordinate far off the grid (or a NaN) is simply out.
          if (!(u + rs / cell >= 0.0 && u - rs / cell < static_cast<double>(nc[a]))) out = true;
          c0[a] = clamped_cell(u - rs / cell, 0L, nc[a] - 1);
          c1[a] = clamped_cell(u + rs / cell, 0L, nc[a] - 1);
        }
        if (out) continue;
        const double Vi = p.m[i] / rho0_;
        const double pref = Vi * V0_ * K_;
        const double off = opt_.offset * hp / h_factor_;  // surface offset, m
        Vec<D> Fi{};
        std::array<long, D> c = c0;
        for (;;) {
          for (int s = head_[flat(c)]; s >= 0; s = next_[s]) {
            const int j = ids_[s];
            const Vec<D> xij = p.x[i] - X[j];
            const double r = norm(xij);
            const double h = opt_.average_smoothing ? 0.5 * (hp + hn_[s]) : hp;
            if (r + off >= Kernel<D>::kSupport * h) continue;
            const double W0 = kern.value(h / h_factor_, h);
            double pot, kij;
            Vec<D> F;
            if constexpr (D == 2) {
              if (axisym_) {
                // Ring pair (contact_ring.hpp); reaches the support only where the in-plane r does.
                const contact::RingPair rp = contact::ring_pair(kern, p.x[i], X[j], wn_[s], h, W0, nexp, off);
                if (!(rp.e > 0.0) && !(rp.k > 0.0)) continue;
                pot = pref * rp.e;
                F = -pref * rp.grad;
                kij = pref * rp.k;
                Fi += F;
                kp_[i] += kij;
                recs.push_back(PairRecord{F, pot, kij, s});
                continue;
              }
            }
            const double g = kern.value(r + off, h) / W0;
            const double gn1 = std::pow(g, nexp - 1.0);
            pot = pref * gn1 * g;
            F = (-pref * nexp * gn1 / W0 * contact::offset_grad_over_r(kern, r, h, off)) * xij;  // repulsive
            Fi += F;
            // Pair stiffness for the step: radial |E''| and transverse |E'|/r, the larger of its
            // values at r and at 0.8 r (a particle closing in during the step).
            kij = pref * std::max(contact::pair_stiffness<D>(kern, r, h, W0, nexp, off),
                                  contact::pair_stiffness<D>(kern, 0.8 * r, h, W0, nexp, off));
            kp_[i] += kij;
            recs.push_back(PairRecord{F, pot, kij, s});
          }
          int a = 0;
          for (; a < D; ++a) {
            if (++c[a] <= c1[a]) break;
            c[a] = c0[a];
          }
          if (a == D) break;
        }
        if (kp_[i] > 0.0) p.a[i] += (1.0 / p.m[i]) * Fi;
      }
    }
    // schedule(static) gives thread t the t-th contiguous block of particles: thread order is
    // particle order. Distributed, every rank takes every rank's pairs in rank order (ranks own
    // consecutive stretches of the global order), so each applies the serial sequence of node
    // reactions to its copy of the Lagrange body: the same bits on every rank and on one.
    std::vector<PairRecord> merged;
    if (sph.distributed()) {
      for (int t = 0; t < used_threads; ++t) merged.insert(merged.end(), thread_pairs_[t].begin(), thread_pairs_[t].end());
      merge_ranks(*sph.comm(), merged);
    }
    const int lists = sph.distributed() ? 1 : used_threads;
    for (int t = 0; t < lists; ++t) {
      for (const PairRecord& rec : sph.distributed() ? merged : thread_pairs_[t]) {
        const int j = ids_[rec.s];
        potential_ += rec.pot;
        if (axisym_) {
          // Whole-ring axial reaction, per radian on the node (the rigid body's units); the
          // radial reactions of a body of revolution cancel round it.
          nodes_->f[j][1] -= rec.F[1] / (2.0 * std::numbers::pi);
        } else {
          nodes_->f[j] -= rec.F;
        }
        kn_[rec.s] += rec.kij;
        ++pairs_;
      }
    }
  }
}

template <int D>
void ContactPotential<D>::stable_dt(const Simulation<D>& sim, StepLimit& limit) const {
  if (!sim.sph || pairs_ == 0) return;
  const auto& sph = *sim.sph;
  const auto& p = sph.p;
  constexpr double cfl = 0.3;
  double best = std::numeric_limits<double>::infinity();
  size_t who = p.n_real;
  for (size_t i = sph.own_begin(); i < std::min(sph.own_end(), kp_.size()); ++i) {
    if (!(kp_[i] > 0.0)) continue;
    const double dt = 2.0 * cfl * std::sqrt(p.m[i] / kp_[i]);
    if (dt < best) best = dt, who = i;
  }
  auto label = [&] { return fmt::format("{}: particle {}", name(), p.id[who]); };
  if (!sph.distributed()) {
    if (who < p.n_real) limit.consider_lazy(best, label);
  } else {  // the first particle of the smallest step over all ranks, its label from its rank
    const Comm& comm = *sph.comm();
    const Comm::MinLoc g = comm.min_loc(best);
    if (g.value < limit.dt) {
      std::string s = comm.rank() == g.rank ? label() : "";
      std::vector<uint8_t> b(s.begin(), s.end());
      comm.broadcast(b, g.rank);
      limit.consider(g.value, std::string(b.begin(), b.end()));
    }
  }
  if (!node_dt_) return;
  for (size_t s = 0; s < kn_.size(); ++s) {
    const double m = nodes_->m[ids_[s]];
    if (!(kn_[s] > 0.0) || !(m > 0.0)) continue;
    limit.consider_lazy(2.0 * cfl * std::sqrt(m / kn_[s]), [&] { return fmt::format("{}: node {}", name(), ids_[s]); });
  }
}

template <int D>
EnergyReport ContactPotential<D>::energy() const {
  EnergyReport e;
  e.contact = potential_;
  e.eroded = eroded_potential_;
  return e;
}

template class ContactPotential<1>;
template class ContactPotential<2>;
template class ContactPotential<3>;

}  // namespace bastion
