// SPDX-License-Identifier: BSD-3-Clause
// The representation's first polygon: a box around the densest region of the histogram.
#include "FiberDefaultPolygon.h"

#include <gtest/gtest.h>

#include <vector>

using fibersurfaces::DensestRegionBox;

TEST(DefaultPolygon, BoxAroundTheDenseRegionNotAnIsolatedSpike)
{
  // 10 x 10 bins over [0, 10] x [-5, 5]: a 3 x 3 block of 100 at bins (6..8, 1..3) and a
  // single spike of 500 at (1, 8). Blurred, the block's centre (7, 2) sums 900, the spike 500.
  std::vector<double> counts(100, 1.0);
  for (int j = 1; j <= 3; ++j)
  {
    for (int i = 6; i <= 8; ++i)
    {
      counts[i + 10 * j] = 100.0;
    }
  }
  counts[1 + 10 * 8] = 500.0;
  const double r1[2] = { 0.0, 10.0 }, r2[2] = { -5.0, 5.0 };
  const auto box = DensestRegionBox(counts.data(), 10, 10, r1, r2, 1);
  EXPECT_DOUBLE_EQ(box[0][0], 6.0); // bins 6..8 along value1: [6, 9]
  EXPECT_DOUBLE_EQ(box[1][0], 9.0);
  EXPECT_DOUBLE_EQ(box[0][1], -4.0); // bins 1..3 along value2: [-4, -1]
  EXPECT_DOUBLE_EQ(box[2][1], -1.0);
  // Counter-clockwise.
  const double area2 = (box[1][0] - box[0][0]) * (box[2][1] - box[1][1]);
  EXPECT_GT(area2, 0.0);
}

TEST(DefaultPolygon, ClampedToTheRangeAndFallsBackWhenEmpty)
{
  std::vector<double> counts(16, 0.0);
  counts[0] = 50.0; // the corner bin
  const double r1[2] = { 0.0, 4.0 }, r2[2] = { 0.0, 4.0 };
  // Blurred, bins (0..1, 0..1) all sum 50; the tie goes to (1, 1), nearest the middle, and
  // its box of 2 bins on each side is clamped to the range on every side.
  auto box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][0], 0.0);
  EXPECT_DOUBLE_EQ(box[0][1], 0.0);
  EXPECT_DOUBLE_EQ(box[2][0], 4.0);
  EXPECT_DOUBLE_EQ(box[2][1], 4.0);
  box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 0);
  EXPECT_DOUBLE_EQ(box[0][0], 1.0);
  EXPECT_DOUBLE_EQ(box[2][0], 2.0);

  std::fill(counts.begin(), counts.end(), 0.0);
  box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][0], 1.2);
  EXPECT_DOUBLE_EQ(box[2][0], 2.8);
  box = DensestRegionBox(nullptr, 0, 0, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][1], 1.2);
}

TEST(DefaultPolygon, UniformHistogramPicksTheMiddle)
{
  std::vector<double> counts(64, 7.0);
  const double r1[2] = { 0.0, 8.0 }, r2[2] = { 0.0, 8.0 };
  const auto box = DensestRegionBox(counts.data(), 8, 8, r1, r2, 1);
  // Interior bins all blur to 63; the nearest to the middle are 3 and 4 (tie: first found).
  EXPECT_GE(box[0][0], 2.0);
  EXPECT_LE(box[2][0], 6.0);
  EXPECT_GE(box[0][1], 2.0);
  EXPECT_LE(box[2][1], 6.0);
}
