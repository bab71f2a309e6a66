#include "boundary/transmitting.hpp"

#include <cmath>
#include <map>

#include "boundary/gravity.hpp"
#include "solver/simulation.hpp"

namespace bastion {

template <int D>
TransmittingBoundary<D>::TransmittingBoundary(std::string name, FeNodes<D>& nodes, std::vector<std::vector<int>> faces,
                                              TransmittingOptions opt)
    : name_(std::move(name)), n_(&nodes), faces_(std::move(faces)), opt_(opt) {
  idx_ = index_faces(faces_);
  work_.reset(idx_.nodes);
  f_.assign(idx_.nodes.size(), Vec<D>{});
  f_ref_.assign(idx_.nodes.size(), Vec<D>{});
}

template <int D>
void TransmittingBoundary<D>::setup(Simulation<D>& sim) {
  // Simulation::initialize computes the bodies' internal forces before the interactions'
  // set-up: f holds the initial internal force of each face node here. Under gravity the face
  // also holds up its nodes' weight (a geostatic start stays at rest).
  // A node on several transmitting faces (a corner of the model) is held once: each boundary
  // takes its share.
  Vec<D> g{};
  std::map<int, int> holders;
  for (const auto& i : sim.interactions) {
    if (const auto* grav = dynamic_cast<const Gravity<D>*>(i.get())) g += grav->acceleration();
    if (const auto* tb = dynamic_cast<const TransmittingBoundary<D>*>(i.get()); tb && tb->n_ == n_ && tb->opt_.initial_reference)
      for (int n : tb->idx_.nodes) holders[n]++;
  }
  for (size_t k = 0; k < idx_.nodes.size(); ++k) {
    const int n = idx_.nodes[k];
    const double share = 1.0 / std::max(1, holders[n]);
    f_ref_[k] = opt_.initial_reference ? -share * (n_->f[n] + n_->m[n] * g) : Vec<D>{};
  }
}

template <int D>
void TransmittingBoundary<D>::forces(Simulation<D>&, double) {
  // The reference traction: an ordinary external force, applied with the others.
  face_shares<D>(n_->x, faces_, idx_, opt_.axisymmetric, s_);
  for (size_t k = 0; k < idx_.nodes.size(); ++k) {
    f_[k] = opt_.initial_reference ? f_ref_[k] : s_[k] * (-opt_.reference_pressure);
    n_->f[idx_.nodes[k]] += f_[k];
  }
}

template <int D>
void TransmittingBoundary<D>::constrain(Simulation<D>& sim, double) {
  // Implicit dashpot: v_end = v + h (a + F / m) with F = -c_n (v_end.n - u_ref) n - c_t v_end_t.
  const double zp = opt_.density * opt_.p_wave_speed, zs = opt_.density * opt_.s_wave_speed;
  const double h = 0.5 * sim.dt;
  std::vector<Vec<D>> total(idx_.nodes.size());
  for (size_t k = 0; k < idx_.nodes.size(); ++k) {
    const int i = idx_.nodes[k];
    const double area = norm(s_[k]);
    const double m = n_->m[i];
    Vec<D> fd{};
    if (area > 0.0 && m > 0.0) {
      const Vec<D> nrm = s_[k] * (1.0 / area);
      const Vec<D> vp = n_->v[i] + n_->a[i] * h;  // end-of-step velocity without the dashpot
      const double cn = zp * area, ct = zs * area;
      const double un_p = dot(vp, nrm);
      const Vec<D> ut_p = vp - nrm * un_p;
      const double un = (un_p + h * cn / m * opt_.reference_velocity) / (1.0 + h * cn / m);
      const Vec<D> ut = ut_p * (1.0 / (1.0 + h * ct / m));
      fd = nrm * (-cn * (un - opt_.reference_velocity)) - ut * ct;
      for (int c = 0; c < D; ++c)
        if (n_->fixed[i] & (1u << c)) fd[c] = 0.0;  // a held component stays held
      n_->a[i] += fd * (1.0 / m);
    }
    total[k] = f_[k] + fd;
  }
  work_.record(total, *n_);
}

template <int D>
void TransmittingBoundary<D>::end_step(Simulation<D>&, double dt) {
  work_.end_step(*n_, dt);
}

template <int D>
EnergyReport TransmittingBoundary<D>::energy() const {
  EnergyReport e;
  e.external_work = opt_.ring * work_.work();
  return e;
}

template class TransmittingBoundary<2>;
template class TransmittingBoundary<3>;

}  // namespace bastion
