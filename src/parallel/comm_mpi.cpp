// Comm over MPI_COMM_WORLD (parallel/comm.hpp); compiled with -DBASTION_MPI=ON only.
#include <mpi.h>

#include <cstring>
#include <stdexcept>

#include "parallel/comm.hpp"

namespace bastion {

namespace {
int world_rank() {
  int r = 0, up = 0;
  MPI_Initialized(&up);
  if (up) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int world_size() {
  int s = 1, up = 0;
  MPI_Initialized(&up);
  if (up) MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}
}  // namespace

const Comm& Comm::world() {
  static const Comm c(world_rank(), world_size());  // after init(): main calls it first
  return c;
}
bool Comm::init(int* argc, char*** argv) {
  int up = 0;
  MPI_Initialized(&up);
  if (!up) check(MPI_Init(argc, argv), "MPI_Init");
  (void)world();
  return true;
}
void Comm::finalize() {
  int up = 0, down = 0;
  MPI_Initialized(&up);
  MPI_Finalized(&down);
  if (up && !down) MPI_Finalize();
}
bool Comm::built_with_mpi() { return true; }

double Comm::min(double x) const {
  double r = x;
  if (size_ > 1) check(MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "min");
  return r;
}
double Comm::max(double x) const {
  double r = x;
  if (size_ > 1) check(MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "max");
  return r;
}
bool Comm::any(bool b) const {
  int v = b ? 1 : 0, r = v;
  if (size_ > 1) check(MPI_Allreduce(&v, &r, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "any");
  return r != 0;
}
uint64_t Comm::sum(uint64_t x) const {
  uint64_t r = x;
  if (size_ > 1) check(MPI_Allreduce(&x, &r, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "sum");
  return r;
}
void Comm::sum(ExactSum& s) const {
  if (size_ < 2) return;
  s.normalize();  // every limb in [0, 2^32) but the top: int64 sums over ranks cannot overflow
  std::array<int64_t, ExactSum::kLimbs> out{};
  check(MPI_Allreduce(s.limb.data(), out.data(), ExactSum::kLimbs, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), "exact sum");
  s.limb = out;
  uint8_t sp = s.special_, spo = 0;
  check(MPI_Allreduce(&sp, &spo, 1, MPI_UINT8_T, MPI_BOR, MPI_COMM_WORLD), "exact sum flags");
  s.special_ = spo;
}
void Comm::sum(std::vector<ExactSum>& s) const {
  if (size_ < 2 || s.empty()) return;
  const size_t n = s.size(), L = ExactSum::kLimbs;
  std::vector<int64_t> in(n * L), out(n * L);
  std::vector<uint8_t> sp(n), spo(n);
  for (size_t k = 0; k < n; ++k) {
    s[k].normalize();
    std::memcpy(in.data() + k * L, s[k].limb.data(), L * sizeof(int64_t));
    sp[k] = s[k].special_;
  }
  check(MPI_Allreduce(in.data(), out.data(), static_cast<int>(n * L), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), "exact sums");
  check(MPI_Allreduce(sp.data(), spo.data(), static_cast<int>(n), MPI_UINT8_T, MPI_BOR, MPI_COMM_WORLD), "exact sum flags");
  for (size_t k = 0; k < n; ++k) {
    std::memcpy(s[k].limb.data(), out.data() + k * L, L * sizeof(int64_t));
    s[k].special_ = spo[k];
  }
}
Comm::MinLoc Comm::min_loc(double x) const {
  struct {
    double v;
    int r;
  } in{x, rank_}, out{x, rank_};
  if (size_ > 1) check(MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, MPI_COMM_WORLD), "min_loc");
  return {out.v, out.r};
}
std::vector<std::vector<uint8_t>> Comm::allgather(const std::vector<uint8_t>& mine) const {
  if (size_ < 2) return {mine};
  std::vector<std::vector<uint8_t>> send(size_, mine);
  std::vector<std::vector<uint8_t>> recv;
  alltoall(send, recv);
  return recv;
}
void Comm::alltoall(const std::vector<std::vector<uint8_t>>& send, std::vector<std::vector<uint8_t>>& recv) const {
  if (size_ < 2) {
    recv = send;
    return;
  }
  // Counts first (as 64-bit: a halo of many particles can pass 2^31 bytes in all), then the
  // bytes by point-to-point messages, chunked below 2^31 bytes each.
  std::vector<uint64_t> scount(size_), rcount(size_);
  for (int q = 0; q < size_; ++q) scount[q] = send[q].size();
  check(MPI_Alltoall(scount.data(), 1, MPI_UINT64_T, rcount.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD), "alltoall counts");
  recv.resize(size_);
  std::vector<MPI_Request> req;
  constexpr uint64_t kChunk = uint64_t{1} << 30;
  for (int q = 0; q < size_; ++q) {
    recv[q].resize(rcount[q]);
    for (uint64_t off = 0; off < rcount[q]; off += kChunk) {
      req.emplace_back();
      check(MPI_Irecv(recv[q].data() + off, static_cast<int>(std::min(kChunk, rcount[q] - off)), MPI_BYTE, q, 7,
                      MPI_COMM_WORLD, &req.back()), "irecv");
    }
  }
  for (int q = 0; q < size_; ++q)
    for (uint64_t off = 0; off < scount[q]; off += kChunk) {
      req.emplace_back();
      check(MPI_Isend(send[q].data() + off, static_cast<int>(std::min(kChunk, scount[q] - off)), MPI_BYTE, q, 7,
                      MPI_COMM_WORLD, &req.back()), "isend");
    }
  check(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE), "waitall");
}
void Comm::broadcast(std::vector<uint8_t>& bytes, int root) const {
  if (size_ < 2) return;
  uint64_t n = bytes.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, root, MPI_COMM_WORLD), "bcast size");
  bytes.resize(n);
  constexpr uint64_t kChunk = uint64_t{1} << 30;
  for (uint64_t off = 0; off < n; off += kChunk)
    check(MPI_Bcast(bytes.data() + off, static_cast<int>(std::min(kChunk, n - off)), MPI_BYTE, root, MPI_COMM_WORLD),
          "bcast");
}
void Comm::abort(int code) const { MPI_Abort(MPI_COMM_WORLD, code); std::abort(); }

}  // namespace bastion
