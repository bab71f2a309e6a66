// The one-rank Comm of the serial build (parallel/comm.hpp): every collective is the identity.
#include <cstdlib>

#include "parallel/comm.hpp"

namespace bastion {

const Comm& Comm::world() {
  static const Comm c(0, 1);
  return c;
}
bool Comm::init(int*, char***) { return false; }
void Comm::finalize() {}
bool Comm::built_with_mpi() { return false; }
double Comm::min(double x) const { return x; }
double Comm::max(double x) const { return x; }
bool Comm::any(bool b) const { return b; }
uint64_t Comm::sum(uint64_t x) const { return x; }
void Comm::sum(ExactSum&) const {}
void Comm::sum(std::vector<ExactSum>&) const {}
Comm::MinLoc Comm::min_loc(double x) const { return {x, 0}; }
std::vector<std::vector<uint8_t>> Comm::allgather(const std::vector<uint8_t>& mine) const { return {mine}; }
void Comm::alltoall(const std::vector<std::vector<uint8_t>>& send, std::vector<std::vector<uint8_t>>& recv) const {
  recv = send;
}
void Comm::broadcast(std::vector<uint8_t>&, int) const {}
void Comm::abort(int code) const { std::exit(code); }

}  // namespace bastion
