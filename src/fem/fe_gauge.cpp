#include "fem/fe_gauge.hpp"

#include <cmath>

namespace bastion {

namespace {
// Corner signs of the VTK quad and hexahedron.
constexpr double kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr double kInsideTol = 1e-9;

template <int D>
std::vector<Vec<D>> corners(const FeBody<D>& body, const FeBlock& b, size_t e, bool current) {
  const int npe = b.nodes_per();
  std::vector<Vec<D>> xs(npe);
  for (int k = 0; k < npe; ++k) {
    const int n = b.conn[e * npe + k];
    xs[k] = current ? body.nodes.x[n] : body.nodes.x0[n];
  }
  return xs;
}
}  // namespace

template <int D>
std::vector<double> shape_functions(const std::array<double, 3>& xi) {
  const int n = 1 << D;
  std::vector<double> N(n);
  for (int a = 0; a < n; ++a) {
    double v = 1.0 / n;
    for (int k = 0; k < D; ++k) v *= 1.0 + kSign[a][k] * xi[k];
    N[a] = v;
  }
  return N;
}

template <int D>
bool natural_coordinates(const std::vector<Vec<D>>& xs, const Vec<D>& x, std::array<double, 3>& xi) {
  const int n = 1 << D;
  if (static_cast<int>(xs.size()) != n) return false;
  xi = {0.0, 0.0, 0.0};
  double size = 0.0;
  for (int a = 1; a < n; ++a) size = std::max(size, norm(xs[a] - xs[0]));
  for (int it = 0; it < 30; ++it) {
    Vec<D> r = x * -1.0;
    double J[3][3] = {};
    for (int a = 0; a < n; ++a) {
      double N = 1.0 / n;
      for (int k = 0; k < D; ++k) N *= 1.0 + kSign[a][k] * xi[k];
      r += N * xs[a];
      for (int j = 0; j < D; ++j) {  // dN/dxi_j
        double dN = kSign[a][j] / n;
        for (int k = 0; k < D; ++k)
          if (k != j) dN *= 1.0 + kSign[a][k] * xi[k];
        for (int i = 0; i < D; ++i) J[i][j] += dN * xs[a][i];
      }
    }
    if (norm(r) < 1e-12 * size) return true;
    double d[3] = {0, 0, 0};
    if constexpr (D == 1) {
      if (!(std::abs(J[0][0]) > 0.0)) return false;
      d[0] = r[0] / J[0][0];
    } else if constexpr (D == 2) {
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      if (!(std::abs(det) > 0.0)) return false;
      d[0] = (J[1][1] * r[0] - J[0][1] * r[1]) / det;
      d[1] = (-J[1][0] * r[0] + J[0][0] * r[1]) / det;
    } else {
      const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                         J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
      if (!(std::abs(det) > 0.0)) return false;
      double inv[3][3];
      inv[0][0] = (J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det;
      inv[0][1] = (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det;
      inv[0][2] = (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det;
      inv[1][0] = (J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det;
      inv[1][1] = (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det;
      inv[1][2] = (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det;
      inv[2][0] = (J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det;
      inv[2][1] = (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det;
      inv[2][2] = (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det;
      for (int i = 0; i < 3; ++i) d[i] = inv[i][0] * r[0] + inv[i][1] * r[1] + inv[i][2] * r[2];
    }
    for (int k = 0; k < D; ++k) xi[k] -= d[k];
    if (std::abs(xi[0]) > 10.0 || std::abs(xi[1]) > 10.0 || std::abs(xi[2]) > 10.0) return false;  // far outside
  }
  return false;
}

template <int D>
std::pair<size_t, std::array<double, 3>> locate_point(const FeBody<D>& body, int part, const Vec<D>& x, bool current,
                                                      size_t hint) {
  std::array<double, 3> xi{};
  auto inside = [&](const FeBlock& b, size_t e) {
    const auto xs = corners(body, b, e, current);
    Vec<D> lo = xs[0], hi = xs[0];
    for (const auto& c : xs)
      for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    for (int k = 0; k < D; ++k) {
      const double pad = 1e-9 * (hi[k] - lo[k]);
      if (x[k] < lo[k] - pad || x[k] > hi[k] + pad) return false;
    }
    if (!natural_coordinates<D>(xs, x, xi)) return false;
    for (int k = 0; k < D; ++k)
      if (std::abs(xi[k]) > 1.0 + kInsideTol) return false;
    return true;
  };
  if (hint != static_cast<size_t>(-1)) {
    const auto [bi, e] = body.locate(hint);
    if (inside(body.blocks[bi], e)) return {hint, xi};
  }
  for (size_t bi = 0; bi < body.blocks.size(); ++bi) {
    const FeBlock& b = body.blocks[bi];
    if (b.part != part || b.type == ElementType::Truss2) continue;
    for (size_t e = 0; e < b.size(); ++e)
      if (!(b.pt.status[e] & kEroded) && inside(b, e)) return {b.global_offset + e, xi};
  }
  return {static_cast<size_t>(-1), xi};
}

template <int D>
std::vector<std::string> FeGauge<D>::columns() const {
  static const char* ax[3] = {"x", "y", "z"};
  std::vector<std::string> c;
  if (kind_ == Kind::Node) {
    for (int k = 0; k < D; ++k) c.push_back(ax[k]);
    for (const char* q : {"displacement_", "velocity_", "acceleration_"})
      for (int k = 0; k < D; ++k) c.push_back(std::string(q) + ax[k]);
    for (const char* q : {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_zx"}) c.push_back(q);
  } else if (kind_ == Kind::Element) {
    for (const char* q : {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_zx", "pressure",
                          "density", "plastic_strain", "damage", "status"})
      c.push_back(q);
    for (const char* q : {"velocity_", "displacement_"})  // of the element centre (mean of its nodes)
      for (int k = 0; k < D; ++k) c.push_back(std::string(q) + ax[k]);
  } else {
    for (int k = 0; k < D; ++k) c.push_back(ax[k]);
    for (const char* q : {"displacement_", "velocity_"})
      for (int k = 0; k < D; ++k) c.push_back(std::string(q) + ax[k]);
    for (const char* q : {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_zx", "pressure",
                          "density", "plastic_strain", "damage", "covered"})
      c.push_back(q);
  }
  return c;
}

template <int D>
std::string FeGauge<D>::units() const {
  if (kind_ == Kind::Point) return "s, m, m, m/s, Pa, Pa, kg/m3, -, -, -";
  return kind_ == Kind::Node ? "s, m, m, m/s, m/s2, Pa" : "s, Pa, Pa, kg/m3, -, -, bits, m/s, m";
}

template <int D>
std::array<double, 6> FeGauge<D>::node_stress(const FeBody<D>& body) const {
  if (!adjacent_done_) {
    adjacent_done_ = true;
    for (size_t bi = 0; bi < body.blocks.size(); ++bi) {
      const FeBlock& b = body.blocks[bi];
      if (b.part != part_ || b.type == ElementType::Truss2) continue;
      const int npe = b.nodes_per();
      for (size_t e = 0; e < b.size(); ++e)
        for (int a = 0; a < npe; ++a)
          if (b.conn[e * npe + a] == static_cast<int>(index_)) adjacent_.push_back({bi, e});
    }
  }
  std::array<double, 6> out{};
  int live = 0;
  for (const auto& [bi, e] : adjacent_) {
    if (body.blocks[bi].pt.status[e] & kEroded) continue;
    const Sym3 sg = body.element_stress(bi, e);
    for (int k = 0; k < 6; ++k) out[k] += sg[k];
    ++live;
  }
  if (live > 0)
    for (auto& o : out) o /= live;
  return out;
}

template <int D>
bool FeGauge<D>::relocate(const FeBody<D>& body) const {
  const auto [g, xi] = locate_point<D>(body, part_, x_, true, index_);
  if (g == static_cast<size_t>(-1)) return false;
  index_ = g;
  xi_ = xi;
  return true;
}

template <int D>
Vec<D> FeGauge<D>::start_position(const FeBody<D>& body) const {
  if (kind_ == Kind::Node) return body.nodes.x0[index_];
  if (kind_ == Kind::Point) return x_;
  const auto [bi, e] = body.locate(index_);
  const FeBlock& b = body.blocks[bi];
  const int npe = b.nodes_per();
  Vec<D> c{};
  for (int a = 0; a < npe; ++a) c = c + body.nodes.x0[b.conn[e * npe + a]];
  return c * (1.0 / npe);
}

template <int D>
std::vector<double> FeGauge<D>::sample(const FeBody<D>& body) const {
  std::vector<double> v;
  const auto& n = body.nodes;
  if (kind_ == Kind::Node) {
    for (int k = 0; k < D; ++k) v.push_back(n.x[index_][k]);
    for (int k = 0; k < D; ++k) v.push_back(n.x[index_][k] - n.x0[index_][k]);
    for (int k = 0; k < D; ++k) v.push_back(n.v[index_][k]);
    for (int k = 0; k < D; ++k) v.push_back(n.a[index_][k]);
    for (double sk : node_stress(body)) v.push_back(sk);
    return v;
  }
  const auto [bi, e] = body.locate(index_);
  const FeBlock& b = body.blocks[bi];
  const Sym3 sg = body.element_stress(bi, e);
  if (kind_ == Kind::Element) {
    for (int k = 0; k < 6; ++k) v.push_back(sg[k]);
    v.push_back(b.pt.p[e]);
    v.push_back(b.pt.rho[e]);
    v.push_back(b.pt.eps_p[e]);
    v.push_back(b.pt.damage[e]);
    v.push_back(b.pt.status[e]);
    const GaugeSample c = measure(body, 0.0);
    for (int k = 0; k < D; ++k) v.push_back(c.velocity[k]);
    for (int k = 0; k < D; ++k) v.push_back(c.displacement[k]);
    return v;
  }
  if (!follow_) covered_ = relocate(body);
  const GaugeSample s = measure(body, 0.0);
  const auto [bj, ej] = body.locate(index_);
  const FeBlock& bb = body.blocks[bj];
  Vec<D> at = x_;
  if (follow_) {  // where the material point is now
    const auto N = shape_functions<D>(xi_);
    at = Vec<D>{};
    for (int a = 0; a < bb.nodes_per(); ++a) at += N[a] * n.x[bb.conn[ej * bb.nodes_per() + a]];
  }
  for (int k = 0; k < D; ++k) v.push_back(at[k]);
  for (int k = 0; k < D; ++k) v.push_back(s.displacement[k]);
  for (int k = 0; k < D; ++k) v.push_back(s.velocity[k]);
  for (int k = 0; k < 6; ++k) v.push_back(s.stress[k]);
  v.push_back(s.pressure);
  v.push_back(covered_ ? bb.pt.rho[ej] : 0.0);
  v.push_back(covered_ ? bb.pt.eps_p[ej] : 0.0);
  v.push_back(covered_ ? bb.pt.damage[ej] : 0.0);
  v.push_back(covered_ ? 1.0 : 0.0);
  return v;
}

template <int D>
GaugeSample FeGauge<D>::measure(const FeBody<D>& body, double time) const {
  GaugeSample s;
  s.time = time;
  const auto& n = body.nodes;
  if (kind_ == Kind::Node) {
    for (int k = 0; k < D; ++k) {
      s.velocity[k] = n.v[index_][k];
      s.displacement[k] = n.x[index_][k] - n.x0[index_][k];
    }
    if (!adjacent_done_) (void)node_stress(body);
    s.has_stress = !adjacent_.empty();
    s.stress = node_stress(body);
    s.pressure = -(s.stress[0] + s.stress[1] + s.stress[2]) / 3.0;
    return s;
  }
  const auto [bi, e] = body.locate(index_);
  const FeBlock& b = body.blocks[bi];
  const int npe = b.nodes_per();
  std::vector<double> N(npe, 1.0 / npe);  // element gauges: the centre
  if (kind_ == Kind::Point) N = shape_functions<D>(xi_);
  if (kind_ == Kind::Point && !covered_) return s;  // a fixed point outside the part now: zeros
  for (int a = 0; a < npe; ++a) {
    const int m = b.conn[e * npe + a];
    for (int k = 0; k < D; ++k) {
      s.velocity[k] += N[a] * n.v[m][k];
      s.displacement[k] += N[a] * (n.x[m][k] - n.x0[m][k]);
    }
  }
  const Sym3 sg = body.element_stress(bi, e);
  for (int k = 0; k < 6; ++k) s.stress[k] = sg[k];
  s.pressure = b.pt.p[e];
  return s;
}

template class FeGauge<1>;
template class FeGauge<2>;
template class FeGauge<3>;
template bool natural_coordinates<2>(const std::vector<Vec<2>>&, const Vec<2>&, std::array<double, 3>&);
template bool natural_coordinates<3>(const std::vector<Vec<3>>&, const Vec<3>&, std::array<double, 3>&);
template std::vector<double> shape_functions<2>(const std::array<double, 3>&);
template std::vector<double> shape_functions<3>(const std::array<double, 3>&);
template std::pair<size_t, std::array<double, 3>> locate_point<2>(const FeBody<2>&, int, const Vec<2>&, bool, size_t);
template std::pair<size_t, std::array<double, 3>> locate_point<3>(const FeBody<3>&, int, const Vec<3>&, bool, size_t);

}  // namespace bastion
