// SPDX-License-Identifier: BSD-3-Clause
#include "FiberRangeGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

using fibersurfaces::Point2;
namespace fs = fibersurfaces;

namespace
{
const std::vector<Point2> UnitSquare = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
// A concave "C": the notch (0.3..1, 0.3..0.7) is outside.
const std::vector<Point2> CShape = { { 0, 0 }, { 1, 0 }, { 1, 0.3 }, { 0.3, 0.3 }, { 0.3, 0.7 },
  { 1, 0.7 }, { 1, 1 }, { 0, 1 } };
}

TEST(RangeGeometry, SegmentDistanceByHand)
{
  EXPECT_DOUBLE_EQ(fs::SegmentDistanceSquared({ 0.5, 1.0 }, { 0, 0 }, { 1, 0 }), 1.0);
  // Beyond an end point: distance to that end point (3-4-5 triangle).
  EXPECT_DOUBLE_EQ(fs::SegmentDistanceSquared({ 4.0, 4.0 }, { 0, 0 }, { 1, 0 }), 25.0);
  // Degenerate segment is a point.
  EXPECT_DOUBLE_EQ(fs::SegmentDistanceSquared({ 3.0, 4.0 }, { 0, 0 }, { 0, 0 }), 25.0);
}

TEST(RangeGeometry, SignedDistanceConvexByHand)
{
  EXPECT_DOUBLE_EQ(fs::SignedDistance(UnitSquare, true, { 0.5, 0.5 }), -0.5);
  EXPECT_DOUBLE_EQ(fs::SignedDistance(UnitSquare, true, { 0.25, 0.5 }), -0.25);
  EXPECT_DOUBLE_EQ(fs::SignedDistance(UnitSquare, true, { 2.0, 0.5 }), 1.0);
  EXPECT_DOUBLE_EQ(fs::SignedDistance(UnitSquare, true, { 2.0, 2.0 }), std::sqrt(2.0));
  // On the boundary: zero, and counted outside (not negative).
  EXPECT_EQ(fs::SignedDistance(UnitSquare, true, { 1.0, 0.5 }), 0.0);
}

TEST(RangeGeometry, SignedDistanceConcaveByHand)
{
  // Inside the notch: outside the polygon, 0.2 from the notch floor and ceiling.
  EXPECT_NEAR(fs::SignedDistance(CShape, true, { 0.8, 0.5 }), 0.2, 1e-15);
  // In the C's spine.
  EXPECT_NEAR(fs::SignedDistance(CShape, true, { 0.1, 0.5 }), -0.1, 1e-15);
  // Beyond the notch, to the right: nearest are the notch mouth corners.
  EXPECT_NEAR(fs::SignedDistance(CShape, true, { 1.2, 0.5 }), std::hypot(0.2, 0.2), 1e-15);
}

TEST(RangeGeometry, OrientationDoesNotChangeSign)
{
  std::vector<Point2> reversed(UnitSquare.rbegin(), UnitSquare.rend());
  for (const Point2& p : { Point2{ 0.3, 0.6 }, Point2{ 1.5, 0.2 }, Point2{ -0.1, -0.1 } })
  {
    EXPECT_DOUBLE_EQ(
      fs::SignedDistance(UnitSquare, true, p), fs::SignedDistance(reversed, true, p));
  }
  EXPECT_GT(fs::TwiceSignedArea(UnitSquare), 0.0);
  EXPECT_LT(fs::TwiceSignedArea(reversed), 0.0);
}

TEST(RangeGeometry, SelfIntersectingUsesEvenOdd)
{
  // A pentagram: the central pentagon is covered twice, so even-odd says outside.
  std::vector<Point2> star;
  for (int k = 0; k < 5; ++k)
  {
    const double a = M_PI / 2 + k * 4 * M_PI / 5;
    star.push_back({ std::cos(a), std::sin(a) });
  }
  EXPECT_FALSE(fs::IsInside(star, { 0.0, 0.0 }));
  // A point in a tip is inside.
  EXPECT_TRUE(fs::IsInside(star, { 0.0, 0.8 }));
  // A bow tie: both lobes inside.
  const std::vector<Point2> bowTie = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } };
  EXPECT_TRUE(fs::IsInside(bowTie, { 0.1, 0.5 }));
  EXPECT_TRUE(fs::IsInside(bowTie, { 0.9, 0.5 }));
  EXPECT_FALSE(fs::IsInside(bowTie, { 0.5, 0.1 }));
}

TEST(RangeGeometry, VertexOnTheTestRayCountsOnce)
{
  // The ray from (0, 0.5) towards +x passes exactly through the vertex (1, 0.5) of a diamond.
  const std::vector<Point2> diamond = { { 0.5, 0 }, { 1, 0.5 }, { 0.5, 1 }, { 0, 0.5 } };
  EXPECT_TRUE(fs::IsInside(diamond, { 0.5, 0.5 }));
  EXPECT_FALSE(fs::IsInside(diamond, { -0.5, 0.5 }));
  // A vertex that only touches the ray from below (a spike) counts zero or two times.
  const std::vector<Point2> spike = { { 0, 0 }, { 2, 0 }, { 1.5, 0.5 }, { 1, 0.2 }, { 0, 0.5 } };
  EXPECT_FALSE(fs::IsInside(spike, { 0.5, 0.5 }));
}

TEST(RangeGeometry, ChordCrossings)
{
  double s = -1;
  ASSERT_TRUE(fs::ChordCrossesSegment({ 0, 0 }, { 2, 0 }, { 1, -1 }, { 1, 1 }, &s));
  EXPECT_DOUBLE_EQ(s, 0.5);
  EXPECT_FALSE(fs::ChordCrossesSegment({ 0, 0 }, { 0.9, 0 }, { 1, -1 }, { 1, 1 }, &s));
  // Touching an end point counts.
  ASSERT_TRUE(fs::ChordCrossesSegment({ 0, 1 }, { 2, 1 }, { 1, -1 }, { 1, 1 }, &s));
  EXPECT_DOUBLE_EQ(s, 0.5);
  // Collinear overlap: first touching point.
  ASSERT_TRUE(fs::ChordCrossesSegment({ 0, 0 }, { 4, 0 }, { 1, 0 }, { 3, 0 }, &s));
  EXPECT_DOUBLE_EQ(s, 0.25);
  // Parallel, apart.
  EXPECT_FALSE(fs::ChordCrossesSegment({ 0, 0 }, { 4, 0 }, { 1, 1 }, { 3, 1 }, &s));
  // Polyline: the first of two crossings.
  const std::vector<Point2> zigzag = { { 1, -1 }, { 1, 1 }, { 3, -1 }, { 3, 1 } };
  std::size_t segment = 99;
  EXPECT_DOUBLE_EQ(fs::FirstChordCrossing(zigzag, false, { 0, 0 }, { 4, 0 }, &segment), 0.25);
  EXPECT_EQ(segment, 0u);
  EXPECT_LT(fs::FirstChordCrossing(zigzag, false, { 0, 5 }, { 4, 5 }), 0.0);
}

TEST(RangeGeometry, RangeMapWidensConstantFields)
{
  const double constant[2] = { 5.0, 5.0 };
  const double normal[2] = { -2.0, 2.0 };
  const auto map = fs::FiberRangeMap::FromDataRange(constant, normal);
  EXPECT_NEAR(map.Normalise(0, 5.0), 0.5, 1e-9);
  EXPECT_EQ(map.Max[0], 5.0 + 5e-6);
  EXPECT_GT(map.Width[0], 0.0);
  EXPECT_NEAR(map.Width[0], 2 * 5.0 * 1e-6, 1e-15);
  EXPECT_DOUBLE_EQ(map.Normalise(1, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(map.Denormalise(1, map.Normalise(1, 1.25)), 1.25);
  // Tiny but non-zero ranges are kept as they are.
  const double tiny[2] = { 1.0, 1.0 + 1e-9 };
  const auto tinyMap = fs::FiberRangeMap::FromDataRange(tiny, tiny);
  EXPECT_NEAR(tinyMap.Width[0], 1e-9, 1e-15);
  EXPECT_EQ(tinyMap.Max[0], 1.0 + 1e-9);
  // A subnormal width would vanish when halved (found by FuzzFieldPair): widened as constant.
  const double subnormal[2] = { 0.0, 4.9e-324 };
  const auto subnormalMap = fs::FiberRangeMap::FromDataRange(subnormal, subnormal);
  EXPECT_NEAR(subnormalMap.Normalise(0, 0.0), 0.5, 1e-9);
  EXPECT_TRUE(std::isfinite(subnormalMap.Normalise(0, 4.9e-324)));
  // Ranges wider than the largest double stay finite (halved arithmetic).
  const double huge[2] = { -1e308, 1e308 };
  const auto hugeMap = fs::FiberRangeMap::FromDataRange(huge, huge);
  EXPECT_EQ(hugeMap.Normalise(0, 1e308), 1.0);
  EXPECT_EQ(hugeMap.Denormalise(0, 0.0), -1e308);
  // A constant at the end of the double range: widened without overflowing (FuzzFieldPair).
  const double lowest[2] = { -1.7976931348623157e308, -1.7976931348623157e308 };
  const auto lowestMap = fs::FiberRangeMap::FromDataRange(lowest, lowest);
  EXPECT_TRUE(std::isfinite(lowestMap.Min[0]));
  const double u = lowestMap.Normalise(0, lowest[0]);
  EXPECT_TRUE(u >= 0.0 && u <= 1.0) << u;
  // Non-finite ranges fall back to [0, 1].
  const double bad[2] = { NAN, 1.0 };
  const auto badMap = fs::FiberRangeMap::FromDataRange(bad, bad);
  EXPECT_EQ(badMap.Min[0], 0.0);
  EXPECT_EQ(badMap.Width[0], 1.0);
}

TEST(RangeGeometry, ClosestPointOnSegmentMatchesTheDistance)
{
  using fibersurfaces::Point2;
  const Point2 a = { 0.0, 0.0 }, b = { 4.0, 0.0 };
  EXPECT_EQ(fibersurfaces::ClosestPointOnSegment({ 1.0, 3.0 }, a, b), (Point2{ 1.0, 0.0 }));
  EXPECT_EQ(fibersurfaces::ClosestPointOnSegment({ -2.0, 1.0 }, a, b), a); // clamped to an end
  EXPECT_EQ(fibersurfaces::ClosestPointOnSegment({ 9.0, -1.0 }, a, b), b);
  EXPECT_EQ(fibersurfaces::ClosestPointOnSegment({ 5.0, 5.0 }, a, a), a); // a point
  const Point2 p = { 2.5, -1.5 }, c = { 1.0, 2.0 };
  const Point2 q = fibersurfaces::ClosestPointOnSegment(p, a, c);
  EXPECT_NEAR((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]),
    fibersurfaces::SegmentDistanceSquared(p, a, c), 1e-12);
}
