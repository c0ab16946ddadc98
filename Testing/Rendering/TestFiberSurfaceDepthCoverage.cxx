// SPDX-License-Identifier: BSD-3-Clause
// Colour and depth must describe the same pixels: every pixel the fiber surfaces colour has
// a depth below 1, and every pixel with a depth below 1 has the surfaces' colour.
// A block of pixels with colour but depth 1.0 was reported in ParaView views (256^2,
// Revolution 128^3, oblique cameras). Its cause is not the mapper: ParaView's orientation-
// axes renderer (layer 1, viewport [0, 0, 0.25, 0.25], Erase on) clears the depth buffer of
// the lower-left quarter-by-quarter block after the scene is drawn, hidden axes or not, and
// a stock Surface representation shows the same block. Testing/Python's
// TestFiberSurfaceDepthCoverage.py checks the ParaView view with the depth read at the end
// of the scene renderer; this test checks a plain VTK window, which has no such renderer.
#include "FiberRenderHelpers.h"

#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdio>

using fibertest::FiberScene;

namespace
{
struct Coverage
{
  std::size_t Coloured = 0;           // pixels that differ from the background
  std::size_t ColourWithoutDepth = 0; // coloured, depth 1
  std::size_t DepthWithoutColour = 0; // depth < 1, background colour
};

/// Colour and depth of the frame the window holds (both of one frame, not rendered again).
Coverage MeasureCoverage(FiberScene& scene)
{
  const vtkSmartPointer<vtkDataArray> colour = scene.CurrentBuffer(VTK_RGB);
  const vtkSmartPointer<vtkDataArray> depth = scene.CurrentBuffer(VTK_ZBUFFER);
  double background[3];
  scene.Renderer->GetBackground(background);
  Coverage c;
  for (vtkIdType i = 0; i < depth->GetNumberOfTuples(); ++i)
  {
    bool coloured = false;
    for (int k = 0; k < 3; ++k)
    {
      coloured |= std::abs(colour->GetComponent(i, k) - 255.0 * background[k]) > 1.5;
    }
    const bool deep = depth->GetComponent(i, 0) < 1.0;
    c.Coloured += coloured;
    c.ColourWithoutDepth += coloured && !deep;
    c.DepthWithoutColour += deep && !coloured;
  }
  return c;
}
}

TEST(FiberSurfaceDepthCoverage, EveryColouredPixelHasADepth)
{
  // The cameras of the report, and two more around the volume, 30 degree view angle.
  const double cameras[][3] = { { 2.6, -1.8, 1.4 }, { 1.3, 0.4, 2.9 }, { -2.2, 2.4, -1.1 },
    { 3.2, -4.0, 2.6 } };
  const int presets[] = { vtkFiberTestVolume::REVOLUTION, vtkFiberTestVolume::MOLECULAR_ORBITAL,
    vtkFiberTestVolume::PRISM };
  for (int preset : presets)
  {
    FiberScene scene(preset, 128, 256, 256);
    for (const auto& position : cameras)
    {
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetPosition(position[0], position[1], position[2]);
      camera->SetFocalPoint(0.0, 0.0, 0.0);
      camera->SetViewUp(0.0, 0.0, 1.0);
      scene.Renderer->ResetCameraClippingRange();
      scene.Window->Render();
      const Coverage c = MeasureCoverage(scene);
      std::printf("preset %d camera (%g, %g, %g): %zu coloured, %zu without depth, %zu depth "
                  "without colour\n",
        preset, position[0], position[1], position[2], c.Coloured, c.ColourWithoutDepth,
        c.DepthWithoutColour);
      EXPECT_GT(c.Coloured, 1000u);
      EXPECT_EQ(c.ColourWithoutDepth, 0u) << "preset " << preset;
      EXPECT_EQ(c.DepthWithoutColour, 0u) << "preset " << preset;
    }
  }
}
