// Segmentation by heat diffusion over the surface: the bone-heat weights of Baran and Popovic, "Automatic rigging
// and animation of 3D characters" (SIGGRAPH 2007, section 4), which Blender's Automatic Weights computes, made to
// hold on the soups real characters are (docs/math.md, "Heat segmentation").
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

struct HeatOptions {
  // kappa of H_i = kappa n_i / d_i^2 (docs/math.md), the pull of a vertex's nearest segments against diffusion.
  double source_weight = 4;
  // Which segments may label vertices (empty: all); the others are not heat sources.
  std::vector<bool> labelling;
  int threads = 0;  // 0 = all cores; more than the machine's processors start only as many
};

// Skin weights from the heat: per vertex its (at most) four segments of largest w_e, those of at least 0.025 kept and
// scaled to sum 1 (as Blender's Automatic Weights drops weights below 0.025), largest first; -1 and 0 pad.
constexpr int weights_per_vertex = 4;
struct VertexWeights {
  Eigen::Matrix<int, Eigen::Dynamic, weights_per_vertex, Eigen::RowMajor> segment;
  Eigen::Matrix<double, Eigen::Dynamic, weights_per_vertex, Eigen::RowMajor> weight;
};

// How far from the mesh's centre the segments may reach, in mesh sizes (its bbox diagonal): farther, the squared
// distances the heat divides by overflow.
constexpr double max_heat_reach = 1e12;

// heat_labels' weights (below), and the labels are their first column.
// @throws std::invalid_argument for a bad soup or graph, or segments beyond max_heat_reach
VertexWeights heat_weights(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                           const HeatOptions& options = {});

// Per vertex of V, the segment of E whose heat weight w_e is largest there, where for every segment e
// (-Delta + H) w_e = H p_e on the surface (Delta the cotangent Laplacian, H_i = kappa n_i / d_i^2 from the distance
// d_i to the nearest segments that vertex i sees, p_e,i = 1/n_i where e is one of them). Vertices at the same
// position are one vertex. A piece of the soup that sees no segment from any vertex takes its nearest segments
// unseen, so every vertex is labelled. Vertices that no triangle uses go to their nearest segment.
// @throws std::invalid_argument for a bad soup or graph, naming the problem
std::vector<int> heat_labels(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                             const HeatOptions& options = {});

// Per vertex of V, its piece of the soup: vertices at the same position are one, and triangles join their corners.
// Two vertices have the same number exactly when they are in the same piece.
std::vector<int> surface_pieces(const Points& V, const Triangles& T);

}  // namespace graphcvt
