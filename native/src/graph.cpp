#include "graphcvt/graph.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace graphcvt {

void validate_graph(const Points& X, const Segments& E) {
  if (E.rows() == 0) throw std::invalid_argument("graph has no segments");
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (!X.row(i).allFinite())
      throw std::invalid_argument("joint " + std::to_string(i) + " has a non-finite coordinate");
  std::set<std::pair<int, int>> seen;
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const std::string name = "segment " + std::to_string(e);
    const int i = E(e, 0), j = E(e, 1);
    if (i < 0 || i >= X.rows() || j < 0 || j >= X.rows())
      throw std::invalid_argument(name + " has a joint index out of range [0, " + std::to_string(X.rows()) + ")");
    if (i == j) throw std::invalid_argument(name + " is a self-loop (joint " + std::to_string(i) + ")");
    if (X.row(i) == X.row(j))
      throw std::invalid_argument(name + " has zero length (joints " + std::to_string(i) + " and " + std::to_string(j) +
                                  " coincide)");
    if (!seen.insert({std::min(i, j), std::max(i, j)}).second)
      throw std::invalid_argument(name + " duplicates an earlier segment between joints " + std::to_string(i) +
                                  " and " + std::to_string(j));
  }
}

std::vector<std::vector<int>> joint_neighbours(int joint_count, const Segments& E) {
  std::vector<std::vector<int>> neighbours(joint_count);
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    neighbours[E(e, 0)].push_back(E(e, 1));
    neighbours[E(e, 1)].push_back(E(e, 0));
  }
  return neighbours;
}

}  // namespace graphcvt
