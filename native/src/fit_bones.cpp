#include "graphcvt/fit_bones.h"

namespace graphcvt {

BoneFitResult fit_bones(const Points& V, const Triangles& T, const std::vector<Bone>& bones, const FitOptions& options,
                        const SkeletonOptions& skeleton_options) {
  validate_bones(bones);
  BoneFitResult result;
  result.graph = skeleton_to_graph(bones, skeleton_options);
  FitOptions fit_options = options;
  fit_options.labelling.assign(result.graph.segment_is_link.size(), true);
  for (std::size_t e = 0; e < fit_options.labelling.size(); ++e)
    fit_options.labelling[e] = !result.graph.segment_is_link[e];
  result.fit = fit_graph(V, T, result.graph.joints, result.graph.segments, fit_options);
  const Points& joints = result.fit.cancelled ? result.graph.joints : result.fit.joints;
  result.head_tail = graph_to_bones(bones, result.graph, joints);

  // Vertex groups go to the fitted bones; a link's cells belong to the ancestor it hangs from.
  std::vector<int> group_of_bone(bones.size(), -1);
  for (int b : result.graph.fitted_bones) {
    group_of_bone[b] = static_cast<int>(result.group_names.size());
    result.group_names.push_back(bones[b].name);
  }
  for (const Bone& bone : bones) result.names.push_back(bone.name);
  result.vertex_labels.reserve(result.fit.vertex_labels.size());
  for (int segment : result.fit.vertex_labels)
    result.vertex_labels.push_back(group_of_bone[result.graph.segment_bone[segment]]);
  // The weights' segments become groups; two segments of one group (a bone and the link hanging from it) add up.
  const VertexWeights& by_segment = result.fit.vertex_weights;
  VertexWeights& by_group = result.vertex_weights;
  by_group.segment.setConstant(by_segment.segment.rows(), weights_per_vertex, -1);
  by_group.weight.setZero(by_segment.segment.rows(), weights_per_vertex);
  for (Eigen::Index i = 0; i < by_segment.segment.rows(); ++i) {
    int used = 0;
    for (int k = 0; k < weights_per_vertex && by_segment.segment(i, k) >= 0; ++k) {
      const int group = group_of_bone[result.graph.segment_bone[by_segment.segment(i, k)]];
      int slot = 0;
      while (slot < used && by_group.segment(i, slot) != group) ++slot;
      if (slot == used) by_group.segment(i, used++) = group;
      by_group.weight(i, slot) += by_segment.weight(i, k);
    }
  }
  return result;
}

}  // namespace graphcvt
