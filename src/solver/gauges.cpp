#include "solver/gauges.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bastion {

const std::vector<std::string>& gauge_quantities() {
  static const std::vector<std::string> q{"density", "pressure", "vx", "vy", "vz", "speed", "internal_energy",
                                          "sxx", "syy", "szz", "sxy", "syz", "szx", "plastic_strain", "damage",
                                          "ux", "uy", "uz"};
  return q;
}
const std::vector<std::string>& gauge_quantity_units() {
  static const std::vector<std::string> u{"kg/m3", "Pa", "m/s", "m/s", "m/s", "m/s", "J/kg",
                                          "Pa", "Pa", "Pa", "Pa", "Pa", "Pa", "-", "-", "m", "m", "m"};
  return u;
}

template <int D>
std::vector<Vec<D>> initial_positions(const Particles<D>& p) {
  uint32_t top = 0;
  for (size_t i = 0; i < p.n_real; ++i) top = std::max(top, p.id[i] + 1);
  std::vector<Vec<D>> x0(top);
  for (size_t i = 0; i < p.n_real; ++i) x0[p.id[i]] = p.x[i];
  return x0;
}

template <int D>
void Gauge<D>::attach(const Particles<D>& p, double kernel_support) {
  double best = std::numeric_limits<double>::infinity();
  size_t who = p.n_real;
  bool reached = false;
  for (size_t i = 0; i < p.n_real; ++i) {
    const double d = norm(p.x[i] - x_);
    if (d < kernel_support * p.h0[i]) reached = true;
    if (d < best) best = d, who = i;
  }
  if (who == p.n_real) throw std::invalid_argument("there are no SPH particles (an FE gauge needs `part`)");
  if (!reached)
    throw std::invalid_argument(fmt::format(
        "outside the model: the nearest particle (id {}) is {:.4g} m away, beyond its kernel support {:.4g} m",
        p.id[who], best, kernel_support * p.h0[who]));
  if (follow_) {
    id_ = p.id[who];
    index_ = who;
    x_ = p.x[who];
  }
}

template <int D>
void Gauge<D>::refresh(const SphSystem<D>& sph) {
  candidates_.clear();
  const auto& p = sph.p;
  double hmax = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) hmax = std::max(hmax, p.h[i]);
  const double reach = Kernel<D>::kSupport * hmax * (1.0 + sph.options().skin) * 1.5;
  for (size_t i = 0; i < p.size(); ++i)
    if (norm2(p.x[i] - x_) < reach * reach) candidates_.push_back(static_cast<uint32_t>(i));
  seen_builds_ = sph.neighbors().builds();
}

template <int D>
std::vector<double> Gauge<D>::sample(const SphSystem<D>& sph, const std::vector<Vec<D>>& x0_by_id) {
  const auto& p = sph.p;
  const auto& q = gauge_quantities();
  std::vector<double> out(q.size(), 0.0);
  auto values = [&](size_t j, double* vals) {
    Vec<3> v3{}, u3{};
    for (int k = 0; k < D; ++k) v3[k] = p.v[j][k];
    const uint32_t id = p.id[j];
    if (j < p.n_real && id < x0_by_id.size())
      for (int k = 0; k < D; ++k) u3[k] = p.x[j][k] - x0_by_id[id][k];
    const double v[] = {p.pt.rho[j], p.pt.p[j], v3[0], v3[1], v3[2], norm(v3), p.pt.e[j],
                        p.pt.s[j][0] - p.pt.p[j], p.pt.s[j][1] - p.pt.p[j], p.pt.s[j][2] - p.pt.p[j],
                        p.pt.s[j][3], p.pt.s[j][4], p.pt.s[j][5], p.pt.eps_p[j], p.pt.damage[j],
                        u3[0], u3[1], u3[2]};
    std::copy(std::begin(v), std::end(v), vals);
  };
  if (follow_) {
    if (index_ >= p.n_real || p.id[index_] != id_) {  // reordered: find the particle again
      index_ = p.n_real;
      for (size_t i = 0; i < p.n_real; ++i)
        if (p.id[i] == id_) { index_ = i; break; }
    }
    covered_ = index_ < p.n_real && !(p.pt.status[index_] & kEroded);
    if (covered_) values(index_, out.data());
    return out;
  }
  // In a distributed run's gathered view (SphSystem::AllParticles) the store is not the one the
  // neighbour list indexes: the candidates are found again each time.
  if (sph.gathered_view() || sph.neighbors().builds() != seen_builds_) refresh(sph);
  double wsum = 0.0, wreal = 0.0;
  const size_t nu = 3, first_u = q.size() - nu;  // ux, uy, uz: from real particles only
  std::vector<double> vals(q.size());
  for (uint32_t j : candidates_) {
    if (j >= p.size() || (p.pt.status[j] & kEroded)) continue;
    const double w = sph.kernel().value(norm(p.x[j] - x_), p.h[j]) * sph.planar_volume(j);
    if (w <= 0.0) continue;
    wsum += w;
    // Ghosts (mirror images) carry their source's id but a mirrored position: they add to
    // every field but the displacement.
    values(j, vals.data());
    for (size_t k = 0; k < first_u; ++k) out[k] += w * vals[k];
    if (j < p.n_real) {
      wreal += w;
      for (size_t k = first_u; k < q.size(); ++k) out[k] += w * vals[k];
    }
  }
  covered_ = wsum > 0.0;
  if (covered_)
    for (size_t k = 0; k < first_u; ++k) out[k] /= wsum;
  if (wreal > 0.0)
    for (size_t k = first_u; k < q.size(); ++k) out[k] /= wreal;
  return out;
}

template std::vector<Vec<1>> initial_positions<1>(const Particles<1>&);
template std::vector<Vec<2>> initial_positions<2>(const Particles<2>&);
template std::vector<Vec<3>> initial_positions<3>(const Particles<3>&);
template class Gauge<1>;
template class Gauge<2>;
template class Gauge<3>;

}  // namespace bastion
