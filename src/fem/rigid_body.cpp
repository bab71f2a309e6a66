#include "fem/rigid_body.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/mesh_input.hpp"

namespace bastion {

namespace {

Vec<3> cross3(const Vec<3>& a, const Vec<3>& b) {
  return Vec<3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
template <int D>
Vec<3> lift(const Vec<D>& a) {
  Vec<3> r{};
  for (int k = 0; k < D; ++k) r[k] = a[k];
  return r;
}
template <int D>
Vec<D> drop(const Vec<3>& a) {
  Vec<D> r{};
  for (int k = 0; k < D; ++k) r[k] = a[k];
  return r;
}
std::array<double, 9> mat_of(const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}
Vec<3> mul(const std::array<double, 9>& R, const Vec<3>& v) {
  return Vec<3>{{R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
                 R[6] * v[0] + R[7] * v[1] + R[8] * v[2]}};
}
Vec<3> mul_t(const std::array<double, 9>& R, const Vec<3>& v) {
  return Vec<3>{{R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
                 R[2] * v[0] + R[5] * v[1] + R[8] * v[2]}};
}
std::array<double, 4> qmul(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// 3-point Gauss rule on [-1, 1].
constexpr double kGx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kGw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
constexpr int kQ[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
constexpr int kH[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

struct Moments {
  double m = 0.0;
  Vec<3> first{};
  std::array<double, 9> second{};  // int rho x_i x_j
  void add(const Vec<3>& x, double dm) {
    m += dm;
    first += x * dm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) second[3 * i + j] += dm * x[i] * x[j];
  }
};

}  // namespace

template <int D>
double RigidBody<D>::ring() const {
  return opt_.axisymmetric ? 2.0 * std::numbers::pi : 1.0;
}

template <int D>
RigidBody<D>::RigidBody(std::string name, const Mesh<D>& mesh, const std::vector<double>& part_density,
                        RigidBodyOptions opt)
    : name_(std::move(name)), opt_(opt), mesh_(mesh) {
  static_assert(D >= 1 && D <= 3);
  if constexpr (D == 1) {
    throw std::invalid_argument("a rigid body from a mesh needs dimension 2 or 3");
  } else {
    if (opt_.axisymmetric && D != 2) throw std::invalid_argument("axisymmetric rigid bodies are 2D");
    Moments mom;
    std::vector<double> node_m(mesh.nodes.size(), 0.0);
    std::vector<char> used(mesh.nodes.size(), 0);
    min_edge_ = std::numeric_limits<double>::infinity();
    const ElementType solid = D == 2 ? ElementType::Quad4 : ElementType::Hex8;
    for (const auto& blk : mesh.blocks) {
      if (blk.type != solid) continue;
      if (blk.part < 0 || static_cast<size_t>(blk.part) >= part_density.size())
        throw std::invalid_argument("rigid body: no density for a part of its mesh");
      const double rho = part_density[blk.part];
      const int npe = nodes_per_element(blk.type);
      for (size_t e = 0; e < blk.size(); ++e) {
        const int* c = blk.connectivity.data() + npe * e;
        double me = 0.0;
        for (int k = 0; k < npe; ++k) {
          used[c[k]] = 1;
          for (int l = k + 1; l < npe; ++l) {
            const double d = norm(mesh.nodes[c[k]] - mesh.nodes[c[l]]);
            if (d > 0.0) min_edge_ = std::min(min_edge_, d);
          }
        }
        if constexpr (D == 2) {
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
              const double xi = kGx[a], eta = kGx[b];
              Vec<2> x{}, dxi{}, deta{};
              for (int k = 0; k < 4; ++k) {
                const Vec<2>& p = mesh.nodes[c[k]];
                x += p * (0.25 * (1 + kQ[k][0] * xi) * (1 + kQ[k][1] * eta));
                dxi += p * (0.25 * kQ[k][0] * (1 + kQ[k][1] * eta));
                deta += p * (0.25 * kQ[k][1] * (1 + kQ[k][0] * xi));
              }
              double dv = (dxi[0] * deta[1] - dxi[1] * deta[0]) * kGw[a] * kGw[b];
              if (opt_.axisymmetric) dv *= x[0];
              mom.add(lift<2>(x), rho * dv);
              me += rho * dv;
            }
        } else {
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              for (int g = 0; g < 3; ++g) {
                const double s[3] = {kGx[a], kGx[b], kGx[g]};
                Vec<3> x{}, d[3]{};
                for (int k = 0; k < 8; ++k) {
                  const Vec<D>& pk = mesh.nodes[c[k]];
                  const Vec<3> p = lift<D>(pk);
                  double f[3], df[3];
                  for (int r = 0; r < 3; ++r) {
                    f[r] = 0.5 * (1 + kH[k][r] * s[r]);
                    df[r] = 0.5 * kH[k][r];
                  }
                  x += p * (f[0] * f[1] * f[2]);
                  d[0] += p * (df[0] * f[1] * f[2]);
                  d[1] += p * (f[0] * df[1] * f[2]);
                  d[2] += p * (f[0] * f[1] * df[2]);
                }
                const double dv = dot(cross3(d[0], d[1]), d[2]) * kGw[a] * kGw[b] * kGw[g];
                mom.add(x, rho * dv);
                me += rho * dv;
              }
        }
        if (!(me > 0.0)) throw std::invalid_argument("rigid body: an element has no positive mass (inverted?)");
        for (int k = 0; k < npe; ++k) node_m[c[k]] += me / npe;
      }
    }
    if (!(mom.m > 0.0)) throw std::invalid_argument(fmt::format("rigid body {}: its mesh has no {} elements", name_,
                                                                D == 2 ? "quad4" : "hex8"));
    // Keep only nodes of the solid elements (the mesh's connectivity keeps the full numbering).
    std::vector<Vec<D>> x = mesh.nodes;
    for (size_t i = 0; i < used.size(); ++i)
      if (!used[i]) node_m[i] = 0.0;
    const Vec<3> c3 = mom.first * (1.0 / mom.m);
    std::array<double, 9> S{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) S[3 * i + j] = mom.second[3 * i + j] - mom.m * c3[i] * c3[j];
    std::array<double, 9> J{};
    const double tr = S[0] + S[4] + S[8];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J[3 * i + j] = (i == j ? tr : 0.0) - S[3 * i + j];
    init_from(std::move(x), std::move(node_m), mom.m, drop<D>(c3), J);
  }
}

template <int D>
RigidBody<D>::RigidBody(std::string name, std::vector<Vec<D>> x, std::vector<double> m, RigidBodyOptions opt)
    : name_(std::move(name)), opt_(opt) {
  if (x.empty() || x.size() != m.size()) throw std::invalid_argument("rigid body: expected one mass per point");
  Moments mom;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(m[i] > 0.0)) throw std::invalid_argument(fmt::format("rigid body: point {} has mass {} <= 0", i + 1, m[i]));
    mom.add(lift<D>(x[i]), m[i]);
  }
  const Vec<3> c3 = mom.first * (1.0 / mom.m);
  std::array<double, 9> J{};
  for (size_t i = 0; i < x.size(); ++i) {
    const Vec<3> r = lift<D>(x[i]) - c3;
    const double r2 = dot(r, r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) J[3 * a + b] += m[i] * ((a == b ? r2 : 0.0) - r[a] * r[b]);
  }
  min_edge_ = std::numeric_limits<double>::infinity();
  if (x.size() <= 4000)
    for (size_t i = 0; i < x.size(); ++i)
      for (size_t j = i + 1; j < x.size(); ++j) {
        const double d = norm(x[i] - x[j]);
        if (d > 0.0) min_edge_ = std::min(min_edge_, d);
      }
  init_from(std::move(x), std::move(m), mom.m, drop<D>(c3), J);
}

template <int D>
void RigidBody<D>::init_from(std::vector<Vec<D>> x, std::vector<double> node_m, double M, Vec<D> c,
                             std::array<double, 9> J) {
  if (opt_.axisymmetric) {
    opt_.translation_only = true;
    opt_.fixed_axes[0] = true;  // the radial direction
  }
  if (D < 3) opt_.fixed_axes[2] = true;
  if (D < 2) opt_.translation_only = true;
  mass_ = M;
  xc_ = c;
  std::array<double, 9> E{1, 0, 0, 0, 1, 0, 0, 0, 1};  // principal axes (columns), body -> world
  if constexpr (D == 3) {
    Eigen::Matrix3d Jm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Jm(i, j) = 0.5 * (J[3 * i + j] + J[3 * j + i]);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Jm);
    Eigen::Matrix3d V = es.eigenvectors();
    if (V.determinant() < 0) V.col(2) = -V.col(2);
    for (int i = 0; i < 3; ++i) {
      inertia_[i] = std::max(es.eigenvalues()(i), 0.0);
      for (int j = 0; j < 3; ++j) E[3 * i + j] = V(i, j);
    }
    // Quaternion of E (Shepperd's method).
    const double t = E[0] + E[4] + E[8];
    std::array<double, 4> q;
    if (t > 0) {
      const double s = 2.0 * std::sqrt(1.0 + t);
      q = {0.25 * s, (E[7] - E[5]) / s, (E[2] - E[6]) / s, (E[3] - E[1]) / s};
    } else if (E[0] > E[4] && E[0] > E[8]) {
      const double s = 2.0 * std::sqrt(1.0 + E[0] - E[4] - E[8]);
      q = {(E[7] - E[5]) / s, 0.25 * s, (E[1] + E[3]) / s, (E[2] + E[6]) / s};
    } else if (E[4] > E[8]) {
      const double s = 2.0 * std::sqrt(1.0 + E[4] - E[0] - E[8]);
      q = {(E[2] - E[6]) / s, (E[1] + E[3]) / s, 0.25 * s, (E[5] + E[7]) / s};
    } else {
      const double s = 2.0 * std::sqrt(1.0 + E[8] - E[0] - E[4]);
      q = {(E[3] - E[1]) / s, (E[2] + E[6]) / s, (E[5] + E[7]) / s, 0.25 * s};
    }
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (auto& v : q) v /= n;
    q_ = q;
    E = mat_of(q_);  // the exact rotation the nodes will use
  } else {
    inertia_ = {0.0, 0.0, J[8]};
  }
  nodes.resize(x.size());
  r_body_.resize(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    nodes.x0[i] = x[i];
    nodes.m[i] = node_m[i];
    r_body_[i] = mul_t(E, lift<D>(x[i] - c));
  }
  place_nodes();
}

template <int D>
std::array<double, 9> RigidBody<D>::rotation() const {
  return mat_of(q_);
}

template <int D>
Vec<3> RigidBody<D>::angular_velocity() const {
  Vec<3> wb{};
  for (int k = 0; k < 3; ++k) wb[k] = inertia_[k] > 0.0 ? pi_[k] / inertia_[k] : 0.0;
  return mul(rotation(), wb);
}

template <int D>
void RigidBody<D>::set_motion(const Vec<D>& v, const Vec<3>& omega) {
  vc_ = v;
  for (int k = 0; k < D; ++k)
    if (opt_.fixed_axes[k]) vc_[k] = 0.0;
  pi_ = Vec<3>{};
  if (!opt_.translation_only) {
    Vec<3> w = omega;
    if (D == 2) w[0] = w[1] = 0.0;
    const Vec<3> wb = mul_t(rotation(), w);
    for (int k = 0; k < 3; ++k) pi_[k] = inertia_[k] * wb[k];
  }
  place_nodes();
}

template <int D>
void RigidBody<D>::place_nodes() {
  const auto R = rotation();
  const Vec<3> w = angular_velocity();
  const Vec<3> v3 = lift<D>(vc_);
  for (size_t i = 0; i < r_body_.size(); ++i) {
    const Vec<3> r = mul(R, r_body_[i]);
    nodes.x[i] = xc_ + drop<D>(r);
    nodes.v[i] = drop<D>(v3 + cross3(w, r));
  }
}

template <int D>
void RigidBody<D>::kick(double dt) {
  for (int k = 0; k < D; ++k)
    if (!opt_.fixed_axes[k]) vc_[k] += dt * force_[k] / mass_;
  if (!opt_.translation_only) {
    Vec<3> tb = mul_t(rotation(), torque_);
    if (D == 2) tb[0] = tb[1] = 0.0;
    pi_ += tb * dt;
  }
  place_nodes();
}

template <int D>
void RigidBody<D>::drift(double dt) {
  xc_ += vc_ * dt;
  if (!opt_.translation_only) {
    // Free-rotor splitting: exact rotations about body axes 1, 2, 3, 2, 1.
    auto rotate_about = [&](int k, double tau) {
      if (!(inertia_[k] > 0.0)) return;
      const double phi = tau * pi_[k] / inertia_[k];
      if (phi == 0.0) return;
      const double c = std::cos(phi), s = std::sin(phi);
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      // Pi <- Rot_k(-phi) Pi
      const double pa = pi_[a], pb = pi_[b];
      pi_[a] = c * pa + s * pb;
      pi_[b] = -s * pa + c * pb;
      std::array<double, 4> dq{std::cos(0.5 * phi), 0.0, 0.0, 0.0};
      dq[1 + k] = std::sin(0.5 * phi);
      q_ = qmul(q_, dq);
    };
    rotate_about(0, 0.5 * dt);
    rotate_about(1, 0.5 * dt);
    rotate_about(2, dt);
    rotate_about(1, 0.5 * dt);
    rotate_about(0, 0.5 * dt);
    const double n = std::sqrt(q_[0] * q_[0] + q_[1] * q_[1] + q_[2] * q_[2] + q_[3] * q_[3]);
    for (auto& v : q_) v /= n;
  }
  place_nodes();
}

template <int D>
void RigidBody<D>::internal_forces(double) {
  std::fill(nodes.f.begin(), nodes.f.end(), Vec<D>{});
}

template <int D>
void RigidBody<D>::finish_forces(double) {
  force_ = Vec<D>{};
  torque_ = Vec<3>{};
  for (size_t i = 0; i < nodes.size(); ++i) {
    force_ += nodes.f[i];
    torque_ += cross3(lift<D>(nodes.x[i] - xc_), lift<D>(nodes.f[i]));
  }
  if (opt_.translation_only) torque_ = Vec<3>{};
  if (D == 2) torque_[0] = torque_[1] = 0.0;
  // Node accelerations of the rigid motion: A + alpha x r + w x (w x r), Euler's equations for alpha.
  const Vec<D> A = acceleration();
  const auto R = rotation();
  Vec<3> alpha{};
  if (!opt_.translation_only) {
    Vec<3> wb{};
    for (int k = 0; k < 3; ++k) wb[k] = inertia_[k] > 0.0 ? pi_[k] / inertia_[k] : 0.0;
    const Vec<3> rhs = mul_t(R, torque_) - cross3(wb, pi_);
    Vec<3> ab{};
    for (int k = 0; k < 3; ++k) ab[k] = inertia_[k] > 0.0 ? rhs[k] / inertia_[k] : 0.0;
    alpha = mul(R, ab);
  }
  const Vec<3> w = angular_velocity();
  for (size_t i = 0; i < nodes.size(); ++i) {
    const Vec<3> r = lift<D>(nodes.x[i] - xc_);
    nodes.a[i] = A + drop<D>(cross3(alpha, r) + cross3(w, cross3(w, r)));
  }
}

template <int D>
Vec<D> RigidBody<D>::acceleration() const {
  Vec<D> A = force_ * (1.0 / mass_);
  for (int k = 0; k < D; ++k)
    if (opt_.fixed_axes[k]) A[k] = 0.0;
  return A;
}

template <int D>
void RigidBody<D>::stable_dt(StepLimit& limit) const {
  const double w = norm(angular_velocity());
  if (w > 0.0 && !opt_.translation_only)
    limit.consider_lazy(opt_.max_rotation_step / w, [&] { return fmt::format("rigid body {} (rotation)", name_); });
  if (opt_.travel_fraction > 0.0 && std::isfinite(min_edge_) && min_edge_ > 0.0) {
    double vmax = 0.0;
    for (const auto& v : nodes.v) vmax = std::max(vmax, norm(v));
    if (vmax > 0.0)
      limit.consider_lazy(opt_.travel_fraction * min_edge_ / vmax,
                          [&] { return fmt::format("rigid body {} (travel)", name_); });
  }
}

template <int D>
EnergyReport RigidBody<D>::energy() const {
  EnergyReport e;
  double rot = 0.0;
  for (int k = 0; k < 3; ++k)
    if (inertia_[k] > 0.0) rot += 0.5 * pi_[k] * pi_[k] / inertia_[k];
  e.kinetic = ring() * (0.5 * mass_ * norm2(vc_) + rot);
  return e;
}

template <int D>
Vec<D> RigidBody<D>::momentum() const {
  return vc_ * (mass_ * ring());
}

template <int D>
Vec<3> RigidBody<D>::angular_momentum() const {
  const Vec<3> spin = mul(rotation(), pi_);
  return (spin + cross3(lift<D>(xc_), lift<D>(vc_)) * mass_) * ring();
}

template <int D>
std::array<double, 9> RigidBody<D>::inertia_world() const {
  const auto R = rotation();
  std::array<double, 9> J{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += R[3 * i + k] * inertia_[k] * R[3 * j + k];
      J[3 * i + j] = s;
    }
  return J;
}

template <int D>
void RigidBody<D>::check_state(double time) const {
  bool ok = true;
  for (int k = 0; k < D; ++k) ok = ok && std::isfinite(xc_[k]) && std::isfinite(vc_[k]);
  for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(pi_[k]);
  if (!ok) throw NumericalError(fmt::format("rigid body {}", name_), time, "position, velocity or spin is not finite");
}

template <int D>
size_t add_rigid_bodies(const Params& root, Simulation<D>& sim,
                        const std::map<std::string, std::shared_ptr<const Material>>& materials, bool axisymmetric) {
  size_t n = 0;
  std::vector<std::string> names;
  for (const auto& tp : root.tables("rigid_bodies")) {
    const Params& t = *tp;
    const std::string name = t.string("name");
    if (std::find(names.begin(), names.end(), name) != names.end())
      t.fail("name", fmt::format("found \"{}\" twice, expected unique rigid body names", name));
    names.push_back(name);
    if constexpr (D == 1) t.fail("name", "rigid bodies need dimension 2 or 3");
    RigidBodyOptions opt;
    opt.axisymmetric = axisymmetric;
    opt.translation_only = t.boolean("translation_only", false);
    const std::string fixed = t.string("fixed_axes", "");
    for (char c : fixed) {
      const int k = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
      if (k < 0 || k >= D) t.fail("fixed_axes", fmt::format("found \"{}\", expected letters among \"{}\"", fixed, std::string("xyz").substr(0, D)));
      opt.fixed_axes[k] = true;
    }
    opt.max_rotation_step = t.number_in("max_rotation_step", opt.max_rotation_step, 1e-6, 1.0);
    opt.travel_fraction = t.number_in("travel_fraction", opt.travel_fraction, 0.0, 10.0);
    if (t.has("points") == t.has("mesh")) t.fail("mesh", "expected one of mesh = { ... } or points = [[x, y, (z,) m], ...]");
    std::unique_ptr<RigidBody<D>> rb;
    try {
      if (t.has("points")) {
        if (t.has("mass")) t.fail("mass", "found mass with points, expected it only for a meshed rigid body (each point carries its mass)");
        std::vector<Vec<D>> x;
        std::vector<double> m;
        for (const auto& r : t.rows("points", D + 1)) {
          Vec<D> p;
          for (int k = 0; k < D; ++k) p[k] = r[k];
          x.push_back(p);
          m.push_back(r[D]);
        }
        if (x.empty()) t.fail("points", "found no point, expected at least one [x, y, (z,) m] row");
        rb = std::make_unique<RigidBody<D>>(name, std::move(x), std::move(m), opt);
      } else {
        double rho = 0.0;
        if (t.has("density")) {
          rho = t.positive("density");
          if (t.has("material")) t.fail("density", "found both density and material, expected one of them");
        } else if (t.has("material")) {
          const std::string mn = t.string("material");
          auto it = materials.find(mn);
          if (it == materials.end()) t.fail("material", fmt::format("found \"{}\", which is not defined under [materials]", mn));
          rho = it->second->reference_density();
        } else {
          t.fail("density", "missing; expected density = rho (kg/m3) or material = \"name\" for a rigid body meshed with elements");
        }
        MeshInput<D> in = mesh_from_params<D>(t.table("mesh"), name);
        std::vector<double> dens(in.mesh.part_names.size(), rho);
        rb = std::make_unique<RigidBody<D>>(name, in.mesh, dens, opt);
        if (t.has("mass")) {  // the outline's density scaled to the given mass (a casing, a hollow round)
          const double target = t.positive("mass");
          for (auto& d : dens) d *= target / rb->mass();
          rb = std::make_unique<RigidBody<D>>(name, in.mesh, dens, opt);
        }
      }
    } catch (const std::invalid_argument& e) {
      t.fail(t.has("points") ? "points" : "mesh", e.what());
    }
    Vec<D> v{};
    if (t.has("velocity")) {
      const auto vv = t.numbers("velocity", D);
      for (int k = 0; k < D; ++k) v[k] = vv[k];
    }
    Vec<3> w{};
    if (t.has("angular_velocity")) {
      if (D == 2) {
        w[2] = t.numbers("angular_velocity", 1)[0];
      } else {
        const auto ww = t.numbers("angular_velocity", 3);
        w = Vec<3>{{ww[0], ww[1], ww[2]}};
      }
      if ((opt.translation_only || axisymmetric) && norm(w) > 0.0)
        t.fail("angular_velocity", "found a spin for a body held to translation (translation_only or axisymmetric)");
    }
    rb->set_motion(v, w);
    sim.other_bodies.push_back(std::move(rb));
    ++n;
  }
  return n;
}

template size_t add_rigid_bodies<1>(const Params&, Simulation<1>&, const std::map<std::string, std::shared_ptr<const Material>>&, bool);
template size_t add_rigid_bodies<2>(const Params&, Simulation<2>&, const std::map<std::string, std::shared_ptr<const Material>>&, bool);
template size_t add_rigid_bodies<3>(const Params&, Simulation<3>&, const std::map<std::string, std::shared_ptr<const Material>>&, bool);

template class RigidBody<1>;
template class RigidBody<2>;
template class RigidBody<3>;

}  // namespace bastion
