#include "graphcvt/centring_fit.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "graphcvt/graph.h"
#include "graphcvt/rigid_shape.h"
#include "graphcvt/soup_tree.h"

namespace graphcvt {

namespace {

// The normal equations of C (centring_fit.h) over the free joints; blocks that touch a fixed joint go to the
// right-hand side.
class NormalEquations {
 public:
  NormalEquations(const Points& X, const std::vector<bool>& is_fixed) : X_(X), unknown_(X.rows(), -1) {
    int n = 0;
    for (Eigen::Index j = 0; j < X.rows(); ++j)
      if (!is_fixed[j]) unknown_[j] = n++;
    rhs_ = Eigen::VectorXd::Zero(3 * n);
  }

  // Adds w r^T r for the residual r = M (sum_a c_a x_a - t), a sum over (joint, coefficient) pairs.
  void add_residual(const std::vector<std::pair<int, double>>& terms, const Eigen::Matrix3d& MtM, const Vec3& t,
                    double w) {
    for (const auto& [a, ca] : terms) {
      if (unknown_[a] < 0) continue;
      Vec3 r = MtM * t;
      for (const auto& [b, cb] : terms) {
        if (unknown_[b] < 0) {
          r -= MtM * (cb * X_.row(b).transpose());
          continue;
        }
        for (int u = 0; u < 3; ++u)
          for (int v = 0; v < 3; ++v)
            if (MtM(u, v) != 0)
              triplets_.emplace_back(3 * unknown_[a] + u, 3 * unknown_[b] + v, w * ca * cb * MtM(u, v));
      }
      rhs_.segment<3>(3 * unknown_[a]) += w * ca * r;
    }
  }

  void factorise() {
    Eigen::SparseMatrix<double> A(rhs_.size(), rhs_.size());
    A.setFromTriplets(triplets_.begin(), triplets_.end());
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success) throw std::runtime_error("centring fit: the joint system is singular");
  }

  // Adds w r^T r for r = (x_j - x_i) - t to the right-hand side only: the matrix part is the same for every t and
  // was added with t = 0 before factorise().
  void add_target(Eigen::VectorXd& rhs, int j, int i, const Vec3& t, double w) const {
    if (unknown_[j] >= 0) rhs.segment<3>(3 * unknown_[j]) += w * t;
    if (unknown_[i] >= 0) rhs.segment<3>(3 * unknown_[i]) -= w * t;
  }

  // Adds w r^T r for r = x_i - t to the right-hand side only (its matrix part added with t = 0).
  void add_pull(Eigen::VectorXd& rhs, int i, const Vec3& t, double w) const {
    if (unknown_[i] >= 0) rhs.segment<3>(3 * unknown_[i]) += w * t;
  }

  Eigen::VectorXd zero_rhs() const { return Eigen::VectorXd::Zero(rhs_.size()); }

  // @returns the joints that solve the factorised system with `extra` added to its right-hand side (fixed joints
  // as they were)
  Points solve(const Eigen::VectorXd& extra) const {
    const Eigen::VectorXd x = ldlt_.solve(rhs_ + extra);
    Points result = X_;
    for (Eigen::Index j = 0; j < X_.rows(); ++j)
      if (unknown_[j] >= 0) result.row(j) = x.segment<3>(3 * unknown_[j]).transpose();
    return result;
  }

 private:
  const Points& X_;
  std::vector<int> unknown_;
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::VectorXd rhs_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

double largest_move(const Points& a, const Points& b) { return (a - b).rowwise().norm().maxCoeff(); }

// The pose prior's part of C: sum_i |x_i - (s R x0_i + t)|^2, the start moved by the similarity that fits it best to
// X (Umeyama), unweighted.
double pose_energy(const Points& X, const Points& rest) {
  const Eigen::Matrix4d similarity = Eigen::umeyama(rest.transpose(), X.transpose(), true);
  const Points moved = ((rest * similarity.topLeftCorner<3, 3>().transpose()).rowwise() +
                        similarity.topRightCorner<3, 1>().transpose());
  return (X - moved).squaredNorm();
}

// The cells the centring asks of (centring_fit.h): each sample's Voronoi cell in the mesh, with cell_reach cut
// across its bone to the square prism of half-side cell_reach about it, so that the bulk beyond a limb's root does
// not draw the limb in. A segment none of whose samples' cut cells holds mesh (a bone far off) keeps whole cells,
// which draw it in.
std::vector<CellMoments> centring_cells(const Domain& domain, const FitOptions& options, const Points& X,
                                        const Segments& E, const Samples& samples, const Points& P) {
  if (!(options.cell_reach > 0)) return clipped_cells(domain, P, options.method, options.threads);
  CellCuts cuts;
  cuts.reach.assign(P.rows(), options.cell_reach);
  cuts.axes.resize(P.rows(), 3);
  for (std::size_t k = 0; k < samples.size(); ++k)
    cuts.axes.row(k) = (X.row(E(samples.edge[k], 1)) - X.row(E(samples.edge[k], 0))).normalized();
  std::vector<CellMoments> cells = clipped_cells(domain, P, options.method, options.threads, cuts);
  std::vector<bool> reaches(E.rows(), false);  // a segment with some sample whose cut cell holds mesh
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cells[k].mass > 0) reaches[samples.edge[k]] = true;
  std::vector<bool> uncut(cells.size(), false);  // the samples of those that reach nothing, whose cells are redone
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!reaches[samples.edge[k]]) cuts.reach[k] = 0, uncut[k] = true;
  if (std::find(uncut.begin(), uncut.end(), true) == uncut.end()) return cells;
  const std::vector<CellMoments> whole = clipped_cells(domain, P, options.method, options.threads, cuts, uncut);
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (uncut[k]) cells[k] = whole[k];
  return cells;
}

// Bones end inside the body: a joint the fit leaves outside the mesh (winding number 0) moves to just inside the
// nearest point of the surface, h/4 past it (or h/8, h/16 where the mesh is thinner there), or else towards the
// centroid of its nearest sample's cell, just past the point where that path enters the mesh (found by bisection).
void move_joints_inside(const Domain& domain, const Segments& E, const Samples& samples, double h,
                        const FitOptions& options, const std::vector<bool>& is_fixed, Points& X) {
  const auto inside = [&](const Vec3& y) { return domain.tree->winding_number(domain.corners, y) != 0; };
  std::vector<bool> on_a_segment(X.rows(), false);  // a joint no segment uses is no part of the rig: it stays
  for (Eigen::Index e = 0; e < E.rows(); ++e) on_a_segment[E(e, 0)] = on_a_segment[E(e, 1)] = true;
  std::vector<int> outside;
  for (Eigen::Index j = 0; j < X.rows(); ++j)
    if (!is_fixed[j] && on_a_segment[j] && !inside(X.row(j).transpose())) outside.push_back(static_cast<int>(j));
  if (outside.empty()) return;
  const Points P = sample_positions(X, E, samples);
  const std::vector<CellMoments> cells = clipped_cells(domain, P, options.method, options.threads);
  // Never onto a neighbour (both ends of a bone may share the nearest cell, or the nearest point): a bone must keep
  // its length.
  const auto onto_neighbour = [&](int j, const Vec3& moved) {
    for (Eigen::Index e = 0; e < E.rows(); ++e)
      if ((E(e, 0) == j || E(e, 1) == j) && (X.row(E(e, 0) == j ? E(e, 1) : E(e, 0)).transpose() - moved).norm() < 1e-3)
        return true;
    return false;
  };
  for (int j : outside) {
    const Vec3 from = X.row(j), nearest_point = domain.tree->closest_point(domain.corners, from);
    const Vec3 inwards = (nearest_point - from).normalized();
    bool moved = false;
    for (double depth : {h / 4, h / 8, h / 16}) {
      const Vec3 candidate = nearest_point + depth * inwards;
      if (inwards.allFinite() && inside(candidate) && !onto_neighbour(j, candidate)) {
        X.row(j) = candidate.transpose();
        moved = true;
        break;
      }
    }
    if (moved) continue;
    int nearest = -1;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const int e = samples.edge[k];
      if ((E(e, 0) != j && E(e, 1) != j) || !(cells[k].mass > 0)) continue;
      if (nearest < 0 || (P.row(k) - X.row(j)).squaredNorm() < (P.row(nearest) - X.row(j)).squaredNorm())
        nearest = static_cast<int>(k);
    }
    if (nearest < 0) continue;
    const Vec3 to = cells[nearest].centroid_or(from);
    if (!inside(to)) continue;
    double out = 0, in = 1;  // the path from -> to is outside at `out` and inside at `in`
    for (int step = 0; step < 30; ++step) (inside(from + 0.5 * (out + in) * (to - from)) ? in : out) = 0.5 * (out + in);
    const Vec3 past_entry = from + std::min(0.98, in + 0.02) * (to - from);  // never all the way to the centroid
    if (!onto_neighbour(j, past_entry)) X.row(j) = past_entry.transpose();
  }
}

// What sample k asks of its bone (centring_fit.h): P_k, the weight and the target c_k; weight 0 for a sample
// whose cell misses the mesh, which pulls nowhere. h is the sampling interval.
struct SamplePull {
  Eigen::Matrix3d projection;
  double weight = 0;
  Vec3 centroid;
};

SamplePull sample_pull(const Domain& domain, const Points& X, const Segments& E, const Samples& samples,
                       const std::vector<std::vector<int>>& neighbours, const Points& P, const CellMoments& cell,
                       std::size_t k, double h, const FitOptions& options) {
  SamplePull pull;
  if (!(cell.mass > 0)) return pull;
  const int i = E(samples.edge[k], 0), j = E(samples.edge[k], 1);
  const double lambda = samples.lambda[k];
  const Vec3 u = (X.row(j) - X.row(i)).normalized();
  const bool terminal = (lambda == 1.0 && neighbours[i].size() == 1) || (lambda == 0.0 && neighbours[j].size() == 1);
  // A sample outside the mesh is drawn all the way to its centroid, which is inside: bones end in the body.
  const bool outside = domain.tree && domain.tree->winding_number(domain.corners, P.row(k).transpose()) == 0;
  // A link is no bone: it ties a child to the ancestor it is not glued to (fit_bones). Inside the mesh its samples
  // are centred as a bone's are and hold the child's part in place; outside, the link crosses empty space where
  // the rig does (the Zebra's Body bone starts below the belly and is tied to the legs from there), and drawing it
  // in would lift the whole rig. So a link's samples outside the mesh pull nowhere.
  if (outside && !options.labelling.empty() && !options.labelling[samples.edge[k]]) return pull;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  pull.projection = terminal || outside ? I : Eigen::Matrix3d(I - (1 - options.axial_weight) * u * u.transpose());
  // Every sample with a cell counts the same (each stands for h of bone), so that thin limbs have as much say per
  // length as the bulk of the body.
  pull.weight = (outside ? options.outside_weight : 1.0) / static_cast<double>(samples.size());
  pull.centroid = cell.centroid_or(P.row(k).transpose());
  // A terminal sample's cell reaches back along its bone only to the middle between it and the sample before, h/2;
  // so its centroid is the sample itself when the mesh goes on h/2 beyond it, and the limb would end h/2 short of
  // its end (along an even cross-section ending at L: t = (t - h/2 + L) / 2 gives t = L - h/2). The target moved
  // h/4 outwards along the bone puts that fixed point at the end: t = (t - h/2 + L) / 2 + h/4 gives t = L.
  if (terminal) pull.centroid += (h / 4) * (lambda == 1.0 ? Vec3(-u) : u);
  return pull;
}

// Align First's steps at most: four parameters, each step moving no joint more than h, settle within a few dozen
// steps where they settle at all. Where they do not, they creep, and the fixed point ends about as well from where 50
// steps leave them: of the 130 cases of docs/accuracy.md four ran to 200 (the Cat's cross case 8.2 s, now 1.2 s;
// the Stegosaurus's J 3.94% -> 3.58% of D, the Parasaurolophus's 4.15% -> 4.33%), and the means stay 1.97%, 2.42%.
constexpr int align_iterations = 50;

// The graph moved as a whole, before the fixed point: x_i = o + s (x0_i - o) + t, one scale s and a translation t
// about the start's centroid o, chosen by the same centring with the cells re-clipped at each step (the paper's
// initialisation by bounding boxes, section 5, done by the cells themselves): a 4 by 4 least-squares problem per
// step, with the damping and the trust region of the fixed point. s stays within [1/4, 4]. (Per-axis scales were
// tried and fitted the self cases worse: docs/accuracy.md.)
// @returns the moved joints, or an empty matrix if `observe` cancelled
Points aligned_as_a_whole(const Domain& domain, const Points& start, const Segments& E, const Samples& samples,
                          double h, const FitOptions& options, const std::vector<std::vector<int>>& neighbours,
                          const std::function<bool(int, int, double, double)>& observe, int& iteration,
                          FitResult& result) {
  const Vec3 o = start.colwise().mean().transpose();
  const Points Y = start.rowwise() - o.transpose();
  const Points Y_samples = sample_positions(Y, E, samples);
  using Parameters = Eigen::Vector4d;  // s, t
  Parameters theta(1, 0, 0, 0);
  const auto place = [&](const Parameters& q) { return Points((q[0] * Y).rowwise() + (o + q.tail<3>()).transpose()); };
  Points X = start;
  for (int step = 1; step <= std::min(options.max_iterations, align_iterations); ++step) {
    ++iteration;
    const Points P = sample_positions(X, E, samples);
    const std::vector<CellMoments> cells = centring_cells(domain, options, X, E, samples, P);
    ++result.evaluations;
    Eigen::Matrix4d M = options.damping * Eigen::Matrix4d::Identity();
    Parameters b = options.damping * theta;
    double value = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const SamplePull pull = sample_pull(domain, X, E, samples, neighbours, P, cells[k], k, h, options);
      if (pull.weight == 0) continue;
      Eigen::Matrix<double, 3, 4> J;  // p_k = o + J theta
      J << Y_samples.row(k).transpose(), Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d PtP = pull.projection.transpose() * pull.projection;
      M += pull.weight * J.transpose() * PtP * J;
      b += pull.weight * J.transpose() * PtP * (pull.centroid - o);
      value += pull.weight * (pull.projection * (P.row(k).transpose() - pull.centroid)).squaredNorm();
    }
    Parameters next = M.ldlt().solve(b);
    next[0] = std::clamp(next[0], 0.25, 4.0);
    if (!next.allFinite()) throw std::runtime_error("centring fit: the alignment gave non-finite parameters");
    double move = largest_move(place(next), X);
    if (move > h) {
      next = theta + (h / move) * (next - theta);
      move = h;
    }
    theta = next;
    X = place(theta);
    if (!observe(0, iteration, value, move)) return Points();
    if (move < options.move_tolerance) break;
  }
  return X;
}

}  // namespace

Points centring_fit(const Domain& domain, const Points& start, const Segments& E, double h, const FitOptions& options,
                    const std::vector<bool>& is_fixed, const std::function<bool(int, int, double, double)>& observe,
                    Samples& samples, FitResult& result) {
  const std::vector<std::vector<int>> neighbours = joint_neighbours(static_cast<int>(start.rows()), E);
  int shape_terms = 0;
  for (const auto& ring : neighbours) shape_terms += static_cast<int>(ring.size());
  const double shape_weight = shape_terms > 0 ? options.shape_weight / shape_terms : 0;
  const double pose_weight = options.pose_weight / static_cast<double>(start.rows());
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  int iteration = 0;
  // With options.align (and no fixed joint) the graph first moves as a whole; where it lands is the rest shape.
  Points rest = start;
  if (options.align && std::find(is_fixed.begin(), is_fixed.end(), true) == is_fixed.end()) {
    samples = sample_graph(start, E, h);
    rest = aligned_as_a_whole(domain, start, E, samples, h, options, neighbours, observe, iteration, result);
    if (rest.rows() == 0) {
      samples = sample_graph(start, E, h);
      return start;
    }
  }
  if (!options.move_joints) {  // Align First alone
    samples = sample_graph(rest, E, h);
    return rest;
  }
  Points X = rest;
  SampleCountRounds counts_so_far;
  // Rounds as in the paper's section 4.1: the lambdas stay fixed while the fixed point runs, so that the samples
  // move continuously with the joints; then the graph is re-sampled, until the sample counts settle, or come back
  // to those of an earlier round: a bone whose length sits at a multiple of h gains and loses a sample in turn
  // (the Parasaurolophus's cross case cycled through 8 rounds, 638 iterations; 471 with the cycle stopped).
  for (int round = 0; round < options.max_rounds; ++round) {
    samples = sample_graph(X, E, h);
    if (counts_so_far.seen_before(samples_per_segment(samples, static_cast<int>(E.rows())))) break;
    ++result.rounds;
    double radius = h, previous_value = std::numeric_limits<double>::infinity();  // the trust region, below
    for (int step = 1; step <= options.max_iterations; ++step) {
      ++iteration;
      const Points P = sample_positions(X, E, samples);
      const std::vector<CellMoments> cells = centring_cells(domain, options, X, E, samples, P);
      ++result.evaluations;

      NormalEquations system(X, is_fixed);
      double value = 0;
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const SamplePull pull = sample_pull(domain, X, E, samples, neighbours, P, cells[k], k, h, options);
        if (pull.weight == 0) continue;
        const int i = E(samples.edge[k], 0), j = E(samples.edge[k], 1);
        const double lambda = samples.lambda[k];
        system.add_residual({{i, lambda}, {j, 1 - lambda}}, pull.projection.transpose() * pull.projection,
                            pull.centroid, pull.weight);
        value += pull.weight * (pull.projection * (P.row(k).transpose() - pull.centroid)).squaredNorm();
      }
      // The priors' matrix parts (their targets follow the joints, below) and the damping.
      for (std::size_t i = 0; i < neighbours.size(); ++i)
        for (int j : neighbours[i])
          system.add_residual({{j, 1.0}, {static_cast<int>(i), -1.0}}, I, Vec3::Zero(), shape_weight);
      for (Eigen::Index i = 0; i < X.rows(); ++i) {
        system.add_residual({{static_cast<int>(i), 1.0}}, I, Vec3::Zero(), pose_weight);
        system.add_residual({{static_cast<int>(i), 1.0}}, I, X.row(i).transpose(), options.damping);
      }
      value += options.shape_weight *
               rigid_shape_energy(X, rest, neighbours, best_frame(X, rest, neighbours, options.local_scale));
      if (pose_weight > 0) value += pose_weight * pose_energy(X, rest);
      system.factorise();

      // With the cells fixed, alternate the local step (rotations and scale of rigid_shape.h, the similarity of the
      // pose prior) and the linear solve, whose matrix does not depend on them, until the joints settle.
      Points next = X;
      for (int local = 0; local < options.local_iterations; ++local) {
        const RigidShapeFrame frame = best_frame(next, rest, neighbours, options.local_scale);
        Eigen::VectorXd targets = system.zero_rhs();
        for (std::size_t i = 0; i < neighbours.size(); ++i)
          for (int j : neighbours[i])
            system.add_target(targets, j, static_cast<int>(i),
                              frame.scale[i] * frame.rotation[i] * (rest.row(j) - rest.row(i)).transpose(),
                              shape_weight);
        if (pose_weight > 0) {
          const Eigen::Matrix4d similarity = Eigen::umeyama(rest.transpose(), next.transpose(), true);
          for (Eigen::Index i = 0; i < X.rows(); ++i)
            system.add_pull(
                targets, static_cast<int>(i),
                similarity.topLeftCorner<3, 3>() * rest.row(i).transpose() + similarity.topRightCorner<3, 1>(),
                pose_weight);
        }
        const Points solved = system.solve(targets);
        const double settled = largest_move(solved, next);
        next = solved;
        if (!(settled >= 0.1 * options.move_tolerance)) break;  // also leaves on NaN, caught below
      }
      if (!next.allFinite()) throw std::runtime_error("centring fit: a step gave non-finite joints");

      // A trust region: no joint moves farther than one sampling interval per evaluation of the cells, which keeps
      // the fixed point from overshooting where the centroids jump. Where it still overshoots, the step before this
      // one raised C: the radius halves, and doubles back up to h after each step that lowers C. (Without this, the
      // fixed point cycled on some rigs until max_iterations: docs/accuracy.md.)
      radius = value > previous_value ? 0.5 * radius : std::min(h, 2 * radius);
      previous_value = value;
      double move = largest_move(next, X);
      if (move > radius) {
        next = X + (radius / move) * (next - X);
        move = radius;
      }
      bool collapsed = false;
      for (Eigen::Index e = 0; e < E.rows() && !collapsed; ++e)
        collapsed = !((next.row(E(e, 1)) - next.row(E(e, 0))).norm() > 1e-9 * domain.bbox_diagonal());
      if (collapsed) {
        result.warnings.push_back("centring fit: a step would collapse a segment; the joints before it were kept");
        samples = sample_graph(X, E, h);
        return X;
      }
      X = next;
      if (!observe(round, iteration, value, move)) {
        samples = sample_graph(start, E, h);
        return start;
      }
      if (move < options.move_tolerance) break;
    }
  }
  samples = sample_graph(X, E, h);
  if (domain.tree) move_joints_inside(domain, E, samples, h, options, is_fixed, X);
  return X;
}

}  // namespace graphcvt
