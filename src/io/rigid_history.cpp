#include "io/rigid_history.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bastion {

namespace {
const char* axis_name(int k) { return k == 0 ? "x" : (k == 1 ? "y" : "z"); }
}  // namespace

template <int D>
std::vector<const RigidBody<D>*> rigid_bodies_of(const Simulation<D>& sim) {
  std::vector<const RigidBody<D>*> out;
  for (const auto& b : sim.other_bodies)
    if (const auto* rb = dynamic_cast<const RigidBody<D>*>(b.get())) out.push_back(rb);
  return out;
}

template <int D>
std::vector<std::string> describe_rigid_bodies(const Simulation<D>& sim) {
  const char* mass_unit = D == 3 || sim.axisymmetric ? "kg" : (D == 2 ? "kg/m" : "kg/m2");
  std::vector<std::string> lines;
  for (const auto* rb : rigid_bodies_of(sim)) {
    auto vec = [](const auto& v, int n) {
      std::string s;
      for (int k = 0; k < n; ++k) s += fmt::format("{}{:.6g}", k ? ", " : "", v[k]);
      return "[" + s + "]";
    };
    const auto& J = rb->principal_moments();
    lines.push_back(fmt::format("rigid body {}: {} nodes, mass {:.6e} {}, principal moments {} kg m2, centre {} m, "
                                "velocity {} m/s",
                                rb->name(), rb->nodes.size(), rb->mass(), mass_unit, vec(J, 3), vec(rb->center(), D),
                                vec(rb->velocity(), D)));
  }
  return lines;
}

template <int D>
RigidHistory<D>::RigidHistory(const std::string& dir, const Simulation<D>& sim, bool resume) : sim_(sim) {
  for (const auto* rb : rigid_bodies_of(sim)) {
    std::vector<std::string> cols{"time"};
    for (const char* q : {"x", "v", "a", "f"})
      for (int k = 0; k < D; ++k) cols.push_back(fmt::format("{}_{}", q, axis_name(k)));
    if constexpr (D == 3)
      for (int k = 0; k < 3; ++k) cols.push_back(fmt::format("w_{}", axis_name(k)));
    else if constexpr (D == 2)
      cols.push_back("w_z");
    paths_.push_back(dir + "/rigid_" + rb->name() + ".csv");
    columns_.push_back(cols.size());
    tracks_.push_back({rb, rb->center(), rb->velocity()});
    if (resume) continue;
    csv_.emplace_back(dir + "/rigid_" + rb->name() + ".csv",
                      fmt::format("rigid body {}: centre position x, velocity v, acceleration a, summed interaction "
                                  "force f, angular velocity w",
                                  rb->name()),
                      "s, m, m/s, m/s2, N (model units: N/m planar 2D, N/rad axisymmetric), rad/s", cols);
  }
}

template <int D>
void RigidHistory<D>::write_row() {
  for (size_t b = 0; b < tracks_.size(); ++b) {
    Track& t = tracks_[b];
    const RigidBody<D>& rb = *t.body;
    if (!started_) { t.x0 = rb.center(); t.v0 = rb.velocity(); }
    const Vec<D> a = rb.acceleration();
    std::vector<double> row{sim_.time};
    for (int k = 0; k < D; ++k) row.push_back(rb.center()[k]);
    for (int k = 0; k < D; ++k) row.push_back(rb.velocity()[k]);
    for (int k = 0; k < D; ++k) row.push_back(a[k]);
    for (int k = 0; k < D; ++k) row.push_back(rb.force()[k]);
    if constexpr (D >= 2) {
      const Vec<3> w = rb.angular_velocity();
      if constexpr (D == 3) row.insert(row.end(), {w[0], w[1], w[2]});
      else row.push_back(w[2]);
    }
    csv_[b].row(row);
    const double v0 = norm(t.v0);
    if (v0 > 0.0) {
      const double decel = -dot(a, t.v0) / v0;
      if (decel > t.peak_decel) { t.peak_decel = decel; t.peak_time = sim_.time; }
    }
  }
  started_ = true;
}

template <int D>
nlohmann::json RigidHistory<D>::summary() const {
  nlohmann::json arr = nlohmann::json::array();
  for (const Track& t : tracks_) {
    const RigidBody<D>& rb = *t.body;
    auto list = [](const Vec<D>& v) { return std::vector<double>(v.c.begin(), v.c.end()); };
    const auto& J = rb.principal_moments();
    arr.push_back({{"name", rb.name()},
                   {"mass", rb.mass()},
                   {"principal_moments_kg_m2", std::vector<double>(J.begin(), J.end())},
                   {"initial_centre_m", list(t.x0)},
                   {"initial_velocity_m_s", list(t.v0)},
                   {"final_centre_m", list(rb.center())},
                   {"final_velocity_m_s", list(rb.velocity())},
                   {"displacement_m", list(rb.center() - t.x0)},
                   {"peak_deceleration_m_s2", t.peak_decel},
                   {"peak_deceleration_time_s", t.peak_time}});
  }
  return arr;
}

#define BASTION_RIGID_HISTORY(D)                                                             \
  template std::vector<const RigidBody<D>*> rigid_bodies_of<D>(const Simulation<D>&);        \
  template std::vector<std::string> describe_rigid_bodies<D>(const Simulation<D>&);          \
  template class RigidHistory<D>;
BASTION_RIGID_HISTORY(1)
BASTION_RIGID_HISTORY(2)
BASTION_RIGID_HISTORY(3)
#undef BASTION_RIGID_HISTORY

}  // namespace bastion
