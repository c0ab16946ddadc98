// SPDX-License-Identifier: BSD-3-Clause
// The reference tracer against closed-form fiber surfaces: Prism (P extruded along z) and
// Revolution (P revolved about z), with perspective and parallel cameras, closed polygons
// and open polylines, analytic fields and sampled ones (trilinear and cubic B-spline, both
// exact for the linear Prism fields away from the border).
#include "FiberClosedForms.h"
#include "FiberReferenceTracer.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberTestVolume.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fs = fibersurfaces;
using fs::Point2;
using fs::Vec3;

using fibertest::ClosedFormHit;
using fibertest::Inf;
using fibertest::PrismHit;
using fibertest::RevolutionHit;

namespace
{

struct Scene
{
  fs::ReferenceTracer Tracer;
  fs::TracerGrid Grid;
  std::vector<Point2> Polygon; // data units = normalised units here (range [-1,1] mapped)
  Scene(const std::vector<Point2>& polygon, double range1Lo, double range1Hi, bool closed = true)
  {
    const int dims[3] = { 17, 17, 17 };
    this->Grid = fs::TracerGrid::ForTestVolume(dims);
    const double r1[2] = { range1Lo, range1Hi };
    const double r2[2] = { -1.0, 1.0 };
    this->Tracer.RangeMap = fs::FiberRangeMap::FromDataRange(r1, r2);
    vtkNew<vtkFiberPolygonSet> set;
    std::vector<double> xy;
    for (const Point2& v : polygon)
    {
      xy.insert(xy.end(), { v[0], v[1] });
    }
    set->AddPolygon(xy.data(), static_cast<int>(polygon.size()), closed);
    this->Tracer.SetPolygons(set);
    this->Polygon = polygon;
    this->Tracer.Width = 64;
    this->Tracer.Height = 48;
    this->Tracer.StepVoxels = 0.02;
    this->Tracer.Camera.Position = { 3.0, 2.5, 2.0 };
    this->Tracer.Camera.FocalPoint = { 0.0, 0.0, 0.0 };
    this->Tracer.Camera.ViewUp = { 0.0, 0.0, 1.0 };
    this->Tracer.Camera.ViewAngle = 35.0;
  }
};

const std::vector<Point2> Arrow = { { -0.6, -0.5 }, { 0.6, -0.5 }, { 0.2, 0.0 }, { 0.6, 0.5 },
  { -0.6, 0.5 } };

/// Compares a trace with a closed form per pixel; returns the number of disagreeing pixels.
template <typename ClosedForm>
int Compare(const Scene& scene, const fs::TraceResult& result, ClosedForm closedForm,
  double tolerance, double* worst, int* hits, bool (*keep)(const Vec3&) = nullptr)
{
  int disagree = 0;
  *worst = 0.0;
  *hits = 0;
  for (int j = 0; j < result.Height; ++j)
  {
    for (int i = 0; i < result.Width; ++i)
    {
      Vec3 o, d;
      scene.Tracer.Camera.Ray(i + 0.5, j + 0.5, result.Width, result.Height, o, d);
      double t0 = 0, t1 = -1;
      double expected = Inf;
      if (fs::ReferenceTracer::ClipToGrid(scene.Grid, o, d, &t0, &t1))
      {
        expected = closedForm(o, d, t0, t1);
      }
      const double got = result.Distance[j * result.Width + i];
      if (keep && std::isfinite(expected) &&
        !keep({ o[0] + expected * d[0], o[1] + expected * d[1], o[2] + expected * d[2] }))
      {
        continue;
      }
      if (std::isfinite(expected) != std::isfinite(got))
      {
        ++disagree;
        continue;
      }
      if (std::isfinite(expected))
      {
        ++*hits;
        *worst = std::max(*worst, std::abs(expected - got));
        disagree += std::abs(expected - got) > tolerance;
      }
    }
  }
  return disagree;
}
}

TEST(ReferenceTracer, CameraRaysFollowVTKConventions)
{
  fs::TracerCamera camera;
  camera.Position = { 0, 0, 10 };
  camera.ViewAngle = 90.0;
  Vec3 o, d;
  camera.Ray(50, 25, 100, 50, o, d); // the centre of the image
  EXPECT_NEAR(d[2], -1.0, 1e-15);
  camera.Ray(50, 50, 100, 50, o, d); // top edge: 45 degrees up for a 90 degree view angle
  EXPECT_NEAR(d[1], -d[2], 1e-15);
  camera.Parallel = true;
  camera.ParallelScale = 2.0;
  camera.Ray(100, 50, 100, 50, o, d); // top right corner: (aspect * scale, scale)
  EXPECT_NEAR(o[0], 4.0, 1e-15);
  EXPECT_NEAR(o[1], 2.0, 1e-15);
  EXPECT_NEAR(d[2], -1.0, 1e-15);
}

TEST(ReferenceTracer, PrismAnalyticMatchesClosedForm)
{
  Scene scene(Arrow, -1.0, 1.0);
  const fs::AnalyticSampler field(fs::TestPreset::Prism);
  const fs::TraceResult result = scene.Tracer.Trace(field, scene.Grid);
  double worst;
  int hits;
  const int disagree = Compare(
    scene, result,
    [&](const Vec3& o, const Vec3& d, double t0, double t1) {
      return PrismHit(scene.Polygon, true, o, d, t0, t1).T;
    },
    1e-9, &worst, &hits);
  EXPECT_GT(hits, 500);
  EXPECT_LE(disagree, 2) << "worst " << worst; // a grazing double crossing inside one step
  EXPECT_LT(worst, 1e-9);

  // Normals: perpendicular to the hit segment, facing the camera.
  int checked = 0;
  for (int j = 0; j < result.Height; ++j)
  {
    for (int i = 0; i < result.Width; ++i)
    {
      const int pixel = j * result.Width + i;
      if (result.Polygon[pixel] < 0)
        continue;
      Vec3 o, d;
      scene.Tracer.Camera.Ray(i + 0.5, j + 0.5, result.Width, result.Height, o, d);
      double t0, t1;
      fs::ReferenceTracer::ClipToGrid(scene.Grid, o, d, &t0, &t1);
      const ClosedFormHit exact = PrismHit(scene.Polygon, true, o, d, t0, t1);
      if (std::abs(exact.T - result.Distance[pixel]) > 1e-9)
        continue;
      const Vec3& n = result.Normal[pixel];
      EXPECT_GT(std::abs(n[0] * exact.Normal[0] + n[1] * exact.Normal[1]), 0.9999);
      EXPECT_LE(n[0] * d[0] + n[1] * d[1] + n[2] * d[2], 0.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(ReferenceTracer, PrismParallelCameraAndOpenPolyline)
{
  Scene scene(Arrow, -1.0, 1.0, /*closed=*/false);
  scene.Tracer.Camera.Parallel = true;
  scene.Tracer.Camera.ParallelScale = 1.3;
  const fs::AnalyticSampler field(fs::TestPreset::Prism);
  const fs::TraceResult result = scene.Tracer.Trace(field, scene.Grid);
  double worst;
  int hits;
  const int disagree = Compare(
    scene, result,
    [&](const Vec3& o, const Vec3& d, double t0, double t1) {
      return PrismHit(scene.Polygon, false, o, d, t0, t1).T;
    },
    1e-9, &worst, &hits);
  EXPECT_GT(hits, 500);
  EXPECT_LE(disagree, 2) << "worst " << worst;
}

TEST(ReferenceTracer, PrismSampledTrilinearAndBSplineMatchClosedForm)
{
  vtkNew<vtkFiberTestVolume> source;
  source->SetPresetToPrism();
  source->SetDimensions(17, 17, 17);
  source->SetOutputScalarType(VTK_DOUBLE);
  source->Update();
  vtkImageData* image = source->GetOutput();
  Scene scene(Arrow, -1.0, 1.0);
  auto closedForm = [&](const Vec3& o, const Vec3& d, double t0, double t1) {
    return PrismHit(scene.Polygon, true, o, d, t0, t1).T;
  };
  double worst;
  int hits;
  const fs::ImageSampler linear(
    image, image->GetPointData()->GetArray("f1"), image->GetPointData()->GetArray("f2"));
  EXPECT_LE(
    Compare(scene, scene.Tracer.Trace(linear, scene.Grid), closedForm, 1e-9, &worst, &hits), 2);
  EXPECT_GT(hits, 500);

  // A cubic B-spline reproduces linear functions wherever its 4^3 support is inside the
  // data (2 voxels from the faces; the polygon keeps x and y away from them).
  const fs::ImageSampler bspline(image, image->GetPointData()->GetArray("f1"),
    image->GetPointData()->GetArray("f2"), fs::FiberInterpolation::CubicBSpline);
  EXPECT_LE(Compare(scene, scene.Tracer.Trace(bspline, scene.Grid), closedForm, 1e-9, &worst, &hits,
              [](const Vec3& p) { return std::abs(p[2]) < 0.7; }),
    2);
  EXPECT_GT(hits, 300);
}

TEST(ReferenceTracer, RevolutionAnalyticMatchesClosedForm)
{
  // (r, z) with r in [0, sqrt 2]: a vase of cones plus a disk at the bottom.
  const std::vector<Point2> vase = { { 0.25, -0.7 }, { 0.6, -0.7 }, { 0.8, 0.1 }, { 0.35, 0.7 } };
  Scene scene(vase, 0.0, std::sqrt(2.0));
  const fs::AnalyticSampler field(fs::TestPreset::Revolution);
  const fs::TraceResult result = scene.Tracer.Trace(field, scene.Grid);
  double worst;
  int hits;
  const int disagree = Compare(
    scene, result,
    [&](const Vec3& o, const Vec3& d, double t0, double t1) {
      return RevolutionHit(scene.Polygon, o, d, t0, t1);
    },
    1e-8, &worst, &hits);
  EXPECT_GT(hits, 500);
  EXPECT_LE(disagree, 2) << "worst " << worst;
}

TEST(ReferenceTracer, NoDataIsNeverCrossed)
{
  // A field that is NaN for x > 0: a polygon boundary only reachable through the NaN half
  // is not hit, and the NaN gap itself is not a crossing.
  struct HalfNaN : fs::FieldSampler
  {
    bool Evaluate(const Vec3& p, double f[2]) const override
    {
      f[0] = p[0];
      f[1] = p[1];
      return p[0] <= 0.0;
    }
  } field;
  Scene scene({ { 0.2, -0.5 }, { 0.6, -0.5 }, { 0.6, 0.5 }, { 0.2, 0.5 } }, -1.0, 1.0);
  const fs::TraceResult result = scene.Tracer.Trace(field, scene.Grid);
  EXPECT_EQ(result.HitCount(), 0u);
}

TEST(ReferenceTracer, ClipToGridHandlesDirectionsAndMisses)
{
  const int dims[3] = { 3, 3, 3 };
  fs::TracerGrid grid = fs::TracerGrid::ForTestVolume(dims);
  double t0, t1;
  ASSERT_TRUE(fs::ReferenceTracer::ClipToGrid(grid, { -5, 0, 0 }, { 1, 0, 0 }, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 4.0);
  EXPECT_DOUBLE_EQ(t1, 6.0);
  EXPECT_FALSE(fs::ReferenceTracer::ClipToGrid(grid, { -5, 2, 0 }, { 1, 0, 0 }, &t0, &t1));
  // Camera inside the volume: starts at 0.
  ASSERT_TRUE(fs::ReferenceTracer::ClipToGrid(grid, { 0, 0, 0 }, { 0, 0, 1 }, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 0.0);
  EXPECT_DOUBLE_EQ(t1, 1.0);
  // A rotated grid (90 degrees about z) with anisotropic spacing.
  grid.Spacing = { 2.0, 1.0, 1.0 };
  grid.Origin = { 0, 0, 0 };
  const double rotation[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  std::copy(rotation, rotation + 9, grid.Direction);
  grid.Update();
  Vec3 world;
  grid.IndexToWorld({ 1, 0, 0 }, world);
  EXPECT_NEAR(world[1], 2.0, 1e-15); // index x runs along world +y with spacing 2
  Vec3 back;
  grid.WorldToIndex(world, back);
  EXPECT_NEAR(back[0], 1.0, 1e-15);
  ASSERT_TRUE(fs::ReferenceTracer::ClipToGrid(grid, { -0.5, -10, 0.5 }, { 0, 1, 0 }, &t0, &t1));
  EXPECT_NEAR(t0, 10.0, 1e-12);
  EXPECT_NEAR(t1, 14.0, 1e-12);
}
