// SPDX-License-Identifier: BSD-3-Clause
// A window-less fiber surface scene for the CPU ray caster (FiberRayCaster): a volume and
// polygons prepared the way vtkFiberSurfaceVolumeMapper prepares them (packed pair, signed
// distance planes, macrocells), a vtkCamera-like camera, and the per-pixel distances the
// DESIGN.md section 5 measures compare. Shared by the caster tests and the caster benchmark.
#ifndef FiberCasterScene_h
#define FiberCasterScene_h

#include "FiberClosedForms.h"
#include "FiberRayCaster.h"
#include "FiberReferenceTracer.h"
#include "vtkFiberFieldPair.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"
#include "vtkFiberTestVolume.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fibertest
{
/// The caster's view of a TracerCamera (vtkCamera's conventions) on a TracerGrid, with the
/// volume matrix the identity. Without a clipping range (near >= far), near and far planes
/// enclose the grid's bounding sphere (a small near plane when the camera is inside it). The
/// mapper builds its views from VTK's camera; only the window-less tests need this one.
inline fibersurfaces::FiberRayCaster::View ViewFromCamera(const fibersurfaces::TracerCamera& camera,
  const fibersurfaces::TracerGrid& grid, int width, int height, double nearPlane = 0.0,
  double farPlane = 0.0)
{
  using fibersurfaces::Vec3;
  fibersurfaces::FiberRayCaster::View view;
  view.Width = width;
  view.Height = height;
  auto normalized = [](Vec3 v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return n > 0.0 ? Vec3{ v[0] / n, v[1] / n, v[2] / n } : v;
  };
  const Vec3 forward = normalized({ camera.FocalPoint[0] - camera.Position[0],
    camera.FocalPoint[1] - camera.Position[1], camera.FocalPoint[2] - camera.Position[2] });
  const double upDot =
    camera.ViewUp[0] * forward[0] + camera.ViewUp[1] * forward[1] + camera.ViewUp[2] * forward[2];
  const Vec3 up = normalized({ camera.ViewUp[0] - upDot * forward[0],
    camera.ViewUp[1] - upDot * forward[1], camera.ViewUp[2] - upDot * forward[2] });
  const Vec3 right = { forward[1] * up[2] - forward[2] * up[1],
    forward[2] * up[0] - forward[0] * up[2], forward[0] * up[1] - forward[1] * up[0] };
  // World -> view (camera at the origin looking down -z), as vtkCamera's view transform.
  const Vec3& e = camera.Position;
  const double worldToView[16] = { right[0], right[1], right[2],
    -(right[0] * e[0] + right[1] * e[1] + right[2] * e[2]), up[0], up[1], up[2],
    -(up[0] * e[0] + up[1] * e[1] + up[2] * e[2]), -forward[0], -forward[1], -forward[2],
    forward[0] * e[0] + forward[1] * e[1] + forward[2] * e[2], 0, 0, 0, 1 };
  // Clipping planes around the grid's bounding sphere (a small near plane from inside it).
  Vec3 centre, corner;
  const Vec3 middle = { 0.5 * (grid.Dims[0] - 1), 0.5 * (grid.Dims[1] - 1),
    0.5 * (grid.Dims[2] - 1) };
  grid.IndexToWorld(middle, centre);
  grid.IndexToWorld({ 0.0, 0.0, 0.0 }, corner);
  const double radius = std::sqrt((corner[0] - centre[0]) * (corner[0] - centre[0]) +
    (corner[1] - centre[1]) * (corner[1] - centre[1]) +
    (corner[2] - centre[2]) * (corner[2] - centre[2]));
  const double distance = (centre[0] - e[0]) * forward[0] + (centre[1] - e[1]) * forward[1] +
    (centre[2] - e[2]) * forward[2];
  if (!(nearPlane < farPlane) || !(nearPlane > 0.0 || camera.Parallel))
  {
    farPlane = std::max(distance + 1.01 * radius, 1e-3);
    nearPlane = std::max(distance - 1.01 * radius, 1e-4 * farPlane);
  }
  const double aspect = static_cast<double>(width) / std::max(1, height);
  double projection[16] = {};
  if (camera.Parallel)
  {
    projection[0] = 1.0 / (aspect * camera.ParallelScale);
    projection[5] = 1.0 / camera.ParallelScale;
    projection[10] = -2.0 / (farPlane - nearPlane);
    projection[11] = -(farPlane + nearPlane) / (farPlane - nearPlane);
    projection[15] = 1.0;
  }
  else
  {
    const double f = 1.0 / std::tan(camera.ViewAngle * 3.14159265358979323846 / 360.0);
    projection[0] = f / aspect;
    projection[5] = f;
    projection[10] = -(farPlane + nearPlane) / (farPlane - nearPlane);
    projection[11] = -2.0 * farPlane * nearPlane / (farPlane - nearPlane);
    projection[14] = -1.0;
  }
  const double* m = grid.IndexToWorldMatrix;
  const double indexToWorld[16] = { m[0], m[1], m[2], grid.Origin[0], m[3], m[4], m[5],
    grid.Origin[1], m[6], m[7], m[8], grid.Origin[2], 0, 0, 0, 1 };
  double indexToView[16];
  vtkMatrix4x4::Multiply4x4(worldToView, indexToWorld, indexToView);
  vtkMatrix4x4::Multiply4x4(projection, indexToView, view.IndexToClip);
  std::copy(m, m + 9, view.IndexToDataset);
  return view;
}

struct CasterScene
{
  using RayCaster = fibersurfaces::FiberRayCaster;

  vtkSmartPointer<vtkImageData> Image;
  vtkNew<vtkFiberPolygonSet> Polygons;
  vtkNew<vtkFiberFieldPair> Pair;
  vtkNew<vtkFiberSignedDistanceField> Distance;
  RayCaster Caster;
  RayCaster::Settings Settings;
  RayCaster::Material Material;
  fibersurfaces::TracerCamera Camera;
  fibersurfaces::TracerGrid Grid;
  int Width = 0;
  int Height = 0;
  int MacrocellSize = 8;
  bool ExactFits = true;
  const float* OpaqueDepth = nullptr;
  double ClippingRange[2] = { 0.0, 0.0 }; // near >= far: around the grid

  /// A test volume preset on [-1, 1]^3 with its default polygons.
  CasterScene(int preset, int dims, int width, int height)
    : Width(width)
    , Height(height)
  {
    vtkNew<vtkFiberTestVolume> source;
    source->SetPreset(preset);
    source->SetDimensions(dims, dims, dims);
    source->Update();
    source->GetDefaultPolygons(this->Polygons);
    this->Image = source->GetOutput();
    this->Initialise();
  }

  /// Any image with point arrays f1 and f2; set the polygons, then Prepare().
  CasterScene(vtkImageData* image, int width, int height)
    : Image(image)
    , Width(width)
    , Height(height)
  {
    this->Initialise();
  }

  void Initialise()
  {
    // The rendering tests' camera and material (Testing/Rendering/FiberRenderHelpers.h).
    this->Camera.Position = { 3.2, -4.0, 2.6 };
    this->Camera.FocalPoint = { 0.0, 0.0, 0.0 };
    this->Camera.ViewUp = { 0.0, 0.0, 1.0 };
    this->Camera.ViewAngle = 30.0;
    this->Prepare();
  }

  /// Packs the pair, builds the planes and the macrocells, hands the polygons over: call
  /// after changing the image, the polygons, the interpolation or the macrocell size.
  void Prepare()
  {
    this->Grid = fibersurfaces::TracerGrid::FromImage(this->Image);
    this->Pair->SetField1(this->Image->GetPointData()->GetArray("f1"));
    this->Pair->SetField2(this->Image->GetPointData()->GetArray("f2"));
    this->Pair->Update();
    this->Distance->SetPolygons(this->Polygons);
    this->Distance->SetRange1(this->Pair->GetUsedRange1());
    this->Distance->SetRange2(this->Pair->GetUsedRange2());
    this->Distance->Update();
    this->Caster.SetVolume(this->Pair->GetOutput()->GetPointer(0), this->Grid.Dims);
    this->Caster.BuildMacrocells(this->MacrocellSize,
      this->Settings.Interpolation == fibersurfaces::FiberInterpolation::CubicBSpline ? 1 : 0);
    this->ExactFits = this->Caster.SetPolygons(this->Polygons, this->Distance, this->RangeMap());
  }

  fibersurfaces::FiberRangeMap RangeMap() const
  {
    return fibersurfaces::FiberRangeMap::FromDataRange(
      this->Pair->GetUsedRange1(), this->Pair->GetUsedRange2());
  }

  double Voxel() const { return this->Grid.MinimumSpacing(); }

  RayCaster::View View() const
  {
    RayCaster::View view = ViewFromCamera(this->Camera, this->Grid, this->Width, this->Height,
      this->ClippingRange[0], this->ClippingRange[1]);
    view.OpaqueDepth = this->OpaqueDepth;
    return view;
  }

  RayCaster::Image Render()
  {
    const RayCaster::View view = this->View();
    RayCaster::Image image;
    this->Caster.Render(view, this->Settings, this->Material, image);
    return image;
  }

  /// Per pixel, the world distance along the camera's ray to the frame's depth hit (+inf:
  /// nothing).
  std::vector<double> Distances(const RayCaster::Image& image) const
  {
    std::vector<double> distances(static_cast<std::size_t>(image.Width) * image.Height,
      std::numeric_limits<double>::infinity());
    for (int j = 0; j < image.Height; ++j)
    {
      for (int i = 0; i < image.Width; ++i)
      {
        const std::size_t pixel = static_cast<std::size_t>(j) * image.Width + i;
        const float* q = &image.HitPoint[3 * pixel];
        if (!std::isfinite(q[0]))
        {
          continue;
        }
        fibersurfaces::Vec3 world, origin, direction;
        this->Grid.IndexToWorld({ q[0], q[1], q[2] }, world);
        this->Camera.Ray(i + 0.5, j + 0.5, image.Width, image.Height, origin, direction);
        distances[pixel] = (world[0] - origin[0]) * direction[0] +
          (world[1] - origin[1]) * direction[1] + (world[2] - origin[2]) * direction[2];
      }
    }
    return distances;
  }

  /// The double-precision reference tracer on the same image and polygons (first hit of any
  /// polygon: make them opaque to compare depths).
  std::vector<double> TracerReference(double stepVoxels,
    fibersurfaces::FiberInterpolation interpolation =
      fibersurfaces::FiberInterpolation::Linear) const
  {
    const fibersurfaces::ImageSampler field(this->Image,
      this->Image->GetPointData()->GetArray("f1"), this->Image->GetPointData()->GetArray("f2"),
      interpolation);
    fibersurfaces::ReferenceTracer tracer;
    tracer.Camera = this->Camera;
    tracer.Width = this->Width;
    tracer.Height = this->Height;
    tracer.StepVoxels = stepVoxels;
    tracer.RangeMap = this->RangeMap();
    tracer.SetPolygons(this->Polygons);
    return tracer.Trace(field, field.GetGrid()).Distance;
  }

  /// Per pixel, hit(origin, direction, t0, t1): a closed-form first hit within the ray's
  /// stretch [t0, t1] inside the test volumes' box [-1, 1]^3.
  template <typename HitFunction>
  std::vector<double> ClosedFormReference(HitFunction hit) const
  {
    const int dims[3] = { 2, 2, 2 };
    const auto box = fibersurfaces::TracerGrid::ForTestVolume(dims);
    std::vector<double> reference(static_cast<std::size_t>(this->Width) * this->Height,
      std::numeric_limits<double>::infinity());
    for (int j = 0; j < this->Height; ++j)
    {
      for (int i = 0; i < this->Width; ++i)
      {
        fibersurfaces::Vec3 o, d;
        this->Camera.Ray(i + 0.5, j + 0.5, this->Width, this->Height, o, d);
        double t0, t1;
        if (fibersurfaces::ReferenceTracer::ClipToGrid(box, o, d, &t0, &t1))
        {
          reference[static_cast<std::size_t>(j) * this->Width + i] = hit(o, d, t0, t1);
        }
      }
    }
    return reference;
  }

  /// Makes every polygon opaque (the caster's depth is the first opaque hit, the tracer's the
  /// first hit of any polygon).
  void MakeOpaque()
  {
    for (int p = 0; p < this->Polygons->GetNumberOfPolygons(); ++p)
    {
      double rgba[4];
      this->Polygons->GetColor(p, rgba);
      this->Polygons->SetColor(p, rgba[0], rgba[1], rgba[2], 1.0);
    }
    this->Prepare();
  }

  void SetSinglePolygon(const std::vector<double>& xy, bool closed = true)
  {
    this->Polygons->RemoveAllPolygons();
    this->Polygons->AddPolygon(xy.data(), static_cast<int>(xy.size() / 2), closed);
    this->Polygons->SetColor(0, 0.3, 0.6, 0.9, 1.0);
    this->Prepare();
  }
};

/// Per pixel, the closed-form hit of a Revolution scene's polygon 0 (FiberClosedForms.h).
inline std::vector<double> RevolutionReference(const CasterScene& scene)
{
  const std::vector<fibersurfaces::Point2> polygon(scene.Polygons->GetCleanVertices(0));
  return scene.ClosedFormReference(
    [&](const fibersurfaces::Vec3& o, const fibersurfaces::Vec3& d, double t0, double t1) {
      return RevolutionHit(polygon, o, d, t0, t1);
    });
}
}

#endif
