#include "io/run_output.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <set>

#include "bastion_version.hpp"
#include "core/error.hpp"
#include "fem/fe_output.hpp"
#include "fem/rigid_body.hpp"
#include "io/field_pieces.hpp"
#include "io/step_report_text.hpp"
#include "io/vtk_writer.hpp"
#include "parallel/comm.hpp"

namespace bastion {

Listing::Listing(const std::string& path, bool append) : path_(path), f_(std::fopen(path.c_str(), append ? "a" : "w")) {
  if (!f_) throw OutputError(path, std::strerror(errno), errno);
}
Listing::~Listing() {
  if (f_) std::fclose(f_);
}
void Listing::line(const std::string& text) {
  if (path_.empty()) return;  // silent
  std::fputs((text + "\n").c_str(), stdout);
  std::fflush(stdout);
  file_only(text);
}
void Listing::file_only(const std::string& text) {
  // Never throws: the listing carries the error messages. After the first failed line (disk
  // full) it says so once on stderr and stops writing; the lines before stay in the file.
  if (!f_ || failed_) return;
  try {
    io::append_whole(f_, path_, text + "\n");
  } catch (const OutputError& e) {
    failed_ = true;
    std::fprintf(stderr, "warning: %s; the listing goes on on stdout only\n", e.what());
  }
}

namespace {

/// summary.json's "crater" object and the listing's crater lines (analysis/crater.hpp).
nlohmann::json crater_report(const CraterResult& c, Listing& listing) {
  auto dims = [](const CraterDims& d) {
    return nlohmann::json{{"diameter_m", d.diameter}, {"depth_m", d.depth}, {"volume", d.volume}};
  };
  nlohmann::json j{{"apparent", dims(c.apparent)},
                   {"true", dims(c.true_crater)},
                   {"lip_height_m", c.lip_height},
                   {"displaced_volume", c.displaced_volume},
                   {"airborne_volume", c.airborne_volume},
                   {"airborne_particles", c.airborne},
                   {"cavity",
                    {{"found", c.cavity_found},
                     {"vented", c.vented},
                     {"width_m", c.cavity_width},
                     {"height_m", c.cavity_height},
                     {"volume", c.cavity_volume},
                     {"equivalent_diameter_m", c.cavity_equivalent_diameter}}},
                   {"profile", {{"r_m", c.r}, {"top_true_m", c.top_true}, {"top_apparent_m", c.top_apparent}}}};
  listing.line(fmt::format("crater (at the original ground level; volumes m3 axisymmetric, m2 planar):"));
  listing.line(fmt::format("  apparent: diameter {:.3f} m, depth {:.3f} m, volume {:.4g}, lip {:.3f} m", c.apparent.diameter,
                           c.apparent.depth, c.apparent.volume, c.lip_height));
  listing.line(fmt::format("  true:     diameter {:.3f} m, depth {:.3f} m, volume {:.4g}; displaced soil {:.4g}, "
                           "{:.4g} of it airborne ({} particles, landed ballistically)",
                           c.true_crater.diameter, c.true_crater.depth, c.true_crater.volume, c.displaced_volume,
                           c.airborne_volume, c.airborne));
  if (c.cavity_found)
    listing.line(fmt::format("  cavity{}: width {:.3f} m, height {:.3f} m, volume {:.4g}, equivalent diameter {:.3f} m",
                             c.vented ? " (vented: open to the surface)" : " (closed: camouflet)", c.cavity_width,
                             c.cavity_height, c.cavity_volume, c.cavity_equivalent_diameter));
  else
    listing.line("  cavity: none (soil at the charge centre)");
  return j;
}

/// summary.json's "culvert" object and the listing's culvert lines (analysis/culvert_monitor.hpp).
nlohmann::json culvert_report(const CulvertResult& c, Listing& listing) {
  auto peak = [](const WallDisplacement::Peak& p) {
    return nlohmann::json{{"peak_m", p.value}, {"time_s", p.time}, {"height_m", p.height}, {"permanent_m", p.final}};
  };
  nlohmann::json damage = nlohmann::json::object();
  for (int k = 0; k < kCulvertMembers; ++k)
    damage[culvert_member_name(static_cast<CulvertMember>(k))] = {
        {"area_m2", c.damage.area[k]}, {"above_half_m2", c.damage.above_half[k]}, {"above_0_9_m2", c.damage.above_09[k]}};
  nlohmann::json j{{"near_wall_displacement", peak(c.displacement)},
                   {"near_wall_deflection", peak(c.deflection)},
                   {"peak_horizontal_stress",
                    {{"value_Pa", c.stress.value}, {"time_s", c.stress.time}, {"where_m", {c.stress.where[0], c.stress.where[1]}}}},
                   {"damaged_area", damage}};
  listing.line("culvert (near side wall: horizontal, towards the opening +; areas m2 of the section):");
  listing.line(fmt::format("  wall displacement: peak {:.4g} mm at t = {:.4g} ms, y = {:.3f} m; permanent {:.4g} mm",
                           1e3 * c.displacement.value, 1e3 * c.displacement.time, c.displacement.height,
                           1e3 * c.displacement.final));
  listing.line(fmt::format("  wall deflection (ends' mean removed): peak {:.4g} mm at t = {:.4g} ms, y = {:.3f} m; "
                           "permanent {:.4g} mm",
                           1e3 * c.deflection.value, 1e3 * c.deflection.time, c.deflection.height, 1e3 * c.deflection.final));
  listing.line(fmt::format("  peak horizontal stress {:.4g} MPa at t = {:.4g} ms, [{:.3f}, {:.3f}] m", c.stress.value / 1e6,
                           1e3 * c.stress.time, c.stress.where[0], c.stress.where[1]));
  for (int k = 0; k < kCulvertMembers; ++k)
    listing.line(fmt::format("  {:<12} area {:.4g}, damage > 0.5: {:.4g}, > 0.9: {:.4g}",
                             culvert_member_name(static_cast<CulvertMember>(k)), c.damage.area[k], c.damage.above_half[k],
                             c.damage.above_09[k]));
  return j;
}

/// summary.json's "ground_shock" object and its listing lines (analysis/ground_shock.hpp). A fit
/// that cannot be made (a gauge that saw no motion) is reported as such, not thrown: the run is over.
nlohmann::json ground_shock_report(const GroundShockSettings& gs, const std::vector<GaugeMeasures>& measures,
                                   Listing& listing) {
  std::vector<GroundShockPoint> pts;
  for (const auto& g : gs.gauges)
    pts.push_back({g.name, g.range, measures[g.measure].speed.value, measures[g.measure].speed.time});
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : pts)
    points.push_back({{"gauge", p.gauge}, {"range_m", p.range}, {"scaled_range_m_per_kg3", p.range / std::cbrt(gs.charge_mass)},
                      {"peak_velocity_m_s", p.peak_velocity}, {"time_s", p.time}});
  nlohmann::json j{{"charge", gs.charge}, {"charge_mass_kg", gs.charge_mass}, {"points", points}};
  listing.line(fmt::format("ground shock from charge {} ({:.4g} kg{}), peak velocity against range:", gs.charge,
                           gs.charge_mass, gs.planar ? " per metre" : ""));
  for (const auto& p : pts)
    listing.line(fmt::format("  {:<16} R = {:.4g} m: {:.4g} m/s at {:.4g} ms", p.gauge, p.range, p.peak_velocity, 1e3 * p.time));
  GroundShockFit f;
  try {
    f = fit_ground_shock(pts, gs.charge_mass, gs.manual_n, gs.planar);
  } catch (const std::invalid_argument& e) {
    j["fit"] = {{"error", e.what()}};
    listing.line(fmt::format("  no fit: {}", e.what()));
    return j;
  }
  j["fit"] = {{"n", f.n}, {"amplitude_m_s_at_1m", f.amplitude}, {"scaled_amplitude_m_s", f.scaled_amplitude},
              {"r2", f.r2}, {"points", f.points}};
  listing.line(fmt::format("  fit v = A R^-n: n = {:.3f}, A = {:.4g} m/s at 1 m ({:.4g} m/s at 1 m/kg^(1/3)), r2 = {:.4f}",
                           f.n, f.amplitude, f.scaled_amplitude, f.r2));
  if (gs.planar) {
    j["tm5_855_1"] = {{"applies", false},
                      {"note", "plane strain: the charge is a line charge (kg/m); TM 5-855-1 is for a point charge"}};
    listing.line("  TM 5-855-1: not compared (plane strain: a line charge, the manual's formula is for a point charge)");
  } else if (f.manual_n > 0.0) {
    j["tm5_855_1"] = {{"applies", true},          {"n", f.manual_n},
                      {"n_difference", f.n - f.manual_n}, {"velocity_f1_m_s", f.manual_velocity},
                      {"apparent_coupling_factor", f.apparent_coupling}};
    listing.line(fmt::format("  TM 5-855-1 with the soil's n = {}: fitted n {:+.3f} from it; the peaks are {:.3g} times "
                             "the manual's at f = 1 (apparent coupling factor)",
                             f.manual_n, f.n - f.manual_n, f.apparent_coupling));
  }
  return j;
}

/// summary.json's "fragments" object and the listing's lines (analysis/fragment_monitor.hpp).
/// Masses: the model's, and the whole body's across the symmetry planes.
nlohmann::json fragments_report(const FragmentsSettings& s, const FragmentsReport& r, Listing& listing) {
  const FragmentResult& f = r.fragments;
  const double whole = std::ldexp(1.0, static_cast<int>(s.find.planes.size()));
  nlohmann::json largest = nlohmann::json::array();
  for (size_t k = 0; k < f.fragments.size() && k < 10; ++k) {
    const Fragment& g = f.fragments[k];
    largest.push_back({{"particles", g.particles}, {"mass_kg", g.mass}, {"whole_mass_kg", g.whole_mass},
                       {"planes_touched", g.planes_touched}, {"copies_in_whole_body", g.copies}});
  }
  nlohmann::json j{{"body", s.body},
                   {"damage_threshold", s.damage},
                   {"link_m", s.find.link},
                   {"min_particles", s.find.min_particles},
                   {"symmetry_planes", s.find.planes.size()},
                   {"broken_mass_fraction", r.broken_fraction},
                   {"mean_damage", r.mean_damage},
                   {"damage_settled_s", r.settled_time},
                   {"damage_still_growing", r.still_growing},
                   {"fragments_whole_body", f.whole_count},
                   {"fragments_model", f.fragments.size()},
                   {"body_mass_kg", f.body_mass},
                   {"intact_mass_kg", f.intact_mass},
                   {"debris_mass_kg", f.debris_mass},
                   {"debris_sets", f.debris_sets},
                   {"largest", largest}};
  // The outer faces of the body (not those on a symmetry plane): damage in their two outer layers.
  nlohmann::json faces = nlohmann::json::array();
  std::string face_text;
  for (const FaceDamage& fd : r.faces) {
    const std::string name = fmt::format("{}{}", "xyz"[fd.axis], fd.side < 0 ? "min" : "max");
    faces.push_back({{"face", name}, {"position_m", fd.position}, {"particles", fd.particles}, {"mass_kg", fd.mass},
                     {"broken_mass_fraction", fd.broken_fraction}, {"mean_damage", fd.mean_damage}});
    face_text += fmt::format("{}{} {:.1f} % / {:.3f}", face_text.empty() ? "" : ", ", name, 100.0 * fd.broken_fraction,
                             fd.mean_damage);
  }
  j["faces"] = faces;
  // The most broken section normal to each axis (one layer of particles, by initial position).
  nlohmann::json sections = nlohmann::json::array();
  std::string section_text;
  for (const SectionDamage& sd : r.sections) {
    const char axis = "xyz"[sd.axis];
    sections.push_back({{"normal", std::string(1, axis)}, {"position_m", sd.position}, {"particles", sd.particles},
                        {"mass_kg", sd.mass}, {"broken_mass_fraction", sd.broken_fraction}});
    section_text += fmt::format("{}{} = {:.4g} m {:.1f} %", section_text.empty() ? "" : ", ", axis, sd.position,
                                100.0 * sd.broken_fraction);
  }
  j["sections"] = sections;
  j["broken_through"] = r.broken_through;
  listing.line(fmt::format("fragments of body \"{}\" (damage >= {:g} is broken; {} symmetry plane(s): whole-body counts "
                           "and masses are the model's mirrored):",
                           s.body, s.damage, s.find.planes.size()));
  listing.line(fmt::format("  broken: {:.1f} % of the mass, mean damage {:.3f}; the broken fraction {} (within 1 % of "
                           "its last value from t = {:.4g} ms)",
                           100.0 * r.broken_fraction, r.mean_damage,
                           r.still_growing ? "was still growing at the end" : "had stopped growing", 1e3 * r.settled_time));
  std::string masses;
  for (size_t k = 0; k < f.fragments.size() && k < 5; ++k)
    masses += fmt::format("{}{:.4g}", k ? ", " : "", f.fragments[k].whole_mass);
  listing.line(fmt::format("  {:g} fragment(s) of {} particles or more in the whole body ({} in the model); largest "
                           "(kg; kg/m planar 2D): {}; debris {:.4g} of {:.4g}",
                           f.whole_count, s.find.min_particles, f.fragments.size(), masses.empty() ? "none" : masses,
                           whole * f.debris_mass, whole * f.body_mass));
  if (!face_text.empty())
    listing.line("  outer faces (their two outer layers of particles, by initial position), broken mass / mean damage: " +
                 face_text);
  if (!section_text.empty())
    listing.line(fmt::format("  most broken section normal to each axis (one layer of particles, by initial position), "
                             "broken mass: {}; broken through (a layer all broken): {}",
                             section_text, r.broken_through ? "yes" : "no"));
  return j;
}

/// damage_history.csv: the [fragments] body's broken mass fraction and mean damage per history
/// row, written whole (temporary file, then renamed) with the summary.
void write_damage_history(const std::string& path, const std::string& body, const DamageHistory& h) {
  std::string text = fmt::format("# damage history of body \"{}\"; units: s, -, -; bastion {}\n", body, BASTION_VERSION);
  text += "time,broken_fraction,mean_damage\n";
  char row[96];
  for (size_t k = 0; k < h.size(); ++k) {
    std::snprintf(row, sizeof row, "%.10e,%.10e,%.10e\n", h.time()[k], h.broken_fraction()[k], h.mean_damage()[k]);
    text += row;
  }
  vtk::write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) throw std::runtime_error(std::strerror(errno));
  });
}

}  // namespace

template <int D>
RunOutput<D>::RunOutput(const std::string& dir, Model<D>& model, Listing& listing, bool resume)
    : dir_(dir), model_(model), listing_(listing), pvd_(dir + "/result.pvd", !resume),
      rigid_(dir, *model.sim, resume), resume_(resume) {
  if (resume) {  // the files exist; visit_state() opens them at the checkpoint's lengths
    for (const auto& g : model_.gauges) {
      gauge_path_.push_back(dir_ + "/gauge_" + g.name() + ".csv");
      gauge_peak_.emplace_back(gauge_quantities().size(), 0.0);
      gauge_peak_time_.emplace_back(gauge_quantities().size(), 0.0);
    }
    if constexpr (D >= 2)
      for (const auto& g : model_.fe_gauges) fe_gauge_path_.push_back(dir_ + "/gauge_" + g.name() + ".csv");
    gauge_measures_.resize(model_.gauges.size() + model_.fe_gauges.size());  // and x0_by_id_: visit_state
    return;
  }
  glstat_ = std::fopen((dir_ + "/glstat.csv").c_str(), "w");
  if (!glstat_) throw OutputError(dir_ + "/glstat.csv", std::strerror(errno), errno);
  io::append_whole(glstat_, dir_ + "/glstat.csv",
                   fmt::format("# global statistics; units: s, J (J/m in planar 2D, J/m2 in 1D, full 3D energy "
                               "axisymmetric); bastion {}\n"
                               "time,dt,cycle,kinetic,internal,hourglass,eroded,contact,external_work,total,"
                               "energy_error,momentum_x,momentum_y,momentum_z,dt_controller\n",
                               BASTION_VERSION));
  std::string units;
  for (const auto& u : gauge_quantity_units()) units += (units.empty() ? "" : " ") + u;
  std::vector<std::string> cols{"time"};
  for (const auto& q : gauge_quantities()) cols.push_back(q);
  cols.push_back("overpressure");  // p - p(t = 0), Pa
  cols.push_back("impulse");       // integral of the positive overpressure, Pa s
  units += " Pa Pa.s";
  if (model_.sim->sph) x0_by_id_ = initial_positions(model_.sim->sph->p);
  for (const auto& g : model_.gauges) {
    const auto& x = g.position();
    std::string pos;
    for (int k = 0; k < D; ++k) pos += fmt::format("{}{:.6g}", k ? ", " : "", x[k]);
    gauge_csv_.emplace_back(dir_ + "/gauge_" + g.name() + ".csv",
                            g.follows() ? fmt::format("gauge {} follows particle {}, initially at [{}] m", g.name(),
                                                      g.particle_id(), pos)
                                        : fmt::format("gauge {} at fixed point [{}] m, SPH-interpolated", g.name(), pos),
                            "s, " + units, cols);
    gauge_peak_.emplace_back(gauge_quantities().size(), 0.0);
    gauge_peak_time_.emplace_back(gauge_quantities().size(), 0.0);
  }
  if constexpr (D >= 2) {
    if (model_.fe)
      matsum_ = std::make_unique<io::CsvWriter>(
          dir_ + "/matsum.csv", "FE part energies and momentum",
          "s, J (J/m planar 2D, whole ring axisymmetric), kg m/s, count", matsum_columns(*model_.fe));
    for (const auto& g : model_.fe_gauges) {
      std::vector<std::string> c{"time"};
      for (const auto& q : g.columns()) c.push_back(q);
      fe_gauge_csv_.emplace_back(dir_ + "/gauge_" + g.name() + ".csv", fmt::format("gauge {} at {}", g.name(), g.where()),
                                 g.units(), c);
    }
  }
  gauge_measures_.resize(model_.gauges.size() + model_.fe_gauges.size());
}

template <int D>
RunOutput<D>::~RunOutput() {
  if (glstat_) std::fclose(glstat_);
}

template <int D>
void RunOutput<D>::write_fields(const std::array<std::string, 2>* pieces) {
  // pieces: a distributed run's frame written a piece per rank, its indexes {FE, particles}
  // written already (io/field_pieces.hpp); result.pvd lists them in the place of the files.
  const auto& sim = *model_.sim;
  const int frame = frames_++;
  last_field_time_ = sim.time;
  if constexpr (D >= 2) {
    if (model_.fe) {
      const std::string file = pieces ? (*pieces)[0] : fmt::format("fe_{:04d}.vtu", frame);
      if (!pieces) write_fe_vtu(dir_ + "/" + file, *model_.fe);
      pvd_.add(sim.time, file, 1);
    }
  }
  write_rigid_bodies(frame);
  if (!sim.sph) return;
  if (pieces) {
    pvd_.add(sim.time, (*pieces)[1], 0);
    return;
  }
  std::vector<std::array<double, 3>> pts;
  std::vector<vtk::DataArray> arrays;
  particle_frame(*sim.sph, 0, sim.sph->p.n_real, x0_by_id_, pts, arrays);
  const std::string file = fmt::format("particles_{:04d}.vtp", frame);
  vtk::write_vtp(dir_ + "/" + file, pts, arrays);
  pvd_.add(sim.time, file, 0);
}

template <int D>
void RunOutput<D>::write_rigid_bodies(int frame) {
  // Each rigid body as its own .vtu (parts 2, 3, ...): its mesh cells at the current node
  // positions, or one vertex per point mass; point arrays velocity and displacement.
  int part = 2;
  for (const auto& b : model_.sim->other_bodies) {
    const auto* rb = dynamic_cast<const RigidBody<D>*>(b.get());
    if (!rb) continue;
    const auto& nd = rb->nodes;
    std::vector<std::array<double, 3>> pts(nd.size(), {0.0, 0.0, 0.0});
    std::vector<double> vel(3 * nd.size(), 0.0), disp(3 * nd.size(), 0.0);
    for (size_t i = 0; i < nd.size(); ++i)
      for (int k = 0; k < D; ++k) {
        pts[i][k] = nd.x[i][k];
        vel[3 * i + k] = nd.v[i][k];
        disp[3 * i + k] = nd.x[i][k] - nd.x0[i][k];
      }
    std::vector<int32_t> conn, offsets;
    std::vector<uint8_t> types;
    for (const auto& blk : rb->mesh().blocks) {
      const int npe = nodes_per_element(blk.type);
      const uint8_t vt = blk.type == ElementType::Truss2  ? vtk::VTK_LINE
                         : blk.type == ElementType::Quad4 ? vtk::VTK_QUAD
                                                          : vtk::VTK_HEXAHEDRON;
      for (size_t e = 0; e < blk.size(); ++e) {
        for (int k = 0; k < npe; ++k) conn.push_back(blk.connectivity[e * npe + k]);
        offsets.push_back(static_cast<int32_t>(conn.size()));
        types.push_back(vt);
      }
    }
    if (types.empty())
      for (size_t i = 0; i < nd.size(); ++i) {
        conn.push_back(static_cast<int32_t>(i));
        offsets.push_back(static_cast<int32_t>(conn.size()));
        types.push_back(vtk::VTK_VERTEX);
      }
    const std::string file = fmt::format("rigid_{}_{:04d}.vtu", rb->name(), frame);
    vtk::write_vtu(dir_ + "/" + file, pts, conn, offsets, types, {{"velocity", 3, vel}, {"displacement", 3, disp}}, {});
    pvd_.add(model_.sim->time, file, part++);
  }
}

template <int D>
void RunOutput<D>::write_history() {
  auto& sim = *model_.sim;
  const EnergyReport e = sim.energy();
  const Vec<D> mom = sim.momentum();
  double m3[3] = {0, 0, 0};
  for (int k = 0; k < D; ++k) m3[k] = mom[k];
  std::string who = sim.limit.what;
  for (auto& ch : who)
    if (ch == ',') ch = ';';
  char row[512];
  std::snprintf(row, sizeof row, "%.10e,%.10e,%ld,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,",
                sim.time, sim.dt, sim.cycle, e.kinetic, e.internal, e.hourglass, e.eroded, e.contact, e.external_work,
                e.total(), sim.energy_error(), m3[0], m3[1], m3[2]);
  io::append_whole(glstat_, dir_ + "/glstat.csv", std::string(row) + "\"" + who + "\"\n");
  rigid_.write_row();
  if constexpr (D >= 2) {
    if (matsum_) matsum_->row(matsum_row(*model_.fe, sim.time));
    for (size_t g = 0; g < model_.fe_gauges.size(); ++g) {
      auto vals = model_.fe_gauges[g].sample(*model_.fe);
      gauge_measures_[model_.gauges.size() + g].add(model_.fe_gauges[g].measure(*model_.fe, sim.time));
      vals.insert(vals.begin(), sim.time);
      fe_gauge_csv_[g].row(vals);
    }
  }
  if constexpr (D == 2)
    if (model_.culvert && model_.fe) model_.culvert->sample(*model_.fe, sim.time);
  if (!sim.sph) return;
  if constexpr (D >= 2)
    if (model_.fragments) model_.fragments->sample(sim.sph->p, sim.time);
  const auto& q = gauge_quantities();
  auto col = [&](const char* name) { return static_cast<size_t>(std::find(q.begin(), q.end(), name) - q.begin()); };
  static const size_t iv = col("vx"), iu = col("ux"), is = col("sxx"), ip = col("pressure");
  for (size_t g = 0; g < model_.gauges.size(); ++g) {
    auto vals = model_.gauges[g].sample(*sim.sph, x0_by_id_);
    for (size_t k = 0; k < vals.size(); ++k)
      if (std::abs(vals[k]) > std::abs(gauge_peak_[g][k])) {
        gauge_peak_[g][k] = vals[k];
        gauge_peak_time_[g][k] = sim.time;
      }
    GaugeSample s;
    s.time = sim.time;
    for (int k = 0; k < 3; ++k) s.velocity[k] = vals[iv + k], s.displacement[k] = vals[iu + k];
    for (int k = 0; k < 6; ++k) s.stress[k] = vals[is + k];
    s.pressure = vals[ip];
    auto& m = gauge_measures_[g];
    m.add(s);
    vals.push_back(m.last_overpressure());
    vals.push_back(m.impulse);
    vals.insert(vals.begin(), sim.time);
    gauge_csv_[g].row(vals);
  }
}

template <int D>
void RunOutput<D>::write_summary(bool normal, const std::string& message, double wall_s) {
  const auto& sim = *model_.sim;
  nlohmann::json j;
  j["bastion_version"] = BASTION_VERSION;
  j["title"] = sim.run.title;
  j["overrides"] = overrides_;
  j["dimension"] = D;
  j["axisymmetric"] = sim.axisymmetric;
  j["termination"] = normal ? "NORMAL" : "ERROR";
  if (!normal) j["error"] = message;
  j["cycles"] = sim.cycle;
  j["end_time_s"] = sim.time;
  j["wall_time_s"] = wall_s;
  // MPI ranks of the run (1 without); the figures below are of the whole model.
  j["ranks"] = Comm::world().size();
  j["particles"] = sim.sph ? sim.sph->p.n_real : 0;
  const EnergyReport e = sim.energy();
  j["energy"] = {{"initial_J", sim.initial_energy()}, {"kinetic_J", e.kinetic},  {"internal_J", e.internal},
                 {"hourglass_J", e.hourglass},         {"eroded_J", e.eroded},    {"contact_J", e.contact},
                 {"external_work_J", e.external_work}, {"total_J", e.total()},    {"relative_error", sim.energy_error()}};
  const Vec<D> mom = sim.momentum();
  j["momentum"] = std::vector<double>(mom.c.begin(), mom.c.end());
  if (wall_s > 0.0 && sim.sph)
    j["particle_steps_per_second"] = static_cast<double>(sim.sph->p.n_real) * sim.cycle / wall_s;
  rigid_.measure_targets(x0_by_id_);  // the penetrations' crater and crushed zone, for both reports below
  nlohmann::json gauges = nlohmann::json::object();
  gauge_measurements(gauges);
  j["gauges"] = gauges;
  if (model_.ground_shock) j["ground_shock"] = ground_shock_report(*model_.ground_shock, gauge_measures_, listing_);
  nlohmann::json est = nlohmann::json::array();  // bastion estimate's lines (analysis/estimates.hpp)
  for (const auto& l : estimates_) {
    nlohmann::json e = {{"subject", l.subject}, {"formula", l.formula}, {"unit", l.unit}, {"note", l.note}};
    e["value"] = std::isnan(l.value) ? nlohmann::json(nullptr) : nlohmann::json(l.value);
    est.push_back(e);
  }
  j["estimates"] = est;
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& b : model_.bodies)
    bodies.push_back({{"name", b.name}, {"material", b.material}, {"particles", b.particles}, {"mass", b.mass}});
  j["bodies"] = bodies;
  nlohmann::json fe_parts = nlohmann::json::array();
  size_t elements = 0;
  for (const auto& p : model_.fe_parts) {
    fe_parts.push_back({{"name", p.name}, {"material", p.material}, {"element", p.element}, {"elements", p.elements},
                        {"nodes", p.nodes}, {"mass", p.mass}});
    elements += p.elements;
  }
  j["fe_parts"] = fe_parts;
  j["rigid_bodies"] = rigid_.summary();
  for (const auto& l : step_report_lines(sim.step_report, "this run")) listing_.line(l);
  j["time_step"] = step_report_json(sim.step_report);
  if (sim.sph && sim.sph->individual_steps()) {  // the share of the SPH sums and material updates done
    const int n = sim.sph->options().individual_steps;
    listing_.line(individual_steps_line(n, sim.sph->evaluations(), sim.sph->particle_steps()));
    j["individual_steps"] = individual_steps_json(n, sim.sph->evaluations(), sim.sph->particle_steps());
  }
  if constexpr (D == 2) {
    if (model_.crater && sim.sph) j["crater"] = crater_report(model_.crater->measure(sim.sph->p), listing_);
    if (model_.culvert && model_.fe) j["culvert"] = culvert_report(model_.culvert->result(*model_.fe), listing_);
  }
  if constexpr (D >= 2)
    if (model_.fragments && sim.sph) {
      const auto& fm = *model_.fragments;
      j["fragments"] = fragments_report(fm.settings(), fm.report(sim.sph->p, x0_by_id_), listing_);
      write_damage_history(dir_ + "/damage_history.csv", fm.settings().body, fm.history());
    }
  j["elements"] = elements;
  if (wall_s > 0.0 && elements > 0) j["element_steps_per_second"] = static_cast<double>(elements) * sim.cycle / wall_s;
  const std::string text = j.dump(2) + "\n";
  vtk::write_file_atomically(dir_ + "/summary.json", [&](std::FILE* f) {
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) throw std::runtime_error(std::strerror(errno));
  });
}

template <int D>
void RunOutput<D>::write_last() {
  // The state the run stopped in: one more history row and, unless fields were written at
  // this very time, one more field output. Output failures are listed, not thrown: the stop's
  // own message comes next.
  try {
    write_history();
    if (model_.sim->time != last_field_time_) write_fields();
  } catch (const std::exception& e) {
    listing_.line(fmt::format("warning: last output not written: {}", e.what()));
  }
}

template <int D>
void RunOutput<D>::gauge_measurements(nlohmann::json& gauges) const {
  static const char* ax[3] = {"x", "y", "z"};
  static const char* sc[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
  // Stress components that can be non-zero: 1D xx; 2D xx, yy, zz (hoop or plane strain), xy; 3D all.
  const int ns = D == 1 ? 1 : (D == 2 ? 4 : 6);
  auto peak = [](const Peak& p, const char* unit) {
    return nlohmann::json{{"value", p.value}, {"time_s", p.time}, {"unit", unit}};
  };
  for (size_t g = 0; g < gauge_measures_.size(); ++g) {
    const bool sph = g < model_.gauges.size();
    const std::string name = sph ? model_.gauges[g].name() : model_.fe_gauges[g - model_.gauges.size()].name();
    nlohmann::json o = nlohmann::json::object();
    if (sph) {  // the per-quantity peaks as before: {"peak": signed largest |value|, "time_s"}
      for (size_t k = 0; k < gauge_quantities().size(); ++k)
        o[gauge_quantities()[k]] = {{"peak", gauge_peak_[g][k]}, {"time_s", gauge_peak_time_[g][k]}};
      o["kind"] = model_.gauges[g].follows() ? "sph_particle" : "sph_fixed";
    } else {
      const auto& fg = model_.fe_gauges[g - model_.gauges.size()];
      using K = typename FeGauge<D>::Kind;
      o["kind"] = fg.kind() == K::Node ? "fe_node" : fg.kind() == K::Element ? "fe_element"
                                         : (fg.follows() ? "fe_point_material" : "fe_point_fixed");
      o["where"] = fg.where();
    }
    const GaugeMeasures& m = gauge_measures_[g];
    o["peak_velocity"] = peak(m.speed, "m/s");
    o["peak_displacement"] = peak(m.displacement, "m");
    for (int k = 0; k < D; ++k) {
      o[fmt::format("peak_velocity_{}", ax[k])] = peak(m.velocity_c[k], "m/s");
      o[fmt::format("peak_displacement_{}", ax[k])] = peak(m.displacement_c[k], "m");
      o[fmt::format("residual_displacement_{}", ax[k])] = {{"value", m.residual_displacement[k]}, {"unit", "m"}};
    }
    o["residual_displacement"] = {{"value", norm(m.residual_displacement)},
                                  {"components", std::vector<double>(m.residual_displacement.c.begin(),
                                                                     m.residual_displacement.c.begin() + D)},
                                  {"time_s", m.last_time}, {"unit", "m"}};
    std::string line = fmt::format("gauge {}: peak velocity {:.4g} m/s at {:.4g} s, peak displacement {:.4g} m at {:.4g} s, "
                                   "residual displacement {:.4g} m", name, m.speed.value, m.speed.time,
                                   m.displacement.value, m.displacement.time, norm(m.residual_displacement));
    if (m.has_stress) {
      for (int k = 0; k < ns; ++k) o[fmt::format("peak_stress_{}", sc[k])] = peak(m.stress[k], "Pa");
      o["peak_pressure"] = peak(m.pressure, "Pa");
      o["peak_overpressure"] = peak(m.overpressure, "Pa");
      o["initial_pressure"] = {{"value", m.pressure0}, {"unit", "Pa"}};
      o["impulse"] = {{"value", m.impulse}, {"unit", "Pa s"}};
      line += fmt::format(", peak stress_xx {:.4g} Pa at {:.4g} s, peak overpressure {:.4g} Pa, impulse {:.4g} Pa s",
                          m.stress[0].value, m.stress[0].time, m.overpressure.value, m.impulse);
    }
    gauges[name] = o;
    listing_.line(line);
  }
  for (const auto& line : rigid_.penetration_lines()) listing_.line(line);
}

template class RunOutput<1>;
template class RunOutput<2>;
template class RunOutput<3>;

}  // namespace bastion
