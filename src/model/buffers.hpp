#pragma once
// [[buffers]]: the easy path where SPH soil ends. The anchors' practice (seed 000 section 2.6,
// Fig. 2): SPH only where the soil is torn apart, an FE layer of the same soil around it, tied
// to the particles, ending in transmitting (non-reflecting) faces. One table says so; it is
// expanded into ordinary [[parts]], [[ties]] and [[boundaries]] tables before the model is
// built, so each piece is built, checked and reported (`bastion check`) as if written out, and
// every error still names the [[buffers]] table.
//
//   [[buffers]]
//   sph_body = "soil"              a [[bodies]] name whose shape is a box
//   sides = ["xmax", "ymin"]       faces of the box the buffer covers ("xmin" ... "zmax"); the
//                                  other faces stay free surface, symmetry planes or the axis
//   thickness = 2.0                m, of the layer beyond each listed face
//   element_size = 0.05            m, next to the SPH body [the body's spacing]
//   growth = 1.1                   element size ratio going outward [1: uniform]
//   max_element_size = 0.5         m [no limit]
//   transmitting = true            the outer faces absorb [true]; false leaves them free
//   name = "soil_buffer"           the FE part [<sph_body>_buffer]
//   hourglass = {...}, bulk_viscosity = {...}   passed on to the part ([[parts]] keys)
// Generated, all named after the part:
//   * [[parts]] name: the body's material, a block mesh over the box grown by `thickness` on
//     the listed sides with the box itself as the hole (geometry/structured_mesh.hpp), element
//     size element_size across the box's extent and growing by `growth` beyond it; the body's
//     `geostatic` table if it has one (boundary/gravity.hpp);
//   * [[ties]] sph_body - name on the hole faces (coupling/tied_interface.hpp);
//   * a transmitting [[boundaries]] on the outer face of each listed side;
//   * an FE symmetry [[boundaries]] on each unlisted block face that lies on an SPH symmetry
//     plane of the scenario (the FE layer is mirrored like the particles).
#include "core/params.hpp"

namespace bastion {

/// A copy of root with every [[buffers]] table expanded (root itself if there are none).
/// dimension: the scenario's. Errors are InputErrors naming the buffer table and key.
Params expand_buffers(const Params& root, int dimension);

}  // namespace bastion
