// SPDX-License-Identifier: BSD-3-Clause
// The two backends draw the same frame: the GLSL in VTK's ray caster and the C++ ray caster
// (fibersurfaces::FiberRayCaster) give the same pixels, colours within a few levels and
// depths within the interpolation floor, for every preset with its default polygons (one
// translucent), open polylines, the B-spline and guaranteed hits; and the comparison fails
// when a polygon vertex moves. Also: Auto picks the CPU on a software rasteriser.
#include "FiberRenderHelpers.h"

#include <gtest/gtest.h>

#include <cstdio>

using fibertest::FiberScene;

namespace
{
struct Frame
{
  std::vector<double> Distance;
  std::vector<int> Rgb;
};

Frame Draw(FiberScene& scene, int backend)
{
  scene.Mapper->SetBackend(backend);
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastBackend(), backend);
  Frame f;
  f.Distance = scene.RenderedDistances(); // renders again, on the same backend
  const vtkSmartPointer<vtkDataArray> rgb = scene.CurrentBuffer(VTK_RGB);
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      f.Rgb.push_back(static_cast<int>(rgb->GetComponent(i, c)));
    }
  }
  return f;
}

struct Difference
{
  double ChangedPixels =
    0.0; // fraction of the pixels either frame hits whose colour differs by > 8 levels
  double CoverageDifference = 0.0; // fraction hit by one frame only
  double DepthRmsVoxels = 0.0;     // over the pixels both hit
};

Difference Compare(const Frame& a, const Frame& b, double voxel)
{
  std::size_t hit = 0, changed = 0, onlyOne = 0, both = 0;
  double sum = 0.0;
  for (std::size_t p = 0; p < a.Distance.size(); ++p)
  {
    const bool ha = std::isfinite(a.Distance[p]), hb = std::isfinite(b.Distance[p]);
    if (!ha && !hb)
    {
      continue;
    }
    ++hit;
    onlyOne += ha != hb;
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(a.Rgb[3 * p + c] - b.Rgb[3 * p + c]));
    }
    changed += worst > 8;
    if (ha && hb)
    {
      ++both;
      const double e = (a.Distance[p] - b.Distance[p]) / voxel;
      sum += e * e;
    }
  }
  Difference d;
  d.ChangedPixels = hit ? static_cast<double>(changed) / hit : 0.0;
  d.CoverageDifference = hit ? static_cast<double>(onlyOne) / hit : 0.0;
  d.DepthRmsVoxels = both ? std::sqrt(sum / both) : 0.0;
  return d;
}

void Report(const char* what, const Difference& d)
{
  std::printf(
    "%s: %.4f %% of the hit pixels differ in colour by more than 8 levels, %.4f %% are hit "
    "by one backend only, depth rms %.2e voxel\n",
    what, 100.0 * d.ChangedPixels, 100.0 * d.CoverageDifference, d.DepthRmsVoxels);
}
}

TEST(FiberSurfaceBackends, BothBackendsDrawTheSameFrame)
{
  if (fibertest::TestBackend() == vtkFiberSurfaceVolumeMapper::BACKEND_CPU)
  {
    GTEST_SKIP() << "compares both backends itself: runs once, in the GPU pass";
  }
  const int dims = 40;
  const double voxel = 2.0 / (dims - 1);
  struct Case
  {
    const char* Name;
    int Preset;
    bool BSpline;
    bool Guaranteed;
  };
  const Case cases[] = { { "Prism", vtkFiberTestVolume::PRISM, false, false },
    { "Revolution", vtkFiberTestVolume::REVOLUTION, false, false },
    { "Sphere-Plane", vtkFiberTestVolume::SPHERE_PLANE, false, false },
    { "Molecular Orbital (one translucent)", vtkFiberTestVolume::MOLECULAR_ORBITAL, false, false },
    { "Molecular Orbital, B-spline", vtkFiberTestVolume::MOLECULAR_ORBITAL, true, false },
    { "Marschner-Lobb, guaranteed", vtkFiberTestVolume::MARSCHNER_LOBB, false, true } };
  for (const Case& c : cases)
  {
    FiberScene scene(c.Preset, dims, 200, 200);
    if (c.BSpline)
    {
      scene.Mapper->SetInterpolationToCubicBSpline();
    }
    scene.Mapper->SetGuaranteedHits(c.Guaranteed);
    const Frame gpu = Draw(scene, vtkFiberSurfaceVolumeMapper::BACKEND_GPU);
    const Frame cpu = Draw(scene, vtkFiberSurfaceVolumeMapper::BACKEND_CPU);
    const Difference d = Compare(gpu, cpu, voxel);
    Report(c.Name, d);
    EXPECT_LE(d.ChangedPixels, 0.002) << c.Name;
    EXPECT_LE(d.CoverageDifference, 0.002) << c.Name;
    EXPECT_LE(d.DepthRmsVoxels, 0.001) << c.Name;
  }

  // An open polyline (its chord test) on both.
  FiberScene open(vtkFiberTestVolume::PRISM, dims, 200, 200);
  open.Polygons->RemoveAllPolygons();
  const double zigzag[] = { -0.7, -0.6, -0.2, 0.5, 0.2, -0.5, 0.7, 0.6 };
  const double colour[4] = { 0.9, 0.8, 0.2, 1.0 };
  open.Polygons->AddPolygon(zigzag, 4, false, colour);
  const Frame openGpu = Draw(open, vtkFiberSurfaceVolumeMapper::BACKEND_GPU);
  const Frame openCpu = Draw(open, vtkFiberSurfaceVolumeMapper::BACKEND_CPU);
  const Difference dOpen = Compare(openGpu, openCpu, voxel);
  Report("open polyline", dOpen);
  EXPECT_LE(dOpen.ChangedPixels, 0.002);
  EXPECT_LE(dOpen.CoverageDifference, 0.002);

  // The comparison bites: the arrow head's notch vertex moved by 0.05 of the 2-unit range
  // (about a voxel) on the CPU side only.
  FiberScene moved(vtkFiberTestVolume::PRISM, dims, 200, 200);
  const Frame reference = Draw(moved, vtkFiberSurfaceVolumeMapper::BACKEND_GPU);
  double v[2];
  moved.Polygons->GetVertex(0, 2, v);
  moved.Polygons->SetVertex(0, 2, v[0] + 0.1, v[1]);
  const Difference dMoved =
    Compare(reference, Draw(moved, vtkFiberSurfaceVolumeMapper::BACKEND_CPU), voxel);
  Report("Prism, CPU with a vertex moved by 0.05 of the range", dMoved);
  EXPECT_GT(std::max(dMoved.ChangedPixels, dMoved.CoverageDifference), 0.01);
}

TEST(FiberSurfaceBackends, AutoPicksTheCPUOnASoftwareRasteriser)
{
  EXPECT_TRUE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("softpipe"));
  EXPECT_TRUE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("Gallium 0.4 on SWR"));
  EXPECT_TRUE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("Mesa X11 Software Rasterizer"));
  EXPECT_FALSE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(
    vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer("AMD Radeon Pro W6800 (radeonsi, navi21)"));
  EXPECT_FALSE(vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer(nullptr));

  FiberScene scene(vtkFiberTestVolume::PRISM, 24, 64, 64);
  scene.Mapper->SetBackendToAuto();
  EXPECT_EQ(scene.Mapper->GetLastBackend(), vtkFiberSurfaceVolumeMapper::BACKEND_AUTO);
  scene.Render();
  const bool software =
    vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer(scene.Mapper->GetOpenGLRenderer());
  EXPECT_EQ(scene.Mapper->GetLastBackend(),
    software ? vtkFiberSurfaceVolumeMapper::BACKEND_CPU : vtkFiberSurfaceVolumeMapper::BACKEND_GPU)
    << scene.Mapper->GetOpenGLRenderer();
}
