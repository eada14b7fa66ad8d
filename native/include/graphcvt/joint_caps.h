// Joint caps (docs/math.md, "Joint caps"): a mechanical character's balls, rings and pads around its joints are
// pieces of their own, and its artist gives each wholly to the bone above the joint (the Robot's neck ring and hip
// balls to its body, its knee pads to the thighs). The heat splits such a piece between the bones that meet in it,
// or gives it to the bone that starts there.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// A joint that caps may belong to: where it is, which group a cap around it goes to (-1: none), and how large a cap
// may be (a piece whose bbox diagonal is this or more is a limb, not a cap: the shortest bone starting there).
struct CapJoint {
  Vec3 position;
  int owner = -1;
  double largest_cap = 0;
};

// Per vertex of V, the owner of the cap it belongs to, or -1: a piece of the soup (surface_pieces) is a cap when
// exactly one of the joints lies inside it (its winding number is not zero there) and its bbox diagonal is less than
// that joint's largest_cap.
std::vector<int> joint_cap_owners(const Points& V, const Triangles& T, const std::vector<CapJoint>& joints);

}  // namespace graphcvt
