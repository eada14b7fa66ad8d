// Facing, a step of Align First (docs/math.md, "Facing"): a template may face another way than the character.
// Game exports often face +x or +y, Blender's templates face -y. Where the template's left-right axis is the mesh's
// front-back axis, the template is turned a quarter about the vertical (z, as in Blender), the way that points its
// toes where the mesh's feet point, and its joints' bounding box is placed on the mesh's axis by axis, as the paper
// places its templates (section 5, "Initialization", after [BP07]).
#pragma once

#include "graphcvt/mirror_symmetry.h"
#include "graphcvt/types.h"

namespace graphcvt {

// The horizontal axis along which a rig's mates (the pairs i != j) lie apart: 0 (x) or 1 (y), -1 when they lie
// apart mostly along z. Without mates (a rig named Bone.001...), the normal of the horizontal plane through the
// joints' bbox centre that maps them onto themselves: each joint's image within a mean 5% of the bbox diagonal of
// another, and less than half as far as with the other plane; else -1.
int left_right_axis(const Points& X, const MirrorPairs& pairs);

// The horizontal direction from a mesh's legs to its feet, which point forward: the area-weighted centroid of the
// triangles in the lowest 4% of its height, less that of the triangles between 8% and 20% of it.
Vec3 feet_direction(const Points& V, const Triangles& T);

// The horizontal direction of a rig's toes: the sum of (tail - head) over the bones (rows of `bones`: head joint,
// tail joint) that run more across than up and whose midpoints lie in the lowest 15% of the joints' height.
Vec3 toe_direction(const Points& X, const Segments& bones);

// X turned a quarter about the vertical through its bbox centre: sign +1 counter-clockwise seen from above (x to y).
Points turned_a_quarter(const Points& X, int sign);

struct Facing {
  Points joints;          // turned and placed, or X as it was
  int quarter_turns = 0;  // +1 counter-clockwise seen from above, -1 clockwise, 0 not turned
  bool guessed = false;   // turned, but neither the feet nor the toes said which way (fit_bones then fits both)
};

// X turned to face the mesh's way where its left-right axis (from `pairs`) is the horizontal axis normal to the
// mesh's own, the mirror plane's normal (mirror_plane, within 0.5% of the diagonal); else X as it is.
Facing faced_to_mesh(const Points& V, const Triangles& T, const Points& X, const Segments& bones,
                     const MirrorPairs& pairs);

}  // namespace graphcvt
