// SPDX-License-Identifier: BSD-3-Clause
// Renderer benchmark: frame time against error for vtkFiberSurfaceVolumeMapper, as markdown
// tables (BENCHMARKS.md). Errors are DESIGN.md section 5 measures against the CPU reference
// tracer on the very volume rendered (trilinear, double precision). Needs a display (run
// under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"). Asserts nothing about time.
//
//   FiberRenderBenchmark [--quick]
#include "FiberRenderHelpers.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

using fibertest::CompareDepths;
using fibertest::DepthErrors;
using fibertest::FiberScene;
using fibertest::MakeOpaque;

namespace
{
struct Timing
{
  double Median = 0, Min = 0, Max = 0;
};

/// Renders `frames` times (after one warm-up frame that builds shaders and textures),
/// nudging the camera so every frame really draws.
Timing TimeFrames(FiberScene& scene, int frames)
{
  scene.Render();
  std::vector<double> ms;
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  for (int f = 0; f < frames; ++f)
  {
    camera->Azimuth(f % 2 ? -0.5 : 0.5);
    const auto start = std::chrono::steady_clock::now();
    scene.Render();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  if (frames % 2)
  {
    camera->Azimuth(-0.5);
  }
  std::sort(ms.begin(), ms.end());
  return { ms[ms.size() / 2], ms.front(), ms.back() };
}
}

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  // Debian's VTK defaults to the Sequential backend; use threads unless told otherwise.
  const char* backend = std::getenv("VTK_SMP_BACKEND_IN_USE");
  vtkSMPTools::SetBackend(backend && *backend ? backend : "STDThread");
  const int image = quick ? 96 : 256;
  const int frames = quick ? 1 : 3;
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // rows appear as they are measured
  std::printf("# FiberRenderBenchmark%s: %dx%d images, median/min/max of %d frames, SMP %s x %d\n\n",
    quick ? " (quick)" : "", image, image, frames, vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());

  // 1. Speed against error over segment sizes, fixed and guaranteed, on the hard case.
  {
    const int dims = quick ? 24 : 64;
    const double referenceStep = quick ? 0.05 : 0.01;
    std::printf("## Marschner-Lobb %d^3: segment size against error (reference: CPU tracer, step %g voxel)\n\n",
      dims, referenceStep);
    std::printf("| mode | segment (voxel) | ms median | ms min | ms max | rms_depth_err_vox | p99_depth_err_vox | missed_px_frac | of which wrong surface | false_px_frac |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    FiberScene scene(vtkFiberTestVolume::MARSCHNER_LOBB, dims, image, image);
    scene.Render();
    const std::vector<double> reference = fibertest::TracerReference(scene, referenceStep);
    const std::vector<double> segments = quick ? std::vector<double>{ 1.0, 0.25 }
                                               : std::vector<double>{ 2.0, 1.0, 0.5, 0.25, 0.1, 0.05 };
    for (bool guaranteed : { false, true })
    {
      for (double segment : segments)
      {
        scene.Mapper->SetGuaranteedHits(guaranteed);
        scene.Mapper->SetSegmentSize(segment);
        const Timing t = TimeFrames(scene, frames);
        const DepthErrors e = CompareDepths(scene.RenderedDistances(), reference, 2.0 / (dims - 1));
        std::printf("| %s | %g | %.1f | %.1f | %.1f | %.2e | %.2e | %.5f | %.5f | %.5f |\n",
          guaranteed ? "guaranteed" : "fixed", segment, t.Median, t.Min, t.Max, e.RmsVoxels,
          e.P99Voxels, e.MissedFraction, e.WrongSurfaceFraction, e.FalseFraction);
        if (guaranteed)
        {
          break; // the segment size only applies to no-data stretches in guaranteed mode
        }
      }
    }
    std::printf("\n");
  }

  // 2. Macrocell size (and skipping off) against frame time, smooth and entropic data, both
  //    marching modes.
  {
    const int dims = quick ? 32 : 96;
    std::printf("## %d^3 volumes, segment 0.25: macrocell size against frame time\n\n", dims);
    std::printf("| data | mode | macrocell (voxels) | skipping | ms median | ms min | ms max | macrocell build ms |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (int preset : { static_cast<int>(vtkFiberTestVolume::MOLECULAR_ORBITAL),
           static_cast<int>(vtkFiberTestVolume::TURBULENCE) })
    {
      FiberScene scene(preset, dims, image, image);
      MakeOpaque(scene);
      for (bool guaranteed : { false, true })
      {
        scene.Mapper->SetGuaranteedHits(guaranteed);
        for (int n : { 1, 2, 4, 8 })
        {
          scene.Mapper->SetMacrocellSize(n);
          scene.Mapper->SetSkipEmptySpace(true);
          const Timing t = TimeFrames(scene, frames);
          std::printf("| %s | %s | %d | on | %.1f | %.1f | %.1f | %.1f |\n", scene.Source->GetPresetName(),
            guaranteed ? "guaranteed" : "fixed", n, t.Median, t.Min, t.Max,
            scene.Mapper->GetLastMacrocellMilliseconds());
        }
        scene.Mapper->SetMacrocellSize(4);
        scene.Mapper->SetSkipEmptySpace(false);
        const Timing t = TimeFrames(scene, frames);
        std::printf("| %s | %s | 4 | off | %.1f | %.1f | %.1f | - |\n", scene.Source->GetPresetName(),
          guaranteed ? "guaranteed" : "fixed", t.Median, t.Min, t.Max);
      }
    }
    std::printf("\n");
  }

  // 3. Volume size against frame time and edit latency (a polygon edit: SDF rebuild + upload).
  {
    std::printf("## Molecular Orbital, segment 0.25: volume size, frame time and polygon-edit latency\n\n");
    std::printf("| volume | voxels | ms median | ms min | ms max | edit: SDF build+upload ms | edit: next frame ms |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    const std::vector<int> sizes = quick ? std::vector<int>{ 16, 32 } : std::vector<int>{ 64, 128, 256 };
    for (int dims : sizes)
    {
      FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, image, image);
      MakeOpaque(scene);
      const Timing t = TimeFrames(scene, frames);
      // The edit: move one vertex, render once.
      double v[2];
      scene.Polygons->GetVertex(0, 0, v);
      scene.Polygons->SetVertex(0, 0, v[0] + 0.01, v[1]);
      const auto start = std::chrono::steady_clock::now();
      scene.Render();
      const double frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      std::printf("| %d^3 | %.1fM | %.1f | %.1f | %.1f | %.2f | %.1f |\n", dims,
        dims * static_cast<double>(dims) * dims / 1e6, t.Median, t.Min, t.Max,
        scene.Mapper->GetLastDistanceFieldMilliseconds(), frame);
    }
    std::printf("\n");
  }
  // 4. Reconstruction filter and distance evaluation, each against the tracer with the same
  //    filter (exact distances).
  {
    const int dims = quick ? 24 : 64;
    const double referenceStep = quick ? 0.05 : 0.02;
    std::printf("## Molecular Orbital %d^3, 3 polygons, segment 0.25: filter and distance evaluation\n\n", dims);
    std::printf("| filter | distances | ms median | ms min | ms max | rms_depth_err_vox | p99_depth_err_vox | missed_px_frac | false_px_frac |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, dims, image, image);
    MakeOpaque(scene);
    scene.Render();
    const std::vector<double> linear = fibertest::TracerReference(scene, referenceStep);
    const std::vector<double> bspline =
      fibertest::TracerReference(scene, referenceStep, fibersurfaces::ImageSampler::Interpolation::CubicBSpline);
    struct Row
    {
      const char* Filter;
      const char* Distances;
      int Interpolation;
      bool Manual;
      bool Exact;
    };
    const Row rows[] = { { "trilinear (texture unit)", "exact near boundary", 0, false, true },
      { "trilinear (8 fetches, float)", "exact near boundary", 0, true, true },
      { "trilinear (texture unit)", "SDF texture 256^2", 0, false, false },
      { "cubic B-spline (8 trilinear)", "exact near boundary", 1, false, true } };
    for (const Row& row : rows)
    {
      scene.Mapper->SetInterpolation(row.Interpolation);
      scene.Mapper->SetManualTrilinear(row.Manual);
      scene.Mapper->SetExactDistance(row.Exact);
      const Timing t = TimeFrames(scene, frames);
      const DepthErrors e = CompareDepths(
        scene.RenderedDistances(), row.Interpolation == 1 ? bspline : linear, 2.0 / (dims - 1));
      std::printf("| %s | %s | %.1f | %.1f | %.1f | %.2e | %.2e | %.5f | %.5f |\n", row.Filter,
        row.Distances, t.Median, t.Min, t.Max, e.RmsVoxels, e.P99Voxels, e.MissedFraction,
        e.FalseFraction);
    }
    std::printf("\n");
  }
  std::printf("FiberRenderBenchmark: done\n");
  return 0;
}
