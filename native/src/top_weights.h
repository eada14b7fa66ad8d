// The largest weights of each vertex, kept as they are offered (private to the library's sources): surface_heat.cpp
// collects each segment's heat in it, mirrored_weights.cpp the average of a vertex's and its mirror image's.
#pragma once

#include <algorithm>
#include <vector>

#include "graphcvt/surface_heat.h"

namespace graphcvt {

// The largest weights of every vertex, largest first; of equal weights the smaller segment first.
class TopWeights {
 public:
  explicit TopWeights(int vertex_count)
      : segment_(vertex_count * weights_per_vertex, -1), weight_(vertex_count * weights_per_vertex, -1.0) {}

  void offer(int vertex, int segment, double weight) {
    int* s = &segment_[vertex * weights_per_vertex];
    double* w = &weight_[vertex * weights_per_vertex];
    int k = weights_per_vertex;
    while (k > 0 && (s[k - 1] < 0 || weight > w[k - 1] || (weight == w[k - 1] && segment < s[k - 1]))) --k;
    if (k == weights_per_vertex) return;
    for (int m = weights_per_vertex - 1; m > k; --m) s[m] = s[m - 1], w[m] = w[m - 1];
    s[k] = segment;
    w[k] = weight;
  }

  void merge(const TopWeights& other) {
    for (std::size_t v = 0; v < segment_.size() / weights_per_vertex; ++v)
      for (int k = 0; k < weights_per_vertex; ++k)
        if (other.segment_[v * weights_per_vertex + k] >= 0)
          offer(static_cast<int>(v), other.segment_[v * weights_per_vertex + k],
                other.weight_[v * weights_per_vertex + k]);
  }

  // The vertex's weights of at least 0.025 of their sum (the largest always), scaled to sum 1; -1 and 0 pad.
  template <typename Segments, typename Weights>
  void write(int vertex, Segments&& segments, Weights&& weights) const {
    const int* s = &segment_[vertex * weights_per_vertex];
    const double* w = &weight_[vertex * weights_per_vertex];
    double total = 0;
    for (int k = 0; k < weights_per_vertex; ++k)
      if (s[k] >= 0 && w[k] > 0) total += w[k];
    double kept = 0;
    for (int k = 0; k < weights_per_vertex; ++k) {
      const bool keep = s[k] >= 0 && (k == 0 || (w[k] > 0 && w[k] >= 0.025 * total));
      segments[k] = keep ? s[k] : -1;
      weights[k] = keep ? std::max(w[k], 0.0) : 0.0;
      kept += weights[k];
    }
    if (kept > 0) {
      for (int k = 0; k < weights_per_vertex; ++k) weights[k] /= kept;
    } else {
      weights[0] = 1;  // a vertex no heat reached keeps its label whole
    }
  }

 private:
  std::vector<int> segment_;
  std::vector<double> weight_;
};

}  // namespace graphcvt
