// Clipped Voronoi cells Vor(p_k) ∩ Omega of a point set, computed in parallel with a deterministic result.
#pragma once

#include <string>
#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/domain.h"

namespace graphcvt {

// fast: clip_local for a closed soup, which touches only the triangles near each cell, and clip_fast otherwise;
// pipeline: always clip_fast, the per-triangle pipeline; reference: the paper's whole-soup clipping. All three give
// the same cells (tested to 1e-9).
enum class ClipMethod { fast, pipeline, reference };

// @throws std::invalid_argument for an unknown name
ClipMethod clip_method_from_name(const std::string& name);

// One CellMoments per point of P. Coincident points share their cell equally.
// @param[in] threads  0 = all cores; the result has the same bits for any thread count
// Optional cuts of the cells: point k's cell is also cut to within reach[k] of P_k across axes_k (the square prism
// of half-side reach[k] about the line through P_k along the unit vector axes_k), or along every axis (the cube
// about P_k) when `axes` is empty. reach[k] <= 0 (or no reach at all): no cut.
struct CellCuts {
  std::vector<double> reach;
  Points axes;
};

// How far from the domain's bbox centre a point may lie, in its bbox diagonals: the integrals over tetrahedra from a
// point farther off lose their digits.
constexpr double max_cell_reach = 1e6;

// @param[in] cuts     empty (the default), or one reach (and axis) per point of P
// @param[in] wanted   empty (the default): every cell; else one flag per point of P, and only the flagged points'
//                     cells are clipped (the others come back empty; the Voronoi diagram is still all of P's)
// @throws std::invalid_argument for a non-finite point, or one beyond max_cell_reach
std::vector<CellMoments> clipped_cells(const Domain& domain, const Points& P, ClipMethod method, int threads = 0,
                                       const CellCuts& cuts = {}, const std::vector<bool>& wanted = {});

}  // namespace graphcvt
