#pragma once
// Work done by nodal forces that an interaction applies, accumulated so that it matches the
// kinetic energy those forces put in under the kick-drift-kick leapfrog exactly:
//   v_{n+1/2} = v_n + dt/2 a_n,  v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}
//   => the share of a force F in 1/2 m (v_{n+1}^2 - v_n^2) is
//      dW = dt/4 [F_n . (v_n + v_{n+1/2}) + F_{n+1} . (v_{n+1/2} + v_{n+1})].
// record() is called once per step where the force is applied (forces() or constrain(), with
// the node velocities then, v_{n+1/2}), end_step() after the closing kick (velocities v_{n+1}).
// The first record() (Simulation::initialize) only stores F_0 and v_0.
#include <vector>

#include "core/vec.hpp"
#include "fem/fe_nodes.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

template <int D>
class NodalWork {
 public:
  /// `nodes`: the node indices (unique) the forces act on, in the order of the F arrays.
  void reset(std::vector<int> nodes) {
    idx_ = std::move(nodes);
    f_prev_.assign(idx_.size(), Vec<D>{});
    f_cur_.assign(idx_.size(), Vec<D>{});
    v_prev_.assign(idx_.size(), Vec<D>{});
    v_half_.assign(idx_.size(), Vec<D>{});
    primed_ = false;
    stepped_ = false;
  }
  const std::vector<int>& nodes() const { return idx_; }
  /// Forces applied now (one per node of nodes()), and the velocities they act against.
  void record(const std::vector<Vec<D>>& f, const FeNodes<D>& n) {
    if (!primed_) {
      for (size_t k = 0; k < idx_.size(); ++k) {
        f_prev_[k] = f[k];
        v_prev_[k] = n.v[idx_[k]];
      }
      primed_ = true;
      return;
    }
    for (size_t k = 0; k < idx_.size(); ++k) {
      f_cur_[k] = f[k];
      v_half_[k] = n.v[idx_[k]];
    }
    stepped_ = true;
  }
  /// Replace the velocity that v_{n+1/2} will be taken as (a constraint that sets v).
  void set_half_velocity(size_t k, const Vec<D>& v) { v_half_[k] = v; }
  void end_step(const FeNodes<D>& n, double dt) {
    if (!stepped_) return;
    double w = 0.0;
    for (size_t k = 0; k < idx_.size(); ++k) {
      const Vec<D>& v_end = n.v[idx_[k]];
      w += dot(f_prev_[k], v_prev_[k] + v_half_[k]) + dot(f_cur_[k], v_half_[k] + v_end);
      f_prev_[k] = f_cur_[k];
      v_prev_[k] = v_end;
    }
    work_ += 0.25 * dt * w;
    stepped_ = false;
  }
  void visit_state(StateVisitor& v) {
    v.array("work.f_prev", f_prev_); v.array("work.f_cur", f_cur_); v.array("work.v_prev", v_prev_);
    v.array("work.v_half", v_half_); v.value("work.work", work_); v.value("work.primed", primed_);
    v.value("work.stepped", stepped_);
  }
  double work() const { return work_; }  // J in the nodes' units (per metre planar, per radian axisymmetric)

 private:
  std::vector<int> idx_;
  std::vector<Vec<D>> f_prev_, f_cur_, v_prev_, v_half_;
  double work_ = 0.0;
  bool primed_ = false, stepped_ = false;
};

}  // namespace bastion
