// SPDX-License-Identifier: BSD-3-Clause
// Depth accuracy of the GPU fiber surfaces against independent references (DESIGN.md
// section 5 measures): the Revolution closed form, and the CPU reference tracer on the same
// sampled (trilinear) volume. Each test prints its measures.
#include "FiberClosedForms.h"
#include "FiberDepthExpectations.h"
#include "FiberTestVolumes.h"

#include "vtkDoubleArray.h"

#include <gtest/gtest.h>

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
/// Per pixel, the closed-form hit of the Revolution preset's first polygon.
std::vector<double> RevolutionReference(FiberScene& scene)
{
  const std::vector<fibersurfaces::Point2> polygon(scene.Polygons->GetCleanVertices(0));
  return fibertest::ClosedFormReference(
    scene, [&](const fibersurfaces::Vec3& o, const fibersurfaces::Vec3& d, double t0, double t1) {
      return fibertest::RevolutionHit(polygon, o, d, t0, t1);
    });
}

}

TEST(FiberSurfaceAccuracy, RevolutionFixedSegmentsAgainstClosedForm)
{
  // The setting: Revolution 128^3 at 512^2, segment 0.25 voxel, fixed segments.
  const int dims = 128;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 512, 512);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Render();
  ExpectDepthAccuracy("Revolution 128^3 @512^2, segment 0.25, fixed", scene.RenderedDistances(),
    RevolutionReference(scene), 2.0 / (dims - 1), 0.02, 0.005, 50000u);
}

TEST(FiberSurfaceAccuracy, RevolutionGuaranteedAgainstClosedForm)
{
  const int dims = 128;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 512, 512);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Mapper->SetGuaranteedHits(true);
  scene.Render();
  const DepthErrors e =
    CompareDepths(scene.RenderedDistances(), RevolutionReference(scene), 2.0 / (dims - 1));
  Report("Revolution 128^3 @512^2, guaranteed", e);
  EXPECT_LE(e.RmsVoxels, 0.02);
  EXPECT_LE(e.MissedFraction, 0.0005);
  EXPECT_LE(e.FalseFraction, 0.0005);
}

TEST(FiberSurfaceAccuracy, MolecularOrbitalAgainstReferenceTracer)
{
  // Three polygons on smooth sampled data, with the texture unit's trilinear filtering and
  // with trilinear in float from 8 fetches. All opaque here: with a translucent one in front
  // the mapper's depth is the first opaque hit behind it, the tracer's the first of any.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 160, 160);
  MakeOpaque(scene);
  scene.Mapper->SetSegmentSize(0.25);
  scene.Render();
  const std::vector<double> reference = TracerReference(scene, 0.02);
  for (bool manual : { false, true })
  {
    scene.Mapper->SetManualTrilinear(manual);
    scene.Render();
    ExpectDepthAccuracy(manual ? "Molecular Orbital 48^3 @160^2 vs tracer, manual trilinear"
                               : "Molecular Orbital 48^3 @160^2 vs tracer, hardware trilinear",
      scene.RenderedDistances(), reference, 2.0 / (dims - 1), 0.02, 0.005, 3000u);
  }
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
  ExpectDepthAccuracy("Molecular Orbital 24^3 @160^2 B-spline vs B-spline tracer", rendered,
    TracerReference(scene, 0.02, fibersurfaces::FiberInterpolation::CubicBSpline), 2.0 / (dims - 1),
    0.02, 0.005, 3000u);
  // And it is really a different surface from the trilinear one.
  const DepthErrors againstLinear =
    CompareDepths(rendered, TracerReference(scene, 0.02), 2.0 / (dims - 1));
  Report("  same render vs the trilinear tracer", againstLinear);
  EXPECT_GT(againstLinear.RmsVoxels, 0.05);
}

namespace
{

void LookAtImage(FiberScene& scene, vtkImageData* image, double distance, bool parallel)
{
  double bounds[6], centre[3];
  image->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
  }
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + 0.8 * distance, centre[1] - distance, centre[2] + 0.6 * distance);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.1);
  scene.Renderer->ResetCameraClippingRange(bounds);
}
}

TEST(FiberSurfaceAccuracy, OrientedAnisotropicGridPerspectiveAndParallel)
{
  const int dims[3] = { 40, 44, 30 };
  vtkSmartPointer<vtkImageData> image = fibertest::OrientedMolecularOrbital(dims);
  for (bool parallel : { false, true })
  {
    FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 8, 160, 160);
    MakeOpaque(scene);
    scene.Mapper->SetInputData(image);
    LookAtImage(scene, image, 3.0, parallel);
    scene.Window->Render();
    const double voxel = 0.04; // the smallest spacing
    ExpectDepthAccuracy(
      parallel ? "Oriented anisotropic grid, parallel" : "Oriented anisotropic grid, perspective",
      scene.RenderedDistances(),
      TracerReference(scene, 0.02, fibersurfaces::FiberInterpolation::Linear, image), voxel, 0.02,
      0.005, 2000u);
  }
}

TEST(FiberSurfaceAccuracy, CameraInsideTheVolume)
{
  // The camera sits inside the Molecular Orbital volume, between the lobes; the mapper then
  // starts rays on the near plane.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 160, 160);
  MakeOpaque(scene);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.55, -0.75, 0.1);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewAngle(70.0);
  camera->SetClippingRange(0.01, 5.0);
  scene.Window->Render();
  ExpectDepthAccuracy("Camera inside the volume", scene.RenderedDistances(),
    TracerReference(scene, 0.02), 2.0 / (dims - 1), 0.02, 0.005, 3000u);
}

TEST(FiberSurfaceAccuracy, LargeOffsetsAndTinyRangesGiveTheSameSurface)
{
  // f1 -> 1e6 + 1e-3 f1 and f2 -> -1e-9 f2 (double arrays), with the polygons mapped the same
  // way, describe the same fiber surfaces: the depths must not change. Float32 of the raw
  // values could not even tell 1e6 + 1e-3 f1 apart; the mapper normalises in double first.
  const int dims = 40;
  FiberScene plain(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 128, 128);
  MakeOpaque(plain);
  plain.Render();
  const std::vector<double> expected = plain.RenderedDistances();

  FiberScene shifted(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, 128, 128);
  shifted.Source->Update();
  vtkNew<vtkImageData> image;
  image->CopyStructure(shifted.Source->GetOutput());
  vtkDataArray* f1 = shifted.Source->GetOutput()->GetPointData()->GetArray("f1");
  vtkDataArray* f2 = shifted.Source->GetOutput()->GetPointData()->GetArray("f2");
  vtkNew<vtkDoubleArray> g1, g2;
  g1->SetName("f1");
  g2->SetName("f2");
  for (vtkIdType i = 0; i < f1->GetNumberOfTuples(); ++i)
  {
    g1->InsertNextValue(1e6 + 1e-3 * f1->GetTuple1(i));
    g2->InsertNextValue(-1e-9 * f2->GetTuple1(i));
  }
  image->GetPointData()->AddArray(g1);
  image->GetPointData()->AddArray(g2);
  shifted.Mapper->SetInputData(image);
  MakeOpaque(shifted);
  for (int p = 0; p < shifted.Polygons->GetNumberOfPolygons(); ++p)
  {
    for (int v = 0; v < shifted.Polygons->GetNumberOfVertices(p); ++v)
    {
      double xy[2];
      shifted.Polygons->GetVertex(p, v, xy);
      shifted.Polygons->SetVertex(p, v, 1e6 + 1e-3 * xy[0], -1e-9 * xy[1]);
    }
  }
  shifted.Render();
  ExpectDepthAccuracy("1e6 + 1e-3 f1, -1e-9 f2 vs plain", shifted.RenderedDistances(), expected,
    2.0 / (dims - 1), 1e-3, 0.002, 1500u);
}
