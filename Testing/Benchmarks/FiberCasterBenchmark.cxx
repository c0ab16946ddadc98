// SPDX-License-Identifier: BSD-3-Clause
// CPU backend benchmark: vtkFiberSurfaceVolumeMapper's frames with SetBackendToCPU
// (fibersurfaces::FiberRayCaster) on 1 and 2 threads, interleaved with its GLSL frames
// (SetBackendToGPU) on the same scene, camera and settings; frame time, CPU time per march
// sample, 1 -> 2 thread scaling and the agreement of the two frames (pixel set, depth, colour),
// both read back from the window. Markdown tables on stdout; asserts nothing about time. Needs a
// display (xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"); say which renderer gave the numbers.
//
//   FiberCasterBenchmark [--quick] [--frames N] [--image N] [--no-gpu] [--scene TEXT]
//                        [--minimum-step VOXELS] [--details]
//     (--help describes them)
//
// Times: wall time of the mapper's render (the CPU backend's: the caster, the depth read-back
// and the frame's upload and draw), and the process CPU time it took (less sensitive to other
// load on a shared machine; with 2 threads, the sum over both).
//
// Scenes (issue 14): Molecular Orbital 64^3 with its 3 default polygons, Revolution 128^3, and
// a polygon that matches nothing, at 400^2, camera (3.2, -4, 2.6) looking at the origin,
// 30 degree view angle, segment 0.25 voxel, fixed steps (and guaranteed steps).
#include "FiberThreads.h"
#include "FiberBenchmarkHarness.h"
#include "FiberCLI.h"
#include "FiberRenderHelpers.h"

#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

using fiberbench::Clock;
using fiberbench::Median;
using fiberbench::MillisecondsSince;
using fiberbench::ProcessCpuMilliseconds;
using fibertest::FiberScene;

namespace
{
struct Options
{
  bool Quick = false;
  bool Gpu = true;
  bool Details = false;
  int Frames = 5;
  int Image = 400;
  double MinimumStep = 1e-3;
  std::string Scene;
};

/// One frame of the scene's mapper on a backend (the CPU one on `threads` threads), timed.
struct TimedFrame
{
  double Milliseconds = 0.0;
  double ProcessMilliseconds = 0.0;
  unsigned long long Samples = 0;
};

TimedFrame RenderOn(FiberScene& scene, int backend, int threads = 2)
{
  TimedFrame frame;
  scene.Mapper->SetBackend(backend);
  auto render = [&]() {
    const double process = ProcessCpuMilliseconds();
    const auto start = Clock::now();
    scene.Render();
    scene.Window->WaitForCompletion();
    frame.Milliseconds = MillisecondsSince(start);
    frame.ProcessMilliseconds = ProcessCpuMilliseconds() - process;
  };
  if (backend == vtkFiberSurfaceVolumeMapper::BACKEND_CPU)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false), render);
    frame.Samples = scene.Mapper->GetLastSamples();
  }
  else
  {
    render();
  }
  return frame;
}

/// The window's colour buffer (RGB, 8 bits) as it is.
std::vector<unsigned char> ColourBuffer(FiberScene& scene)
{
  const vtkSmartPointer<vtkDataArray> buffer = scene.CurrentBuffer(VTK_RGB); // keeps it alive
  vtkUnsignedCharArray* rgb = vtkUnsignedCharArray::SafeDownCast(buffer);
  return std::vector<unsigned char>(
    rgb->GetPointer(0), rgb->GetPointer(0) + 3 * rgb->GetNumberOfTuples());
}

struct Agreement
{
  std::size_t OnlyGpu = 0, OnlyCpu = 0, Both = 0;
  double RmsVoxels = 0.0, P99Voxels = 0.0, MaxVoxels = 0.0;
  std::size_t ColourOff = 0; // pixels more than 2 levels apart in some channel
  int ColourMax = 0;
};

/// The GLSL frame against the CPU frame of the same camera, both as the window holds them.
Agreement Compare(FiberScene& scene, const std::vector<double>& gpu,
  const std::vector<unsigned char>& gpuRgb, const std::vector<double>& cpu,
  const std::vector<unsigned char>& cpuRgb, double voxel, bool details)
{
  Agreement a;
  std::vector<double> errors;
  for (std::size_t i = 0; i < gpu.size(); ++i)
  {
    const bool g = std::isfinite(gpu[i]), c = std::isfinite(cpu[i]);
    a.OnlyGpu += g && !c;
    a.OnlyCpu += c && !g;
    if (g && c)
    {
      ++a.Both;
      errors.push_back(std::abs(gpu[i] - cpu[i]) / voxel);
    }
    if (details && (g != c || (g && std::abs(gpu[i] - cpu[i]) > 1e-3 * voxel)))
    {
      const int width = scene.Window->GetSize()[0];
      std::printf("    pixel (%d, %d): GLSL %.6f, CPU %.6f (world units)\n",
        static_cast<int>(i % width), static_cast<int>(i / width), gpu[i], cpu[i]);
    }
  }
  double sum = 0.0;
  for (double e : errors)
  {
    sum += e * e;
    a.MaxVoxels = std::max(a.MaxVoxels, e);
  }
  std::sort(errors.begin(), errors.end());
  a.RmsVoxels = errors.empty() ? 0.0 : std::sqrt(sum / errors.size());
  a.P99Voxels = errors.empty() ? 0.0 : errors[static_cast<std::size_t>(0.99 * (errors.size() - 1))];
  for (std::size_t i = 0; i < gpu.size() && 3 * i + 2 < cpuRgb.size() && 3 * i + 2 < gpuRgb.size();
       ++i)
  {
    int worst = 0;
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(
        worst, std::abs(static_cast<int>(cpuRgb[3 * i + k]) - static_cast<int>(gpuRgb[3 * i + k])));
    }
    a.ColourMax = std::max(a.ColourMax, worst);
    a.ColourOff += worst > 2;
  }
  return a;
}

struct Row
{
  std::string Scene;
  std::string Mode;
  double Gpu = NAN, Cpu1 = NAN, Cpu2 = NAN, Cpu1Process = NAN, Cpu2Process = NAN;
  std::uint64_t Samples = 0;
  int Subsampling = 1; // the CPU frames' largest subsampling factor (1: full resolution)
};

void NudgeCamera(FiberScene& scene, int frame)
{
  // Alternate 0.5 degree either side so that every frame really draws.
  scene.Renderer->GetActiveCamera()->Azimuth(frame % 2 == 0 ? 0.5 : -0.5);
}
}

int main(int argc, char* argv[])
{
  Options opt;
  CLI::App app(
    "The CPU backend's frames (FiberRayCaster, 1 and 2 threads) interleaved with the GLSL "
    "frames on the same scenes: frame time, CPU time per march sample, thread scaling and the "
    "agreement of the two frames. Markdown on stdout; nothing is asserted on time. Needs a "
    "display (xvfb-run) for the GLSL part.",
    "FiberCasterBenchmark");
  fibersurfaces::cli::Configure(app);
  app.add_flag("--quick", opt.Quick,
    "small scenes, 1 frame at 96x96 unless --frames or --image say otherwise (what ctest runs)");
  app.add_option("--frames", opt.Frames, "timed frames per measurement (their median is shown)")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(1, 1000));
  app.add_option("--image", opt.Image, "image width and height in pixels")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(16, 8192));
  bool noGpu = false;
  app.add_flag("--no-gpu", noGpu, "the CPU backend only (no GLSL frames, no agreement table)");
  app.add_option("--scene", opt.Scene, "only the scenes whose name contains TEXT")
    ->type_name("TEXT");
  app
    .add_option("--minimum-step", opt.MinimumStep,
      "the guaranteed steps' minimum step in voxels (vtkFiberSurfaceVolumeMapper::SetMinimumStep)")
    ->type_name("VOXELS")
    ->check(fibersurfaces::cli::Numbers(1e-6, 1.0));
  app.add_flag("--details", opt.Details,
    "list the pixels where the two frames disagree by more than 1e-3 voxel");
  int exitCode = 0;
  if (!fibersurfaces::cli::ParseOrReport(app, argc, argv, &exitCode))
  {
    return exitCode;
  }
  opt.Gpu = !noGpu;
  if (opt.Quick)
  {
    opt.Frames = app.count("--frames") ? opt.Frames : 1;
    opt.Image = app.count("--image") ? opt.Image : 96;
  }
  fibersurfaces::SetProcessSMPBackend(); // threads unless VTK_SMP_BACKEND_IN_USE says otherwise

  struct SceneSpec
  {
    const char* Name;
    int Preset;
    int Dims;
    bool MatchNothing;
  };
  const std::vector<SceneSpec> specs = opt.Quick
    ? std::vector<SceneSpec>{ { "Molecular Orbital 32^3", vtkFiberTestVolume::MOLECULAR_ORBITAL, 32,
                                false },
        { "Revolution 48^3", vtkFiberTestVolume::REVOLUTION, 48, false } }
    : std::vector<SceneSpec>{ { "Molecular Orbital 64^3", vtkFiberTestVolume::MOLECULAR_ORBITAL, 64,
                                false },
        { "Revolution 128^3", vtkFiberTestVolume::REVOLUTION, 128, false },
        { "Molecular Orbital 64^3, a polygon matching nothing",
          vtkFiberTestVolume::MOLECULAR_ORBITAL, 64, true } };

  std::string renderer = "none";
  std::vector<Row> rows;
  std::vector<std::pair<std::string, Agreement>> agreements;
  for (const SceneSpec& spec : specs)
  {
    if (std::string(spec.Name).find(opt.Scene) == std::string::npos)
    {
      continue;
    }
    for (bool guaranteed : { false, true })
    {
      FiberScene scene(spec.Preset, spec.Dims, opt.Image, opt.Image);
      if (spec.MatchNothing)
      {
        scene.Polygons->RemoveAllPolygons();
        const double far[] = { 50.0, 50.0, 60.0, 50.0, 60.0, 60.0 };
        scene.Polygons->AddPolygon(far, 3, true);
      }
      scene.Mapper->SetSegmentSize(0.25);
      scene.Mapper->SetGuaranteedHits(guaranteed);
      scene.Mapper->SetMinimumStep(opt.MinimumStep);
      scene.Mapper->SetManualTrilinear(true);
      if (opt.Gpu)
      {
        RenderOn(
          scene, vtkFiberSurfaceVolumeMapper::BACKEND_GPU); // warm-up: input, textures, shader
      }
      RenderOn(
        scene, vtkFiberSurfaceVolumeMapper::BACKEND_CPU); // warm-up: caster inputs, live flags
      if (renderer == "none")
      {
        renderer = scene.Mapper->GetOpenGLRenderer();
      }
      Row row;
      row.Scene = spec.Name;
      row.Mode = guaranteed ? "guaranteed" : "fixed 0.25";
      std::vector<double> gpuMs, cpu1Ms, cpu2Ms, cpu1Process, cpu2Process;
      // Interleaved: GLSL, CPU 1 thread, CPU 2 threads, per camera position.
      for (int f = 0; f < opt.Frames; ++f)
      {
        NudgeCamera(scene, f);
        if (opt.Gpu)
        {
          gpuMs.push_back(RenderOn(scene, vtkFiberSurfaceVolumeMapper::BACKEND_GPU).Milliseconds);
        }
        for (int threads : { 1, 2 })
        {
          const TimedFrame frame =
            RenderOn(scene, vtkFiberSurfaceVolumeMapper::BACKEND_CPU, threads);
          (threads == 1 ? cpu1Ms : cpu2Ms).push_back(frame.Milliseconds);
          (threads == 1 ? cpu1Process : cpu2Process).push_back(frame.ProcessMilliseconds);
          row.Samples = frame.Samples;
          row.Subsampling = std::max(row.Subsampling, scene.Mapper->GetLastSubsamplingFactor());
        }
      }
      if (opt.Frames % 2 == 1)
      {
        NudgeCamera(scene, opt.Frames); // back to the starting camera
      }
      row.Gpu = opt.Gpu ? Median(gpuMs) : NAN;
      row.Cpu1 = Median(cpu1Ms);
      row.Cpu2 = Median(cpu2Ms);
      row.Cpu1Process = Median(cpu1Process);
      row.Cpu2Process = Median(cpu2Process);
      rows.push_back(row);
      if (opt.Gpu && !spec.MatchNothing)
      {
        // Agreement at the starting camera, with the shader's manual trilinear (float, as the
        // caster) and with the texture unit's trilinear filtering.
        for (bool manual : { true, false })
        {
          scene.Mapper->SetManualTrilinear(manual);
          RenderOn(scene, vtkFiberSurfaceVolumeMapper::BACKEND_GPU);
          const std::vector<double> gpu = scene.CurrentDistances();
          const std::vector<unsigned char> gpuRgb = ColourBuffer(scene);
          RenderOn(scene, vtkFiberSurfaceVolumeMapper::BACKEND_CPU);
          const std::vector<double> cpu = scene.CurrentDistances();
          const std::vector<unsigned char> cpuRgb = ColourBuffer(scene);
          const std::string name = std::string(spec.Name) + ", " + row.Mode +
            (manual ? ", manual trilinear" : ", hardware trilinear");
          if (opt.Details)
          {
            std::printf("  %s:\n", name.c_str());
          }
          agreements.push_back(
            { name, Compare(scene, gpu, gpuRgb, cpu, cpuRgb, 2.0 / (spec.Dims - 1), opt.Details) });
        }
      }
    }
  }

  std::printf("\nFrame time at %dx%d, medians of %d interleaved frames of "
              "vtkFiberSurfaceVolumeMapper (GLSL on %s; "
              "CPU backend: FiberRayCaster, vtkSMPTools STDThread, %d hardware threads)\n\n",
    opt.Image, opt.Image, opt.Frames, renderer.c_str(),
    static_cast<int>(std::thread::hardware_concurrency()));
  std::printf("| scene | steps | GLSL ms | CPU 1 thread ms | CPU 2 threads ms | 1->2 threads | "
              "GLSL / CPU 2 | "
              "CPU time 1 thread ms | CPU time 2 threads ms | samples | CPU subsampling | "
              "ns/sample (1 thread CPU "
              "time) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
  {
    std::printf(
      "| %s | %s | %.1f | %.1f | %.1f | %.2fx | %.1fx | %.1f | %.1f | %llu | %d | %.1f |\n",
      r.Scene.c_str(), r.Mode.c_str(), r.Gpu, r.Cpu1, r.Cpu2, r.Cpu1 / r.Cpu2, r.Gpu / r.Cpu2,
      r.Cpu1Process, r.Cpu2Process, static_cast<unsigned long long>(r.Samples), r.Subsampling,
      r.Samples ? 1e6 * r.Cpu1Process / r.Samples : NAN);
  }
  if (!agreements.empty())
  {
    std::printf(
      "\nCPU backend's frame vs GLSL frame, same camera, both read back from the window (depths in "
      "voxels along the ray; colour: pixels more than 2 of 255 levels apart)\n\n");
    std::printf("| scene | GLSL only px | CPU only px | both px | rms depth diff | p99 | max | "
                "colour off px | "
                "colour max diff |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [name, a] : agreements)
    {
      std::printf("| %s | %zu | %zu | %zu | %.2e | %.2e | %.2e | %zu | %d |\n", name.c_str(),
        a.OnlyGpu, a.OnlyCpu, a.Both, a.RmsVoxels, a.P99Voxels, a.MaxVoxels, a.ColourOff,
        a.ColourMax);
    }
  }
  std::printf("\nFiberCasterBenchmark: done\n");
  return 0;
}
