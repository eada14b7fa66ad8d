// Where a graph starts against the mesh it is fitted into, in units of the mesh's bbox diagonal. The cells draw a
// graph in only from nearby: the bundled human's rig moved 10 mesh sizes away came back, with the paper's energy,
// with bones 2.8 mesh sizes long and 13 mesh sizes off; moved a million away, it came back unmoved and the paper's
// energy negative by rounding; at 100 times the mesh's size (other units), 50 steps of the centring fit took more
// than 5 minutes (a hundred times the samples). So fit_graph refuses a start that far off or that large, and with
// align it first places such a start on the mesh's box (the paper's initialisation, section 5), for Align First to
// finish.
#pragma once

#include "graphcvt/types.h"

namespace graphcvt {

struct StartPlacement {
  double distance = 0;  // between the joints' bbox and the mesh's, 0 where they touch or overlap
  double size = 0;      // the joints' bbox diagonal
};

// Refused without align: farther than this from the mesh's box, or larger than this.
constexpr double refused_start_distance = 1, refused_start_size = 10;
// Placed on the mesh's box first with align: farther than this, or larger or smaller than these (Align First's own
// scale goes from 1/4 to 4).
constexpr double placed_start_distance = 0.5, placed_start_largest = 4, placed_start_smallest = 0.125;

// X and the mesh's box [lo, hi] in the same units; the result in the box's diagonals.
StartPlacement start_placement(const Points& X, const Vec3& lo, const Vec3& hi);

// X scaled about its bbox centre to the diagonal of [lo, hi] and moved to that box's centre.
Points placed_on_box(const Points& X, const Vec3& lo, const Vec3& hi);

}  // namespace graphcvt
