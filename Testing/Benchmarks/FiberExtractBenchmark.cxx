// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberExtractBenchmark: what a mesh costs against what a frame costs, on one scene.
 *
 * The Revolution test volume (float32 fields f = (r, z)) at 128^3, 256^3 and 512^3 with the
 * vase polygon of Data/Revolution.fsp:
 *  - extraction: vtkFiberSurfaceExtract::Update() from scratch (range distance, flying edges,
 *    normals, area), without and with the enclosed volume (a clip);
 *  - re-extraction after a one-vertex edit of the polygon (what a drag costs with a mesh);
 *  - ray casting the same scene with the CPU caster (FiberRayCaster, no window) at 1024^2:
 *    the set-up after a data change (packing, distance planes, macrocells), one frame, and
 *    the polygon edit (distance planes, hand-over) plus a frame;
 *  - the mesh's accuracy against the closed form at 64^3 to 512^3 (vertex distances to the
 *    revolved vase, area against Pappus).
 * Medians of N runs (std::chrono::steady_clock), the threads vtkSMPTools uses. A measuring
 * program: it asserts nothing on time.
 *
 * Usage: FiberExtractBenchmark [--quick] [--repetitions N] (--help describes them)
 */
#include "FiberBenchmarkHarness.h"
#include "FiberCLI.h"
#include "FiberThreads.h"
#include "FiberCasterScene.h"
#include "FiberClosedForms.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceExtract.h"
#include "vtkFiberTestVolume.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace
{
/// The median wall time of `repetitions` calls of `measured`, each after `prepare` (not timed).
double MedianMilliseconds(
  int repetitions, const std::function<void()>& prepare, const std::function<void()>& measured)
{
  std::vector<double> ms;
  for (int r = 0; r < repetitions; ++r)
  {
    prepare();
    const fiberbench::Clock::time_point start = fiberbench::Clock::now();
    measured();
    ms.push_back(fiberbench::MillisecondsSince(start));
  }
  return fiberbench::Median(ms);
}

// The vase of Data/Revolution.fsp, and the same with its top vertex moved (a drag).
const double Vase[] = { 0.25, -0.7, 0.6, -0.7, 0.8, 0.1, 0.35, 0.7 };
const double EditedVase[] = { 0.25, -0.7, 0.6, -0.7, 0.8, 0.1, 0.4, 0.65 };
}

int main(int argc, char* argv[])
{
  bool quick = false;
  int repetitions = 3;
  CLI::App app("Extraction against ray casting on one scene (the Revolution vase): extraction, "
               "the enclosed volume, re-extraction after an edit and the CPU caster's set-up, "
               "frame and edit, then the mesh's accuracy against the closed form. Markdown on "
               "stdout; nothing is asserted on time.",
    "FiberExtractBenchmark");
  fibersurfaces::cli::Configure(app);
  app.add_flag("--quick", quick, "small sizes (the ctest smoke test)");
  app.add_option("--repetitions", repetitions, "timed runs per measurement (their median)")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(1, 1000));
  int exitCode = 0;
  if (!fibersurfaces::cli::ParseOrReport(app, argc, argv, &exitCode))
  {
    return exitCode;
  }
  fibersurfaces::SetProcessSMPBackend(); // threads unless VTK_SMP_BACKEND_IN_USE says otherwise
  const std::vector<int> sizes =
    quick ? std::vector<int>{ 32, 64 } : std::vector<int>{ 128, 256, 512 };
  const int pixels = quick ? 256 : 1024;
  std::printf("FiberExtractBenchmark: %d threads (%s), medians of %d, frames %dx%d\n\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), repetitions, pixels,
    pixels);
  std::printf("| volume | triangles | extract ms | extract + volume ms | re-extract after edit ms "
              "| cast set-up ms | cast frame ms | cast edit + frame ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes)
  {
    vtkNew<vtkFiberTestVolume> source;
    source->SetPreset(vtkFiberTestVolume::REVOLUTION);
    source->SetDimensions(n, n, n);
    source->SetOutputScalarType(VTK_FLOAT);
    source->Update();
    vtkImageData* image = source->GetOutput();

    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(image);
    extract->ComputeVolumesOff();
    const auto setVase = [&](const double* vertices) {
      extract->GetPolygons()->RemoveAllPolygons();
      extract->GetPolygons()->AddPolygon(vertices, 4, true);
    };
    setVase(Vase);
    extract->Update(); // warm-up (first allocations)
    const double extractMs = MedianMilliseconds(
      repetitions, [&] { extract->Modified(); }, [&] { extract->Update(); });
    const vtkIdType triangles = extract->GetOutput()->GetNumberOfCells();
    // The clip behind EnclosedVolume (vtkTableBasedClipDataSet of the whole image into an
    // unstructured grid) grows to minutes past 128^3: measured once, up to 128^3.
    double volumeMs = -1.0;
    if (n <= 128)
    {
      extract->ComputeVolumesOn();
      volumeMs = MedianMilliseconds(
        1, [&] { extract->Modified(); }, [&] { extract->Update(); });
    }
    extract->ComputeVolumesOff();
    int flip = 0;
    const double editMs = MedianMilliseconds(
      repetitions, [&] { setVase((flip++ % 2) ? Vase : EditedVase); }, [&] { extract->Update(); });

    // The ray caster on the same image and polygon.
    fibertest::CasterScene scene(image, pixels, pixels);
    scene.Polygons->AddPolygon(Vase, 4, true);
    const double setupMs = MedianMilliseconds(
      repetitions, [] {}, [&] { scene.Prepare(); });
    scene.Render(); // warm-up
    const double frameMs = MedianMilliseconds(
      repetitions, [] {}, [&] { scene.Render(); });
    const double castEditMs = MedianMilliseconds(
      repetitions,
      [&] {
        scene.Polygons->RemoveAllPolygons();
        scene.Polygons->AddPolygon((flip++ % 2) ? Vase : EditedVase, 4, true);
      },
      [&] {
        scene.Distance->Update();
        scene.Caster.SetPolygons(scene.Polygons, scene.Distance, scene.RangeMap());
        scene.Render();
      });
    char volume[32] = "-";
    if (volumeMs >= 0.0)
    {
      std::snprintf(volume, sizeof(volume), "%.0f", volumeMs);
    }
    std::printf("| %d^3 | %lld | %.0f | %s | %.0f | %.0f | %.0f | %.0f |\n", n,
      static_cast<long long>(triangles), extractMs, volume, editMs, setupMs, frameMs, castEditMs);
    std::fflush(stdout);
  }
  // The mesh against the closed form (f = (r, z): the vase revolved about z), at sizes the
  // unit tests do not reach; the area against Pappus' theorem.
  std::printf(
    "\n| volume | triangles | vertex distance rms, voxels | max, voxels | area error %% |\n");
  std::printf("|---|---|---|---|---|\n");
  std::vector<fibersurfaces::Point2> vase;
  for (int i = 0; i < 4; ++i)
  {
    vase.push_back({ Vase[2 * i], Vase[2 * i + 1] });
  }
  double trueArea, trueVolume;
  fibertest::RevolvedMeasures(vase, &trueArea, &trueVolume);
  for (int n : quick ? std::vector<int>{ 64 } : std::vector<int>{ 64, 128, 256, 512 })
  {
    vtkNew<vtkFiberTestVolume> source;
    source->SetPreset(vtkFiberTestVolume::REVOLUTION);
    source->SetDimensions(n, n, n);
    source->SetOutputScalarType(VTK_FLOAT);
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputConnection(source->GetOutputPort());
    extract->GetPolygons()->AddPolygon(Vase, 4, true);
    extract->ComputeVolumesOff();
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    const auto [rms, worst] =
      fibertest::RevolutionVertexDistances(mesh->GetPoints(), vase, 2.0 / (n - 1));
    const double area = mesh->GetFieldData()->GetArray("SurfaceArea")->GetComponent(0, 0);
    std::printf("| %d^3 | %lld | %.4f | %.3f | %+.2f |\n", n,
      static_cast<long long>(mesh->GetNumberOfCells()), rms, worst,
      100.0 * (area / trueArea - 1.0));
    std::fflush(stdout);
  }
  std::printf("\nFiberExtractBenchmark: done\n");
  return 0;
}
