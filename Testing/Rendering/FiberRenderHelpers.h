// SPDX-License-Identifier: BSD-3-Clause
// A fiber surface scene for the rendering tests: test volume -> mapper -> volume -> offscreen
// window, depth read-back, distance along each pixel's ray, and baseline comparison.
#ifndef FiberRenderHelpers_h
#define FiberRenderHelpers_h

#include "FiberDepthErrors.h"
#include "FiberFieldArrays.h"
#include "FiberReferenceTracer.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkFiberTestVolume.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <cstdlib>
#include <limits>
#include <string>

namespace fibertest
{
/// The backend the rendering tests run on: FIBERSURFACES_TEST_BACKEND=gpu|cpu (ctest runs
/// FiberRenderingTests once with each), else the mapper's default (Auto).
inline int TestBackend()
{
  const char* name = std::getenv("FIBERSURFACES_TEST_BACKEND");
  const std::string backend = name ? name : "";
  return backend == "gpu" ? vtkFiberSurfaceVolumeMapper::BACKEND_GPU
    : backend == "cpu"    ? vtkFiberSurfaceVolumeMapper::BACKEND_CPU
                          : vtkFiberSurfaceVolumeMapper::BACKEND_AUTO;
}

struct FiberScene
{
  vtkNew<vtkFiberTestVolume> Source;
  vtkNew<vtkFiberPolygonSet> Polygons;
  vtkNew<vtkFiberSurfaceVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  FiberScene(int preset, int dims, int width, int height)
  {
    this->Mapper->SetBackend(TestBackend());
    this->Source->SetPreset(preset);
    this->Source->SetDimensions(dims, dims, dims);
    this->Source->GetDefaultPolygons(this->Polygons);
    this->Mapper->SetInputConnection(this->Source->GetOutputPort());
    this->Mapper->SetPolygons(this->Polygons);
    this->Property->SetAmbient(0.25);
    this->Property->SetDiffuse(0.75);
    this->Property->SetSpecular(0.25);
    this->Property->SetSpecularPower(24.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.1, 0.1, 0.15);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0); // depth read-back must be the pixel centre's
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(3.2, -4.0, 2.6);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
  }

  void Render()
  {
    this->Renderer->ResetCameraClippingRange(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
    this->Window->Render();
  }

  /// The reference tracer's camera for the renderer's camera.
  fibersurfaces::TracerCamera TracerCamera()
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    fibersurfaces::TracerCamera camera;
    c->GetPosition(camera.Position.data());
    c->GetFocalPoint(camera.FocalPoint.data());
    c->GetViewUp(camera.ViewUp.data());
    camera.ViewAngle = c->GetViewAngle();
    camera.Parallel = c->GetParallelProjection() != 0;
    camera.ParallelScale = c->GetParallelScale();
    return camera;
  }

  /// Per pixel, the distance along the pixel's ray to the rendered surface (+inf: nothing),
  /// from the depth buffer of a frame rendered again (as vtkWindowToImageFilter does by
  /// default: the window renders, the clipping range stays).
  std::vector<double> RenderedDistances()
  {
    this->Window->Render();
    return this->CurrentDistances();
  }

  /// The same distances from the depth buffer as it is, without rendering again.
  std::vector<double> CurrentDistances()
  {
    return this->DistancesFromDepth(this->CurrentBuffer(VTK_ZBUFFER));
  }

  /// The window's buffer as it is, without rendering again (vtkWindowToImageFilter renders
  /// first by default): VTK_RGB (unsigned char, 3 per pixel) or VTK_ZBUFFER (window depths),
  /// rows from the bottom.
  vtkSmartPointer<vtkDataArray> CurrentBuffer(int bufferType)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferType(bufferType);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    return grab->GetOutput()->GetPointData()->GetScalars();
  }

  /// Per pixel, the distance along the pixel's ray to the point of window depth z (one value
  /// per pixel, rows from the bottom; 1 or NaN: nothing there, +inf).
  std::vector<double> DistancesFromDepth(vtkDataArray* z)
  {
    int* size = this->Window->GetSize();
    const fibersurfaces::TracerCamera camera = this->TracerCamera();
    std::vector<double> distances(
      static_cast<std::size_t>(size[0]) * size[1], std::numeric_limits<double>::infinity());
    for (int j = 0; j < size[1]; ++j)
    {
      for (int i = 0; i < size[0]; ++i)
      {
        const double depth = z->GetComponent(j * size[0] + i, 0);
        if (!(depth < 1.0))
        {
          continue;
        }
        this->Renderer->SetDisplayPoint(i + 0.5, j + 0.5, depth);
        this->Renderer->DisplayToWorld();
        double world[4];
        this->Renderer->GetWorldPoint(world);
        fibersurfaces::Vec3 origin, direction;
        camera.Ray(i + 0.5, j + 0.5, size[0], size[1], origin, direction);
        double t = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          t += (world[c] / world[3] - origin[c]) * direction[c];
        }
        distances[j * size[0] + i] = t;
      }
    }
    return distances;
  }

  /// Saves the colour buffer as PNG (for looking at it, and for new baselines).
  void SavePNG(const std::string& path)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(path.c_str());
    writer->Write();
  }

  /// vtkTesting image comparison against Testing/Baselines/<name>.png. On failure the test
  /// image and the difference land in the build's Testing/Temporary.
  bool MatchesBaseline(const std::string& name, double threshold)
  {
    vtkNew<vtkTesting> testing;
    const std::string baseline = std::string(FIBERSURFACES_BASELINE_DIR) + "/" + name + ".png";
    testing->AddArgument("-V");
    testing->AddArgument(baseline.c_str());
    testing->AddArgument("-T");
    testing->AddArgument(FIBERSURFACES_TEMPORARY_DIR);
    testing->SetRenderWindow(this->Window);
    return testing->RegressionTest(threshold) == vtkTesting::PASSED;
  }
};

/// Makes every polygon opaque: the mapper's depth is its first OPAQUE hit, the tracer's the
/// first hit of any polygon, so depth comparisons need opaque polygons.
inline void MakeOpaque(FiberScene& scene)
{
  for (int p = 0; p < scene.Polygons->GetNumberOfPolygons(); ++p)
  {
    double rgba[4];
    scene.Polygons->GetColor(p, rgba);
    scene.Polygons->SetColor(p, rgba[0], rgba[1], rgba[2], 1.0);
  }
}

/// The CPU reference tracer on the very volume the mapper renders (the scene's source, or
/// `input`), in double precision with the same reconstruction filter, per pixel of the
/// scene's window and camera.
inline std::vector<double> TracerReference(FiberScene& scene, double stepVoxels,
  fibersurfaces::FiberInterpolation interpolation = fibersurfaces::FiberInterpolation::Linear,
  vtkImageData* input = nullptr)
{
  vtkImageData* image = input ? input : scene.Source->GetOutput();
  const fibersurfaces::ImageSampler field(image, image->GetPointData()->GetArray("f1"),
    image->GetPointData()->GetArray("f2"), interpolation);
  fibersurfaces::ReferenceTracer tracer;
  tracer.Camera = scene.TracerCamera();
  int* size = scene.Window->GetSize();
  tracer.Width = size[0];
  tracer.Height = size[1];
  tracer.StepVoxels = stepVoxels;
  // The finite ranges the mapper normalises over (the rule of FiberFieldArrays.h).
  fibersurfaces::FiberFieldRanges ranges;
  ranges.Include(image->GetPointData()->GetArray("f1"), image->GetPointData()->GetArray("f2"));
  tracer.RangeMap = fibersurfaces::FiberRangeMap::FromDataRange(ranges.Range[0], ranges.Range[1]);
  tracer.SetPolygons(scene.Polygons);
  return tracer.Trace(field, field.GetGrid()).Distance;
}

/// Per pixel of the scene's window and camera, hit(origin, direction, t0, t1): a closed-form
/// first hit along the pixel's ray within [t0, t1], the ray's stretch inside the test
/// volumes' box [-1, 1]^3 (+inf where the ray misses the box).
template <typename HitFunction>
std::vector<double> ClosedFormReference(FiberScene& scene, HitFunction hit)
{
  const int grid[3] = { 2, 2, 2 }; // only the box matters, not the resolution
  const auto tracerGrid = fibersurfaces::TracerGrid::ForTestVolume(grid);
  const auto camera = scene.TracerCamera();
  int* size = scene.Window->GetSize();
  std::vector<double> reference(
    static_cast<std::size_t>(size[0]) * size[1], std::numeric_limits<double>::infinity());
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = 0; i < size[0]; ++i)
    {
      fibersurfaces::Vec3 o, d;
      camera.Ray(i + 0.5, j + 0.5, size[0], size[1], o, d);
      double t0, t1;
      if (fibersurfaces::ReferenceTracer::ClipToGrid(tracerGrid, o, d, &t0, &t1))
      {
        reference[j * size[0] + i] = hit(o, d, t0, t1);
      }
    }
  }
  return reference;
}

}

#endif
