#include "materials/material.hpp"

#include <algorithm>
#include <cmath>

namespace bastion {

double Eos::energy_for_pressure(double rho, double p0) const { return 0.0; }

Material::Material(std::string name, std::unique_ptr<Eos> eos, std::unique_ptr<Strength> strength,
                   std::unique_ptr<Failure> failure)
    : name_(std::move(name)), eos_(std::move(eos)), strength_(std::move(strength)), failure_(std::move(failure)) {
  if (strength_) strength_->bind(*eos_);
}

void Material::evaluate_eos(PointState& st) const {
  const double c2 = eos_->evaluate(st);
  if (st.status & kEroded) st.p = 0.0;
  else if ((st.status & kFailedTension) && st.p < 0.0) st.p = 0.0;
  const double g = strength_ ? strength_->shear_modulus(st) : 0.0;
  st.c = std::sqrt(std::max(c2, 0.0) + 4.0 * g / (3.0 * st.rho));
}

void Material::init(PointState& st) const {
  eos_->init(st);
  if (strength_) strength_->init(st);
  evaluate_eos(st);
}

void Material::update(PointState& st, const StepInput& in) const {
  if (st.status & kEroded) {
    st.s = Sym3{};
    st.p = 0.0;
    return;
  }
  const double c2 = eos_->evaluate(st);
  if (strength_) strength_->update(st, in);
  if (failure_) failure_->update(st, in);
  if (st.status & kEroded) {
    st.s = Sym3{};
    st.p = 0.0;
  }
  const double g = strength_ ? strength_->shear_modulus(st) : 0.0;
  st.c = std::sqrt(std::max(c2, 0.0) + 4.0 * g / (3.0 * st.rho));
}

std::vector<std::string> Material::state_fields() const {
  std::vector<std::string> f;
  auto add = [&f](const std::vector<std::string>& more) {
    for (const auto& s : more)
      if (std::find(f.begin(), f.end(), s) == f.end()) f.push_back(s);
  };
  if (strength_) add(strength_->state_fields());
  if (failure_) add(failure_->state_fields());
  return f;
}

}  // namespace bastion
