// SPDX-License-Identifier: BSD-3-Clause
// Interactive frames: while the user interacts (a high desired update rate), the mapper ray
// casts every second pixel in each direction and draws the result with its depth. The
// surfaces must keep occluding and being occluded by opaque geometry, colour and depth must
// describe the same pixels, and the surface must stay where the full frame puts it.
#include "FiberRenderHelpers.h"

#include "vtkActor.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

using fibertest::FiberScene;

namespace
{
struct Frame
{
  std::vector<double> Distance; // along each pixel's ray, +inf where depth is 1
  std::vector<bool> Coloured;   // differs from the background
};

Frame Grab(FiberScene& scene)
{
  Frame f;
  f.Distance = scene.RenderedDistances();
  const vtkSmartPointer<vtkDataArray> rgb = scene.CurrentBuffer(VTK_RGB);
  double background[3];
  scene.Renderer->GetBackground(background);
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    bool coloured = false;
    for (int c = 0; c < 3; ++c)
    {
      coloured |= std::abs(rgb->GetComponent(i, c) - 255.0 * background[c]) > 1.5;
    }
    f.Coloured.push_back(coloured);
  }
  return f;
}

/// Renders one frame as the interactor does while the user drags (desired update rate 15),
/// or a still frame (VTK's default still rate).
void Render(FiberScene& scene, bool interactive)
{
  scene.Window->SetDesiredUpdateRate(interactive ? 15.0 : 0.0001);
  scene.Render();
}
}

TEST(FiberSurfaceInteractive, ReducedResolutionKeepsDepth)
{
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 301, 240); // odd size: rounding
  fibertest::MakeOpaque(scene);
  scene.Mapper->SetInteractiveSubsamplingFactor(2);
  Render(scene, false);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
  const Frame still = Grab(scene);
  // RenderedDistances re-renders the window: keep the interactive rate for the grab.
  Render(scene, true);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 2);
  scene.Window->SetDesiredUpdateRate(15.0);
  const Frame interactive = Grab(scene);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 2);

  std::size_t stillHits = 0, colourWithoutDepth = 0, depthWithoutColour = 0, both = 0, far = 0;
  double sum = 0.0;
  const double voxel = 2.0 / (dims - 1);
  for (std::size_t i = 0; i < still.Distance.size(); ++i)
  {
    const bool hit = std::isfinite(interactive.Distance[i]);
    stillHits += std::isfinite(still.Distance[i]);
    colourWithoutDepth += interactive.Coloured[i] && !hit;
    depthWithoutColour += hit && !interactive.Coloured[i];
    if (hit && std::isfinite(still.Distance[i]))
    {
      ++both;
      const double error = std::abs(interactive.Distance[i] - still.Distance[i]) / voxel;
      far += error > 1.0; // a neighbour's ray hit another part of the surface
      sum += std::min(error, 1.0) * std::min(error, 1.0);
    }
  }
  std::printf("interactive vs still: %zu still hits, %zu in both, rms %.4f voxel, %zu more than "
              "a voxel apart, %zu colour without depth, %zu depth without colour\n",
    stillHits, both, std::sqrt(sum / std::max<std::size_t>(both, 1)), far, colourWithoutDepth,
    depthWithoutColour);
  EXPECT_GT(stillHits, 10000u);
  EXPECT_EQ(colourWithoutDepth, 0u);
  EXPECT_EQ(depthWithoutColour, 0u);
  // Each pixel shows the surface its block's ray hit: the same surface, off by at most the
  // distance between neighbouring rays, except along silhouettes.
  EXPECT_GT(both, 0.97 * stillHits);
  EXPECT_LT(far, 0.03 * stillHits);
  EXPECT_LT(std::sqrt(sum / std::max<std::size_t>(both, 1)), 0.35);
  // Rays are at most half a pixel from the pixel they colour, so coverage differs from the
  // full frame's only next to its silhouettes: every pixel that one frame hits and the other
  // does not has both hits and misses of the full frame in its 3 x 3 neighbourhood.
  const int* size = scene.Window->GetSize();
  std::size_t misplaced = 0, differing = 0;
  for (int j = 1; j + 1 < size[1]; ++j)
  {
    for (int i = 1; i + 1 < size[0]; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * size[0] + i;
      if (std::isfinite(still.Distance[p]) == std::isfinite(interactive.Distance[p]))
      {
        continue;
      }
      ++differing;
      int hits = 0;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          hits += std::isfinite(still.Distance[p + dj * size[0] + di]);
        }
      }
      misplaced += hits == 0 || hits == 9;
    }
  }
  std::printf(
    "coverage: %zu pixels differ from the full frame, %zu of them away from a silhouette\n",
    differing, misplaced);
  EXPECT_EQ(misplaced, 0u);

  // Off: interactive frames are full frames.
  scene.Mapper->SetInteractiveSubsampling(false);
  Render(scene, true);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
}

TEST(FiberSurfaceInteractive, OcclusionWithGeometryBothWays)
{
  // One sphere inside the vase, hidden by its walls, and one outside it, in front of the
  // wall: in interactive frames as in still ones, the surface hides the first and the
  // second hides the surface.
  const int dims = 48;
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, dims, 240, 240);
  fibertest::MakeOpaque(scene);
  scene.Mapper->SetInteractiveSubsamplingFactor(2);
  const double centres[2][3] = { { 0.0, 0.0, 0.0 }, { 0.62, -0.78, 0.2 } };
  const double radii[2] = { 0.2, 0.25 };
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(centres[k][0], centres[k][1], centres[k][2]);
    sphere->SetRadius(radii[k]);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(48);
    vtkNew<vtkPolyDataMapper> sphereMapper;
    sphereMapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(sphereMapper);
    actor->GetProperty()->SetColor(0.9, 0.2, 0.2);
    scene.Renderer->AddActor(actor);
  }

  Render(scene, false);
  const std::vector<double> still = scene.RenderedDistances();
  scene.Volume->VisibilityOff();
  Render(scene, false);
  const std::vector<double> sphereOnly = scene.RenderedDistances();
  scene.Volume->VisibilityOn();
  Render(scene, true);
  scene.Window->SetDesiredUpdateRate(15.0);
  const std::vector<double> interactive = scene.RenderedDistances();
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 2);
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/FiberInteractiveOcclusion.png");

  // Pixels where the sphere is the nearest thing in the still frame, and pixels where the
  // surface is in front of the sphere.
  std::size_t sphereInFront = 0, sphereKept = 0, surfaceInFront = 0, surfaceKept = 0;
  const double voxel = 2.0 / (dims - 1);
  for (std::size_t i = 0; i < still.size(); ++i)
  {
    if (!std::isfinite(sphereOnly[i]) || !std::isfinite(still[i]))
    {
      continue;
    }
    if (std::abs(still[i] - sphereOnly[i]) < 1e-6)
    {
      ++sphereInFront;
      sphereKept += std::abs(interactive[i] - sphereOnly[i]) < 1e-6;
    }
    else if (still[i] < sphereOnly[i] - 2.0 * voxel)
    {
      ++surfaceInFront;
      surfaceKept += interactive[i] < sphereOnly[i] - 1e-6;
    }
  }
  std::printf("sphere in front: %zu pixels, %zu kept in the interactive frame; surface in front: "
              "%zu, %zu kept\n",
    sphereInFront, sphereKept, surfaceInFront, surfaceKept);
  EXPECT_GT(sphereInFront, 1000u);
  EXPECT_GT(surfaceInFront, 300u);
  // The full-resolution depth test decides at every pixel, so the sphere in front stays
  // exactly; the surface in front may lose pixels only along its silhouette.
  EXPECT_GE(sphereKept, 0.99 * sphereInFront);
  EXPECT_GE(surfaceKept, 0.97 * surfaceInFront);
}

TEST(FiberSurfaceInteractive, AdaptiveFactorFitsTheAllocatedTime)
{
  // The default factor adapts: full resolution when a full frame fits the allocated render
  // time, the coarsest factor when nothing does; still frames are always full resolution.
  FiberScene scene(vtkFiberTestVolume::PRISM, 24, 96, 96);
  ASSERT_EQ(scene.Mapper->GetInteractiveSubsamplingFactor(), 0);
  scene.Mapper->SetInteractiveFrameTime(0.0); // the allocated time alone
  Render(scene, false);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
  scene.Window->SetDesiredUpdateRate(1.05); // about 0.95 s for the volume
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
  scene.Window->SetDesiredUpdateRate(1e6); // 1 microsecond: nothing fits
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(),
    vtkFiberSurfaceVolumeMapper::MaximumAdaptiveSubsamplingFactor);
  Render(scene, false);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
}

TEST(FiberSurfaceInteractive, InteractiveFrameTimeCapsTheAllocatedTime)
{
  // The mapper's own interactive frame time applies where it is shorter than the allocated
  // time: with 0.95 s allocated, a frame time that no frame fits gives the coarsest factor,
  // a generous one full resolution; still frames stay full resolution.
  FiberScene scene(vtkFiberTestVolume::PRISM, 24, 96, 96);
  EXPECT_EQ(scene.Mapper->GetInteractiveFrameTime(),
    fibersurfaces::FiberRenderSettings::DefaultInteractiveFrameTime);
  Render(scene, false);
  scene.Window->SetDesiredUpdateRate(1.05);
  scene.Mapper->SetInteractiveFrameTime(1e-6);
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(),
    vtkFiberSurfaceVolumeMapper::MaximumAdaptiveSubsamplingFactor);
  scene.Mapper->SetInteractiveFrameTime(5.0); // longer than allocated: the allocated time
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
  scene.Mapper->SetInteractiveFrameTime(-2.0);
  EXPECT_EQ(scene.Mapper->GetInteractiveFrameTime(), 0.0) << "clamped to its limits";
  scene.Mapper->SetInteractiveFrameTime(1e-6);
  Render(scene, false);
  EXPECT_EQ(scene.Mapper->GetLastSubsamplingFactor(), 1);
}
