// Pieces far from the rest of a soup (far_pieces.h): found by where they lie, and refused by a fit that moves joints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graphcvt/far_pieces.h"
#include "graphcvt/fit.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const Mesh body = box(Vec3(0, 0, 0), Vec3(1, 1, 2));

Mesh with_speck_at(double x) { return merged(body, box(Vec3(x, 0.5, 1), Vec3(x + 0.01, 0.51, 1.01))); }

TEST(far_pieces, a_speck_far_off_is_found_where_it_lies) {
  const auto far = far_pieces(with_speck_at(5).V, with_speck_at(5).T);
  ASSERT_TRUE(far);
  EXPECT_EQ(far->pieces, 1);
  EXPECT_EQ(far->triangles, 12);
  EXPECT_NEAR(far->area_share, 6e-4 / (10 + 6e-4), 1e-12);
  EXPECT_NEAR(far->box_growth, Vec3(5.01, 1, 2).norm() / Vec3(1, 1, 2).norm(), 1e-12);
  EXPECT_TRUE(far->around.isApprox(Vec3(5.005, 0.505, 1.005)));
}

TEST(far_pieces, a_speck_near_the_body_or_the_body_alone_is_no_far_piece) {
  EXPECT_FALSE(far_pieces(body.V, body.T));
  EXPECT_FALSE(far_pieces(with_speck_at(1.2).V, with_speck_at(1.2).T));  // within a quarter of the body's size
  // Two bodies alike far apart are both the soup's core: no piece is the stray (what the fit then does is its own).
  Mesh twins = merged(body, box(Vec3(10, 0, 0), Vec3(11, 1, 2)));
  EXPECT_FALSE(far_pieces(twins.V, twins.T));
}

TEST(far_pieces, a_fit_that_moves_joints_refuses_them_and_weights_alone_do_not) {
  Points X(2, 3);
  X << 0.5, 0.5, 0.3, 0.5, 0.5, 1.7;
  Segments E(1, 2);
  E << 0, 1;
  const Mesh specked = with_speck_at(5);
  FitOptions options;
  options.threads = 1;
  EXPECT_THAT([&] { fit_graph(specked.V, specked.T, X, E, options); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "1 piece of the mesh (12 triangles, 0.006% of its area) lies far from the rest, the largest around "
                  "(5.005, 0.505, 1.005): the fit sizes everything by the mesh's bounding box, which they make 2.24 "
                  "times as large; delete them, or leave them out of the fit")));
  options.move_joints = false;
  EXPECT_EQ(fit_graph(specked.V, specked.T, X, E, options).vertex_labels.size(), specked.V.rows());
}

}  // namespace
}  // namespace graphcvt::testing
