// Fitting a graph into a triangle soup: L-BFGS on F (Eq. 6) with fixed lambdas, re-sampled between runs until
// the sample counts settle (paper section 4).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "graphcvt/clipped_cells.h"
#include "graphcvt/sampling.h"
#include "graphcvt/surface_heat.h"
#include "graphcvt/types.h"

namespace graphcvt {

// paper: L-BFGS on F = G~ + gamma |Omega| R (Eq. 6). centring: bones centred in the mesh's cross-sections with the
// rig's shape kept up to joint rotations and one scale (centring_fit.h); gamma, keep_rest_shape and the L-BFGS
// tolerances do not apply to it.
enum class FitModel { paper, centring };

// @throws std::invalid_argument for an unknown name
FitModel fit_model_from_name(const std::string& name);

// How FitResult::vertex_labels are made. heat: bone heat over the surface (surface_heat.h); cells: each vertex to the
// segment of its nearest sample, the paper's Voronoi cells (vertex_labels.h); automatic (the default): heat up to
// heat_vertex_limit mesh vertices, cells above with a warning (heat's sparse factor grows to 1.2 GB and 12 s at
// 560k vertices, docs/performance.md).
enum class Segmentation { automatic, heat, cells };
constexpr int heat_vertex_limit = 150000;

// @throws std::invalid_argument for an unknown name
Segmentation segmentation_from_name(const std::string& name);

struct FitOptions {
  FitModel model = FitModel::paper;
  double gamma = 0.02;           // regularisation weight (Eq. 6), 3D default of the paper
  bool keep_rest_shape = false;  // measure R from the starting graph's Laplacian (regularisation.h)
  bool align = false;            // first move the graph as a whole (ignored when joints are fixed). paper:
                                 // axis scales and translation minimising F (joint_parametrisation.h);
                                 // centring: one scale and a translation by the same centring (centring_fit.h)
  bool move_joints = true;       // then move the joints one by one (either model); false without align: the
                                 // joints stay where they are and only the segmentation is made
  bool mirror = true;            // where the mesh is its own mirror image about an axis plane through its
                                 // bbox centre, make the fitted joints so (mirror_symmetry.h)
  std::vector<std::pair<int, int>> mirror_pairs;  // with mirror: joints known to be each other's image
                                                  // (fit_bones: by bone names); the others pair by position
  std::vector<int> mirror_unpaired;   // with mirror: joints known to have no image (fit_bones: those of a sided bone
                                      // whose namesake is missing, a one-legged rig's leg); they stay as fitted
  double h = 0;                       // sampling interval in mesh units; <= 0: h_fraction of the bbox diagonal
  double h_fraction = 0.02;           // section 4.1
  std::vector<int> fixed_joints;      // joints that do not move
  int max_iterations = 200;           // L-BFGS iterations per round
  int max_rounds = 8;                 // re-sampling rounds
  double gradient_tolerance = 1e-7;   // |grad F| in normalised units (bbox diagonal 1), section 5
  double decrease_tolerance = 1e-10;  // decrease of F between iterations, normalised units
  double shape_weight = 30;           // centring: mu, weight of the rig's shape against the centring
  double local_scale = 0.5;           // centring: a of rigid_shape.h, how freely the proportions adapt
  double outside_weight = 1;          // centring: weight of a sample outside the mesh against one inside
  double axial_weight = 0.2;          // centring: beta, share of the along-bone pull that is kept
  double pose_weight = 0;             // centring: nu, weight of the template's pose up to one similarity; 0 lets
                                      // limbs turn (a template in another pose), 1 holds a rig that already
                                      // stands as the character does
  double cell_reach = 0;              // centring: > 0 cuts each sample's cell, across its bone, to within this of
                                      // the bone (a fraction of the bbox diagonal): a limb is centred in itself, not
                                      // drawn into the bulk beyond its root, and a thicker part does not pull; for a
                                      // rig that already stands about right (docs/accuracy.md). 0: whole cells
  double damping = 1e-3;              // centring: eps, weight of staying where the last iteration ended
  double move_tolerance = 1e-3;       // centring: stop when no joint moves farther (normalised units)
  int local_iterations = 30;          // centring: rotation/scale and joint updates per evaluation of the cells
  ClipMethod method = ClipMethod::fast;
  Segmentation segmentation = Segmentation::automatic;
  std::vector<bool> labelling;  // the segments that are bones (empty: all); fit_bones leaves out links. Heat labels
                                // vertices with bones only (a link's vertices belong to the bones around it), and
                                // the centring fit does not pull a link's samples outside the mesh
  int threads = 0;              // 0 = all cores; more than the machine's processors start only as many
  // Called after each L-BFGS iteration with (round, iteration, F in caller units); returning false cancels.
  std::function<bool(int, int, double)> progress;
};

struct FitResult {
  Points joints;                 // fitted X*, caller's units
  Points samples;                // final samples
  std::vector<int> sample_edge;  // segment of each sample
  std::vector<double> sample_lambda;
  std::vector<double> sample_mass;  // m_k of each sample's clipped cell
  Points sample_centroid;           // c_k
  std::vector<int> vertex_labels;   // segment of each mesh vertex (FitOptions::segmentation)
  VertexWeights vertex_weights;     // up to four segments per mesh vertex and their weights, largest first
                                    // (surface_heat.h); the cells give each vertex its label whole
  int iterations = 0;               // L-BFGS iterations over all rounds (centring: fixed-point iterations)
  int evaluations = 0;              // F + grad F evaluations
  int rounds = 0;
  std::vector<double> energy_history;         // F after each iteration, caller's units (centring: C of
                                              // centring_fit.h before each step, caller's length^2)
  std::vector<double> gradient_norm_history;  // |grad F| after each iteration, caller's units (centring: the
                                              // largest joint move of each iteration, caller's units)
  double volume = 0;                          // |Omega|
  bool flipped = false;                       // the soup faced inward and was flipped
  int mirror_axis = -1;                       // the axis normal to the mirror plane the joints were made
                                              // symmetric about (FitOptions::mirror), -1 for none
  double mirror_offset = 0;                   // and where that plane cuts it, in the caller's units
  bool cancelled = false;
  std::vector<std::string> warnings;
  double seconds = 0;
};

// The options' own checks, those that need no mesh or graph (a caller can ask them first: the CLI's usage errors).
// @throws std::invalid_argument naming the option
void check_fit_options(const FitOptions& options);

// @throws std::invalid_argument for bad input (naming the problem), std::runtime_error if the fit cannot proceed
FitResult fit_graph(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                    const FitOptions& options = {});

}  // namespace graphcvt
