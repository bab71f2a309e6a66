#pragma once
// What a checkpoint of a `bastion run` holds besides the output folder's counters: the
// simulation (bodies, interactions, energy reference), the SPH gauges and the time loop's
// schedule (next field, history and checkpoint times), in this order (io/checkpoint.hpp).
#include <fmt/format.h>

#include <exception>
#include <string>

#include "core/error.hpp"
#include "parallel/comm.hpp"
#include "model/build.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

struct LoopState {
  double next_field = 0.0;       // s
  double next_hist = 0.0;        // s
  double next_checkpoint = 0.0;  // s
  bool warned = false;           // the energy warning was given
};

inline LoopState initial_loop(const RunControls& r) {
  LoopState l;
  l.next_field = r.output_interval > 0 ? r.output_interval : r.end_time;
  l.next_hist = r.history_interval;
  l.next_checkpoint = r.checkpoint_interval > 0 ? r.checkpoint_interval : r.end_time;
  return l;
}

template <int D>
void visit_model_state(StateVisitor& v, Model<D>& m, LoopState& loop) {
  m.sim->visit_state(v);
  for (auto& g : m.gauges) g.visit_state(v);
  v.section("loop");
  v.value("next_field", loop.next_field);
  v.value("next_hist", loop.next_hist);
  v.value("next_checkpoint", loop.next_checkpoint);
  v.value("warned", loop.warned);
  // The rank count that wrote it: each rank's file holds its own share of the SPH particles and
  // the FE elements (its copies of the others' elements are stale), so a restart takes as many.
  const Comm& comm = Comm::world();
  const uint32_t ranks_now = static_cast<uint32_t>(comm.size()), rank_now = static_cast<uint32_t>(comm.rank());
  uint32_t ranks = ranks_now, rank = rank_now;
  v.value("ranks", ranks);
  v.value("rank", rank);
  if (v.loading() && (ranks != ranks_now || rank != rank_now))
    throw std::runtime_error(fmt::format("written by rank {} of a run on {} MPI rank(s), read by rank {} of {}: a restart "
                                         "takes the rank count of the run that wrote it ({})",
                                         rank, ranks, rank_now, ranks_now,
                                         ranks > 1 ? fmt::format("mpirun -np {}", ranks) : "no mpirun"));
}

/// A restart's load: the records in order into the model that wrote them. A state the loaders
/// reject (a count or index that does not fit the model) becomes an InputError naming the
/// checkpoint, like every other refusal (exit 2, nothing written).
template <int D>
void restore_model_state(StateVisitor& v, Model<D>& m, LoopState& loop, const std::string& path) {
  try {
    visit_model_state(v, m, loop);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(SourceLoc{path}, "", std::string("checkpoint refused: ") + e.what());
  }
}

}  // namespace bastion
