// SPDX-License-Identifier: BSD-3-Clause
// The fast CPU ray caster (FiberRayCaster) without a window: against the Prism and Revolution
// closed forms and against the double-precision reference tracer on the same sampled data
// (trilinear and cubic B-spline), with open polylines, translucent polygons, no-data regions,
// the hard cases of the GPU tests, and the invariants of its implementation (skipping on or
// off, 1 or 2 threads, pixel strides, opaque-geometry termination, the march's float Floor).
// Each accuracy test prints the DESIGN.md section 5 measures.
#include "FiberCasterScene.h"
#include "FiberClosedForms.h"
#include "FiberDepthErrors.h"
#include "FiberRayMarch.h"
#include "FiberTestVolumes.h"

#include "vtkDoubleArray.h"
#include "vtkExtractVOI.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

namespace fs = fibersurfaces;
using fibertest::CasterScene;
using fibertest::CompareDepths;
using fibertest::DepthErrors;
using fibertest::Report;
using fibertest::RevolutionReference;
using Caster = fs::FiberRayCaster;
using Linear = fs::FiberInterpolation;

namespace
{
/// Per pixel, the closed-form hit of a Prism scene's polygon p.
std::vector<double> PrismReference(const CasterScene& scene, int p = 0)
{
  const std::vector<fs::Point2> polygon(scene.Polygons->GetCleanVertices(p));
  const bool closed = scene.Polygons->GetClosed(p);
  return scene.ClosedFormReference([&](const fs::Vec3& o, const fs::Vec3& d, double t0, double t1) {
    return fibertest::PrismHit(polygon, closed, o, d, t0, t1).T;
  });
}

std::size_t HitCount(const Caster::Image& image)
{
  return static_cast<std::size_t>(
    std::count_if(image.Depth.begin(), image.Depth.end(), [](float z) { return z < 1.0f; }));
}

/// Pixels where exactly one of two frames has a hit, and the largest depth difference (in
/// voxels along the ray) where both have one.
struct FrameDifference
{
  std::size_t DifferentPixels = 0;
  std::size_t BothHit = 0;
  std::size_t BitIdentical = 0;
  double MaximumVoxels = 0.0;
};

FrameDifference Difference(const CasterScene& scene, const Caster::Image& a, const Caster::Image& b)
{
  FrameDifference d;
  const std::vector<double> da = scene.Distances(a), db = scene.Distances(b);
  for (std::size_t i = 0; i < da.size(); ++i)
  {
    if (std::isfinite(da[i]) != std::isfinite(db[i]))
    {
      ++d.DifferentPixels;
    }
    else if (std::isfinite(da[i]))
    {
      ++d.BothHit;
      d.BitIdentical += std::memcmp(&a.Color[4 * i], &b.Color[4 * i], 4 * sizeof(float)) == 0 &&
        a.Depth[i] == b.Depth[i];
      d.MaximumVoxels = std::max(d.MaximumVoxels, std::abs(da[i] - db[i]) / scene.Voxel());
    }
  }
  return d;
}
}

TEST(FiberRayCaster, PrismMatchesClosedForm)
{
  // f1 = x, f2 = y are exactly trilinear: what remains is the march's and float's error.
  // Fixed segments miss corners the ray clips by less than a segment; guaranteed steps do not.
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  scene.SetSinglePolygon({ -0.6, -0.5, 0.6, -0.5, 0.2, 0.0, 0.6, 0.5, -0.6, 0.5 });
  const std::vector<double> reference = PrismReference(scene);
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    const DepthErrors e = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
    Report(
      std::string("Prism 48^3 arrow vs closed form, ") + (guaranteed ? "guaranteed" : "fixed 0.25"),
      e);
    EXPECT_GT(e.ReferenceHits, 8000u);
    EXPECT_LE(e.RmsVoxels, 2e-4);
    EXPECT_LE(e.P99Voxels, 5e-5);
    EXPECT_LE(e.MissedFraction + e.FalseFraction, guaranteed ? 0.0005 : 0.005);
  }
}

TEST(FiberRayCaster, OpenPolylineMatchesClosedForm)
{
  // The arrow as an open polyline: its fiber surface is the extruded polyline, found by the
  // chord test and refined on the crossed segment's side function; perspective and parallel.
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  scene.SetSinglePolygon(
    { -0.6, -0.5, 0.6, -0.5, 0.2, 0.0, 0.6, 0.5, -0.6, 0.5 }, /*closed=*/false);
  for (bool parallel : { false, true })
  {
    scene.Camera.Parallel = parallel;
    scene.Camera.ParallelScale = 1.3;
    const std::vector<double> reference = PrismReference(scene);
    const DepthErrors e = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
    Report(std::string("Prism 48^3 open arrow vs closed form, ") +
        (parallel ? "parallel" : "perspective"),
      e);
    EXPECT_GT(e.ReferenceHits, 6000u);
    EXPECT_LE(e.RmsVoxels, 2e-4);
    EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
  }
}

TEST(FiberRayCaster, GuaranteedOpenPolylinesMatchTheClosedForm)
{
  // Random open polylines on f = (x, y), where the speed bound is exact: guaranteed steps land
  // on the polyline itself (|d| / G is the whole way there), so a sample lies on it to float
  // rounding. A chord test that decides each chord's crossing on its own (parametric, with
  // [0, 1] bounds) then drops crossings whose parameter rounds past both chords' ends; the
  // crossing must be decided by the sides of the samples, which two chords share.
  CasterScene scene(vtkFiberTestVolume::PRISM, 32, 80, 80);
  std::uint32_t state = 12345u;
  auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  double worst[2] = { 0.0, 0.0 };
  int failing[2] = { 0, 0 };
  const int cases = 60;
  for (int c = 0; c < cases; ++c)
  {
    std::vector<double> xy;
    const int vertices = 2 + c % 5;
    for (int v = 0; v < 2 * vertices; ++v)
    {
      xy.push_back(-0.85 + 1.7 * uniform());
    }
    scene.SetSinglePolygon(xy, /*closed=*/false);
    scene.Prepare();
    const std::vector<double> reference = PrismReference(scene);
    for (int guaranteed = 0; guaranteed < 2; ++guaranteed)
    {
      scene.Settings.GuaranteedHits = guaranteed == 1;
      const DepthErrors e =
        CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
      const double missed = e.MissedFraction + e.FalseFraction;
      worst[guaranteed] = std::max(worst[guaranteed], missed);
      failing[guaranteed] += missed > 0.0005 ? 1 : 0;
    }
  }
  scene.Settings.GuaranteedHits = false;
  std::cout << cases << " random open polylines: fixed steps worst " << worst[0] << " ("
            << failing[0] << " cases over 0.05 %), guaranteed worst " << worst[1] << " ("
            << failing[1] << " cases)" << std::endl;
  EXPECT_EQ(failing[1], 0);
  EXPECT_LE(worst[1], 0.0005);
}

TEST(FiberRayCaster, RevolutionMatchesClosedForm)
{
  // Revolution 128^3, segment 0.25: the trilinear interpolant of sqrt(x^2 + y^2) is not the
  // cone, so this also measures the data's own error (the GPU test's bounds).
  CasterScene scene(vtkFiberTestVolume::REVOLUTION, 128, 256, 256);
  const std::vector<double> reference = RevolutionReference(scene);
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    const DepthErrors e = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
    Report(std::string("Revolution 128^3 @256^2 vs closed form, ") +
        (guaranteed ? "guaranteed" : "fixed 0.25"),
      e);
    EXPECT_GT(e.ReferenceHits, 12000u);
    EXPECT_LE(e.RmsVoxels, 0.02);
    if (guaranteed)
    {
      EXPECT_LE(e.MissedFraction, 0.0005);
      EXPECT_LE(e.FalseFraction, 0.0005);
    }
    else
    {
      EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
    }
  }
}

TEST(FiberRayCaster, MolecularOrbitalMatchesReferenceTracer)
{
  // Three polygons on smooth sampled data against the double-precision tracer on the same
  // trilinear interpolant (1/50 voxel steps, bisection to double precision).
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 160, 160);
  scene.MakeOpaque();
  const std::vector<double> reference = scene.TracerReference(0.02);
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    const DepthErrors e = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
    Report(std::string("Molecular Orbital 48^3 @160^2 vs tracer, ") +
        (guaranteed ? "guaranteed" : "fixed 0.25"),
      e);
    EXPECT_GT(e.ReferenceHits, 3000u);
    EXPECT_LE(e.RmsVoxels, 0.02);
    EXPECT_LE(e.P99Voxels, 1e-4);
    EXPECT_LE(e.MissedFraction + e.FalseFraction, guaranteed ? 0.001 : 0.005);
  }
}

TEST(FiberRayCaster, CubicBSplineMatchesReferenceTracer)
{
  // The B-spline caster against the tracer with the same B-spline, on coarse data where the
  // two filters differ visibly.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 24, 160, 160);
  scene.Settings.Interpolation = fs::FiberInterpolation::CubicBSpline;
  scene.MakeOpaque();
  const std::vector<double> rendered = scene.Distances(scene.Render());
  const DepthErrors e =
    CompareDepths(rendered, scene.TracerReference(0.02, Linear::CubicBSpline), scene.Voxel());
  Report("Molecular Orbital 24^3 @160^2 B-spline vs B-spline tracer", e);
  EXPECT_GT(e.ReferenceHits, 3000u);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.P99Voxels, 1e-4);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
  const DepthErrors linear = CompareDepths(rendered, scene.TracerReference(0.02), scene.Voxel());
  Report("  the same frame vs the trilinear tracer", linear);
  EXPECT_GT(linear.RmsVoxels, 0.05); // really another surface
}

TEST(FiberRayCaster, OrientedAnisotropicGridPerspectiveAndParallel)
{
  const int dims[3] = { 40, 44, 30 };
  CasterScene scene(fibertest::OrientedMolecularOrbital(dims), 160, 160);
  vtkNew<vtkFiberTestVolume> preset;
  preset->SetPresetToMolecularOrbital();
  preset->GetDefaultPolygons(scene.Polygons);
  scene.MakeOpaque();
  double bounds[6], centre[3];
  scene.Image->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
  }
  scene.Camera.FocalPoint = { centre[0], centre[1], centre[2] };
  scene.Camera.Position = { centre[0] + 2.4, centre[1] - 3.0, centre[2] + 1.8 };
  scene.Camera.ParallelScale = 1.1;
  for (bool parallel : { false, true })
  {
    scene.Camera.Parallel = parallel;
    const DepthErrors e =
      CompareDepths(scene.Distances(scene.Render()), scene.TracerReference(0.02), scene.Voxel());
    Report(
      parallel ? "Oriented anisotropic grid, parallel" : "Oriented anisotropic grid, perspective",
      e);
    EXPECT_GT(e.ReferenceHits, 2000u);
    // The rms holds the odd pixel where a fixed segment stepped over a clip thinner than
    // itself onto a crossing less than a voxel behind (the GPU tests' bound); p99 is float's.
    EXPECT_LE(e.RmsVoxels, 0.02);
    EXPECT_LE(e.P99Voxels, 1e-4);
    EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
  }
}

TEST(FiberRayCaster, CameraInsideTheVolume)
{
  // Between the lobes, with a wide view angle: rays start on the near plane.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 160, 160);
  scene.MakeOpaque();
  scene.Camera.Position = { 0.55, -0.75, 0.1 };
  scene.Camera.ViewAngle = 70.0;
  scene.ClippingRange[0] = 0.01;
  scene.ClippingRange[1] = 5.0;
  const DepthErrors e =
    CompareDepths(scene.Distances(scene.Render()), scene.TracerReference(0.02), scene.Voxel());
  Report("Camera inside the volume", e);
  EXPECT_GT(e.ReferenceHits, 3000u);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.P99Voxels, 1e-4);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
}

TEST(FiberRayCaster, HeadlightShadingFollowsTheSurfaceNormal)
{
  // A square prism on an anisotropic grid (f1 = x, f2 = y in world units, whatever the
  // spacing): with the headlight and no specular term, a hit's colour is
  // base * (ambient + diffuse * |n . v|) with n the wall's normal in world space. This checks
  // the chain rule, the border-cut gradients and the index -> dataset normal transform.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(30, 50, 20);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(2.0 / 29, 2.0 / 49, 2.0 / 19);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    f1->InsertNextValue(p[0]);
    f2->InsertNextValue(p[1]);
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  CasterScene scene(image, 120, 120);
  scene.SetSinglePolygon({ -0.5, -0.4, 0.5, -0.4, 0.5, 0.6, -0.5, 0.6 });
  scene.Material.Ambient = 0.2f;
  scene.Material.Diffuse = 0.8f;
  scene.Material.Specular = 0.0f;
  const Caster::Image frame = scene.Render();
  const std::vector<fs::Point2> polygon(scene.Polygons->GetCleanVertices(0));
  int checked = 0;
  double worst = 0.0;
  for (int j = 0; j < scene.Height; ++j)
  {
    for (int i = 0; i < scene.Width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * scene.Width + i;
      fs::Vec3 o, d;
      scene.Camera.Ray(i + 0.5, j + 0.5, scene.Width, scene.Height, o, d);
      double t0, t1;
      if (!fs::ReferenceTracer::ClipToGrid(scene.Grid, o, d, &t0, &t1) ||
        !(frame.Depth[pixel] < 1.0f))
      {
        continue;
      }
      const fibertest::ClosedFormHit hit = fibertest::PrismHit(polygon, true, o, d, t0, t1);
      const fs::Vec3 p = { o[0] + hit.T * d[0], o[1] + hit.T * d[1], o[2] + hit.T * d[2] };
      // Away from the prism's edges and the grid's faces (where the stencil is cut).
      const double margin = 0.15;
      if (!std::isfinite(hit.T) || std::abs(p[2]) > 1.0 - margin ||
        (std::abs(std::abs(p[0]) - 0.5) < margin && std::abs(std::abs(p[1] - 0.1) - 0.5) < margin))
      {
        continue;
      }
      const double cosine =
        std::abs(hit.Normal[0] * d[0] + hit.Normal[1] * d[1] + hit.Normal[2] * d[2]);
      const double expected = 0.3 * (0.2 + 0.8 * cosine); // red channel of (0.3, 0.6, 0.9)
      worst = std::max(worst, std::abs(frame.Color[4 * pixel] - expected));
      ++checked;
    }
  }
  std::cout << "headlight shading: " << checked << " pixels, worst red error " << worst
            << std::endl;
  EXPECT_GT(checked, 2000);
  EXPECT_LT(worst, 1e-4);
}

TEST(FiberRayCaster, TranslucentPolygonsCompositeFrontToBack)
{
  // Two nested squares 0.05 apart (1.2 voxels), drawn with segments of 4 voxels so that the
  // walls of both mostly fall into one bracket: the inner one, listed first, opaque blue; the
  // outer one translucent red. Unlit (ambient 1), a ray through both walls must show
  // 0.4 red + 0.6 blue at the depth of the opaque wall, which needs the hits of a bracket
  // sorted along the ray (unsorted, the opaque blue would end the ray first).
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  scene.Polygons->RemoveAllPolygons();
  const double inner[] = { -0.55, -0.55, 0.55, -0.55, 0.55, 0.55, -0.55, 0.55 };
  const double outer[] = { -0.6, -0.6, 0.6, -0.6, 0.6, 0.6, -0.6, 0.6 };
  const double blue[4] = { 0.0, 0.0, 1.0, 1.0 };
  const double red[4] = { 1.0, 0.0, 0.0, 0.4 };
  scene.Polygons->AddPolygon(inner, 4, true, blue);
  scene.Polygons->AddPolygon(outer, 4, true, red);
  scene.Prepare();
  scene.Material.Ambient = 1.0f;
  scene.Material.Diffuse = 0.0f;
  scene.Material.Specular = 0.0f;
  scene.Settings.SegmentSize = 4.0;
  scene.Camera.Position = { 2.0, -5.0, 0.8 };
  const std::vector<fs::Point2> innerPolygon(scene.Polygons->GetCleanVertices(0));
  const std::vector<fs::Point2> outerPolygon(scene.Polygons->GetCleanVertices(1));
  const double longChord = 5.0 * scene.Voxel(); // longer than a segment: seen by fixed steps
  auto check =
    [&](const char* what, double expected[4],
      std::function<bool(const fs::Vec3&, const fs::Vec3&, double, double, double*)> select) {
      const Caster::Image frame = scene.Render();
      const std::vector<double> distances = scene.Distances(frame);
      int selected = 0, right = 0;
      for (int j = 0; j < scene.Height; ++j)
      {
        for (int i = 0; i < scene.Width; ++i)
        {
          const std::size_t pixel = static_cast<std::size_t>(j) * scene.Width + i;
          fs::Vec3 o, d;
          scene.Camera.Ray(i + 0.5, j + 0.5, scene.Width, scene.Height, o, d);
          double t0, t1, depth;
          if (!fs::ReferenceTracer::ClipToGrid(scene.Grid, o, d, &t0, &t1) ||
            !select(o, d, t0, t1, &depth))
          {
            continue;
          }
          ++selected;
          const float* c = &frame.Color[4 * pixel];
          right += std::abs(c[0] - expected[0]) < 1e-5 && std::abs(c[1] - expected[1]) < 1e-5 &&
            std::abs(c[2] - expected[2]) < 1e-5 && std::abs(c[3] - expected[3]) < 1e-5 &&
            std::abs(distances[pixel] - depth) < 0.02 * scene.Voxel();
        }
      }
      std::cout << what << ": " << right << " of " << selected << " pixels right" << std::endl;
      EXPECT_GT(selected, 4000) << what;
      EXPECT_GE(right, 0.998 * selected) << what;
    };
  double mixed[4] = { 0.4, 0.0, 0.6, 1.0 };
  check("translucent red in front of opaque blue", mixed,
    [&](const fs::Vec3& o, const fs::Vec3& d, double t0, double t1, double* depth) {
      const double tOuter = fibertest::PrismHit(outerPolygon, true, o, d, t0, t1).T;
      const double tInner = fibertest::PrismHit(innerPolygon, true, o, d, t0, t1).T;
      const double tInnerExit = fibertest::PrismHit(innerPolygon, true, o, d, tInner + 1e-9, t1).T;
      *depth = tInner;
      return std::isfinite(tInner) && tOuter < tInner - 0.1 * scene.Voxel() &&
        !(tInnerExit - tInner < longChord);
    });

  // One translucent square alone, fine segments: a ray through two of its walls shows both
  // layers, 0.4 + 0.6 * 0.4 = 0.64 of red with alpha 0.64, at the depth of the first.
  scene.Polygons->RemovePolygon(0);
  scene.Prepare();
  scene.Settings.SegmentSize = 0.25;
  double twice[4] = { 0.64, 0.0, 0.0, 0.64 };
  check("two layers of translucent red", twice,
    [&](const fs::Vec3& o, const fs::Vec3& d, double t0, double t1, double* depth) {
      const double tIn = fibertest::PrismHit(outerPolygon, true, o, d, t0, t1).T;
      const double tOut = fibertest::PrismHit(outerPolygon, true, o, d, tIn + 1e-9, t1).T;
      const double tAgain = fibertest::PrismHit(outerPolygon, true, o, d, tOut + 1e-9, t1).T;
      *depth = tIn;
      return std::isfinite(tOut) && tOut - tIn > longChord && !std::isfinite(tAgain);
    });
}

TEST(FiberRayCaster, NoDataIsNeverCrossed)
{
  // f = (x, y) with f1 NaN for x > 0.1: a square whose right wall lies in the no-data half
  // must show its other walls and nothing along the no-data border; a square entirely in
  // the no-data half must not show at all. Against the tracer on the same data.
  auto image = fibertest::SampledBox(
    40, [](double x, double, double) { return x > 0.1 ? std::nan("") : x; },
    [](double, double y, double) { return y; });
  CasterScene scene(image, 160, 160);
  scene.SetSinglePolygon({ -0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5 });
  const Caster::Image frame = scene.Render();
  const DepthErrors e =
    CompareDepths(scene.Distances(frame), scene.TracerReference(0.02), scene.Voxel());
  Report("square across a no-data border vs tracer", e);
  EXPECT_GT(e.ReferenceHits, 3000u);
  EXPECT_LE(e.RmsVoxels, 2e-4);
  // Misses: corner clips thinner than a segment, and crossings less than a step before the
  // no-data border (the next sample has no data, so the bracket is dropped, as on the GPU).
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.01);
  double largestX = -1.0;
  for (std::size_t pixel = 0; pixel < frame.Depth.size(); ++pixel)
  {
    if (frame.Depth[pixel] < 1.0f)
    {
      fs::Vec3 world;
      scene.Grid.IndexToWorld(
        { frame.HitPoint[3 * pixel], frame.HitPoint[3 * pixel + 1], frame.HitPoint[3 * pixel + 2] },
        world);
      largestX = std::max(largestX, world[0]);
    }
  }
  std::cout << "largest x of a hit: " << largestX << std::endl;
  EXPECT_LT(largestX, 0.1);

  scene.SetSinglePolygon({ 0.3, -0.3, 0.7, -0.3, 0.7, 0.3, 0.3, 0.3 });
  const Caster::Image none = scene.Render();
  EXPECT_EQ(HitCount(none), 0u);
}

TEST(FiberRayCaster, GuaranteedHitsFindASliverThatFixedSegmentsMiss)
{
  // 1e-3 wide in f1 (1/8 texel, 1/40 voxel): both walls inside one fixed segment.
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  scene.SetSinglePolygon({ 0.2, -0.6, 0.201, -0.6, 0.201, 0.6, 0.2, 0.6 });
  const std::vector<double> reference = PrismReference(scene);
  const DepthErrors fixed =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("sliver, fixed segments 0.25", fixed);
  scene.Settings.GuaranteedHits = true;
  const DepthErrors guaranteed =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("sliver, guaranteed", guaranteed);
  EXPECT_GT(guaranteed.ReferenceHits, 2000u);
  EXPECT_GT(fixed.MissedFraction, 0.2);
  EXPECT_LE(guaranteed.MissedFraction + guaranteed.FalseFraction, 0.001);
  EXPECT_LE(guaranteed.RmsVoxels, 1e-3);
}

TEST(FiberRayCaster, MarschnerLobbGuaranteedFindsWhatFixedSegmentsMiss)
{
  CasterScene scene(vtkFiberTestVolume::MARSCHNER_LOBB, 40, 128, 128);
  scene.MakeOpaque();
  scene.Settings.SegmentSize = 1.0;
  const std::vector<double> reference = scene.TracerReference(0.02);
  const DepthErrors fixed =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("Marschner-Lobb 40^3, fixed segments 1 voxel", fixed);
  scene.Settings.GuaranteedHits = true;
  const DepthErrors guaranteed =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("Marschner-Lobb 40^3, guaranteed", guaranteed);
  EXPECT_GT(guaranteed.ReferenceHits, 2500u);
  EXPECT_GT(fixed.MissedFraction, 0.1);
  EXPECT_LE(guaranteed.MissedFraction, 0.01);
  EXPECT_LE(guaranteed.FalseFraction, 0.005);
}

TEST(FiberRayCaster, PlateauExactlyOnAPolygonEdge)
{
  // f1 = min(x, 0.2): every sample of the plateau x >= 0.2 has d = 0 for the polygon's right
  // edge; the sign rule must put it on one side consistently (no speckle), as the tracer.
  auto image = fibertest::SampledBox(
    40, [](double x, double, double) { return std::min(x, 0.2); },
    [](double, double y, double) { return y; });
  CasterScene scene(image, 160, 160);
  scene.SetSinglePolygon({ -0.5, -0.5, 0.2, -0.5, 0.2, 0.5, -0.5, 0.5 });
  const std::vector<double> reference = scene.TracerReference(0.02);
  scene.Settings.MinimumStep = 0.05;
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    const DepthErrors e = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
    Report(guaranteed ? "plateau on an edge, guaranteed" : "plateau on an edge, fixed", e);
    EXPECT_GT(e.ReferenceHits, 2000u);
    EXPECT_LE(e.RmsVoxels, 0.01);
    EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.01);
  }
}

TEST(FiberRayCaster, DataOnABoundaryOverARegionAreDrawnAtABoundedCost)
{
  // f2 is constant and lies exactly on an open polyline's segment (and on a closed polygon's
  // edge): the distance is 0 along whole rays. Guaranteed steps used to crawl there at the
  // minimum step (160 s for a 64 x 64 frame); now the floor grows after a run of floor steps,
  // so the frame costs a few times a fixed-step frame and says which rays ran along a
  // boundary. The overlap of an open polyline is drawn where the tracer draws it (its first
  // point along the ray), once: a translucent polyline composites one layer, not one per chord.
  auto image = fibertest::SampledBox(
    24, [](double x, double, double) { return x; }, [](double, double, double) { return 0.7; });
  CasterScene scene(image, 64, 64);
  struct Case
  {
    const char* Name;
    std::vector<double> Vertices;
    bool Closed;
  };
  const Case cases[] = { { "open polyline on the data", { -0.5, 0.7, 0.5, 0.7 }, false },
    { "closed polygon with an edge on the data", { -0.5, 0.7, 0.5, 0.7, 0.5, 0.9, -0.5, 0.9 },
      true } };
  for (const Case& c : cases)
  {
    scene.SetSinglePolygon(c.Vertices, c.Closed);
    const std::vector<double> reference = scene.TracerReference(0.02);
    scene.Settings.GuaranteedHits = false;
    const Caster::Image fixed = scene.Render();
    scene.Settings.GuaranteedHits = true;
    const Caster::Image guaranteed = scene.Render();
    std::cout << c.Name << ": fixed " << fixed.Samples << " samples, guaranteed "
              << guaranteed.Samples << " samples, " << guaranteed.RaysAlongBoundaries
              << " rays along the boundary" << std::endl;
    EXPECT_LE(guaranteed.Samples, 8 * fixed.Samples + 64 * 64 * 400) << c.Name;
    // The opaque overlap ends its rays at once; the closed polygon's rays run along the edge.
    EXPECT_EQ(guaranteed.RaysAlongBoundaries > 0, c.Closed) << c.Name;
    EXPECT_EQ(fixed.RaysAlongBoundaries, 0u) << c.Name;
    if (c.Closed)
    {
      // Which side an edge's own points lie on is decided by rounding in the interpolant:
      // the double tracer's c (1 - w) + c w flips between sides along a ray, the caster's
      // c + w (c - c) stays on the edge. Only the cost is compared here.
      continue;
    }
    for (const Caster::Image* frame : { &fixed, &guaranteed })
    {
      const DepthErrors e = CompareDepths(scene.Distances(*frame), reference, scene.Voxel());
      Report(std::string(c.Name) + (frame == &fixed ? ", fixed" : ", guaranteed"), e);
      EXPECT_GT(e.ReferenceHits, 1000u) << c.Name;
      EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.01) << c.Name;
    }
  }
  // Translucent overlap: one layer of alpha 0.4 wherever the polyline is drawn.
  scene.SetSinglePolygon(cases[0].Vertices, false);
  scene.Polygons->SetColor(0, 0.2, 0.8, 0.4, 0.4);
  scene.Prepare();
  scene.Settings.GuaranteedHits = false;
  const std::uint64_t fixedSamples = scene.Render().Samples;
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    const Caster::Image frame = scene.Render();
    if (guaranteed)
    {
      // Translucent: the rays go on through the overlap, along the polyline.
      EXPECT_GT(frame.RaysAlongBoundaries, 1000u);
      EXPECT_LE(frame.Samples, 8 * fixedSamples + 64 * 64 * 400);
    }
    std::size_t hits = 0, oneLayer = 0;
    for (std::size_t i = 0; i < frame.Depth.size(); ++i)
    {
      if (frame.Depth[i] < 1.0f)
      {
        ++hits;
        oneLayer += std::abs(frame.Color[4 * i + 3] - 0.4f) < 1e-4f ? 1 : 0;
      }
    }
    EXPECT_GT(hits, 1000u);
    EXPECT_EQ(oneLayer, hits) << (guaranteed ? "guaranteed" : "fixed");
  }
  scene.Settings.GuaranteedHits = false;
}

TEST(FiberRayCaster, RaysThroughVerticesAndAlongTheWalls)
{
  // The square prism's vertex edge in the middle column of an odd-sized image, then a
  // narrow view straight down the walls (grazing rays).
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 161, 161);
  scene.SetSinglePolygon({ -0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5 });
  scene.Camera.Position = { 3.0, 3.0, 0.3 };
  std::vector<double> reference = PrismReference(scene);
  std::vector<double> rendered = scene.Distances(scene.Render());
  const DepthErrors vertex = CompareDepths(rendered, reference, scene.Voxel());
  Report("square prism, rays through the vertex edge", vertex);
  EXPECT_LE(vertex.RmsVoxels, 2e-4);
  EXPECT_LE(vertex.MissedFraction + vertex.FalseFraction, 0.002);
  int columnHits = 0;
  for (int j = 0; j < 161; ++j)
  {
    const std::size_t i = static_cast<std::size_t>(j) * 161 + 80;
    if (std::isfinite(reference[i]))
    {
      ++columnHits;
      ASSERT_TRUE(std::isfinite(rendered[i])) << "row " << j;
      EXPECT_NEAR(rendered[i], reference[i], 1e-3 * scene.Voxel()) << "row " << j;
    }
  }
  EXPECT_GT(columnHits, 40);

  scene.Camera.Position = { 0.02, 0.03, 6.0 };
  scene.Camera.FocalPoint = { 0.02, 0.03, 0.0 };
  scene.Camera.ViewUp = { 0.0, 1.0, 0.0 };
  scene.Camera.ViewAngle = 20.0;
  reference = PrismReference(scene);
  const DepthErrors grazing =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("square prism seen along its walls (grazing)", grazing);
  EXPECT_GT(grazing.ReferenceHits, 1000u);
  EXPECT_LE(grazing.RmsVoxels, 0.01);
  EXPECT_LE(grazing.MissedFraction + grazing.FalseFraction, 0.01);
}

TEST(FiberRayCaster, SegmentSizeExtremesAndTheSmallestVolume)
{
  // A tiny segment is exact (no loop limit on the CPU); 16 voxels may miss surfaces but must
  // not invent any, and refines the ones it finds onto the surface. A 2^3 volume (one cell)
  // still draws the exact prism.
  CasterScene scene(vtkFiberTestVolume::PRISM, 32, 96, 96);
  scene.SetSinglePolygon({ -0.5, -0.4, 0.6, -0.3, 0.1, 0.7 });
  const std::vector<double> reference = PrismReference(scene);
  scene.Settings.SegmentSize = 0.003;
  const DepthErrors fine = CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("segment 0.003 voxel", fine);
  EXPECT_LE(fine.RmsVoxels, 2e-4);
  EXPECT_LE(fine.MissedFraction + fine.FalseFraction, 0.002);
  scene.Settings.SegmentSize = 16.0;
  const DepthErrors coarse =
    CompareDepths(scene.Distances(scene.Render()), reference, scene.Voxel());
  Report("segment 16 voxels", coarse);
  EXPECT_LE(coarse.FalseFraction, 0.002);
  EXPECT_LE(coarse.RmsVoxels, 0.05);
  EXPECT_GT((1.0 - coarse.MissedFraction) * coarse.ReferenceHits, 0.1 * coarse.ReferenceHits);

  CasterScene tiny(vtkFiberTestVolume::PRISM, 2, 96, 96);
  tiny.SetSinglePolygon({ -0.5, -0.4, 0.6, -0.3, 0.1, 0.7 });
  tiny.Settings.SegmentSize = 0.002;
  const DepthErrors one =
    CompareDepths(tiny.Distances(tiny.Render()), PrismReference(tiny), 2.0 / 47);
  Report("2x2x2 volume vs closed form (in 1/47 of the box)", one);
  EXPECT_GT(one.ReferenceHits, 2000u);
  EXPECT_LE(one.RmsVoxels, 2e-3);
  EXPECT_LE(one.MissedFraction + one.FalseFraction, 0.005);
}

TEST(FiberRayCaster, TenThousandVertexPolygonUsesTheDistanceField)
{
  // Beyond the 256 exact vertices the mapper holds, distances come from the 256^2 planes
  // alone: the cylinder to the texture's accuracy.
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  std::vector<double> circle;
  for (int v = 0; v < 10000; ++v)
  {
    const double a = 2.0 * M_PI * v / 10000.0;
    circle.push_back(0.1 + 0.6 * std::cos(a));
    circle.push_back(-0.05 + 0.6 * std::sin(a));
  }
  scene.SetSinglePolygon(circle);
  EXPECT_FALSE(scene.ExactFits);
  const DepthErrors e =
    CompareDepths(scene.Distances(scene.Render()), PrismReference(scene), scene.Voxel());
  Report("10000-vertex circle vs closed form (distance field only)", e);
  EXPECT_GT(e.ReferenceHits, 6000u);
  EXPECT_LE(e.RmsVoxels, 0.05);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
}

TEST(FiberRayCaster, ExactDistanceBudgetIsPerPolygon)
{
  // A polygon over the exact-vertex budget falls back to its own plane; the others keep
  // exact distances. A thin sliver loses its tips to the SDF's rounded corners: with the budget
  // applied to all polygons (as before), adding a 1000-vertex circle cost the sliver ~10 % of
  // its pixels. Counted: pixels the sliver's closed form hits where the frame has no hit at
  // all (the circle can hide the sliver but never remove a hit).
  CasterScene scene(vtkFiberTestVolume::PRISM, 48, 160, 160);
  const std::vector<double> sliver = { -0.7, -0.6, 0.7, -0.52, 0.66, -0.46 };
  scene.SetSinglePolygon(sliver);
  const std::vector<double> reference = PrismReference(scene);
  auto lost = [&](const Caster::Image& image) {
    std::size_t hits = 0, missed = 0;
    for (std::size_t i = 0; i < reference.size(); ++i)
    {
      if (std::isfinite(reference[i]))
      {
        ++hits;
        missed += image.Depth[i] >= 1.0f ? 1 : 0;
      }
    }
    return static_cast<double>(missed) / static_cast<double>(std::max<std::size_t>(hits, 1));
  };
  const double exactAlone = lost(scene.Render());
  scene.Settings.ExactDistance = false;
  const double planeAlone = lost(scene.Render());
  scene.Settings.ExactDistance = true;

  std::vector<double> circle;
  for (int v = 0; v < 1000; ++v)
  {
    const double a = 2.0 * M_PI * v / 1000.0;
    circle.push_back(-0.45 + 0.25 * std::cos(a));
    circle.push_back(0.45 + 0.25 * std::sin(a));
  }
  scene.Polygons->AddPolygon(circle.data(), 1000, true);
  scene.Prepare();
  EXPECT_FALSE(scene.ExactFits);
  const double exactWithCircle = lost(scene.Render());
  std::cout << "sliver pixels lost: exact " << exactAlone << ", SDF only " << planeAlone
            << ", exact beside a 1000-vertex circle " << exactWithCircle << std::endl;
  EXPECT_GT(planeAlone, exactAlone + 0.02) << "the scene no longer shows the SDF's rounding";
  EXPECT_LE(exactWithCircle, exactAlone + 1e-3);
}

TEST(FiberRayCaster, SkippingEmptySpaceDoesNotChangeTheFrame)
{
  // Fixed steps sample the same global grid with or without skipping; only the brackets at
  // the borders of live stretches differ (they close at the border), so hits may move by a
  // refinement tolerance, and a crossing pair inside one segment may be split differently.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 64, 160, 160);
  for (bool guaranteed : { false, true })
  {
    scene.Settings.GuaranteedHits = guaranteed;
    scene.Settings.SkipEmptySpace = true;
    const Caster::Image skipping = scene.Render();
    scene.Settings.SkipEmptySpace = false;
    const Caster::Image marching = scene.Render();
    const FrameDifference d = Difference(scene, skipping, marching);
    std::cout << (guaranteed ? "guaranteed" : "fixed") << ": skipping " << skipping.Samples
              << " samples, without " << marching.Samples << "; " << d.DifferentPixels
              << " pixels differ in coverage, " << d.BitIdentical << " of " << d.BothHit
              << " bit-identical, largest depth difference " << d.MaximumVoxels << " voxel"
              << std::endl;
    EXPECT_GT(d.BothHit, 3000u);
    EXPECT_LE(d.DifferentPixels, d.BothHit / 1000);
    EXPECT_LE(d.MaximumVoxels, 1e-3);
    EXPECT_LT(skipping.Samples, marching.Samples * (guaranteed ? 9 : 5) / 10);
  }
}

TEST(FiberRayCaster, LeapingOverDeadMacrocellsKeepsTheFrame)
{
  // Leaps start at a dead macrocell and end where the ray leaves the cube of dead macrocells
  // around it: the march must see the same calls as when it steps through each of them.
  // Small macrocells and a small polygon make long leaps that end next to live macrocells.
  auto expectSameFrame = [](CasterScene& scene, const std::string& name) {
    scene.Settings.LeapOverEmptySpace = true;
    const Caster::Image leaping = scene.Render();
    scene.Settings.LeapOverEmptySpace = false;
    const Caster::Image stepping = scene.Render();
    scene.Settings.LeapOverEmptySpace = true;
    std::cout << name << ": " << HitCount(stepping) << " pixels hit, " << stepping.Samples
              << " samples" << std::endl;
    EXPECT_GT(HitCount(stepping), 300u) << name;
    EXPECT_EQ(leaping.Samples, stepping.Samples) << name;
    EXPECT_EQ(0,
      std::memcmp(
        leaping.Color.data(), stepping.Color.data(), stepping.Color.size() * sizeof(float)))
      << name;
    EXPECT_EQ(0,
      std::memcmp(
        leaping.Depth.data(), stepping.Depth.data(), stepping.Depth.size() * sizeof(float)))
      << name;
  };
  CasterScene orbital(vtkFiberTestVolume::MOLECULAR_ORBITAL, 64, 160, 160);
  expectSameFrame(orbital, "Molecular Orbital, macrocell 8");
  orbital.MacrocellSize = 2;
  orbital.Prepare();
  expectSameFrame(orbital, "Molecular Orbital, macrocell 2");
  orbital.Settings.GuaranteedHits = true;
  expectSameFrame(orbital, "Molecular Orbital, macrocell 2, guaranteed");
  orbital.Settings.GuaranteedHits = false;
  orbital.Camera.Position = { 0.1, -0.2, 0.15 }; // inside the volume
  orbital.Camera.FocalPoint = { 1.0, 1.0, 0.5 };
  expectSameFrame(orbital, "Molecular Orbital, macrocell 2, camera inside");
  CasterScene revolution(vtkFiberTestVolume::REVOLUTION, 96, 160, 160);
  revolution.MacrocellSize = 4;
  revolution.Prepare();
  revolution.Camera.Parallel = true;
  revolution.Camera.ParallelScale = 1.2;
  expectSameFrame(revolution, "Revolution, macrocell 4, parallel camera");
  CasterScene prism(vtkFiberTestVolume::PRISM, 48, 161, 161);
  prism.MacrocellSize = 2;
  prism.SetSinglePolygon({ 0.1, 0.1, 0.3, 0.1, 0.3, 0.3, 0.1, 0.3 });
  expectSameFrame(prism, "Prism, macrocell 2, a small polygon");
}

TEST(FiberRayCaster, HitRegionIsTheSmallestRectangleOfTheHits)
{
  // The mapper draws only this rectangle of the frame: it must hold every hit, tightly.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 32, 150, 130);
  for (int stride : { 1, 3 })
  {
    scene.Settings.PixelStride = stride;
    const Caster::Image image = scene.Render();
    int lo[2] = { image.Width, image.Height }, hi[2] = { 0, 0 };
    for (int j = 0; j < image.Height; ++j)
    {
      for (int i = 0; i < image.Width; ++i)
      {
        if (!std::isnan(image.HitPoint[3 * (static_cast<std::size_t>(j) * image.Width + i)]))
        {
          lo[0] = std::min(lo[0], i);
          lo[1] = std::min(lo[1], j);
          hi[0] = std::max(hi[0], i + 1);
          hi[1] = std::max(hi[1], j + 1);
        }
      }
    }
    ASSERT_GT(hi[0], lo[0]) << "stride " << stride;
    EXPECT_EQ(lo[0], image.HitRegion[0]) << "stride " << stride;
    EXPECT_EQ(lo[1], image.HitRegion[1]) << "stride " << stride;
    EXPECT_EQ(hi[0] - lo[0], image.HitRegion[2]) << "stride " << stride;
    EXPECT_EQ(hi[1] - lo[1], image.HitRegion[3]) << "stride " << stride;
    EXPECT_LT(image.HitRegion[2] * image.HitRegion[3], image.Width * image.Height)
      << "stride " << stride;
  }
  scene.SetSinglePolygon({ 5, 5, 6, 5, 6, 6, 5, 6 }); // matches nothing
  const Caster::Image empty = scene.Render();
  EXPECT_EQ(0, empty.HitRegion[2] * empty.HitRegion[3]);
}

/// Renders the scene with and without skipping inside the live macrocells (subcells and
/// distance jumps, fixed steps): the frames must be the same bits, with fewer samples.
void ExpectSkippingWithinMacrocellsKeepsTheFrame(
  CasterScene& scene, const std::string& name, double maximumRatio)
{
  scene.Settings.SkipWithinMacrocells = true;
  const Caster::Image skipping = scene.Render();
  scene.Settings.SkipWithinMacrocells = false;
  const Caster::Image plain = scene.Render();
  scene.Settings.SkipWithinMacrocells = true;
  std::cout << name << ": " << skipping.Samples << " samples, " << plain.Samples
            << " without skipping inside "
            << "macrocells; " << HitCount(plain) << " pixels hit" << std::endl;
  EXPECT_GT(HitCount(plain), 500u) << name;
  EXPECT_LE(
    static_cast<double>(skipping.Samples), maximumRatio * static_cast<double>(plain.Samples))
    << name;
  EXPECT_EQ(
    0, std::memcmp(skipping.Color.data(), plain.Color.data(), plain.Color.size() * sizeof(float)))
    << name;
  EXPECT_EQ(
    0, std::memcmp(skipping.Depth.data(), plain.Depth.data(), plain.Depth.size() * sizeof(float)))
    << name;
  EXPECT_EQ(0,
    std::memcmp(
      skipping.HitPoint.data(), plain.HitPoint.data(), plain.HitPoint.size() * sizeof(float)))
    << name;
}

TEST(FiberRayCaster, SkippingWithinMacrocellsKeepsTheFrame)
{
  // Every bracket in which a boundary can be crossed keeps its samples, so the frames are
  // bit-identical: three polygons, one translucent (several hits per ray), for the macrocell
  // sizes that split into 4^3 subcells of 2 voxels (the default 8), 2^3 of 2 and 3 voxels,
  // 4^3 of 4 voxels, and not at all (5: distance jumps only).
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 160, 160);
  for (int size : { 8, 4, 6, 16, 5 })
  {
    scene.MacrocellSize = size;
    scene.Prepare();
    ExpectSkippingWithinMacrocellsKeepsTheFrame(
      scene, "Molecular Orbital, macrocell " + std::to_string(size), 0.8);
  }
  scene.MacrocellSize = 8;
  scene.Settings.Interpolation = fs::FiberInterpolation::CubicBSpline; // subcells with a halo
  scene.Prepare();
  ExpectSkippingWithinMacrocellsKeepsTheFrame(scene, "Molecular Orbital, cubic B-spline", 0.8);
  scene.Settings.Interpolation = fs::FiberInterpolation::Linear;
  scene.Settings.ExactDistance = false; // distances from the planes only
  ExpectSkippingWithinMacrocellsKeepsTheFrame(scene, "Molecular Orbital, distance field only", 0.8);
  scene.Settings.ExactDistance = true;
  scene.Camera.Position = { 0.55, -0.75, 0.1 }; // inside the volume
  scene.Camera.ViewAngle = 70.0;
  scene.ClippingRange[0] = 0.01;
  scene.ClippingRange[1] = 5.0;
  ExpectSkippingWithinMacrocellsKeepsTheFrame(scene, "Molecular Orbital, camera inside", 0.8);
}

TEST(FiberRayCaster, SkippingWithinMacrocellsKeepsOpenPolylinesAndNoData)
{
  // An open polyline's chord test may meet it between samples in different subcells, and a
  // skipped no-data sample would join brackets across the no-data border (a false wall
  // there): both keep their samples.
  CasterScene prism(vtkFiberTestVolume::PRISM, 48, 160, 160);
  prism.SetSinglePolygon(
    { -0.6, -0.5, 0.6, -0.5, 0.2, 0.0, 0.6, 0.5, -0.6, 0.5 }, /*closed=*/false);
  ExpectSkippingWithinMacrocellsKeepsTheFrame(prism, "Prism, open arrow", 0.95);
  CasterScene orbital(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 160, 160);
  for (int p = 0; p < orbital.Polygons->GetNumberOfPolygons(); ++p)
  {
    orbital.Polygons->SetClosed(p, p != 1); // one open polyline among closed polygons
  }
  orbital.Prepare();
  ExpectSkippingWithinMacrocellsKeepsTheFrame(orbital, "Molecular Orbital, an open polyline", 0.95);
  // A no-data slab |x| < 0.1 (points 18 to 21 of 40, inside one macrocell) through a square
  // whose wall x = 0 lies in it: samples on both sides of the slab differ in sign, but no
  // bracket joins them.
  auto image = fibertest::SampledBox(
    40, [](double x, double, double) { return std::abs(x) < 0.1 ? std::nan("") : x; },
    [](double, double y, double) { return y; });
  CasterScene noData(image, 160, 160);
  noData.SetSinglePolygon({ -0.5, -0.5, 0.0, -0.5, 0.0, 0.5, -0.5, 0.5 });
  ExpectSkippingWithinMacrocellsKeepsTheFrame(noData, "square with a wall in a no-data slab", 0.95);
  // f1 steps from -0.5 to 0.5 across a no-data plane x = 0: the speed bound, blind to the
  // step, would let a distance jump cross it from far inside to far outside.
  auto step = fibertest::SampledBox(
    41,
    [](double x, double, double) {
      return std::abs(x) < 1e-9 ? std::nan("") : (x < 0 ? -0.5 : 0.5) + 0.05 * x;
    },
    [](double, double y, double) { return y; });
  CasterScene stepScene(step, 160, 160);
  stepScene.SetSinglePolygon({ -0.7, -0.5, 0.0, -0.5, 0.0, 0.5, -0.7, 0.5 });
  ExpectSkippingWithinMacrocellsKeepsTheFrame(stepScene, "a step across a no-data plane", 0.95);
}

TEST(FiberRayCaster, OneAndTwoThreadsGiveIdenticalFrames)
{
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 150, 130);
  Caster::Image frames[2];
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false),
      [&]() { frames[threads - 1] = scene.Render(); });
  }
  EXPECT_GT(HitCount(frames[0]), 1500u);
  EXPECT_EQ(frames[0].Samples, frames[1].Samples);
  EXPECT_EQ(0,
    std::memcmp(
      frames[0].Color.data(), frames[1].Color.data(), frames[0].Color.size() * sizeof(float)));
  EXPECT_EQ(0,
    std::memcmp(
      frames[0].Depth.data(), frames[1].Depth.data(), frames[0].Depth.size() * sizeof(float)));
  // NaN != NaN: compare the hit points bit for bit as well.
  EXPECT_EQ(0,
    std::memcmp(frames[0].HitPoint.data(), frames[1].HitPoint.data(),
      frames[0].HitPoint.size() * sizeof(float)));
}

TEST(FiberRayCaster, PixelStrideReplicatesEveryNthPixel)
{
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 100, 70);
  const Caster::Image full = scene.Render();
  scene.Settings.PixelStride = 3;
  const Caster::Image coarse = scene.Render();
  EXPECT_LT(9 * coarse.Samples, full.Samples * 11 / 10);
  int mismatches = 0;
  for (int j = 0; j < scene.Height; ++j)
  {
    for (int i = 0; i < scene.Width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * scene.Width + i;
      const std::size_t traced = static_cast<std::size_t>(j - j % 3) * scene.Width + (i - i % 3);
      mismatches +=
        std::memcmp(&coarse.Color[4 * pixel], &full.Color[4 * traced], 4 * sizeof(float)) != 0 ||
        coarse.Depth[pixel] != full.Depth[traced];
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(HitCount(coarse), 500u);
}

TEST(FiberRayCaster, PixelStrideWithoutReplicationKeepsTheTracedPixels)
{
  // ReplicateStride false: the image is the traced pixels alone, the same values as the
  // replicated frame's at each block's lower-left pixel; the hit region stays in the
  // viewport's pixels.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 100, 70);
  scene.Settings.PixelStride = 3;
  const Caster::Image replicated = scene.Render();
  scene.Settings.ReplicateStride = false;
  const Caster::Image compact = scene.Render();
  ASSERT_EQ(compact.Width, 34);
  ASSERT_EQ(compact.Height, 24);
  ASSERT_EQ(compact.Color.size(), 4u * 34 * 24);
  EXPECT_EQ(compact.Samples, replicated.Samples);
  for (int a = 0; a < 4; ++a)
  {
    EXPECT_EQ(compact.HitRegion[a], replicated.HitRegion[a]);
  }
  int mismatches = 0;
  for (int j = 0; j < compact.Height; ++j)
  {
    for (int i = 0; i < compact.Width; ++i)
    {
      const std::size_t traced = static_cast<std::size_t>(j) * compact.Width + i;
      const std::size_t pixel = static_cast<std::size_t>(3 * j) * scene.Width + 3 * i;
      mismatches += std::memcmp(&compact.Color[4 * traced], &replicated.Color[4 * pixel],
                      4 * sizeof(float)) != 0 ||
        compact.Depth[traced] != replicated.Depth[pixel];
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(HitCount(compact), 50u);
}

TEST(FiberRayCaster, OpaqueGeometryDepthStopsTheRays)
{
  // An opaque plane at the median depth of the surface: hits in front of it stay (up to the
  // refinement of a bracket that now closes at the plane), hits behind it vanish.
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 120, 120);
  scene.MakeOpaque();
  const Caster::Image open = scene.Render();
  std::vector<float> depths;
  for (float z : open.Depth)
  {
    if (z < 1.0f)
    {
      depths.push_back(z);
    }
  }
  ASSERT_GT(depths.size(), 1500u);
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  const float plane = depths[depths.size() / 2];
  const std::vector<float> opaque(open.Depth.size(), plane);
  scene.OpaqueDepth = opaque.data();
  const Caster::Image blocked = scene.Render();
  std::size_t kept = 0, behind = 0, wrong = 0;
  for (std::size_t pixel = 0; pixel < open.Depth.size(); ++pixel)
  {
    if (open.Depth[pixel] < plane - 1e-4f)
    {
      ++kept;
      wrong += !(std::abs(blocked.Depth[pixel] - open.Depth[pixel]) < 1e-6f);
    }
    else if (open.Depth[pixel] > plane + 1e-4f && open.Depth[pixel] < 1.0f)
    {
      ++behind;
      wrong += blocked.Depth[pixel] < 1.0f && !(blocked.Depth[pixel] <= plane + 1e-6f);
    }
    wrong += blocked.Depth[pixel] < 1.0f && blocked.Depth[pixel] > plane + 1e-6f;
  }
  std::cout << kept << " hits in front of the plane, " << behind << " behind, " << wrong << " wrong"
            << std::endl;
  EXPECT_GT(kept, 700u);
  EXPECT_GT(behind, 700u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_LT(blocked.Samples, open.Samples);
}

TEST(FiberRayCaster, InterpolateBetweenHitsTracesFewerRaysForNearlyTheSameFrame)
{
  // A view where a voxel covers several pixels (48^3 at 400^2) of an opaque surface: the
  // interpolated still frame takes far fewer samples, covers the same pixels and differs by
  // more than 8 levels in a few pixels at most; the pixels it fills lie on the traced surface.
  CasterScene scene(vtkFiberTestVolume::REVOLUTION, 48, 400, 400);
  const Caster::Image traced = scene.Render();
  scene.Settings.InterpolateBetweenHits = true;
  const Caster::Image filled = scene.Render();
  const std::size_t hits = HitCount(traced);
  ASSERT_GT(hits, 20000u);
  std::size_t coverage = 0, off = 0, moved = 0;
  for (std::size_t pixel = 0; pixel < traced.Depth.size(); ++pixel)
  {
    const bool a = traced.Depth[pixel] < 1.0f, b = filled.Depth[pixel] < 1.0f;
    coverage += a != b;
    float worst = 0.0f;
    for (int c = 0; c < 4; ++c)
    {
      worst = std::max(worst, std::abs(traced.Color[4 * pixel + c] - filled.Color[4 * pixel + c]));
    }
    off += worst > 8.0f / 255.0f;
    if (a && b)
    {
      double e2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        e2 += std::pow(
          static_cast<double>(traced.HitPoint[3 * pixel + c] - filled.HitPoint[3 * pixel + c]), 2);
      }
      // The mean of hits on a smooth surface lies within a few thousandths of a voxel of it;
      // a pixel between two that see past a feature one pixel thin (the revolved disk seen
      // edge-on) does not.
      moved += e2 > 0.05 * 0.05;
    }
  }
  std::cout << "samples " << traced.Samples << " -> " << filled.Samples << ", coverage differs in "
            << coverage << ", colour off in " << off << " of " << hits
            << " pixels, hit moved by more than 0.05 voxel in " << moved << std::endl;
  EXPECT_LT(filled.Samples, traced.Samples * 2 / 3);
  EXPECT_LE(coverage, hits / 1000);
  EXPECT_LE(off, hits / 500);
  EXPECT_LE(moved, hits / 1000);
  for (int a = 0; a < 4; ++a)
  {
    EXPECT_NEAR(filled.HitRegion[a], traced.HitRegion[a], 2);
  }

  // Opaque geometry: no pixel filled with a surface behind it.
  std::vector<float> depths;
  for (float z : traced.Depth)
  {
    if (z < 1.0f)
    {
      depths.push_back(z);
    }
  }
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  const float plane = depths[depths.size() / 2];
  const std::vector<float> opaque(traced.Depth.size(), plane);
  scene.OpaqueDepth = opaque.data();
  const Caster::Image blocked = scene.Render();
  std::size_t behind = 0, kept = 0;
  for (float z : blocked.Depth)
  {
    behind += z < 1.0f && z > plane + 1e-6f;
    kept += z < 1.0f;
  }
  EXPECT_EQ(behind, 0u);
  EXPECT_GT(kept, hits / 4);
  scene.OpaqueDepth = nullptr;

  // Guaranteed hits and subsampled frames trace every pixel as before.
  scene.Settings.GuaranteedHits = true;
  const Caster::Image guaranteed = scene.Render();
  scene.Settings.InterpolateBetweenHits = false;
  const Caster::Image guaranteedTraced = scene.Render();
  EXPECT_EQ(guaranteed.Samples, guaranteedTraced.Samples);
  EXPECT_EQ(guaranteed.Color, guaranteedTraced.Color);
  scene.Settings.GuaranteedHits = false;
  scene.Settings.PixelStride = 2;
  const Caster::Image coarse = scene.Render();
  scene.Settings.InterpolateBetweenHits = true;
  const Caster::Image coarseFilled = scene.Render();
  EXPECT_EQ(coarse.Color, coarseFilled.Color);
  EXPECT_EQ(coarse.Depth, coarseFilled.Depth);
}

TEST(FiberRayCaster, NothingToDrawGivesAnEmptyFrame)
{
  CasterScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 32, 64, 64);
  // A polygon that matches nothing: every macrocell is dead, not one sample is taken.
  scene.SetSinglePolygon({ 5.0, 5.0, 6.0, 5.0, 6.0, 6.0 });
  const Caster::Image nothing = scene.Render();
  EXPECT_EQ(HitCount(nothing), 0u);
  EXPECT_EQ(scene.Caster.GetLiveFraction(), 0.0);
  EXPECT_EQ(nothing.Samples, 0u);
  // Volumes thinner than 2 points along an axis, and a missing volume, are refused.
  const int thin[3] = { 1, 5, 7 };
  std::vector<float> pair(2 * 35, 0.5f);
  EXPECT_FALSE(scene.Caster.SetVolume(pair.data(), thin));
  const int dims[3] = { 4, 4, 4 };
  EXPECT_FALSE(scene.Caster.SetVolume(nullptr, dims));
  const Caster::Image refused = scene.Render();
  EXPECT_EQ(refused.Depth.size(), 64u * 64u);
  EXPECT_EQ(HitCount(refused), 0u);
  // No polygons at all.
  scene.Polygons->RemoveAllPolygons();
  scene.Prepare();
  EXPECT_EQ(HitCount(scene.Render()), 0u);
}

TEST(FiberRayMarch, FloorIsStdFloor)
{
  // The march's float Floor (no library call) gives std::floor's value: integers, halves,
  // values just off integers, tiny and huge magnitudes, infinities and NaN.
  std::vector<float> values = { 0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 1e-30f, -1e-30f, 2.999999f,
    -2.000001f, 8388607.5f, -8388607.5f, 8388608.0f, -8388608.0f, 16777217.0f, -3e9f, 3e38f,
    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity() };
  for (int i = -2000; i <= 2000; ++i)
  {
    const float x = 0.37f * static_cast<float>(i);
    values.push_back(x);
    values.push_back(std::nextafter(std::round(x), 1e30f));
    values.push_back(std::nextafter(std::round(x), -1e30f));
  }
  for (const float x : values)
  {
    EXPECT_EQ(fs::Floor(x), std::floor(x)) << x;
  }
  EXPECT_TRUE(std::isnan(fs::Floor(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_EQ(fs::Floor(-2.5), -3.0); // double: std::floor itself
}

namespace
{
/// A range model whose every sample lies on the boundary of its one closed polygon.
struct OnTheBoundary
{
  using Real = float;
  static constexpr int MaximumNumberOfPolygons = 1;
  mutable std::vector<float> Times;
  int NumberOfPolygons() const { return 1; }
  bool Closed(int) const { return true; }
  bool Sample(float t, float u[2], float d[]) const
  {
    this->Times.push_back(t);
    u[0] = u[1] = 0.5f;
    d[0] = 0.0f;
    return true;
  }
  float Chord(int, const float*, const float*, int*, bool*) const { return -1.0f; }
  float Side(int, int, const float*) const { return 0.0f; }
  float BoundaryValue(int, int, float) const { return 0.0f; }
};
struct NeverDone
{
  bool Composite(const fs::MarchHit<float>&) { return false; }
};
} // namespace

TEST(FiberRayMarch, GuaranteedStepsSurviveAVanishingSpeedBound)
{
  // A sample on the boundary (distance 0) under a speed bound so small that 1 / (slope speed)
  // overflows float: the steps must still be the minimum step, every one at a finite t.
  OnTheBoundary model;
  NeverDone sink;
  fs::MarchPolicy<float> policy;
  policy.Guaranteed = true;
  policy.MinimumStep = 0.01f;
  fs::RayMarch<OnTheBoundary, NeverDone> march(model, sink, policy, 0.0f);
  march.March(0.0f, 1.0f, 1e-44f);
  ASSERT_GE(model.Times.size(), 100u);
  EXPECT_LE(model.Times.size(), 102u);
  for (const float t : model.Times)
  {
    ASSERT_TRUE(std::isfinite(t));
  }
  EXPECT_EQ(model.Times.back(), 1.0f);
}

namespace
{
/// A piece of `scene`'s image (point extent `owned`, grown by `ghosts` points within the whole
/// extent, as ParaView delivers an MPI piece) drawn by a caster of its own, with the whole
/// volume's ranges, owned box and whole box: its frame, and its pixels' hit distances.
struct PieceFrame
{
  Caster::Image Image;
  std::vector<double> Distances;
};

PieceFrame RenderPiece(CasterScene& scene, const int owned[6], int ghosts, bool tellTheBoxes)
{
  int whole[6], data[6];
  scene.Image->GetExtent(whole);
  for (int a = 0; a < 3; ++a)
  {
    data[2 * a] = std::max(whole[2 * a], owned[2 * a] - ghosts);
    data[2 * a + 1] = std::min(whole[2 * a + 1], owned[2 * a + 1] + ghosts);
  }
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(scene.Image);
  voi->SetVOI(data);
  voi->Update();
  CasterScene piece(voi->GetOutput(), scene.Width, scene.Height);
  piece.Camera = scene.Camera;
  piece.Settings = scene.Settings;
  piece.Polygons->DeepCopy(scene.Polygons);
  piece.Pair->UseCustomRangesOn();
  piece.Pair->SetRange1(scene.Pair->GetUsedRange1());
  piece.Pair->SetRange2(scene.Pair->GetUsedRange2());
  piece.Prepare();
  if (tellTheBoxes)
  {
    int lo[3], hi[3], wholeLo[3], wholeHi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = owned[2 * a] - data[2 * a];
      hi[a] = owned[2 * a + 1] - data[2 * a];
      wholeLo[a] = whole[2 * a] - data[2 * a];
      wholeHi[a] = whole[2 * a + 1] - data[2 * a];
    }
    piece.Caster.SetOwnedBox(lo, hi);
    piece.Caster.SetWholeBox(wholeLo, wholeHi);
  }
  PieceFrame frame;
  frame.Image = piece.Render();
  frame.Distances = piece.Distances(frame.Image);
  return frame;
}
}

TEST(FiberRayCaster, PiecesWithGhostPointsDrawTheWholeVolume)
{
  // An MPI piece (DESIGN.md section 8): the points it owns, with ghost points around it, the
  // owned and the whole box told to the caster. Opaque surfaces: per pixel the nearest hit
  // of the pieces must be the whole volume's, with no pixel lost or added at the shared
  // planes, and the shading there the whole volume's (ghost points for the gradient). Cut
  // along z, the camera looking down through both cuts, and grazing along one of them.
  for (const bool bspline : { false, true })
  {
    CasterScene scene(vtkFiberTestVolume::REVOLUTION, 48, 200, 200);
    scene.Settings.Interpolation = bspline ? Linear::CubicBSpline : Linear::Linear;
    scene.MakeOpaque();
    for (const bool grazing : { false, true })
    {
      if (grazing)
      {
        const double z = -1.0 + 2.0 * 23.0 / 47.0; // the plane z index 23
        scene.Camera.Position = { -5.5, 0.3, z };
        scene.Camera.FocalPoint = { 0.0, 0.0, z };
      }
      const Caster::Image whole = scene.Render();
      const std::vector<double> reference = scene.Distances(whole);
      const int cuts[][2] = { { 0, 23 }, { 23, 31 }, { 31, 47 } };
      // Ghosts and boxes (as ParaView delivers a piece now), the boxes without ghosts (a
      // filter upstream that passes none), and pieces alone (as before: no boxes).
      for (const int mode : { 0, 1, 2 })
      {
        const bool told = mode < 2;
        std::vector<double> nearest(reference.size(), std::numeric_limits<double>::infinity());
        std::vector<float> color(4 * reference.size(), 0.0f);
        for (const auto& cut : cuts)
        {
          const int owned[6] = { 0, 47, 0, 47, cut[0], cut[1] };
          const PieceFrame piece =
            RenderPiece(scene, owned, mode == 0 ? (bspline ? 3 : 1) : 0, told);
          for (std::size_t i = 0; i < nearest.size(); ++i)
          {
            if (piece.Distances[i] < nearest[i])
            {
              nearest[i] = piece.Distances[i];
              std::copy(&piece.Image.Color[4 * i], &piece.Image.Color[4 * i] + 4, &color[4 * i]);
            }
          }
        }
        std::size_t coverage = 0, shading = 0, hits = 0; // hits: within a voxel
        double worst = 0.0;
        for (std::size_t i = 0; i < nearest.size(); ++i)
        {
          // A pixel lost or added, or a hit on another surface (more than a voxel away: a
          // crossing lost at a shared plane, the ray going on to the next surface).
          if (std::isfinite(reference[i]) != std::isfinite(nearest[i]) ||
            std::abs(reference[i] - nearest[i]) > scene.Voxel())
          {
            ++coverage;
            continue;
          }
          if (!std::isfinite(reference[i]))
          {
            continue;
          }
          ++hits;
          worst = std::max(worst, std::abs(reference[i] - nearest[i]) / scene.Voxel());
          float off = 0.0f;
          for (int c = 0; c < 3; ++c)
          {
            off = std::max(off, std::abs(color[4 * i + c] - whole.Color[4 * i + c]));
          }
          shading += off > 8.0f / 255.0f ? 1 : 0;
        }
        std::cout << (bspline ? "B-spline" : "linear") << (grazing ? ", grazing" : ", oblique")
                  << (mode == 0      ? ", ghosts and boxes"
                         : mode == 1 ? ", boxes alone"
                                     : ", pieces alone")
                  << ": " << hits << " pixels hit, " << coverage << " lost or added, " << shading
                  << " shaded more than 8 levels off, largest depth difference " << worst
                  << " voxel" << std::endl;
        EXPECT_GT(hits, 3000u);
        if (mode == 0)
        {
          EXPECT_LE(coverage, 2u);
          EXPECT_LE(shading, 2u);
          EXPECT_LE(worst, 0.01);
        }
        else if (mode == 1 && !bspline)
        {
          // Without ghosts the planes are the borders (no crossing lost there); shading
          // near them uses the cut gradient.
          EXPECT_LE(coverage, 2u);
        }
        else if (mode == 2 && bspline)
        {
          // The seam this guards against: the B-spline clamped at a piece's border moves the
          // surface there (54 lost or added and 116 shading pixels obliquely when written).
          EXPECT_GT(coverage + shading, 10u);
        }
      }
    }
  }
}

TEST(FiberRayCaster, GuaranteedPiecesFindEachCrossingOnce)
{
  // Guaranteed steps in MPI pieces (DESIGN.md section 8): translucent polygons, so that a
  // crossing found by two pieces (both sampling the shared plane) composites twice and one
  // found by none leaves a hole. The pieces' frames are composited front to back per pixel
  // (slabs along z: along a ray they come in the order of their hits) and compared with the
  // whole volume's frame: at most 0.01 % of the pixels more than 8 levels off (issue 21).
  // Cameras: oblique through both cuts, grazing along the plane z index 23 (the middle row
  // of an odd height runs inside it), and looking along the plane's normal.
  for (const bool bspline : { false, true })
  {
    CasterScene scene(vtkFiberTestVolume::REVOLUTION, 48, 200, 201);
    scene.Settings.Interpolation = bspline ? Linear::CubicBSpline : Linear::Linear;
    scene.Settings.GuaranteedHits = true;
    for (int p = 0; p < scene.Polygons->GetNumberOfPolygons(); ++p)
    {
      double rgba[4];
      scene.Polygons->GetColor(p, rgba);
      scene.Polygons->SetColor(p, rgba[0], rgba[1], rgba[2], 0.45);
    }
    scene.Prepare();
    const double z23 = -1.0 + 2.0 * 23.0 / 47.0; // the plane z index 23
    for (const int camera : { 0, 1, 2 })
    {
      if (camera == 1)
      {
        scene.Camera.Position = { -5.5, 0.3, z23 };
        scene.Camera.FocalPoint = { 0.0, 0.0, z23 };
      }
      else if (camera == 2)
      {
        scene.Camera.Position = { 0.4, -0.3, 6.0 };
        scene.Camera.FocalPoint = { 0.0, 0.0, 0.0 };
        scene.Camera.ViewUp = { 0.0, 1.0, 0.0 };
      }
      const Caster::Image whole = scene.Render();
      const int cuts[][2] = { { 0, 23 }, { 23, 31 }, { 31, 47 } };
      std::vector<PieceFrame> pieces;
      for (const auto& cut : cuts)
      {
        const int owned[6] = { 0, 47, 0, 47, cut[0], cut[1] };
        pieces.push_back(RenderPiece(scene, owned, bspline ? 3 : 1, true));
      }
      const std::size_t n = whole.Color.size() / 4;
      std::size_t off = 0, covered = 0;
      for (std::size_t i = 0; i < n; ++i)
      {
        std::vector<std::size_t> order;
        for (std::size_t k = 0; k < pieces.size(); ++k)
        {
          if (std::isfinite(pieces[k].Distances[i]))
          {
            order.push_back(k);
          }
        }
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
          return pieces[a].Distances[i] < pieces[b].Distances[i];
        });
        float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
        for (const std::size_t k : order)
        {
          const float* c = &pieces[k].Image.Color[4 * i];
          for (int ch = 0; ch < 4; ++ch)
          {
            color[ch] += (1.0f - color[3]) * c[ch];
          }
        }
        float worst = 0.0f;
        for (int ch = 0; ch < 4; ++ch)
        {
          worst = std::max(worst, std::abs(color[ch] - whole.Color[4 * i + ch]));
        }
        off += worst > 8.0f / 255.0f ? 1 : 0;
        covered += whole.Color[4 * i + 3] > 0.0f ? 1 : 0;
      }
      std::cout << (bspline ? "B-spline" : "linear")
                << (camera == 0      ? ", oblique"
                       : camera == 1 ? ", grazing z23"
                                     : ", along the normal")
                << ": " << covered << " pixels covered, " << off
                << " more than 8 levels off the whole volume" << std::endl;
      EXPECT_GT(covered, 3000u);
      EXPECT_LE(off, n / 10000);
    }
  }
}
