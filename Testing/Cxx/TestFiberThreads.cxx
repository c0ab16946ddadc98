// SPDX-License-Identifier: BSD-3-Clause
// FiberThreads.h: library calls run on threads without changing the process's vtkSMPTools
// backend; a process's own choice (VTK_SMP_BACKEND_IN_USE) is respected; programs choose once.
#include "FiberThreads.h"
#include "vtkFiberRangeDistance.h"
#include "vtkFiberTestVolume.h"
#include "vtkFiberPolygonSet.h"

#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace fs = fibersurfaces;

namespace
{
/// Restores the environment variable and the backend the test process started with.
struct RestoreSMP
{
  std::string Backend = vtkSMPTools::GetBackend();
  const char* Env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  std::string EnvValue = Env ? Env : "";
  ~RestoreSMP()
  {
    if (Env)
    {
      setenv("VTK_SMP_BACKEND_IN_USE", EnvValue.c_str(), 1);
    }
    else
    {
      unsetenv("VTK_SMP_BACKEND_IN_USE");
    }
    vtkSMPTools::SetBackend(Backend.c_str());
  }
};
}

TEST(Threads, LibraryCallsUseThreadsAndLeaveTheProcessBackendAlone)
{
  RestoreSMP restore;
  unsetenv("VTK_SMP_BACKEND_IN_USE");
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  EXPECT_EQ(fs::PreferredSMPBackend(), "STDThread") << "VTK's default, not chosen: threads";
  const std::string inside =
    fs::OnPreferredSMPBackend([] { return std::string(vtkSMPTools::GetBackend()); });
  EXPECT_EQ(inside, "STDThread");
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential") << "the process's own, after";

  // A filter's update, the same way.
  vtkNew<vtkFiberTestVolume> volume;
  volume->SetDimensions(16, 16, 16);
  vtkNew<vtkFiberRangeDistance> distance;
  distance->SetInputConnection(volume->GetOutputPort());
  const double box[] = { 0.2, 0.2, 0.8, 0.2, 0.8, 0.8, 0.2, 0.8 };
  distance->GetPolygons()->AddPolygon(box, 4, true);
  distance->Update();
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential");

  // The process chose Sequential itself: respected.
  setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 1);
  EXPECT_EQ(fs::PreferredSMPBackend(), "Sequential");
  EXPECT_EQ(
    fs::OnPreferredSMPBackend([] { return std::string(vtkSMPTools::GetBackend()); }), "Sequential");

  // Programs choose for the whole process.
  unsetenv("VTK_SMP_BACKEND_IN_USE");
  EXPECT_TRUE(fs::SetProcessSMPBackend());
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "STDThread");
  EXPECT_TRUE(fs::SetProcessSMPBackend("Sequential"));
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential");
  EXPECT_FALSE(fs::SetProcessSMPBackend("NoSuchBackend"));
}
