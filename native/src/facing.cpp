#include "graphcvt/facing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "graphcvt/domain.h"
#include "graphcvt/polygon_clip.h"
#include "graphcvt/surface_distance.h"

namespace graphcvt {

namespace {

constexpr int up = 2;  // z, as in Blender

// A quarter turn about the vertical: +1 takes x to y, -1 takes y to x.
Vec3 quarter_turned(const Vec3& v, int sign) { return Vec3(-sign * v.y(), sign * v.x(), v.z()); }

Vec3 horizontal(Vec3 v) {
  v[up] = 0;
  return v;
}

// Adds the area and the first moment of the part of a triangle between two heights: clipped, so that a low-poly
// mesh's long triangles count where their area lies.
void add_band_part(std::vector<Vec3> polygon, double low, double high, double& area, Vec3& moment) {
  std::vector<double> sides;
  std::vector<Vec3> clipped;
  Vec3 entry, exit;
  for (const BisectorPlane& plane : {BisectorPlane::through(Vec3(0, 0, low), -Vec3::UnitZ()),
                                     BisectorPlane::through(Vec3(0, 0, high), Vec3::UnitZ())}) {
    const PlaneSide side = classify_polygon(polygon, plane, sides);
    if (side == PlaneSide::outside) return;
    if (side == PlaneSide::crossing) clip_polygon(polygon, sides, clipped, entry, exit), polygon.swap(clipped);
  }
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    const double fan = 0.5 * (polygon[k] - polygon[0]).cross(polygon[k + 1] - polygon[0]).norm();
    area += fan, moment += fan * (polygon[0] + polygon[k] + polygon[k + 1]) / 3;
  }
}

}  // namespace

int left_right_axis(const Points& X, const MirrorPairs& pairs) {
  Vec3 apart = Vec3::Zero();
  for (const auto& [i, j] : pairs)
    if (i != j) apart += (X.row(i) - X.row(j)).cwiseAbs().transpose();
  int axis = 0;
  if (apart.maxCoeff(&axis) > 0) return apart[axis] > 0.5 * apart.sum() && axis != up ? axis : -1;
  // No named mates: the horizontal plane through the joints' bbox centre that maps them best onto themselves.
  if (X.rows() == 0) return -1;
  const Vec3 lo = X.colwise().minCoeff(), hi = X.colwise().maxCoeff();
  double misfit[2] = {0, 0};
  for (const int a : {0, 1}) {
    const MirrorPlane plane{a, 0.5 * (lo[a] + hi[a])};
    for (Eigen::Index i = 0; i < X.rows(); ++i)
      misfit[a] += ((-X).rowwise() + plane.mirrored(X.row(i)).transpose()).rowwise().norm().minCoeff() / X.rows();
  }
  axis = misfit[1] < misfit[0] ? 1 : 0;
  return misfit[axis] < 0.5 * misfit[1 - axis] && misfit[axis] < 0.05 * (hi - lo).norm() ? axis : -1;
}

Vec3 feet_direction(const Points& V, const Triangles& T) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int c = 0; c < 3; ++c) low = std::min(low, V(T(t, c), up)), high = std::max(high, V(T(t, c), up));
  const double height = high - low;
  Vec3 moment[2] = {Vec3::Zero(), Vec3::Zero()};  // feet, legs
  double area[2] = {0, 0};
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const std::vector<Vec3> triangle{V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2))};
    add_band_part(triangle, low - height, low + 0.04 * height, area[0], moment[0]);
    add_band_part(triangle, low + 0.08 * height, low + 0.2 * height, area[1], moment[1]);
  }
  if (!(area[0] > 0 && area[1] > 0)) return Vec3::Zero();
  return horizontal(moment[0] / area[0] - moment[1] / area[1]);
}

Vec3 toe_direction(const Points& X, const Segments& bones) {
  if (X.rows() == 0) return Vec3::Zero();
  const double low = X.col(up).minCoeff(), high = X.col(up).maxCoeff();
  Vec3 toes = Vec3::Zero();
  for (Eigen::Index e = 0; e < bones.rows(); ++e) {
    const Vec3 head = X.row(bones(e, 0)), tail = X.row(bones(e, 1));
    const Vec3 along = tail - head;
    if (0.5 * (head[up] + tail[up]) <= low + 0.15 * (high - low) && horizontal(along).norm() > std::abs(along[up]))
      toes += along;
  }
  return horizontal(toes);
}

Facing faced_to_mesh(const Points& V, const Triangles& T, const Points& X, const Segments& bones,
                     const MirrorPairs& pairs) {
  Facing facing{X};
  const int rig_left_right = left_right_axis(X, pairs);
  if (rig_left_right < 0 || V.rows() == 0 || X.rows() == 0) return facing;
  const auto [lo, hi] = soup_bounding_box(V, T);
  // The mesh's left-right axis: its mirror plane as Mirror finds it, else a rougher one (a character posed a little
  // off its symmetry, as the Zombie's arms are, or with an uneven part, as the Peach's leaf, still faces one way).
  const SurfaceDistance surface(V, T);  // one tree for both planes
  const auto within = [&](double tolerance) {
    return [&, tolerance](const Vec3& p) { return surface(p) <= tolerance; };
  };
  auto plane = mirror_plane(within(0.005 * (hi - lo).norm()), V, T);
  if (!plane) plane = mirror_plane(within(0.02 * (hi - lo).norm()), V, T, 0.8);
  if (!plane || plane->axis == up || plane->axis == rig_left_right) return facing;

  // Which quarter turn: the one that points the toes along the feet, on the mesh's front-back axis.
  const int forward = rig_left_right;  // the mesh's front-back axis is the rig's left-right one
  const Vec3 feet = feet_direction(V, T), toes = toe_direction(X, bones);
  const double say = quarter_turned(toes, +1)[forward] * feet[forward];
  const double height = hi[up] - lo[up];
  facing.guessed = !(std::abs(feet[forward]) > 0.01 * height && toes.norm() > 0.01 * height);
  facing.quarter_turns = facing.guessed || say > 0 ? +1 : -1;

  facing.placed_on_the_box = placed_on_the_mesh_box(V, T, X);
  facing.joints = turned_to_face(V, T, X, facing.quarter_turns, facing.placed_on_the_box);
  return facing;  // Align First's one scale and translation follow
}

bool placed_on_the_mesh_box(const Points& V, const Triangles& T, const Points& X) {
  if (T.rows() == 0 || X.rows() == 0) return false;
  const auto [mesh_lo, mesh_hi] = soup_bounding_box(V, T);
  const Vec3 rig = X.colwise().maxCoeff() - X.colwise().minCoeff(), mesh = mesh_hi - mesh_lo;
  if (!(rig.x() > 0 && rig.y() > 0 && mesh.x() > 0 && mesh.y() > 0)) return false;
  // How much longer each footprint is along x than along y, as a logarithm: > 0 longer along x.
  const double rig_lean = std::log(rig.x() / rig.y()), mesh_lean = std::log(mesh.x() / mesh.y());
  return std::min(std::abs(rig_lean), std::abs(mesh_lean)) > std::log(1.1) && rig_lean * mesh_lean > 0;
}

Points turned_to_face(const Points& V, const Triangles& T, const Points& X, int sign, bool place_on_the_box) {
  Points turned = turned_a_quarter(X, sign);
  if (!place_on_the_box || T.rows() == 0 || X.rows() == 0) return turned;
  // The paper's placement (section 5, "Initialization", after [BP07]) along the two axes the turn swapped.
  const Vec3 lo = turned.colwise().minCoeff(), hi = turned.colwise().maxCoeff();
  const auto [mesh_lo, mesh_hi] = soup_bounding_box(V, T);
  for (int a : {0, 1})
    if (hi[a] > lo[a])
      turned.col(a) =
          ((turned.col(a).array() - lo[a]) * ((mesh_hi[a] - mesh_lo[a]) / (hi[a] - lo[a])) + mesh_lo[a]).matrix();
  return turned;
}

Points turned_a_quarter(const Points& X, int sign) {
  if (X.rows() == 0) return X;
  const Vec3 centre = 0.5 * (X.colwise().minCoeff() + X.colwise().maxCoeff()).transpose();
  Points turned(X.rows(), 3);
  for (Eigen::Index j = 0; j < X.rows(); ++j)
    turned.row(j) = (centre + quarter_turned(X.row(j).transpose() - centre, sign)).transpose();
  return turned;
}

}  // namespace graphcvt
