// Sampling of segments (section 4.1, Fig. 7).
#include <gtest/gtest.h>

#include "graphcvt/sampling.h"

namespace graphcvt {
namespace {

TEST(sampling, terminal_joints_are_sampled_and_branch_joints_are_not) {
  Points X(3, 3);
  X << 0, 0, 0, 1, 0, 0, 1, 0.5, 0;  // a chain: 0 and 2 are terminal, 1 has valence 2
  Segments E(2, 2);
  E << 0, 1, 1, 2;
  const Samples s = sample_graph(X, E, 0.1);
  const Points P = sample_positions(X, E, s);
  int at_0 = 0, at_1 = 0, at_2 = 0;
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    at_0 += (P.row(k) - X.row(0)).norm() < 1e-12;
    at_1 += (P.row(k) - X.row(1)).norm() < 1e-12;
    at_2 += (P.row(k) - X.row(2)).norm() < 1e-12;
  }
  EXPECT_EQ(at_0, 1);
  EXPECT_EQ(at_1, 0);
  EXPECT_EQ(at_2, 1);
  // 10 intervals on the first segment (11 points less the branch joint), 5 on the second (6 less the branch).
  EXPECT_EQ(samples_per_segment(s, 2), (std::vector<int>{10, 5}));
}

TEST(sampling, spacing_is_at_most_h) {
  Points X(2, 3);
  X << 0, 0, 0, 1, 1, 1;
  Segments E(1, 2);
  E << 0, 1;
  const double h = 0.07;
  const Samples s = sample_graph(X, E, h);
  const Points P = sample_positions(X, E, s);
  for (Eigen::Index k = 1; k < P.rows(); ++k) EXPECT_LE((P.row(k) - P.row(k - 1)).norm(), h + 1e-12);
  for (double lambda : s.lambda) {
    EXPECT_GE(lambda, 0.0);
    EXPECT_LE(lambda, 1.0);
  }
}

TEST(sampling, short_segment_between_branches_gets_its_midpoint) {
  // A star 0-1, 1-2, 1-3 and 2-4, 2-5: segment 1-2 joins two branch joints and is shorter than h.
  Points X(6, 3);
  X << 0, 0, 0, 1, 0, 0, 1.01, 0, 0, 1, 1, 0, 2, 1, 0, 2, -1, 0;
  Segments E(5, 2);
  E << 0, 1, 1, 2, 1, 3, 2, 4, 2, 5;
  const Samples s = sample_graph(X, E, 0.1);
  EXPECT_EQ(samples_per_segment(s, 5)[1], 1);
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.edge[k] == 1) EXPECT_DOUBLE_EQ(s.lambda[k], 0.5);
}

TEST(sampling, tiny_h_is_refused_rather_than_a_fit_that_never_ends) {
  Points X(2, 3);
  X << 0, 0, 0, 1, 0, 0;
  Segments E(1, 2);
  E << 0, 1;
  EXPECT_EQ(sample_graph(X, E, 1.0 / 9999).size(), 10000u);  // the most
  EXPECT_THROW(sample_graph(X, E, 1.0 / 10001), std::invalid_argument);
  EXPECT_THROW(sample_graph(X, E, 1e-9), std::invalid_argument);
  EXPECT_THROW(sample_graph(X, E, 0), std::invalid_argument);
  EXPECT_THROW(sample_graph(X, E, std::nan("")), std::invalid_argument);
}

TEST(sampling, rounds_end_when_the_counts_come_back_to_any_earlier_round) {
  SampleCountRounds rounds;
  EXPECT_FALSE(rounds.seen_before({9, 5, 7}));
  EXPECT_FALSE(rounds.seen_before({8, 5, 7}));
  EXPECT_FALSE(rounds.seen_before({8, 4, 7}));
  EXPECT_TRUE(rounds.seen_before({8, 4, 7}));  // settled
  EXPECT_TRUE(rounds.seen_before({9, 5, 7}));  // a cycle back to the first round
  EXPECT_FALSE(rounds.seen_before({9, 5}));
}

}  // namespace
}  // namespace graphcvt
