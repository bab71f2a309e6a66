#include "explosive/charge.hpp"

#include "core/size_limit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "materials/eos/jwl.hpp"

namespace bastion {

namespace {
constexpr double kPi = std::numbers::pi;

template <int D>
std::string fmt_vec(const Vec<D>& v) {
  std::string s = "[";
  for (int k = 0; k < D; ++k) s += fmt::format("{}{:.6g}", k ? ", " : "", v[k]);
  return s + "]";
}

template <int D>
std::vector<double> to_list(const Vec<D>& v) {
  return std::vector<double>(v.c.begin(), v.c.end());
}

/// A shape seen through bounds that start at the axis r = 0 and end on a whole number of
/// spacings, so fill_lattice puts the rings at r = (k + 1/2) dx (axisymmetric own lattice).
template <int D>
class FromAxis final : public Shape<D> {
 public:
  FromAxis(const Shape<D>& s, double dx) : s_(s), dx_(dx) {}
  bool contains(const Vec<D>& x) const override { return s_.contains(x); }
  void bounds(Vec<D>& lo, Vec<D>& hi) const override {
    s_.bounds(lo, hi);
    lo[0] = 0.0;
    hi[0] = std::ceil(hi[0] / dx_ - 1e-9) * dx_;
  }
  std::string describe() const override { return s_.describe(); }

 private:
  const Shape<D>& s_;
  double dx_;
};
}  // namespace

template <int D>
ChargeSpec<D> read_charge(const Params& t, size_t index, const std::map<std::string, size_t>& mat_index,
                          const std::vector<std::shared_ptr<const Material>>& materials, bool axisymmetric) {
  ChargeSpec<D> ch;
  ch.table = &t;
  ch.name = t.string("name", fmt::format("charge{}", index + 1));
  ch.material_name = t.string("material");
  const auto it = mat_index.find(ch.material_name);
  if (it == mat_index.end()) {
    std::string known;
    for (const auto& [k, v] : mat_index) known += (known.empty() ? "" : ", ") + k;
    t.fail("material", fmt::format("charge \"{}\": found \"{}\", which is not defined under [materials] (defined: {}); "
                                   "e.g. [materials.{}] preset = \"TNT\"",
                                   ch.name, ch.material_name, known.empty() ? "none" : known, ch.material_name));
  }
  ch.material = it->second;
  const Material& mat = *materials[ch.material];
  const auto* jwl = dynamic_cast<const JwlEos*>(&mat.eos());
  if (!jwl || !(jwl->detonation_velocity() > 0.0))
    t.fail("material", fmt::format("charge \"{}\": material \"{}\" is not an explosive (expected a JWL EOS with a "
                                   "detonation_velocity, e.g. preset = \"TNT\")",
                                   ch.name, ch.material_name));
  ch.density = mat.reference_density();
  ch.mass = t.positive("mass");
  const std::string shape = t.choice("shape", {"sphere", "cylinder"});
  const auto c = t.numbers("center", D);
  for (int k = 0; k < D; ++k) ch.center[k] = c[k];
  ch.spacing = t.has("spacing") ? t.positive("spacing") : 0.0;
  if (t.has("detonation")) ch.detonation = &t.table("detonation");
  if (axisymmetric && ch.center[0] != 0.0)
    t.fail("center", fmt::format("charge \"{}\": found x = {}, expected an axisymmetric charge on the axis (x = 0)",
                                 ch.name, ch.center[0]));

  const double vol = ch.mass / ch.density;  // m^D (per unit length / area below 3D)
  const bool solid = D == 3 || axisymmetric;
  const SourceLoc& loc = t.loc("shape");
  Params st(t.key_path("shape"), loc);
  st.bind_schema(t.schema(), "shape");  // a shape table made here, read as the file's shapes are
  if (shape == "sphere") {
    double r;
    if (solid) r = std::cbrt(3.0 * vol / (4.0 * kPi));
    else if (D == 2) r = std::sqrt(vol / kPi);
    else r = 0.5 * vol;
    st.set("type", std::string("sphere"), loc);
    st.set("center", to_list<D>(ch.center), loc);
    st.set("radius", r, loc);
    ch.description = fmt::format("sphere of radius {:.4g} m at {}", r, fmt_vec<D>(ch.center));
  } else {
    Vec<D> axis{};
    axis[D - 1] = 1.0;
    if (t.has("axis")) {
      const auto a = t.numbers("axis", D);
      for (int k = 0; k < D; ++k) axis[k] = a[k];
      if (!(norm(axis) > 0.0)) t.fail("axis", "found a zero vector, expected the cylinder's direction");
      axis = axis * (1.0 / norm(axis));
    }
    if (axisymmetric && (axis[0] != 0.0))
      t.fail("axis", fmt::format("charge \"{}\": an axisymmetric cylinder lies along the axis, expected axis = [0, 1]",
                                 ch.name));
    const double ld = t.positive("length_diameter", 1.0);
    double r, len;
    if (solid) { r = std::cbrt(vol / (2.0 * kPi * ld)); len = 2.0 * r * ld; }
    else if (D == 2) { r = std::sqrt(vol / (4.0 * ld)); len = 2.0 * r * ld; }
    else { len = vol; r = 0.5 * vol; }
    st.set("type", std::string("cylinder"), loc);
    st.set("base", to_list<D>(ch.center - 0.5 * len * axis), loc);
    st.set("axis", to_list<D>(axis), loc);
    st.set("length", len, loc);
    st.set("radius", r, loc);
    ch.description = fmt::format("cylinder of radius {:.4g} m, length {:.4g} m at {}", r, len, fmt_vec<D>(ch.center));
  }
  ch.shape = make_shape<D>(st);
  st.finish();
  return ch;
}

template <int D>
double lattice_mass(const std::vector<Vec<D>>& x, double dx, double rho, bool axisymmetric) {
  double m = 0.0;
  for (const auto& p : x) m += (axisymmetric ? 2.0 * kPi * p[0] : 1.0) * std::pow(dx, D) * rho;
  return m;
}

template <int D>
ChargeCut<D> cut_charge(const ChargeSpec<D>& ch, std::vector<HostLattice<D>>& hosts, bool axisymmetric,
                        const std::array<double, D>* align, const std::array<bool, D>* aligned) {
  const Params& t = *ch.table;
  ChargeCut<D> cut;
  size_t taken = 0, best = 0;
  std::vector<std::string> spacings;
  double dx = 0.0;
  bool mixed = false;
  for (auto& h : hosts) {
    std::vector<Vec<D>> keep;
    size_t mine = 0;
    for (const auto& x : *h.x) {
      if (ch.shape->contains(x)) {
        ++mine;
        if (ch.spacing == 0.0) cut.x.push_back(x);
      } else {
        keep.push_back(x);
      }
    }
    if (mine == 0) continue;
    *h.x = std::move(keep);
    if (mine > best) { best = mine; cut.v = h.v; }
    if (taken > 0 && h.dx != dx) mixed = true;
    dx = taken > 0 ? dx : h.dx;
    taken += mine;
    spacings.push_back(fmt::format("{} ({} m)", h.name, h.dx));
  }
  if (taken == 0)
    t.fail("center", fmt::format("charge \"{}\" ({}) lies outside every body: no particle of any [[bodies]] is "
                                 "inside it; expected a charge placed in an SPH body",
                                 ch.name, ch.description));
  if (ch.spacing > 0.0) {
    cut.dx = ch.spacing;
    try {
      cut.x = axisymmetric ? fill_lattice<D>(FromAxis<D>(*ch.shape, ch.spacing), ch.spacing, align, aligned)
                           : fill_lattice<D>(*ch.shape, ch.spacing, align, aligned);
    } catch (const LatticeTooLarge& e) {
      t.fail("spacing", e.what());
    }
    if (cut.x.empty())
      t.fail("spacing", fmt::format("charge \"{}\" ({}) holds no particle at spacing {} m: expected a smaller spacing",
                                    ch.name, ch.description, ch.spacing));
  } else {
    if (mixed) {
      std::string list;
      for (const auto& s : spacings) list += (list.empty() ? "" : ", ") + s;
      t.fail("center", fmt::format("charge \"{}\" covers bodies of different spacings ({}): give it its own spacing",
                                   ch.name, list));
    }
    cut.dx = dx;
  }
  cut.mass = lattice_mass<D>(cut.x, cut.dx, ch.density, axisymmetric);
  return cut;
}

template <int D>
double inside_fraction(const ChargeSpec<D>& ch, double dx, const std::vector<std::array<double, 3>>& planes,
                       bool axisymmetric) {
  if (planes.empty()) return 1.0;
  Vec<D> lo, hi;
  ch.shape->bounds(lo, hi);
  double vol = 1.0;
  for (int k = 0; k < D; ++k) vol *= std::max(hi[k] - lo[k], 1e-300);
  // At most 1e6 samples (fewer where the model size limit is lower, as in the fuzz targets).
  const double samples = std::min(1e6, 0.5 * static_cast<double>(model_size_limit()));
  const double fine = std::max(0.25 * dx, std::pow(vol / samples, 1.0 / D));
  const auto pts = fill_lattice<D>(*ch.shape, fine);
  double all = 0.0, in = 0.0;
  for (const auto& x : pts) {
    const double w = axisymmetric ? std::abs(x[0]) : 1.0;
    all += w;
    // A sample on a plane is half inside: the sampling lattice may put a row exactly on a
    // symmetry plane through the charge's centre, which counted whole gave a quarter charge up
    // to 11 % too heavy (cube-blast.toml at some spacings).
    double share = 1.0;
    for (const auto& pl : planes) {
      const double s = (x[static_cast<int>(pl[0])] - pl[1]) * pl[2];
      share *= s > 0.0 ? 1.0 : s == 0.0 ? 0.5 : 0.0;
    }
    in += w * share;
  }
  return all > 0.0 ? in / all : 1.0;
}

#define BASTION_CHARGE(D)                                                                                          \
  template struct ChargeSpec<D>;                                                                                   \
  template ChargeSpec<D> read_charge<D>(const Params&, size_t, const std::map<std::string, size_t>&,               \
                                        const std::vector<std::shared_ptr<const Material>>&, bool);                \
  template double lattice_mass<D>(const std::vector<Vec<D>>&, double, double, bool);                               \
  template ChargeCut<D> cut_charge<D>(const ChargeSpec<D>&, std::vector<HostLattice<D>>&, bool,                 \
                                      const std::array<double, D>*, const std::array<bool, D>*);                    \
  template double inside_fraction<D>(const ChargeSpec<D>&, double, const std::vector<std::array<double, 3>>&, bool);
BASTION_CHARGE(1)
BASTION_CHARGE(2)
BASTION_CHARGE(3)
#undef BASTION_CHARGE

}  // namespace bastion
