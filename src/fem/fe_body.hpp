#pragma once
// FeBody: one explicit Lagrangian finite-element body (a set of parts meshed with 4-node quads
// (plane strain or axisymmetric), 8-node hexes and 2-node trusses that share nodes), advanced by
// the same kick-drift-kick leapfrog as SPH (solver/simulation.hpp). Per step:
//   kick/drift       nodes.v += dt/2 a; nodes.x += dt v
//   rates(dt)        velocity gradient L at each element centre from the node velocities in the
//                    current configuration (one-point, uniform-strain B of Flanagan & Belytschko
//                    1981); density from the current volume (m_e / V_e)
//   update_materials the one material-point update Material::update (materials/material.hpp),
//                    one integration point per element, state in PointArrays (as SPH particles)
//   internal_forces  nodes.f = -sum_e V_e sigma_e . b_e  +  hourglass forces (FB 1981 viscous
//                    or stiffness)  +  truss axial forces;  interactions then add external
//                    forces into nodes.f (boundaries, ties, contact)
//   finish_forces    nodes.a = nodes.f / nodes.m (then interactions' constrain() may edit a, v)
// internal_forces() uses the L and the element geometry of the last rates() call (the same x
// and v). The time loop calls advance_points instead: the same three stages with the quads and
// hexes taken one element at a time through all three (fem/fe_element_stages.hpp says why).
// Formulas with their references are in fe_element_stages.hpp, fe_body.cpp and fe_kernels.hpp.
//
// Energy: e advances by the trapezoidal stress power (sigma_n + sigma_n+1)/2 : D dt / rho plus
// the bulk-viscosity work; the hourglass forces' work accumulates per block (EnergyReport::
// hourglass). Erosion: an element whose material sets kEroded (or that reaches a part limit)
// keeps its status for output, carries no stress and no hourglass force from then on, and its
// internal energy is reported under EnergyReport::eroded; a node whose elements are all eroded
// flies on with its mass (its kinetic energy is reported as eroded too). Negative volume or
// length -> NumericalError naming "element N (part P)" and the time. Nodes on the axis (r = 0)
// of an axisymmetric body are held radially (FeNodes::fixed bit 0). Not done: the stored
// stiffness-hourglass forces are not rotated with the element (fine for moderate rotations).
// An axisymmetric truss is a ring of meridional bars (truss_area per metre of circumference,
// "volume" l r_c per radian, force N r_c per radian): no hoop stiffness of its own.
//
// Units and the axisymmetric convention: coordinates m, velocities m/s. Planar 2D is per metre
// of thickness (masses kg/m, forces N/m). Axisymmetric 2D (x = r, y = z) stores everything per
// radian, as FeNodes says: node masses kg/rad (m = sum rho r_c A / n_nodes), forces N/rad,
// element "volumes" m^3/rad (r_c A, r_c the centroid radius); the physical ring volume is
// 2 pi r_c A. A boundary that adds a pressure force on an axisymmetric edge therefore adds
// p * (edge length) * r_mid per radian. energy(), momentum() and part totals are reported for the
// whole body (times 2 pi) so they add up with the SPH system's.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/tensor.hpp"
#include "core/vec.hpp"
#include "fem/fe_nodes.hpp"
#include "geometry/mesh.hpp"
#include "materials/material.hpp"
#include "materials/point_arrays.hpp"
#include "parallel/comm.hpp"
#include "solver/bad_points.hpp"
#include "solver/body.hpp"

namespace bastion {

/// Flanagan & Belytschko (1981) hourglass control of the one-point elements.
struct HourglassOptions {
  enum class Type : uint8_t { Viscous, Stiffness };
  Type type = Type::Viscous;  // viscous: LS-DYNA IHQ=1-like default; stiffness: IHQ=4-like
  double coefficient = 0.1;   // QH (-)
};

/// Artificial bulk viscosity in compression (von Neumann-Richtmyer / Landshoff; LS-DYNA
/// *CONTROL_BULK_VISCOSITY): q = rho l (Q2 l D_kk^2 - Q1 c D_kk) for D_kk < 0, else 0.
struct BulkViscosity {
  double quadratic = 1.5;  // Q2 (-)
  double linear = 0.06;    // Q1 (-)
};

/// One part: a material, element options, and its share of the mesh blocks.
struct FePart {
  std::string name;
  std::shared_ptr<const Material> material;
  HourglassOptions hourglass;
  BulkViscosity bulk_viscosity;
  double truss_area = 0.0;  // m^2, truss (rebar) parts only
  /// Part erosion criteria (0 = off), besides the material's own kEroded status.
  double erode_plastic_strain = 0.0;   // equivalent plastic strain, -
  double erode_volumetric_strain = 0.0;  // |ln(V/V0)| beyond which the element erodes, -
};

/// Elements of one type in one part (structure of arrays; one integration point each).
struct FeBlock {
  ElementType type = ElementType::Quad4;
  int part = 0;                  // index into FeBody::parts
  std::vector<int> conn;         // nodes_per_element(type) node indices per element (VTK order)
  PointArrays pt;                // the material state of each element's integration point
  std::vector<Mat3> L;           // velocity gradient at the centre, 1/s (rates stage)
  std::vector<double> vol0;      // initial volume: m^3 (hex), m^2 (planar quad), m^3/rad (axi quad), m (truss: length; axisymmetric l r_c)
  std::vector<double> vol;       // current volume (same units; truss: current length)
  std::vector<double> mass;      // element mass: kg, kg/m planar, kg/rad axisymmetric
  std::vector<double> length;    // characteristic length for the time step, m (current shape)
  std::vector<double> q;         // bulk viscosity pressure, Pa (added to p in the forces)
  std::vector<double> hg;        // stiffness hourglass: stored generalised forces, hg_stride per element
  std::vector<double> axial;     // truss: axial force, N (output)
  // Scratch, not state: each element's geometry (and hourglass mode rates) from the last
  // staged rates(), which internal_forces() reuses at the same x and v instead of recomputing
  // it (fe_geometry_cache.hpp has the layout). Empty in runs: advance_points keeps each
  // element's geometry local.
  std::vector<double> geom;
  size_t global_offset = 0;      // first global element index of this block
  size_t slot_offset = 0;        // first element-corner force slot of this block (FeBody scratch)
  size_t size() const { return conn.size() / nodes_per_element(type); }
  int nodes_per() const { return nodes_per_element(type); }
};

struct FeOptions {
  bool axisymmetric = false;
  double cfl = 0.9;  // FE time-step scale on L/c (LS-DYNA TSSFAC default 0.9)
};

template <int D>
class FeBody final : public Body<D> {
 public:
  /// Build from a mesh: mesh.part_names[k] must name parts[k] (same order). Node masses are
  /// lumped (each element's mass shared equally by its nodes; trusses add rho A L / 2).
  FeBody(std::string name, const Mesh<D>& mesh, std::vector<FePart> parts, FeOptions opt);

  std::string name() const override { return name_; }
  void kick(double dt) override;
  void drift(double dt) override;
  void prepare(double time) override;
  void rates(double dt) override { rates_stage(dt, false); }
  void update_materials(double dt, double time) override { materials_stage(dt, time, false); }
  void internal_forces(double) override { forces_stage(false); }
  /// The three stages with the quads and hexes in one pass, element by element (rates, material
  /// update, corner forces: fe_element_pass.cpp); the same results to the bit.
  bool advance_points(double dt, double time) override;
  /// Off: advance_points declines, so the time loop calls the three stages (tests compare the two).
  void set_one_pass(bool on) { one_pass_ = on; }
  void finish_forces(double dt) override;
  void stable_dt(StepLimit& limit) const override;
  void part_steps(const StepLimit& own, std::vector<PartStep>& out) const override;
  EnergyReport energy() const override;
  Vec<D> momentum() const override;
  std::string fastest(double& speed) const override;
  void check_state(double time) const override;
  void visit_state(StateVisitor& v) override;  // fe_body_state.cpp
  /// Erodes global element `index` (StepLimit::index of stable_dt): no stress, no force; its
  /// internal energy and the kinetic energy of nodes left without live elements count as eroded.
  bool erode_point(size_t index, double time) override;

  // ---- data (public, structure of arrays; boundaries act on nodes) -----------------------
  FeNodes<D> nodes;
  std::vector<FePart> parts;
  std::vector<FeBlock> blocks;
  std::map<std::string, std::vector<int>> node_sets;                 // from the mesh
  std::map<std::string, std::vector<std::vector<int>>> face_sets;    // from the mesh
  /// Node set `set` of part `part`: "<part>.<set>" if present, else "<set>"; nullptr if neither
  /// (model/build_fe.hpp names the sets so).
  const std::vector<int>* find_node_set(const std::string& part, const std::string& set) const;
  const std::vector<std::vector<int>>* find_face_set(const std::string& part, const std::string& set) const;
  /// Index of the part called `name` in parts, or -1.
  int part_index(const std::string& name) const;

  const FeOptions& options() const { return opt_; }
  bool axisymmetric() const { return opt_.axisymmetric; }
  /// 2 pi for axisymmetric bodies (per-radian storage to whole-body totals), else 1.
  double ring_factor() const;
  size_t element_count() const;
  /// Global element index -> (block, local index).
  std::pair<size_t, size_t> locate(size_t global) const;
  /// "element 12 (part wall)" (1-based global element number, as in the output).
  std::string describe(size_t block, size_t e) const;
  /// "node 7 (part wall) of FE body fe" (1-based node number).
  std::string describe_node(size_t i) const;
  /// Part of each node (the first part whose element uses it), -1 for orphan nodes.
  const std::vector<int>& node_part() const { return node_part_; }
  /// Number of elements using each node that are not eroded; 0 = the node moves freely.
  const std::vector<int>& node_live_elements() const { return node_live_; }
  /// Per-part energies and momentum (matsum.csv), whole-body units as energy().
  struct PartSummary {
    EnergyReport energy;
    Vec<D> momentum{};
    double mass = 0.0;
    size_t eroded = 0;
  };
  std::vector<PartSummary> part_summary() const;
  /// Cauchy stress sigma = s - p I of an element in the global frame, Pa (trusses: their
  /// axial stress sigma_a n n; eroded elements: 0).
  Sym3 element_stress(size_t block, size_t e) const;
  /// Hourglass energy per element block (J, whole-body units).
  double hourglass_energy() const;

  // ---- distributed runs (issue 15; fem/fe_partition.cpp) --------------------------------
  // Every rank holds every node and steps them all (a node update is a few flops); the
  // elements, where the cost is, are split: each block in equal contiguous stretches, one per
  // rank. After the forces every rank has every element's corner forces (allgathered), so each
  // node sums its slots in the one-rank order and the nodes stay the same bits on every rank:
  // boundaries, contacts and gauges then work on nodes as on one rank.
  void set_comm(const Comm& comm);
  bool distributed() const { return comm_ != nullptr && comm_->distributed(); }
  const Comm* comm() const { return comm_; }
  /// This rank's elements of block bi: [own_begin(bi), own_end(bi)) (all of them on one rank).
  size_t own_begin(size_t bi) const { return own_.empty() ? 0 : own_[bi].first; }
  size_t own_end(size_t bi) const { return own_.empty() ? blocks[bi].size() : own_[bi].second; }
  /// While alive, rank `root` holds every element's state (from its owner) and its sums are
  /// local, as one rank's: the writers of io/ and the gauges read it there. Collective.
  class AllElements {
   public:
    explicit AllElements(FeBody& b, int root = 0);
    ~AllElements();
    AllElements(const AllElements&) = delete;
    AllElements& operator=(const AllElements&) = delete;

   private:
    FeBody& b_;
    bool on_ = false;
  };

 private:
  /// A truss's radius for its per-radian units: r_c of its nodes axisymmetric (a ring of
  /// meridional bars, header), 1 otherwise.
  double truss_ring_radius(int n1, int n2) const {
    if constexpr (D == 2)
      if (opt_.axisymmetric) return 0.5 * (nodes.x[n1][0] + nodes.x[n2][0]);
    return 1.0;
  }
  /// Every rank's corner forces and hourglass power of its elements onto every rank.
  void share_element_forces();
  /// Every rank's newly eroded elements (block, index), merged in element order; each rank marks
  /// the others' on its copy. Collective.
  void share_erosions(std::vector<std::pair<size_t, size_t>>& newly);
  /// A stop one rank found (bad elements): every rank throws the message of the rank with the
  /// worst element, so all stop together naming it. `raise` throws this rank's error. Collective.
  void agree_on_bad(const BadPoints& bad, const std::function<void()>& raise) const;
  /// Sums over the elements: exact, so the same bits for any split (local in an AllElements view).
  bool sums_local() const { return !distributed() || all_view_; }
  // The stages (fe_body.cpp, fe_forces.cpp). one_pass: the quads and hexes go through
  // element_pass in rates_stage, and the later stages do only the trusses and what follows the
  // element loops (erosion bookkeeping, checks, the node gather).
  void rates_stage(double dt, bool one_pass);
  void materials_stage(double dt, double time, bool one_pass);
  void forces_stage(bool one_pass);
  /// Block bi's live quads or hexes, one at a time: rates, material update, corner forces; bad
  /// shapes go to `bad` (their update and forces skipped: the step stops), erosions to
  /// eroded_in_pass_[bi].
  void element_pass(size_t bi, double dt, BadPoints& bad);
  void update_truss(FeBlock& b, size_t e, double dt);
  void erode_bookkeeping(const std::vector<std::pair<size_t, size_t>>& newly_eroded);
  [[noreturn]] void bad_element(size_t block, size_t e, double time, const std::string& what) const;
  /// Stop naming the worst element (with its nodes) and listing the five worst; state(block, e)
  /// describes one element's offending values.
  [[noreturn]] void bad_elements(const BadPoints& bad, double time,
                                 const std::function<std::string(size_t, size_t)>& state) const;
  std::string node_positions(size_t block, size_t e) const;
  /// part_summary(), the part masses left at 0 unless `masses` (energy() needs none).
  std::vector<PartSummary> summarize(bool masses) const;

  std::string name_;
  FeOptions opt_;
  std::vector<int> node_part_;
  std::vector<int> node_live_;
  // Gather, not scatter: each element writes its corner forces into its own slots, then each
  // node sums its slots in a fixed order, so results do not depend on the thread count.
  std::vector<Vec<D>> slot_force_;                  // one per element corner, all blocks
  std::vector<uint32_t> node_slot_start_, node_slot_;  // CSR node -> its corner slots
  std::vector<std::vector<double>> hg_power_;       // per block: hourglass power per element, W
  std::vector<double> hg_energy_;                   // per block, accumulated (per-radian units)
  mutable std::vector<double> part_dt_;  // s, each part's smallest step in the last stable_dt
  double last_dt_ = 0.0;
  std::vector<std::vector<uint8_t>> eroded_in_pass_;  // per block: 1 = eroded in this step's update
  bool one_pass_ = true;
  double time_ = 0.0;
  const Comm* comm_ = nullptr;
  std::vector<std::pair<size_t, size_t>> own_;  // per block: this rank's [begin, end)
  bool all_view_ = false;
};

}  // namespace bastion
