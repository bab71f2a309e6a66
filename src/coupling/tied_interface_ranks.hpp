#pragma once
// Every rank's particles on every rank, in the global order (as one rank's store holds them):
// what a set-up that runs once (a tie's bindings, its initial residual) reads in a distributed
// run. Collective; memory as one rank's whole model, for the moment it lives.
#include "sph/sph_system.hpp"

namespace bastion {

template <int D>
Particles<D> gather_everywhere(const SphSystem<D>& sph) {
  Particles<D> mine, other;
  for (int r = 0; r < sph.comm()->size(); ++r) sph.gather(r == sph.comm()->rank() ? mine : other, r);
  return mine;
}

}  // namespace bastion
