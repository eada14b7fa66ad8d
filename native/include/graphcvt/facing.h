// Facing, a step of Align First (docs/math.md, "Facing"): a template may face another way than the character.
// Game exports often face +x or +y, Blender's templates face -y. Where the template's left-right axis is the mesh's
// front-back axis, the template is turned a quarter about the vertical (z, as in Blender), the way that points its
// toes where the mesh's feet point. A template that had been placed on the mesh's bounding box as it stood loses that
// placement in the turn, and is placed on the box again along the two horizontal axes.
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

// Whether the rig X was placed on the mesh's bounding box (soup_bounding_box of V, T) as it stands: its footprint (its
// joints' extents along x and y) and the mesh's are each more than 10% longer one way than the other, and the same way.
// Then a rig facing across the mesh has had its arms fitted into the mesh's depth (the cross cases' per-axis map does
// that), and its proportions are the box's, not its own. A nearly square footprint says nothing.
bool placed_on_the_mesh_box(const Points& V, const Triangles& T, const Points& X);

// X turned a quarter (turned_a_quarter) to face the mesh V, T; with `place_on_the_box`, the turned joints' bounding box
// is then placed on the mesh's along x and y, as the paper places its templates (section 5, after [BP07]).
Points turned_to_face(const Points& V, const Triangles& T, const Points& X, int sign, bool place_on_the_box);

struct Facing {
  Points joints;                   // turned and placed, or X as it was
  int quarter_turns = 0;           // +1 counter-clockwise seen from above, -1 clockwise, 0 not turned
  bool guessed = false;            // turned, but neither the feet nor the toes said which way (fit_bones fits both)
  bool placed_on_the_box = false;  // turned, and placed on the mesh's box along x and y (placed_on_the_mesh_box)
};

// X turned to face the mesh's way where its left-right axis (from `pairs`) is the horizontal axis normal to the
// mesh's own, the mirror plane's normal (mirror_plane: within 0.5% of the diagonal for 90% of the vertices, as
// Mirror finds it, else within 2% for 80%); else X as it is.
Facing faced_to_mesh(const Points& V, const Triangles& T, const Points& X, const Segments& bones,
                     const MirrorPairs& pairs);

}  // namespace graphcvt
