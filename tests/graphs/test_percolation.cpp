#include "thicket/graphs/percolation.hpp"

#include <gtest/gtest.h>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

using Image = std::array<std::int32_t, 3>;

// A ring 0-1-2-3-0 whose closing contact (0, 3) reaches grain 3 through the given image.
ForceNetwork ring_of_four(Image closing_image) {
  return testing::network_of(4, std::vector<ContactRecord>{
                                    {.i = 0, .j = 1, .normal_contact = 1.0},
                                    {.i = 1, .j = 2, .normal_contact = 1.0},
                                    {.i = 2, .j = 3, .normal_contact = 1.0},
                                    {.i = 0, .j = 3, .image = closing_image, .normal_contact = 1.0},
                                });
}

TEST(Percolation, RingClosingThroughTheXBoundaryPercolatesInXOnly) {
  const ForceNetwork network = ring_of_four({-1, 0, 0});
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{true, false, false}));
  const std::vector<ClusterWrapping> wrapping = wrapping_clusters(network);
  ASSERT_EQ(wrapping.size(), 1u);
  EXPECT_EQ(wrapping[0].grains, 4u);
  EXPECT_EQ(wrapping[0].windings, (std::vector<ImageVector>{{1, 0, 0}}));
}

TEST(Percolation, RingClosingInsideTheBoxPercolatesNowhere) {
  const ForceNetwork network = ring_of_four({0, 0, 0});
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{false, false, false}));
  EXPECT_TRUE(wrapping_clusters(network).empty());
}

// A chain that crosses the x boundary (one contact through an image) spans the box as a bounding
// box would see it, but it has no cycle, so it does not wrap.
TEST(Percolation, ATreeCrossingTheBoundaryDoesNotWrap) {
  const ForceNetwork network = testing::network_of(3, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .image = {1, 0, 0}, .normal_contact = 1.0},
                                                          {.i = 1, .j = 2, .image = {0, 1, 0}, .normal_contact = 1.0},
                                                      });
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{false, false, false}));
}

// Grain 1 sits across the x boundary from both 0 and 2: contacts (0, 1) and (2, 1) both reach
// it through image +x. Walking 1 -> 2 runs against the orientation of (2, 1), so the image is
// subtracted and the ring comes back without winding; adding it regardless would give 2x.
TEST(Percolation, OrientationOfEachContactIsRespected) {
  const ForceNetwork network = testing::network_of(4, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .image = {1, 0, 0}, .normal_contact = 1.0},
                                                          {.i = 2, .j = 1, .image = {1, 0, 0}, .normal_contact = 1.0},
                                                          {.i = 2, .j = 3, .normal_contact = 1.0},
                                                          {.i = 0, .j = 3, .normal_contact = 1.0},
                                                      });
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{false, false, false}));
}

// Through the Lees-Edwards y boundary the image (0, 1, 0) also shifts x by Delta, but the winding
// counts lattice images: the ring winds once in y and not in x.
TEST(Percolation, RingThroughTheLeesEdwardsBoundaryWindsInYOnly) {
  const ForceNetwork network = ring_of_four({0, 1, 0});
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(wrapping_clusters(network).at(0).windings, (std::vector<ImageVector>{{0, 1, 0}}));
}

TEST(Percolation, ViewsAndSeparateClustersWrapIndependently) {
  // Ring 0..3 wraps in z through a strong closing contact; pair 4-5 touches twice (two images
  // in z and x together: a two-grain cycle winding (1, 0, 1)).
  const ForceNetwork network = testing::network_of(6, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .normal_contact = 1.0},
                                                          {.i = 1, .j = 2, .normal_contact = 1.0},
                                                          {.i = 2, .j = 3, .normal_contact = 1.0},
                                                          {.i = 0, .j = 3, .image = {0, 0, 1}, .normal_contact = 0.1},
                                                          {.i = 4, .j = 5, .normal_contact = 1.0},
                                                          {.i = 4, .j = 5, .image = {1, 0, 1}, .normal_contact = 1.0},
                                                      });
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{true, false, true}));
  const std::vector<ClusterWrapping> wrapping = wrapping_clusters(network);
  ASSERT_EQ(wrapping.size(), 2u);
  EXPECT_EQ(wrapping[0].wraps, (std::array<bool, 3>{false, false, true}));
  EXPECT_EQ(wrapping[1].windings, (std::vector<ImageVector>{{1, 0, 1}}));
  // The closing contact of the ring is weak (theta = 0.1 / 0.85): the strong view of the ring
  // is an open chain and only the pair wraps.
  EXPECT_EQ(percolating_axes(strong_network(network)), (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(wrapping_clusters(strong_network(network)).size(), 1u);
}

TEST(Percolation, AGrainTouchingItsOwnImageWraps) {
  const ForceNetwork network = testing::network_of(1, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 0, .image = {0, 0, 1}, .normal_contact = 1.0},
                                                      });
  EXPECT_EQ(percolating_axes(network), (std::array<bool, 3>{false, false, true}));
}

}  // namespace
}  // namespace thicket::graphs
