// SPDX-License-Identifier: BSD-3-Clause
#include "FiberRangeGeometry.h"
#include "FiberTestHelpers.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>

using fibersurfaces::Point2;

namespace
{
/// SDF over data ranges [0, 10] x [-1, 1] (so normalising is not the identity).
struct Fixture
{
  vtkNew<vtkFiberPolygonSet> Polygons;
  vtkNew<vtkFiberSignedDistanceField> Field;
  vtkNew<fibertest::MessageCollector> Messages;
  Fixture(int resolution)
  {
    this->Field->SetPolygons(this->Polygons);
    this->Field->SetRange1(0.0, 10.0);
    this->Field->SetRange2(-1.0, 1.0);
    this->Field->SetResolution(resolution);
    this->Messages->Attach(this->Field);
  }
  int Add(std::vector<double> xy, bool closed = true)
  {
    return this->Polygons->AddPolygon(xy.data(), static_cast<int>(xy.size() / 2), closed);
  }
  float Texel(int p, int i, int j) const
  {
    return this->Field->GetPlane(p)[j * this->Field->GetResolution() + i];
  }
  /// The worst deviation of plane p from the exact double-precision signed distance.
  double MaxErrorAgainstExact(int p) const
  {
    const int r = this->Field->GetResolution();
    const auto map = fibersurfaces::FiberRangeMap::FromDataRange(
      this->Field->GetRange1(), this->Field->GetRange2());
    std::vector<Point2> verts;
    for (const Point2& v : this->Polygons->GetCleanVertices(p))
    {
      verts.push_back(map.Normalise(v));
    }
    const bool closed = this->Polygons->GetClosed(p);
    double worst = 0.0;
    for (int j = 0; j < r; ++j)
    {
      for (int i = 0; i < r; ++i)
      {
        // The same float texel centre the builder uses.
        const Point2 u = { (i + 0.5f) / r, (j + 0.5f) / r };
        const double exact =
          std::max(-2.0, std::min(2.0, fibersurfaces::SignedDistance(verts, closed, u)));
        worst = std::max(worst, std::abs(exact - this->Texel(p, i, j)));
      }
    }
    return worst;
  }
};
}

TEST(SignedDistanceField, HandComputedValuesOnASquare)
{
  Fixture f(4); // texel centres at 0.125, 0.375, 0.625, 0.875
  // Data square [2.5, 7.5] x [-0.5, 0.5] -> normalised [0.25, 0.75]^2.
  const int p = f.Add({ 2.5, -0.5, 7.5, -0.5, 7.5, 0.5, 2.5, 0.5 });
  ASSERT_EQ(f.Field->Update(), 1);
  EXPECT_NEAR(f.Texel(p, 1, 1), -0.125, 1e-7); // (0.375, 0.375): 0.125 inside from two edges
  EXPECT_NEAR(f.Texel(p, 2, 1), -0.125, 1e-7);
  EXPECT_NEAR(f.Texel(p, 0, 1), 0.125, 1e-7); // (0.125, 0.375): left of the left edge
  EXPECT_NEAR(f.Texel(p, 0, 0), std::hypot(0.125, 0.125), 1e-7); // diagonal to the corner
  EXPECT_NEAR(f.Texel(p, 3, 3), std::hypot(0.125, 0.125), 1e-7);
  EXPECT_TRUE(f.Field->GetPolygonValid(p));
}

TEST(SignedDistanceField, ExactAgainstDoublePrecisionReference)
{
  Fixture f(128);
  // Convex triangle, concave C, self-intersecting bow tie, open polyline.
  f.Add({ 1, -0.8, 9, -0.6, 5, 0.9 });
  f.Add({ 1, -0.9, 9, -0.9, 9, -0.3, 3, -0.3, 3, 0.3, 9, 0.3, 9, 0.9, 1, 0.9 });
  f.Add({ 1, -0.9, 9, 0.9, 9, -0.9, 1, 0.9 });
  f.Add({ 0.5, 0.0, 4.0, 0.8, 6.0, -0.7, 9.5, 0.2 }, false);
  ASSERT_EQ(f.Field->Update(), 4);
  for (int p = 0; p < 4; ++p)
  {
    // float arithmetic on coordinates in [0, 1]: a few ulps of 1.
    EXPECT_LT(f.MaxErrorAgainstExact(p), 2e-6) << "polygon " << p;
  }
  // Open polylines are unsigned.
  const float* open = f.Field->GetPlane(3);
  for (int t = 0; t < 128 * 128; ++t)
  {
    ASSERT_GE(open[t], 0.0f);
  }
}

TEST(SignedDistanceField, VertexExactlyOnATexelCentre)
{
  Fixture f(8);
  // Normalised vertex (0.3125, 0.5625) is the centre of texel (2, 4): data (3.125, 0.125).
  const int p = f.Add({ 3.125, 0.125, 8.0, 0.125, 8.0, 0.75 });
  f.Field->Update();
  EXPECT_EQ(f.Texel(p, 2, 4), 0.0f);
  EXPECT_LT(f.MaxErrorAgainstExact(p), 1e-6);
}

TEST(SignedDistanceField, PolygonPartlyAndFarOutsideTheRange)
{
  Fixture f(64);
  // Half of the square hangs out of [0, 10] on the left; one vertex is 1e8 range widths out.
  const int half = f.Add({ -5, -0.5, 5, -0.5, 5, 0.5, -5, 0.5 });
  const int far = f.Add({ 2, -0.5, 1e9, 0.0, 2, 0.5 });
  const int containing = f.Add({ -1e6, -1e6, 1e6, -1e6, 1e6, 1e6, -1e6, 1e6 });
  // Beyond 1e9 range widths double arithmetic is no longer exact enough (and 1e300 / 1e-9
  // is not even finite): refused with a warning rather than drawn wrong.
  const int tooFar = f.Add({ 2, -0.5, 1e30, 0.0, 2, 0.5 });
  ASSERT_EQ(f.Field->Update(), 3);
  EXPECT_LT(f.MaxErrorAgainstExact(half), 2e-6);
  EXPECT_LT(f.MaxErrorAgainstExact(far), 2e-6);
  EXPECT_FALSE(f.Field->GetPolygonValid(tooFar));
  EXPECT_TRUE(
    f.Messages->WarningContains("polygon 3 is ignored: a vertex lies more than 1e9 range widths"));
  // The whole range is deep inside the huge square: clamped at -MaximumDistance everywhere.
  for (int t = 0; t < 64 * 64; ++t)
  {
    ASSERT_EQ(f.Field->GetPlane(containing)[t], -2.0f);
  }
}

TEST(SignedDistanceField, OrientationIndependent)
{
  Fixture f(32);
  const int ccw = f.Add({ 1, -0.8, 9, -0.6, 5, 0.9 });
  const int cw = f.Add({ 5, 0.9, 9, -0.6, 1, -0.8 });
  f.Field->Update();
  for (int t = 0; t < 32 * 32; ++t)
  {
    // Same sign exactly; the magnitude may differ by float rounding of the reversed edges.
    ASSERT_EQ(f.Field->GetPlane(ccw)[t] < 0, f.Field->GetPlane(cw)[t] < 0);
    ASSERT_NEAR(f.Field->GetPlane(ccw)[t], f.Field->GetPlane(cw)[t], 1e-6);
  }
}

TEST(SignedDistanceField, InvalidPolygonsGiveNoSurfaceAndAWarning)
{
  Fixture f(16);
  const int good = f.Add({ 1, -0.8, 9, -0.6, 5, 0.9 });
  const int line = f.Add({ 1, 0, 2, 0, 3, 0 });
  const int nan = f.Add({ 1, 0, NAN, 0, 3, 1 });
  EXPECT_EQ(f.Field->Update(), 1);
  EXPECT_TRUE(f.Field->GetPolygonValid(good));
  EXPECT_FALSE(f.Field->GetPolygonValid(line));
  EXPECT_FALSE(f.Field->GetPolygonValid(nan));
  for (int t = 0; t < 16 * 16; ++t)
  {
    ASSERT_EQ(f.Field->GetPlane(line)[t], 2.0f);
    ASSERT_EQ(f.Field->GetPlane(nan)[t], 2.0f);
  }
  EXPECT_TRUE(f.Messages->WarningContains("polygon 1 is ignored: a closed polygon has zero area"));
  EXPECT_TRUE(f.Messages->WarningContains("polygon 2 is ignored: a vertex is NaN"));
  EXPECT_FALSE(f.Messages->WarningContains("intersects itself"));
}

TEST(SignedDistanceField, SelfIntersectingPolygonIsDrawnWithAWarning)
{
  // A bow tie is valid (even-odd inside) but most likely a mistake: built, and said so.
  Fixture f(32);
  const int bowTie = f.Add({ 1, -0.8, 9, 0.8, 9, -0.8, 1, 0.8 });
  EXPECT_EQ(f.Field->Update(), 1);
  EXPECT_TRUE(f.Field->GetPolygonValid(bowTie));
  EXPECT_TRUE(f.Messages->WarningContains("polygon 0 intersects itself"));
  EXPECT_LT(f.MaxErrorAgainstExact(bowTie), 2e-6);
}

TEST(SignedDistanceField, RebuildsOnlyWhenSomethingChanged)
{
  Fixture f(64);
  const int p = f.Add({ 1, -0.8, 9, -0.6, 5, 0.9 });
  f.Field->Update();
  const float before = f.Texel(p, 32, 32);
  f.Field->Update();
  EXPECT_EQ(f.Field->GetLastBuildMilliseconds(), 0.0);
  f.Polygons->SetVertex(p, 2, 5.0, 0.0); // the apex moves down: the centre gets closer to it
  f.Field->Update();
  EXPECT_NE(f.Texel(p, 32, 32), before);
  EXPECT_LT(f.MaxErrorAgainstExact(p), 2e-6);
  // A range change rebuilds too.
  f.Field->SetRange1(0.0, 20.0);
  f.Field->Update();
  EXPECT_LT(f.MaxErrorAgainstExact(p), 2e-6);
}

TEST(SignedDistanceField, BilinearSampleMatchesTexelsAndClampsAtBorders)
{
  Fixture f(4);
  const int p = f.Add({ 2.5, -0.5, 7.5, -0.5, 7.5, 0.5, 2.5, 0.5 });
  f.Field->Update();
  EXPECT_NEAR(f.Field->Sample(p, 0.375, 0.375), f.Texel(p, 1, 1), 1e-7);
  EXPECT_NEAR(f.Field->Sample(p, 0.5, 0.375), 0.5 * (f.Texel(p, 1, 1) + f.Texel(p, 2, 1)), 1e-7);
  EXPECT_NEAR(f.Field->Sample(p, 0.0, 0.0), f.Texel(p, 0, 0), 1e-7);
  EXPECT_NEAR(f.Field->Sample(p, 1.0, 1.0), f.Texel(p, 3, 3), 1e-7);

  vtkSmartPointer<vtkImageData> image = f.Field->ToImageData();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4);
  EXPECT_EQ(image->GetPointData()->GetArray("SignedDistance")->GetComponent(1 * 4 + 2, 0),
    f.Texel(p, 2, 1));
}
