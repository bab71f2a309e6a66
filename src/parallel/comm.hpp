#pragma once
// Comm: the few collective operations a distributed run needs (issue 15), behind one small
// interface so that physics code never includes <mpi.h>. Built with -DBASTION_MPI=ON it wraps
// MPI_COMM_WORLD (parallel/comm_mpi.cpp); without it (the default) it is one rank and every
// operation is the identity (parallel/comm_serial.cpp), so the serial build needs no MPI.
//
// Every operation is collective: all ranks call it in the same order. Reductions whose result
// feeds the physics are exact (min, max, or, ExactSum), so the result does not depend on the
// number of ranks.
#include <cstdint>
#include <vector>

#include "core/exact_sum.hpp"

namespace bastion {

class Comm {
 public:
  /// The run's communicator (MPI_COMM_WORLD, or the one-rank stand-in).
  static const Comm& world();
  /// MPI_Init / MPI_Finalize around main (no-ops in the serial build). True when this build has
  /// MPI; `bastion run` under mpirun in a serial build sees one rank each.
  static bool init(int* argc, char*** argv);
  static void finalize();
  static bool built_with_mpi();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  double min(double x) const;
  double max(double x) const;
  bool any(bool b) const;
  uint64_t sum(uint64_t x) const;
  /// The exact sums of all ranks merged in place (exact: the order does not matter).
  void sum(ExactSum& s) const;
  /// The same for several sums at once (one message).
  void sum(std::vector<ExactSum>& s) const;
  /// Smallest value over the ranks and the lowest rank that holds it.
  struct MinLoc {
    double value;
    int rank;
  };
  MinLoc min_loc(double x) const;
  /// Every rank's bytes, indexed by rank.
  std::vector<std::vector<uint8_t>> allgather(const std::vector<uint8_t>& mine) const;
  /// send[q]: the bytes for rank q; returns recv[q]: the bytes from rank q.
  std::vector<std::vector<uint8_t>> alltoall(const std::vector<std::vector<uint8_t>>& send) const {
    std::vector<std::vector<uint8_t>> recv;
    alltoall(send, recv);
    return recv;
  }
  /// The same into recv, whose buffers keep their capacity from call to call (a halo refresh
  /// every step would otherwise fault in fresh pages each time).
  void alltoall(const std::vector<std::vector<uint8_t>>& send, std::vector<std::vector<uint8_t>>& recv) const;
  /// The root's bytes on every rank.
  void broadcast(std::vector<uint8_t>& bytes, int root) const;
  /// Stops every rank (a rank that cannot go on while the others wait in a collective).
  [[noreturn]] void abort(int code) const;

 private:
  Comm(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0, size_ = 1;
};

}  // namespace bastion
