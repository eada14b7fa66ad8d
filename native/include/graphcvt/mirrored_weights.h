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

// Each vertex of V whose mirror image across `plane` is a vertex (within 1e-5 of V's diagonal) gets the mean of its
// weights and its image's, each of the image's groups taken to its mate: the group of the flipped name
// (mirror_symmetry.h: Arm.L, Arm.R), or for a name without a side the group whose bone (head, tail in `group_bones`)
// lies nearest the mirror image of its own, within `bone_tolerance` of the diagonal, each the other's. The mean
// keeps the four largest, drops those under 0.025 of their sum and sums to 1, as the heat's weights do. A vertex
// without an image keeps its weights.
// @return false, with `weights` unchanged, where a group that some vertex uses has no mate, or one whose bone lies
//         more than `bone_tolerance` of the diagonal from the mirror image of its own (the bones are not symmetric)
bool mirror_weights(const Points& V, const MirrorPlane& plane, const std::vector<std::string>& group_names,
                    const std::vector<std::pair<Vec3, Vec3>>& group_bones, double bone_tolerance,
                    VertexWeights& weights);

}  // namespace graphcvt
