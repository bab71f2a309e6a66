#pragma once
// A material is an EOS + a strength model + a failure model (AUTODYN's composition). Each part
// is a small class with pure-function-like methods on PointState; Material::update runs them
// in a fixed order. The order and the contract are the one place that defines what a
// "material-point update" is, for SPH particles and FE integration points alike.
#include <memory>
#include <string>
#include <vector>

#include "materials/material_point.hpp"

namespace bastion {

/// Pressure from density and energy (and the point's history, e.g. porosity).
class Eos {
 public:
  virtual ~Eos() = default;
  virtual std::string name() const = 0;
  /// Set st.p (Pa) and return the squared bulk sound speed (m2/s2). May update history
  /// (st.alpha for P-alpha). Must not change rho or e.
  virtual double evaluate(PointState& st) const = 0;
  /// Reference density, kg/m3 (the density of the material at rest, as first placed).
  virtual double reference_density() const = 0;
  /// Specific internal energy at which p = p0 at the reference density (J/kg); 0 by default.
  virtual double energy_for_pressure(double rho, double p0) const;
  /// Set initial history (alpha0, ...). Called once per point.
  virtual void init(PointState& st) const {}
  /// The largest bulk sound speed the EOS reaches once compacted over the one at rest (a dry
  /// sand's compaction EOS: 17); 1 for an EOS whose stiffness at rest bounds the time step.
  virtual double compaction_stiffening() const { return 1.0; }
};

/// Deviatoric stress update: objective (Jaumann) elastic trial, then return to the yield surface.
class Strength {
 public:
  virtual ~Strength() = default;
  virtual std::string name() const = 0;
  /// Advance st.s (and st.eps_p, st.eps_p_rate, st.temperature...) over the step, given st.p.
  virtual void update(PointState& st, const StepInput& in) const = 0;
  /// Current shear modulus (Pa), for the sound speed; 0 for fluids.
  virtual double shear_modulus(const PointState& st) const = 0;
  virtual void init(PointState& st) const {}
  /// Called once by Material's constructor with the material's EOS, for models whose surfaces
  /// depend on the EOS history (the RHT cap closes at the P-alpha crush pressure). No-op default.
  virtual void bind(const Eos& eos) {}
  /// Names of PointState fields this model makes meaningful (for output), e.g. "plastic_strain".
  virtual std::vector<std::string> state_fields() const { return {}; }
};

/// Damage, tension limits and erosion, applied after the strength update.
class Failure {
 public:
  virtual ~Failure() = default;
  virtual std::string name() const = 0;
  virtual void update(PointState& st, const StepInput& in) const = 0;
  virtual std::vector<std::string> state_fields() const { return {}; }
};

class Material {
 public:
  Material(std::string name, std::unique_ptr<Eos> eos, std::unique_ptr<Strength> strength,
           std::unique_ptr<Failure> failure);

  /// The material-point update. Given st.rho and st.e already advanced to the end of the step:
  /// 1 EOS gives p and the bulk sound speed; 2 strength advances the deviator with the
  /// Jaumann rate and returns to the yield surface; 3 failure updates damage/erosion;
  /// 4 the longitudinal sound speed sqrt(c_bulk^2 + 4G/(3 rho)) goes to st.c.
  /// Eroded points keep zero stress.
  void update(PointState& st, const StepInput& in) const;
  /// Pressure and sound speed only (no deviatoric change): initial state and output. The
  /// pressure is the one the point's failure state allows, as update() leaves it: none on an
  /// eroded point, no tension on a point failed in tension (a state carried by [run]
  /// start_from: debris of a penetration at -10 GPa from the bare EOS threw 2.6 MJ of kinetic
  /// energy into the first step of seed001/explosion-case-a).
  void evaluate_eos(PointState& st) const;
  /// Initial history fields; then p and c from the EOS.
  void init(PointState& st) const;

  const std::string& name() const { return name_; }
  double reference_density() const { return eos_->reference_density(); }
  const Eos& eos() const { return *eos_; }
  const Strength* strength() const { return strength_.get(); }
  const Failure* failure() const { return failure_.get(); }
  bool has_strength() const { return strength_ != nullptr; }
  /// Union of the state fields of the parts ("plastic_strain", "damage", "distension", ...).
  std::vector<std::string> state_fields() const;

 private:
  std::string name_;
  std::unique_ptr<Eos> eos_;
  std::unique_ptr<Strength> strength_;  // null: hydrodynamic (no deviatoric stress)
  std::unique_ptr<Failure> failure_;    // null: none
};

}  // namespace bastion
