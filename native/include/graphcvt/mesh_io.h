// Reading a triangle soup from OBJ, OFF, PLY or STL with CGAL's polygon-soup reader.
#pragma once

#include <string>

#include "graphcvt/types.h"

namespace graphcvt {

struct MeshFile {
  Points V;
  Triangles T;  // polygons with more than 3 corners are split into fans
};

// @throws std::runtime_error naming the file and the problem (missing, unreadable, unknown format, no triangles)
MeshFile read_mesh(const std::string& path);

}  // namespace graphcvt
