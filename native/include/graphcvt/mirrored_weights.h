// Skin weights made mirror symmetric where the fit made the bones so (fit_bones, after Mirror, mirror_symmetry.h).
//
// The heat follows the triangles, and a mesh that is its own mirror image is seldom triangulated as one: Blender
// splits quads and n-gons along diagonals that are not mirrored. The bundled human has 58 of its 1,854 triangles
// without a mirror image, and with its fitted (symmetric) rig the two hands' weights differed by up to 0.3.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "graphcvt/mirror_symmetry.h"
#include "graphcvt/surface_heat.h"
#include "graphcvt/types.h"

namespace graphcvt {

// Per group (its name and its bone's head and tail) its mate across `plane`, or -1 for none: the group of the
// flipped name (mirror_symmetry.h: Arm.L, Arm.R) if its bone lies within `tolerance` (a length) of the image of this
// one's; for a name without a side (Spine, Bone.001, Foot.L_end), the group whose bone lies nearest the image of its
// own, within `tolerance`, each the other's (a bone on the plane its own).
std::vector<int> group_mates(const std::vector<std::string>& names, const std::vector<std::pair<Vec3, Vec3>>& bones,
                             const MirrorPlane& plane, double tolerance);

// Each vertex of V whose mirror image across `plane` is a vertex (within 1e-5 of the diagonal of the soup V, T:
// soup_bounding_box) gets the mean of its
// weights and its image's, each of the image's groups taken to its mate (group_mates). The mean keeps the four
// largest, drops those under 0.025 of their sum and sums to 1, as the heat's weights do. A vertex without an image
// keeps its weights.
// @return false, with `weights` unchanged, where a group that some vertex uses has no mate
bool mirror_weights(const Points& V, const Triangles& T, const MirrorPlane& plane, const std::vector<int>& mates,
                    VertexWeights& weights);

}  // namespace graphcvt
