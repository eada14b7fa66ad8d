// From an armature's bone list to a graph of joints and segments, and back (docs/math.md, "Armature to graph").
#pragma once

#include <string>
#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

struct Bone {
  std::string name;
  std::string parent;  // empty: no parent
  Vec3 head = Vec3::Zero();
  Vec3 tail = Vec3::Zero();
  bool connected = false;  // head is glued to the parent's tail
  bool deform = true;
  bool fit = true;  // the user's choice; a bone takes part only if fit && deform && long enough
  // A bone that takes part but stays where it is: its cells bound its neighbours' and it gets a group. A joint
  // stays unless a bone that is not fixed ends there (as in Blender's edit mode, a selected bone's ends move and
  // with them the ends glued to them).
  bool fixed = false;
};

struct SkeletonOptions {
  bool link_unconnected = true;  // join an unconnected child to its fitted ancestor's nearer end
};

// The graph of the fitted bones. Joints are bone ends; ends within 1e-6 of the armature size are one joint.
struct SkeletonGraph {
  Points joints;                  // #X by 3
  Segments segments;              // #E by 2, (head joint, tail joint) for bones, (ancestor end, head) for links
  std::vector<int> segment_bone;  // #E: the bone a segment's cells belong to (the ancestor for a link)
  std::vector<bool> segment_is_link;
  std::vector<int> bone_head_joint;  // #bones: joint of the head, -1 if the bone is not fitted
  std::vector<int> bone_tail_joint;
  std::vector<int> carrier;  // #bones: nearest fitted ancestor of an unfitted bone (-1: none or fitted)
  // #bones: for an unfitted bone on the way from its carrier to a fitted descendant joined to it by a link, the
  // link's joints (carrier end, descendant head), from the nearest such descendant; (-1, -1) otherwise.
  std::vector<std::pair<int, int>> spanning_link;
  std::vector<int> fitted_bones;  // indices of the fitted bones, in input order
};

// @throws std::invalid_argument for an empty list, duplicate names, a missing parent, a cycle, non-finite ends
void validate_bones(const std::vector<Bone>& bones);

// Bones in an order where every parent comes before its children.
std::vector<int> parents_first_order(const std::vector<Bone>& bones);

SkeletonGraph skeleton_to_graph(const std::vector<Bone>& bones, const SkeletonOptions& options = {});

// The joints of the graph that only fixed bones end at (empty when no fitted bone is fixed), in increasing order.
std::vector<int> fixed_joints(const std::vector<Bone>& bones, const SkeletonGraph& graph);

// New (head, tail) of every bone: fitted bones from the fitted joints, the others moved rigidly (rotation,
// uniform scale, translation) with the link that spans them (a forearm left out between a fitted upper arm and fitted
// fingers turns with the link from the one to the others), else with their nearest fitted ancestor, or left in
// place when there is none.
std::vector<std::pair<Vec3, Vec3>> graph_to_bones(const std::vector<Bone>& bones, const SkeletonGraph& graph,
                                                  const Points& fitted_joints);

}  // namespace graphcvt
