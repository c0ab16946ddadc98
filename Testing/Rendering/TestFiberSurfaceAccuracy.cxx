// SPDX-License-Identifier: BSD-3-Clause
// Depth accuracy of the GPU fiber surfaces against independent references (DESIGN.md
// section 5 measures): the Revolution closed form, and the CPU reference tracer on the same
// sampled (trilinear) volume. Each test prints its measures.
#include "FiberClosedForms.h"
#include "FiberRenderHelpers.h"

#include <gtest/gtest.h>

using fibertest::CompareDepths;
using fibertest::DepthErrors;
using fibertest::FiberScene;
using fibertest::Report;

namespace
{
/// Per pixel, the closed-form hit of the Revolution preset's first polygon.
std::vector<double> RevolutionReference(FiberScene& scene, int dims)
{
  const int grid[3] = { dims, dims, dims };
  const auto tracerGrid = fibersurfaces::TracerGrid::ForTestVolume(grid);
  const auto camera = scene.TracerCamera();
  int* size = scene.Window->GetSize();
  const std::vector<fibersurfaces::Point2> polygon(scene.Polygons->GetCleanVertices(0));
  std::vector<double> reference(static_cast<std::size_t>(size[0]) * size[1], fibertest::Inf);
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = 0; i < size[0]; ++i)
    {
      fibersurfaces::Vec3 o, d;
      camera.Ray(i + 0.5, j + 0.5, size[0], size[1], o, d);
      double t0, t1;
      if (fibersurfaces::ReferenceTracer::ClipToGrid(tracerGrid, o, d, &t0, &t1))
      {
        reference[j * size[0] + i] = fibertest::RevolutionHit(polygon, o, d, t0, t1);
      }
    }
  }
  return reference;
}

/// The CPU reference tracer on the very volume the mapper renders (double precision, the
/// same reconstruction filter).
std::vector<double> TracerReference(FiberScene& scene, double stepVoxels,
  fibersurfaces::ImageSampler::Interpolation interpolation = fibersurfaces::ImageSampler::Interpolation::Linear)
{
  vtkImageData* image = scene.Source->GetOutput();
  const fibersurfaces::ImageSampler field(image, image->GetPointData()->GetArray("f1"),
    image->GetPointData()->GetArray("f2"), interpolation);
  fibersurfaces::ReferenceTracer tracer;
  tracer.Camera = scene.TracerCamera();
  int* size = scene.Window->GetSize();
  tracer.Width = size[0];
  tracer.Height = size[1];
  tracer.StepVoxels = stepVoxels;
  double r1[2], r2[2];
  image->GetPointData()->GetArray("f1")->GetRange(r1);
  image->GetPointData()->GetArray("f2")->GetRange(r2);
  tracer.RangeMap = fibersurfaces::FiberRangeMap::FromDataRange(r1, r2);
  tracer.SetPolygons(scene.Polygons);
  return tracer.Trace(field, field.GetGrid()).Distance;
}
}

TEST(FiberSurfaceAccuracy, RevolutionFixedSegmentsAgainstClosedForm)
{
  // The setting: Revolution 128^3 at 512^2, segment 0.25 voxel, fixed segments.
  const int dims = 128;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 512, 512);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Render();
  const DepthErrors e =
    CompareDepths(scene.RenderedDistances(), RevolutionReference(scene, dims), 2.0 / (dims - 1));
  Report("Revolution 128^3 @512^2, segment 0.25, fixed", e);
  EXPECT_GT(e.ReferenceHits, 50000u);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
}

TEST(FiberSurfaceAccuracy, RevolutionGuaranteedAgainstClosedForm)
{
  const int dims = 128;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 512, 512);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Mapper->SetGuaranteedHits(true);
  scene.Render();
  const DepthErrors e =
    CompareDepths(scene.RenderedDistances(), RevolutionReference(scene, dims), 2.0 / (dims - 1));
  Report("Revolution 128^3 @512^2, guaranteed", e);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.MissedFraction, 0.0005);
  EXPECT_LE(e.FalseFraction, 0.0005);
}

namespace
{
void MakeOpaque(FiberScene& scene)
{
  for (int p = 0; p < scene.Polygons->GetNumberOfPolygons(); ++p)
  {
    double rgba[4];
    scene.Polygons->GetColor(p, rgba);
    scene.Polygons->SetColor(p, rgba[0], rgba[1], rgba[2], 1.0);
  }
}
}

TEST(FiberSurfaceAccuracy, MolecularOrbitalAgainstReferenceTracer)
{
  // Three polygons on smooth sampled data. All opaque here: with a translucent one in front
  // the mapper's depth is the first opaque hit behind it, the tracer's the first of any.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 160, 160);
  MakeOpaque(scene);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Render();
  const DepthErrors e =
    CompareDepths(scene.RenderedDistances(), TracerReference(scene, 0.02), 2.0 / (dims - 1));
  Report("Molecular Orbital 48^3 @160^2 vs tracer", e);
  EXPECT_GT(e.ReferenceHits, 3000u);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
}

TEST(FiberSurfaceAccuracy, CubicBSplineAgainstReferenceTracer)
{
  // The B-spline mapper against the tracer with the same B-spline, on coarse data where the
  // two filters differ visibly.
  const int dims = 24;
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 160, 160);
  MakeOpaque(scene);
  scene.Mapper->SetInterpolationToCubicBSpline();
  scene.Mapper->SetSegmentSize(0.25);
  scene.Render();
  const std::vector<double> rendered = scene.RenderedDistances();
  const DepthErrors e = CompareDepths(rendered,
    TracerReference(scene, 0.02, fibersurfaces::ImageSampler::Interpolation::CubicBSpline), 2.0 / (dims - 1));
  Report("Molecular Orbital 24^3 @160^2 B-spline vs B-spline tracer", e);
  EXPECT_GT(e.ReferenceHits, 3000u);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.MissedFraction + e.FalseFraction, 0.005);
  // And it is really a different surface from the trilinear one.
  const DepthErrors againstLinear = CompareDepths(rendered, TracerReference(scene, 0.02), 2.0 / (dims - 1));
  Report("  same render vs the trilinear tracer", againstLinear);
  EXPECT_GT(againstLinear.RmsVoxels, 0.05);
}
