// Sampling of the graph's segments (paper section 4.1).
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Samples p_k = lambda_k x_i + (1 - lambda_k) x_j on segment e_k = (i, j). The lambdas stay fixed during one
// L-BFGS run, so that F is a smooth function of X.
struct Samples {
  std::vector<int> edge;       // segment of each sample
  std::vector<double> lambda;  // weight of the segment's first joint
  std::size_t size() const { return edge.size(); }
};

// A sample every h along each segment; terminal joints (valence 1) are sampled, joints of valence > 1 are not
// (Fig. 7); every segment gets at least one sample (its midpoint when nothing else falls on it).
// @throws std::invalid_argument for a bad graph or h not finite and positive
Samples sample_graph(const Points& X, const Segments& E, double h);

// Positions of the samples for joints X.
Points sample_positions(const Points& X, const Segments& E, const Samples& samples);

// Number of samples on each segment (compared between re-sampling rounds).
std::vector<int> samples_per_segment(const Samples& samples, int segment_count);

// The sample counts of the re-sampling rounds so far (section 4.1). Rounds end when the counts settle, or come back
// to those of an earlier round: a bone whose length sits near a multiple of h gains and loses a sample in turn.
class SampleCountRounds {
 public:
  // @returns whether `counts` were seen in an earlier round (they are recorded otherwise)
  bool seen_before(const std::vector<int>& counts);

 private:
  std::vector<std::vector<int>> earlier_;
};

}  // namespace graphcvt
