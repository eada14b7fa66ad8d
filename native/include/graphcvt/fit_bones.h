// Fitting an armature: bones to graph, fit, graph back to bones, and a bone for every mesh vertex.
#pragma once

#include <string>
#include <vector>

#include "graphcvt/fit.h"
#include "graphcvt/skeleton.h"

namespace graphcvt {

struct BoneFitResult {
  std::vector<std::string> names;                // every input bone, in input order
  std::vector<std::pair<Vec3, Vec3>> head_tail;  // new (head, tail) per input bone
  std::vector<std::string> group_names;          // the fitted bones, which receive vertex groups
  std::vector<int> vertex_labels;                // per mesh vertex: index into group_names
  VertexWeights vertex_weights;                  // per mesh vertex: up to four groups (index into group_names,
                                                 // -1 pads) and their weights, summing to 1, largest first
  FitResult fit;                                 // the graph fit underneath
  SkeletonGraph graph;
};

// Whether Align First would turn the bones a quarter about z to face the mesh: their left-right axis (their .L/.R
// mates) is the mesh's front-back axis (facing.h). The add-on's Auto takes Align First then.
// @throws std::invalid_argument for bad bones or mesh, or when no bone can be fitted
bool faces_across(const Points& V, const Triangles& T, const std::vector<Bone>& bones,
                  const SkeletonOptions& skeleton_options = {});

// @throws std::invalid_argument for bad bones or mesh, or when no bone can be fitted
BoneFitResult fit_bones(const Points& V, const Triangles& T, const std::vector<Bone>& bones,
                        const FitOptions& options = {}, const SkeletonOptions& skeleton_options = {});

}  // namespace graphcvt
