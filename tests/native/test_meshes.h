// Closed test solids and soup variants, built exactly so that their volumes are known.
#pragma once

#include <string>
#include <vector>

#include "graphcvt/types.h"

namespace graphcvt::testing {

struct Mesh {
  Points V;
  Triangles T;
};

// A mesh from lists of points and corner indices.
Mesh from_lists(const std::vector<Vec3>& vertices, const std::vector<Eigen::Vector3i>& triangles);

// Axis-aligned box [lo, hi], outward faces; volume is the product of its sides.
Mesh box(const Vec3& lo, const Vec3& hi);

// The prism over a 2D polygon that is star-shaped about `centre` (counter-clockwise), from z0 to z1.
Mesh extruded_star_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& centre, double z0,
                           double z1);

// L-shaped prism: [0,2]x[0,1] ∪ [0,1]x[0,2] in xy, z in [0,1]; volume 3.
Mesh l_solid();

// The box [lo, hi] with each face an n by n grid of quads (split in two), vertices shared: a closed surface fine
// enough for diffusion over it.
Mesh tessellated_box(const Vec3& lo, const Vec3& hi, int n);

// Three arms at 120 degrees from the origin in the xy plane, each `length` long and `width` wide, z in [0, width].
Mesh y_solid(double length, double width);

// Torus with major radius R, minor radius r, n by m quads.
Mesh torus(double R, double r, int n, int m);

// Convex hull of random points (CGAL), a convex polyhedron.
Mesh convex_polyhedron(int point_count, unsigned seed);

// The union of two meshes as one soup (indices shifted).
Mesh merged(const Mesh& a, const Mesh& b);

// Every triangle with its own three vertices: nothing shared.
Mesh unshared(const Mesh& mesh);

// The same mesh with every triangle turned around.
Mesh inward(const Mesh& mesh);

// Each triangle split at its edge midpoints into four, but only for the even triangles: edges of odd neighbours
// then end in T-junctions.
Mesh with_t_junctions(const Mesh& mesh);

// Thin slivers: each triangle split into three about a point very close to one of its edges.
Mesh with_skinny_triangles(const Mesh& mesh);

// The mesh without every k-th triangle (holes).
Mesh with_holes(const Mesh& mesh, int k);

// The segments (0, 1), (1, 2), ... of a chain of `joint_count` joints.
Segments chain(int joint_count);

// Uniform random points in a box.
Points random_points(int count, const Vec3& lo, const Vec3& hi, unsigned seed);

// Data directory of the shared characters (env GRAPHCVT_DATA_DIR or ../shared/data/quaternius beside the repo);
// empty if it does not exist.
std::string data_dir();

// A shared character's mesh, scaled so nothing depends on its units.
Mesh character_mesh(const std::string& name);

}  // namespace graphcvt::testing
