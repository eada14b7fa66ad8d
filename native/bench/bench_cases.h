// The cases of the speed benchmark (issue 4): real characters from shared/data, subdivided to the sizes of the
// paper's Table 5 and to a scale series, each with its own skeleton reduced to the bones that carry skin weight.
#pragma once

#include <string>
#include <vector>

#include "graphcvt/skeleton.h"
#include "graphcvt/types.h"

namespace graphcvt::bench {

struct CaseSpec {
  std::string name;       // row label, also the --case argument
  std::string group;      // "table5" (paper's Table 5 sizes) or "scale" (triangle-count series)
  std::string character;  // file stem in the data folder: STEM.obj and STEM.json
  int subdivisions;       // 1-to-4 midpoint splits of every triangle
  bool reference;         // run the whole-soup reference clipper (it is skipped on the big cases)
};

// Every case, in table order: Table 5 sizes (~2.5k, 5k, 10k, 15k vertices), then the scale series (~16k, 65k,
// 262k, 1M triangles).
const std::vector<CaseSpec>& benchmark_cases();

// @throws std::invalid_argument for an unknown name
const CaseSpec& find_case(const std::string& name);

struct BenchCase {
  CaseSpec spec;
  Points V;  // subdivided mesh, the character's own (Blender world) units
  Triangles T;
  std::vector<Bone> bones;  // fit = false on the bones that carry no weight and on the pruned small ones
  SkeletonGraph graph;      // the fitted graph of `bones`
  int weighted_bones = 0;   // deform bones with a non-zero skin weight sum
};

// Loads STEM.obj and STEM.json from `data_dir`, subdivides, and selects the bones to fit (select_fitted_bones).
// @throws std::runtime_error naming the file and the problem
BenchCase load_case(const CaseSpec& spec, const std::string& data_dir);

// One 1-to-4 split of every triangle at its edge midpoints; a midpoint is shared by the triangles that share the
// edge's two vertex indices, so a closed mesh stays closed (its vertex count is then about 4x).
void subdivide_midpoints(Points& V, Triangles& T);

// Per bone (the JSON's joint order): the sum of its skin weights over all vertices (`skin.weights`).
std::vector<double> skin_weight_sums(const std::string& json_path, std::size_t bone_count);

// Marks fit = false on bones without skin weight, then, while the fitted graph has more than `max_joints` joints,
// on the fitted bone with the smallest weight sum among those with no fitted descendant (fingers, toes, tail
// tips first), so that the remaining bones stay one tree as the paper's 16-19-node skeletons. Unfitted bones
// follow their fitted ancestor (skeleton.h).
void select_fitted_bones(std::vector<Bone>& bones, const std::vector<double>& weight_sums, int max_joints);

}  // namespace graphcvt::bench
