#pragma once
// ExactSum: the exact sum of any number of doubles, independent of the order they are added
// in. The solver's global sums (energy, momentum, mean smoothing length) go through it so that
// one thread, several threads and several MPI ranks, each adding its own part in its own
// order, get the same bits (issue 15's determinism). A plain double sum depends on the order.
//
// Representation: a fixed-point integer of kLimbs limbs of 32 bits each, held in int64 so that
// up to 2^30 additions need no carry (every double is an integer times 2^-1127 .. 2^1024 and
// lands in at most three limbs). value() rounds the exact sum to a double within about one ulp;
// it is a function of the exact value alone, so equal sums give equal bits. Infinities and NaN
// are kept aside (any NaN, or +inf with -inf, gives NaN), as an ordinary sum would give them.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace bastion {

class ExactSum {
 public:
  static constexpr int kLimbs = 68;   // 2176 bits: 2^-1127 (bias) to past 2^1024 with headroom
  static constexpr int kBias = 1127;  // bit 0 of limb 0 weighs 2^-kBias

  void add(double x) {
    // The exponent and the 53-bit significand straight from the bits (frexp/ldexp were a
    // quarter of an FE energy pass): x = (-1)^s m 2^(E - 1075), m = 1.f 2^52 for normal x
    // (E >= 1), m = f for subnormal x (as if E = 1).
    const uint64_t bits = std::bit_cast<uint64_t>(x);
    const int ex = static_cast<int>((bits >> 52) & 0x7ff);
    uint64_t m = bits & ((uint64_t{1} << 52) - 1);
    if (ex == 0x7ff) {
      special_ |= m != 0 ? kNaN : ((bits >> 63) ? kNegInf : kPosInf);
      return;
    }
    if (ex == 0 && m == 0) return;  // +-0
    if (ex != 0) m |= uint64_t{1} << 52;
    const int pos = (ex != 0 ? ex : 1) - 1075 + kBias;  // weight of m's bit 0: 53 .. 2098
    const unsigned __int128 mag = static_cast<unsigned __int128>(m) << (pos % 32);
    const int k = pos / 32;
    const int64_t sign = (bits >> 63) ? -1 : 1;
    limb[k] += sign * static_cast<int64_t>(static_cast<uint64_t>(mag) & 0xffffffffu);
    limb[k + 1] += sign * static_cast<int64_t>(static_cast<uint64_t>(mag >> 32) & 0xffffffffu);
    limb[k + 2] += sign * static_cast<int64_t>(static_cast<uint64_t>(mag >> 64));
    if (++pending_ >= (1 << 30)) normalize();
  }
  ExactSum& operator+=(const ExactSum& o) {
    ExactSum b = o;
    b.normalize();
    normalize();
    for (int k = 0; k < kLimbs; ++k) limb[k] += b.limb[k];
    special_ |= o.special_;
    pending_ = 1;
    return *this;
  }
  /// The sum rounded to a double (a deterministic function of the exact sum).
  double value() const {
    if (special_ & kNaN || (special_ & kPosInf && special_ & kNegInf)) return std::nan("");
    if (special_ & kPosInf) return INFINITY;
    if (special_ & kNegInf) return -INFINITY;
    ExactSum c = *this;
    c.normalize();
    double sign = 1.0;
    if (c.limb[kLimbs - 1] < 0) {  // negative: take the magnitude
      sign = -1.0;
      for (auto& l : c.limb) l = -l;
      c.normalize();
    }
    int t = kLimbs - 1;
    while (t >= 0 && c.limb[t] == 0) --t;
    if (t < 0) return 0.0;
    // The top three limbs (at least 65 significant bits) carry the double; the bits below can
    // only matter at an exact rounding tie, which is settled the same way for equal sums.
    double v = 0.0;
    for (int k = t; k >= 0 && k >= t - 2; --k) v += std::ldexp(static_cast<double>(c.limb[k]), 32 * (k - t));
    return sign * std::ldexp(v, 32 * t - kBias);
  }
  /// Carry every limb into [0, 2^32) but the top one (which keeps the sign): the unique form
  /// of the exact value, ready to be summed limb by limb (MPI_SUM on int64 is exact).
  void normalize() {
    for (int k = 0; k + 1 < kLimbs; ++k) {
      const int64_t carry = limb[k] >> 32;  // floor division by 2^32
      limb[k] -= carry * (int64_t{1} << 32);
      limb[k + 1] += carry;
    }
    pending_ = 0;
  }

  std::array<int64_t, kLimbs> limb{};
  static constexpr uint8_t kNaN = 1, kPosInf = 2, kNegInf = 4;
  uint8_t special_ = 0;  // NaN / +inf / -inf seen (bit-or merges them)

 private:
  int pending_ = 0;  // additions since the last normalize()
};

}  // namespace bastion
