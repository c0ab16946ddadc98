// SPDX-License-Identifier: BSD-3-Clause
#include "FiberRenderHelpers.h"

#include <gtest/gtest.h>

using fibertest::FiberScene;

TEST(FiberSurfaceRendering, Smoke)
{
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, 64, 300, 300);
  scene.Render();
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/smoke.png");
  EXPECT_TRUE(scene.Mapper->GetLastInputValid());
}
