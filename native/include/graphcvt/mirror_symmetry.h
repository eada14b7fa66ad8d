// Mirror symmetry: most characters are their own mirror image about a plane, and so are their artists' rigs. The
// fitted joints are made symmetric where the mesh is: each joint and its mate (its mirror image across the plane)
// are replaced by their mean up to the mirror, and a joint on the plane is moved onto it. It is the symmetric rig
// nearest the fit in least squares, as Blender's X-Axis Mirror keeps a rig while it is edited.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// The plane x[axis] = offset.
struct MirrorPlane {
  int axis = 0;
  double offset = 0;
  Vec3 mirrored(const Vec3& p) const {
    Vec3 q = p;
    q[axis] = 2 * offset - q[axis];
    return q;
  }
};

// The plane normal to a coordinate axis, through the soup's bbox centre or its area centroid, that maps the soup
// onto itself: the one with the largest share of `probes` vertices of triangles (spread by area) whose mirror image
// lies within `tolerance` of a triangle, if that share is at least `min_share` (on a tie, the earlier axis: x first,
// as Blender mirrors; and the bbox centre).
std::optional<MirrorPlane> mirror_plane(const Points& V, const Triangles& T, double tolerance, double min_share = 0.9,
                                        int probes = 2000);
// The same with the test "within `tolerance` of a triangle" given, from a tree already built on the soup.
std::optional<MirrorPlane> mirror_plane(const std::function<bool(const Vec3&)>& near_surface, const Points& V,
                                        const Triangles& T, double min_share = 0.9, int probes = 2000);

// The other side's name by Blender's rules (BLI_string_flip_side_name): a side letter L/R (l/r) after or before a
// separator ". _ -" or a space at the name's end or start, else Left/Right (left/right, LEFT/RIGHT) starting or
// ending it; a trailing ".001" number stays. Empty when the name names no side.
std::string flipped_side_name(const std::string& name);

// Pairs (i, j) of joints that are each other's mirror image, (i, i) for a joint on the plane. `known` pairs come
// first (fit_bones: by bone names), a known (i, i) only within `tolerance` of its image. Every joint in none is
// paired by position: i and j when each is the other's nearest mirror image, within `tolerance`, and both end as many
// segments of `E`; and i with itself when it is its own nearest, within `tolerance` of its image. A segment of `E`
// (the bones; links may shorten) whose two ends would both go onto the plane, halving its length, pairs its ends
// with each other instead. A joint of `unpaired` in no known pair is in none: it has no image (a one-legged rig's
// leg, which pairing by position put onto the plane).
using MirrorPairs = std::vector<std::pair<int, int>>;
MirrorPairs mirror_pairs(const Points& X, const Segments& E, const MirrorPlane& plane, double tolerance,
                         const MirrorPairs& known = {}, const std::vector<int>& unpaired = {});

// X made symmetric. The pairs tie joints into groups, each with one side and the other. A group of one joint a side
// becomes the pair's mean up to the mirror ((x_i + M x_j)/2 and its image): the symmetric joints nearest X in least
// squares. A larger group (a rig connected at the elbow on one side only ties one joint to two) moves each side
// rigidly until the two sides' means are mirror images, so that a link between two joints of one side keeps its
// length. A group tied to its own side (a joint paired with itself) goes onto the plane. Groups with a joint in
// `fixed` stay where they are, and so does every joint in no pair.
Points symmetrised(const Points& X, const MirrorPairs& pairs, const MirrorPlane& plane,
                   const std::vector<bool>& fixed = {});

}  // namespace graphcvt
