#include "graphcvt/sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "graphcvt/graph.h"

namespace graphcvt {

Samples sample_graph(const Points& X, const Segments& E, double h) {
  validate_graph(X, E);
  if (!(std::isfinite(h) && h > 0)) throw std::invalid_argument("sampling interval h must be finite and positive");
  std::vector<int> valence(X.rows(), 0);
  for (Eigen::Index e = 0; e < E.rows(); ++e) ++valence[E(e, 0)], ++valence[E(e, 1)];

  // The interval count of each segment. A bound on the total keeps a tiny h from a fit that never ends: every
  // evaluation builds the samples' Delaunay triangulation and clips each cell, and 55,000 samples (h 1e-5 of the
  // diagonal on a two-bone rig) took the paper's fit 77 s before its first iteration. The finest h of the paper's
  // Fig. 10, 0.01, gives the bundled human 402; the add-on's finest, 0.001, about 4,000.
  constexpr double max_samples = 1e4;
  std::vector<int> intervals(E.rows());
  double total = 0;
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const double n = std::max(1.0, std::ceil((X.row(E(e, 1)) - X.row(E(e, 0))).norm() / h));
    total += n;
    if (!(total <= max_samples)) {
      double length = 0;
      for (Eigen::Index f = 0; f < E.rows(); ++f) length += (X.row(E(f, 1)) - X.row(E(f, 0))).norm();
      char text[160];  // fit_graph samples in units of the mesh's bbox diagonal
      std::snprintf(text, sizeof text,
                    "sampling interval h = %.3g is too small for segments %.3g long together: more than %.0f samples",
                    h, length, max_samples);
      throw std::invalid_argument(text);
    }
    intervals[e] = static_cast<int>(n);
  }

  Samples samples;
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const int n = intervals[e];
    const std::size_t before = samples.size();
    // t runs from x_i (t = 0) to x_j (t = 1); p = lambda x_i + (1 - lambda) x_j with lambda = 1 - t.
    for (int s = 0; s <= n; ++s) {
      const bool at_end = s == 0 || s == n;
      const int joint = s == 0 ? E(e, 0) : E(e, 1);
      if (at_end && valence[joint] != 1) continue;  // Fig. 7: joints shared by segments are skipped
      samples.edge.push_back(static_cast<int>(e));
      samples.lambda.push_back(1.0 - static_cast<double>(s) / n);
    }
    if (samples.size() == before) {
      samples.edge.push_back(static_cast<int>(e));
      samples.lambda.push_back(0.5);
    }
  }
  return samples;
}

Points sample_positions(const Points& X, const Segments& E, const Samples& samples) {
  Points P(samples.size(), 3);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const int e = samples.edge[k];
    const double lambda = samples.lambda[k];
    P.row(k) = lambda * X.row(E(e, 0)) + (1.0 - lambda) * X.row(E(e, 1));
  }
  return P;
}

std::vector<int> samples_per_segment(const Samples& samples, int segment_count) {
  std::vector<int> count(segment_count, 0);
  for (int e : samples.edge) ++count[e];
  return count;
}

bool SampleCountRounds::seen_before(const std::vector<int>& counts) {
  if (std::find(earlier_.begin(), earlier_.end(), counts) != earlier_.end()) return true;
  earlier_.push_back(counts);
  return false;
}

}  // namespace graphcvt
