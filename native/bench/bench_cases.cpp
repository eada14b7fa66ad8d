#include "bench_cases.h"

#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <unordered_map>

#include "graphcvt/mesh_io.h"
#include "graphcvt/skeleton_json.h"

namespace graphcvt::bench {

const std::vector<CaseSpec>& benchmark_cases() {
  // Characters picked for their size after n splits (vertices about 4^n times the original) and for skeletons
  // that, reduced to weighted bones, give 16-19 joints like the paper's. Paper rows they stand beside: Dinosaur
  // 2500, Dog 5435, Victoria 10024, Hulk 15089 vertices. The scale series splits one humanoid 2 to 5 times:
  // 1092 triangles x 4^n = 17k, 70k, 280k, 1.12M.
  static const std::vector<CaseSpec> cases = {
      {"raptor-2.5k", "table5", "Dinosaur_Animated_Pack_-_Dec_2018__Velociraptor", 1, true},
      {"dog-5k", "table5", "Animal_Pack_Vol.2_-_Jul_2017__Dog", 2, true},
      {"alien-10k", "table5", "Alien_Animated_-_April_2019__Alien_Helmet", 1, true},
      {"man-15k", "table5", "Animated_Men_Characters_-_Feb_2019__Male_Casual", 2, true},
      {"goblin-17kT", "scale", "Goblin_Animated__Patreon_Exclusive___Goblin", 2, true},
      {"goblin-70kT", "scale", "Goblin_Animated__Patreon_Exclusive___Goblin", 3, true},
      {"goblin-280kT", "scale", "Goblin_Animated__Patreon_Exclusive___Goblin", 4, false},
      {"goblin-1.1MT", "scale", "Goblin_Animated__Patreon_Exclusive___Goblin", 5, false},
  };
  return cases;
}

const CaseSpec& find_case(const std::string& name) {
  for (const CaseSpec& spec : benchmark_cases())
    if (spec.name == name) return spec;
  throw std::invalid_argument("unknown case '" + name + "'");
}

void subdivide_midpoints(Points& V, Triangles& T) {
  const Eigen::Index vertex_count = V.rows();
  std::unordered_map<std::uint64_t, int> midpoint_of_edge;
  midpoint_of_edge.reserve(static_cast<std::size_t>(T.rows()) * 2);
  std::vector<Vec3> midpoints;
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    const auto [it, inserted] = midpoint_of_edge.try_emplace(key, static_cast<int>(vertex_count + midpoints.size()));
    if (inserted) midpoints.push_back(0.5 * (V.row(a) + V.row(b)).transpose());
    return it->second;
  };
  Triangles split(T.rows() * 4, 3);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const int a = T(t, 0), b = T(t, 1), c = T(t, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    // Three corner triangles and the middle one, all with the parent's orientation.
    split.row(4 * t + 0) << a, ab, ca;
    split.row(4 * t + 1) << ab, b, bc;
    split.row(4 * t + 2) << ca, bc, c;
    split.row(4 * t + 3) << ab, bc, ca;
  }
  if (vertex_count + static_cast<Eigen::Index>(midpoints.size()) > std::numeric_limits<int>::max())
    throw std::runtime_error("subdivision: too many vertices for int indices");
  V.conservativeResize(vertex_count + static_cast<Eigen::Index>(midpoints.size()), 3);
  for (std::size_t i = 0; i < midpoints.size(); ++i) V.row(vertex_count + static_cast<Eigen::Index>(i)) = midpoints[i];
  T.swap(split);
}

std::vector<double> skin_weight_sums(const std::string& json_path, std::size_t bone_count) {
  std::ifstream in(json_path);
  if (!in) throw std::runtime_error(json_path + ": cannot open");
  const nlohmann::json document = nlohmann::json::parse(in);
  std::vector<double> sums(bone_count, 0.0);
  for (const auto& vertex : document.at("skin").at("weights"))
    for (const auto& pair : vertex) {
      const std::size_t joint = pair.at(0).get<std::size_t>();
      if (joint >= bone_count) throw std::runtime_error(json_path + ": skin weight for joint out of range");
      sums[joint] += pair.at(1).get<double>();
    }
  return sums;
}

void select_fitted_bones(std::vector<Bone>& bones, const std::vector<double>& weight_sums, int max_joints) {
  for (std::size_t b = 0; b < bones.size(); ++b)
    if (!(weight_sums[b] > 0)) bones[b].fit = false;
  std::unordered_map<std::string, int> index_of;
  for (std::size_t b = 0; b < bones.size(); ++b) index_of[bones[b].name] = static_cast<int>(b);
  for (;;) {
    const SkeletonGraph graph = skeleton_to_graph(bones);
    if (graph.joints.rows() <= max_joints || graph.fitted_bones.size() <= 1) return;
    std::vector<bool> fitted(bones.size(), false), has_fitted_descendant(bones.size(), false);
    for (int b : graph.fitted_bones) fitted[b] = true;
    for (int b : graph.fitted_bones)
      for (std::string parent = bones[b].parent; !parent.empty(); parent = bones[index_of.at(parent)].parent)
        has_fitted_descendant[index_of.at(parent)] = true;
    int lightest = -1;
    for (int b : graph.fitted_bones)
      if (!has_fitted_descendant[b] && (lightest < 0 || weight_sums[b] < weight_sums[lightest])) lightest = b;
    bones[lightest].fit = false;
  }
}

BenchCase load_case(const CaseSpec& spec, const std::string& data_dir) {
  BenchCase result;
  result.spec = spec;
  const std::string stem = data_dir + "/" + spec.character;
  MeshFile mesh = read_mesh(stem + ".obj");
  result.V = std::move(mesh.V);
  result.T = std::move(mesh.T);
  for (int i = 0; i < spec.subdivisions; ++i) subdivide_midpoints(result.V, result.T);
  result.bones = read_skeleton_json(stem + ".json");
  const std::vector<double> sums = skin_weight_sums(stem + ".json", result.bones.size());
  for (std::size_t b = 0; b < result.bones.size(); ++b)
    if (sums[b] > 0 && result.bones[b].deform) ++result.weighted_bones;
  select_fitted_bones(result.bones, sums, 19);
  result.graph = skeleton_to_graph(result.bones);
  return result;
}

}  // namespace graphcvt::bench
