// SPDX-License-Identifier: BSD-3-Clause
// Numerical hard cases and awkward inputs for the GPU fiber surfaces (issue: robustness),
// each against an exact answer (the Prism closed form) or the CPU reference tracer on the
// same volume: huge polygons, slivers thinner than a distance-field texel, rays through
// polygon vertices and along the surface, plateaus lying exactly on a polygon edge, the
// extremes of the segment size, the smallest volumes, and the GL texture limit.
#include "FiberClosedForms.h"
#include "FiberDepthExpectations.h"
#include "FiberTestVolumes.h"
#include "FiberTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using fibertest::CompareDepths;
using fibertest::DepthErrors;
using fibertest::ExpectDepthAccuracy;
using fibertest::FiberScene;
using fibertest::MakeOpaque;
using fibertest::Report;
using fibertest::TracerReference;

namespace
{
/// Per pixel, the closed-form hit of a Prism scene's polygon `p` (f1 = x, f2 = y exactly, so
/// the fiber surface is the polygon extruded along z, whatever the grid resolution).
std::vector<double> PrismReference(FiberScene& scene, int p = 0)
{
  const std::vector<fibersurfaces::Point2> polygon(scene.Polygons->GetCleanVertices(p));
  const bool closed = scene.Polygons->GetClosed(p);
  return fibertest::ClosedFormReference(
    scene, [&](const fibersurfaces::Vec3& o, const fibersurfaces::Vec3& d, double t0, double t1) {
      return fibertest::PrismHit(polygon, closed, o, d, t0, t1).T;
    });
}

void SetSinglePolygon(FiberScene& scene, const std::vector<double>& xy, bool closed = true)
{
  scene.Polygons->RemoveAllPolygons();
  scene.Polygons->AddPolygon(xy.data(), static_cast<int>(xy.size() / 2), closed);
  scene.Polygons->SetColor(0, 0.3, 0.6, 0.9, 1.0);
}

}

TEST(FiberSurfaceHardCases, TenThousandVertexPolygonUsesTheDistanceTexture)
{
  // A circle of 10 000 vertices: far beyond the 256 vertices the shader holds for exact
  // distances, so the mapper says so and falls back to the 256^2 distance texture. The
  // surface must still be the cylinder, to the texture's accuracy.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::PRISM, dims, 160, 160);
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  std::vector<double> circle;
  for (int v = 0; v < 10000; ++v)
  {
    const double a = 2.0 * M_PI * v / 10000.0;
    circle.push_back(0.1 + 0.6 * std::cos(a));
    circle.push_back(-0.05 + 0.6 * std::sin(a));
  }
  SetSinglePolygon(scene, circle);
  scene.Render();
  EXPECT_TRUE(messages->WarningContains(
    "Polygon 0 has 10000 vertices, more than the exact-distance budget has left (256 of 256)"));
  std::cout << "SDF build for 10000 vertices: " << scene.Mapper->GetLastDistanceFieldMilliseconds()
            << " ms" << std::endl;
  ExpectDepthAccuracy("10000-vertex circle vs closed form", scene.RenderedDistances(),
    PrismReference(scene), 2.0 / (dims - 1), 0.05, 0.005, 6000u);
}

TEST(FiberSurfaceHardCases, SliverThinnerThanATexelIsFoundByGuaranteedHits)
{
  // A rectangle 1e-3 wide in f1 (1/2000 of the range, 1/8 of a distance-field texel, 1/40 of a
  // voxel): both walls lie inside one march segment, so fixed segments see no sign change and
  // miss most of it. Range-space sphere tracing must find it: its steps shrink with the exact
  // distance to the polygon.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::PRISM, dims, 160, 160);
  SetSinglePolygon(scene, { 0.2, -0.6, 0.201, -0.6, 0.201, 0.6, 0.2, 0.6 });
  scene.Mapper->SetSegmentSize(0.25);
  const std::vector<double> reference = PrismReference(scene);
  scene.Render();
  const DepthErrors fixed = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("sliver, fixed segments 0.25", fixed);
  scene.Mapper->SetGuaranteedHits(true);
  scene.Render();
  ExpectDepthAccuracy("sliver, guaranteed", scene.RenderedDistances(), reference, 2.0 / (dims - 1),
    0.05, 0.01, 2000u);
  EXPECT_GT(fixed.MissedFraction, 0.2); // the failure mode this case exists for
}

TEST(FiberSurfaceHardCases, RaysThroughVerticesAndAlongTheWalls)
{
  // Square prism seen from (3, 3, 0.3) towards the origin through an odd-sized image: the
  // middle column's rays lie in the plane x = y and meet the prism exactly on the edge
  // through the vertex (0.5, 0.5). Then from above along z with a narrow perspective: every
  // ray meets the walls at a grazing angle. Both against the closed form.
  const int dims = 48;
  const double voxel = 2.0 / (dims - 1);
  FiberScene scene(vtkFiberTestVolume::PRISM, dims, 161, 161);
  SetSinglePolygon(scene, { -0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5 });
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(3.0, 3.0, 0.3);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Render();
  std::vector<double> reference = PrismReference(scene);
  std::vector<double> rendered = scene.RenderedDistances();
  ExpectDepthAccuracy(
    "square prism, rays through the vertex edge", rendered, reference, voxel, 0.02, 0.005);
  int columnHits = 0;
  for (int j = 0; j < 161; ++j)
  {
    const std::size_t i = static_cast<std::size_t>(j) * 161 + 80;
    if (std::isfinite(reference[i]))
    {
      ++columnHits;
      ASSERT_TRUE(std::isfinite(rendered[i])) << "row " << j;
      EXPECT_NEAR(rendered[i], reference[i], 0.1 * voxel) << "row " << j;
    }
  }
  EXPECT_GT(columnHits, 40);

  camera->SetPosition(0.02, 0.03, 6.0);
  camera->SetFocalPoint(0.02, 0.03, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(20.0);
  scene.Render();
  reference = PrismReference(scene);
  // Along a grazing ray a depth error is the lateral error divided by the grazing angle's
  // sine (here 0.03 to 0.2): allow proportionally more, but the walls must all be there.
  ExpectDepthAccuracy("square prism seen along its walls (grazing)", scene.RenderedDistances(),
    reference, voxel, 0.2, 0.01, 1000u);
}

TEST(FiberSurfaceHardCases, PlateauExactlyOnAPolygonEdge)
{
  // f1 = min(x, 0.2): a plateau filling x >= 0.2 whose value is exactly the f1 of the
  // polygon's right edge, so every sample there has d = 0. The sign rule must make it one
  // side consistently: no speckle of false hits inside the plateau, nothing double counted,
  // and the same surface as the double-precision tracer with the same rule.
  const int dims = 40;
  FiberScene scene(vtkFiberTestVolume::PRISM, dims, 160, 160);
  auto image = fibertest::SampledBox(
    dims, [](double x, double, double) { return std::min(x, 0.2); },
    [](double, double y, double) { return y; });
  scene.Mapper->SetInputData(image);
  SetSinglePolygon(scene, { -0.5, -0.5, 0.2, -0.5, 0.2, 0.5, -0.5, 0.5 });
  for (bool guaranteed : { false, true })
  {
    // On the plateau |d| = 0, so sphere tracing crawls at MinimumStep: keep it at 0.05 voxel
    // here (1e-3 by default), or llvmpipe's loop limit ends the rays (see SegmentSizeExtremes).
    scene.Mapper->SetGuaranteedHits(guaranteed);
    scene.Mapper->SetMinimumStep(0.05);
    scene.Render();
    ExpectDepthAccuracy(guaranteed ? "plateau on an edge, guaranteed" : "plateau on an edge, fixed",
      scene.RenderedDistances(),
      TracerReference(scene, 0.02, fibersurfaces::FiberInterpolation::Linear, image),
      2.0 / (dims - 1), 0.05, 0.01, 2000u);
  }
}

TEST(FiberSurfaceHardCases, SegmentSizeExtremes)
{
  // A tiny segment must be as exact as the default: 0.003 voxel is 18 000 samples per ray
  // here. On llvmpipe, whose shader loops stop after 65535 iterations, 0.001 voxel (54 000
  // samples) loses surfaces far along the ray: the mapper must say so. (Before the sample
  // loop was flattened, 0.003 voxel already lost 36 % of the pixels.) 16 voxels (half the
  // volume per step) may miss surfaces but must neither crash nor invent them, and the hits
  // it finds are refined onto the surface.
  const int dims = 32;
  FiberScene scene(vtkFiberTestVolume::PRISM, dims, 96, 96);
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  SetSinglePolygon(scene, { -0.5, -0.4, 0.6, -0.3, 0.1, 0.7 });
  const std::vector<double> reference = PrismReference(scene);
  scene.Mapper->SetSegmentSize(0.003);
  scene.Render();
  const std::string renderer = scene.Mapper->GetOpenGLRenderer();
  const DepthErrors fine = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("segment 0.003 voxel on " + renderer, fine);
  EXPECT_LE(fine.RmsVoxels, 0.02);
  EXPECT_LE(fine.MissedFraction + fine.FalseFraction, 0.005);
  EXPECT_FALSE(messages->WarningContains("stops shader loops"));

  scene.Mapper->SetSegmentSize(0.001);
  scene.Render();
  const DepthErrors finest = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("segment 0.001 voxel", finest);
  // The loop cap is the GLSL's on llvmpipe: the CPU backend has none and stays exact.
  const bool gpu = scene.Mapper->GetLastBackend() == vtkFiberSurfaceVolumeMapper::BACKEND_GPU;
  const bool llvmpipe = gpu && renderer.find("llvmpipe") != std::string::npos;
  EXPECT_EQ(messages->WarningContains("llvmpipe (software OpenGL) stops shader loops"), llvmpipe);
  if (!gpu)
  {
    EXPECT_LE(finest.RmsVoxels, 0.02);
    EXPECT_LE(finest.MissedFraction + finest.FalseFraction, 0.005);
  }

  scene.Mapper->SetSegmentSize(16.0);
  scene.Render();
  const DepthErrors coarse = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("segment 16 voxels", coarse);
  EXPECT_LE(coarse.FalseFraction, 0.005);
  EXPECT_LE(coarse.RmsVoxels, 0.05);
  EXPECT_GT(coarse.ReferenceHits - coarse.MissedFraction * coarse.ReferenceHits,
    0.1 * coarse.ReferenceHits);
}

TEST(FiberSurfaceHardCases, MarschnerLobbGuaranteedFindsWhatFixedSegmentsMiss)
{
  // High-frequency ripples at a segment of 1 voxel: fixed segments step over thin crossings;
  // the guaranteed mode must find them (against the tracer at 1/50 voxel).
  const int dims = 40;
  FiberScene scene(vtkFiberTestVolume::MARSCHNER_LOBB, dims, 128, 128);
  MakeOpaque(scene);
  scene.Mapper->SetSegmentSize(1.0);
  scene.Render();
  const std::vector<double> reference = TracerReference(scene, 0.02);
  const DepthErrors fixed = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("Marschner-Lobb 40^3, fixed segments 1 voxel", fixed);
  scene.Mapper->SetGuaranteedHits(true);
  scene.Render();
  const DepthErrors guaranteed =
    CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
  Report("Marschner-Lobb 40^3, guaranteed", guaranteed);
  EXPECT_GT(guaranteed.ReferenceHits, 2500u);
  EXPECT_GT(fixed.MissedFraction, 0.1);
  EXPECT_LE(guaranteed.MissedFraction, 0.01);
  EXPECT_LE(guaranteed.FalseFraction, 0.005);
}

TEST(FiberSurfaceHardCases, SmallestVolumes)
{
  // 2 x 2 x 2 points (one cell) still draws the exact prism (f1 = x, f2 = y are trilinear);
  // 1 x 1 x 1 and 1 x N x M are refused with a message, and the scene recovers afterwards.
  FiberScene scene(vtkFiberTestVolume::PRISM, 2, 96, 96);
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  SetSinglePolygon(scene, { -0.5, -0.4, 0.6, -0.3, 0.1, 0.7 });
  // One voxel spans the whole box: a segment of 1/500 voxel samples as densely as 0.1 voxel
  // of a 48^3 volume (the default 0.25 voxel would step over the prism's corners).
  scene.Mapper->SetSegmentSize(0.002);
  scene.Render();
  const std::vector<double> reference = PrismReference(scene);
  ExpectDepthAccuracy("2x2x2 volume vs closed form (in 1/47 of the box)", scene.RenderedDistances(),
    reference, 2.0 / 47, 0.02, 0.005, 2000u);

  for (const auto& dims : { std::array<int, 3>{ 1, 1, 1 }, std::array<int, 3>{ 1, 5, 7 } })
  {
    scene.Source->SetDimensions(dims.data());
    scene.Render();
    EXPECT_FALSE(scene.Mapper->GetLastInputValid());
    EXPECT_TRUE(messages->ErrorContains("at least 2 points along each axis"));
    const std::vector<double> nothing = scene.RenderedDistances();
    EXPECT_EQ(
      std::count_if(nothing.begin(), nothing.end(), [](double t) { return std::isfinite(t); }), 0);
  }
  scene.Source->SetDimensions(2, 2, 2);
  scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastInputValid());
  const DepthErrors e = CompareDepths(scene.RenderedDistances(), reference, 2.0 / 47);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
}

TEST(FiberSurfaceHardCases, VolumeBeyondTheTextureLimitIsRefused)
{
  // One axis one point longer than GL_MAX_3D_TEXTURE_SIZE (2048 on llvmpipe): on the GPU, a
  // clear error naming the limit, nothing drawn, and the next valid input renders again. The
  // CPU backend has no texture limit and draws it.
  FiberScene scene(vtkFiberTestVolume::PRISM, 16, 64, 64);
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  if (fibertest::TestBackend() == vtkFiberSurfaceVolumeMapper::BACKEND_CPU)
  {
    const int dims = 2049;
    scene.Source->SetDimensions(dims, 3, 3);
    scene.Render();
    EXPECT_TRUE(scene.Mapper->GetLastInputValid());
    EXPECT_EQ(scene.Mapper->GetLastBackend(), vtkFiberSurfaceVolumeMapper::BACKEND_CPU);
    EXPECT_FALSE(messages->ErrorContains("texture limit"));
    return;
  }
  scene.Mapper->SetBackendToGPU(); // the limit is the GPU's
  scene.Render();
  ASSERT_TRUE(scene.Mapper->GetLastInputValid());
  const int maximum =
    vtkTextureObject::GetMaximumTextureSize3D(vtkOpenGLRenderWindow::SafeDownCast(scene.Window));
  ASSERT_GT(maximum, 0);
  scene.Source->SetDimensions(maximum + 1, 2, 2);
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(messages->ErrorContains("3D texture limit of " + std::to_string(maximum)));
  const std::vector<double> nothing = scene.RenderedDistances();
  EXPECT_EQ(
    std::count_if(nothing.begin(), nothing.end(), [](double t) { return std::isfinite(t); }), 0);
  scene.Source->SetDimensions(16, 16, 16);
  scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastInputValid());
}
