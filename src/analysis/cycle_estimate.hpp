#pragma once
// How many cycles a run will take, from a short probe of its first steps. The stable step of a
// blast grows as the hot gas expands (sedov-2d: 6e-5 s at t = 0, 6e-4 s at the end: end_time /
// dt0 was 10x too many cycles) and shrinks in an impact: dt0 alone misleads. The probe's
// (time, dt) samples give dt ~ t^p over its second half (a blast wave's self-similar phase has
// p = nu/(nu+2) <= 0.6: dt ~ h/U, U ~ t^(-nu/(nu+2))); the rest of the run is integrated with
// that law, p clamped to [0, 0.75]: a falling dt (an impact, a detonation running into the
// charge) is held at the probe's last value, since it levels off as the compression does
// (ogive-impact: dt falls 40 % in the first 5 % of the run, then recovers; extrapolated, that
// fall gave twice the cycles), and a noisy probe cannot make the estimate diverge.
#include <limits>
#include <vector>

namespace bastion {

struct CycleEstimate {
  double cycles = 0.0;  // probe cycles + the extrapolated rest
  double exponent = 0.0;  // p of dt ~ t^p fitted (0: dt held at the probe's last value)
  bool fitted = false;    // false: too few samples or too short a time range to fit p
  bool held_min = false;  // an interaction set dt: the rest at the probe's late mean dt
  bool capped = false;    // the extrapolated growth reached dt_ceiling and was held there
};

/// samples: (time after the step, the next dt) of each probe cycle, in order; end_time: the
/// run's. With no samples: end_time / dt0 is the caller's business. interaction_limited: an
/// interaction (contact) set dt in the probe: its dt follows the approach and the burial of a
/// projectile, not a law in t, so no growth is extrapolated and the rest of the run is taken
/// at the mean dt of the probe's second half (seed001/dam-head at 0.3 m: the contact's dt
/// rose 4x in the probe as the projectile approached, and fell 4x after it: the fitted growth
/// gave a fifth of the cycles).
/// dt_ceiling (s): a step the run's dt cannot grow past, the solids' own stable step (FE
/// elements and particles with strength do not speed up as a blast's gas expands): the growth
/// is held there (seed000/culvert at
/// 100 mm: the probe saw dt ~ t^0.75 as the products expanded; extrapolated to 40 ms that gave a
/// tenth of the cycles, while the compacted sand and the concrete held dt at 3.6e-6 s).
CycleEstimate extrapolate_cycles(const std::vector<double>& times, const std::vector<double>& dts, double end_time,
                                 bool interaction_limited = false,
                                 double dt_ceiling = std::numeric_limits<double>::infinity());

}  // namespace bastion
