// SPDX-License-Identifier: BSD-3-Clause
// CPU ray caster benchmark (fibersurfaces::FiberRayCaster): frame time, ns per sample and
// 1 -> 2 thread scaling, interleaved with the GLSL mapper (vtkFiberSurfaceVolumeMapper) on the
// same scene, camera and settings, and the agreement of the two frames (pixel set, depth,
// colour). Markdown tables on stdout; asserts nothing about time. The GLSL part needs a display
// (xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"); say which renderer gave the numbers.
//
//   FiberCasterBenchmark [--quick] [--frames N] [--image N] [--no-gpu] [--scene TEXT]
//                        [--minimum-step VOXELS] [--details]
//     --scene: only the scenes whose name contains TEXT; --minimum-step: of guaranteed steps;
//     --details: list the pixels where the two frames disagree by more than 1e-3 voxel.
//
// Times: wall time of the frame, and the process CPU time it took (less sensitive to other
// load on a shared machine; with 2 threads, the sum over both).
//
// Scenes (issue 14): Molecular Orbital 64^3 with its 3 default polygons, Revolution 128^3, and
// a polygon that matches nothing, at 400^2, camera (3.2, -4, 2.6) looking at the origin,
// 30 degree view angle, segment 0.25 voxel, fixed steps (and guaranteed steps).
#include "FiberRayCaster.h"
#include "FiberRenderHelpers.h"
#include "vtkFiberFieldPair.h"
#include "vtkFiberSignedDistanceField.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace fs = fibersurfaces;
using fibertest::FiberScene;
using Clock = std::chrono::steady_clock;

namespace
{
double MillisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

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

double ProcessMilliseconds()
{
  return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

/// The CPU caster fed from a FiberScene the way the mapper's CPU backend would be: the same
/// packed pair, distance planes, macrocells, polygons, camera matrices, material and lights.
struct CpuSide
{
  vtkNew<vtkFiberFieldPair> Pair;
  vtkNew<vtkFiberSignedDistanceField> Distance;
  fs::FiberRayCaster Caster;
  fs::FiberRayCaster::Settings Settings;
  bool ExactFits = true;

  void Prepare(FiberScene& scene)
  {
    vtkImageData* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    this->Pair->SetField1(image->GetPointData()->GetArray(scene.Mapper->GetFiberArray1()));
    this->Pair->SetField2(image->GetPointData()->GetArray(scene.Mapper->GetFiberArray2()));
    this->Pair->Update();
    this->Distance->SetPolygons(scene.Polygons);
    this->Distance->SetResolution(scene.Mapper->GetDistanceFieldResolution());
    this->Distance->SetRange1(this->Pair->GetUsedRange1());
    this->Distance->SetRange2(this->Pair->GetUsedRange2());
    this->Distance->Update();
    int dims[3];
    image->GetDimensions(dims);
    this->Caster.SetVolume(this->Pair->GetOutput()->GetPointer(0), dims);
    const bool bspline = scene.Mapper->GetInterpolation() == vtkFiberSurfaceVolumeMapper::CUBIC_BSPLINE;
    this->Caster.BuildMacrocells(scene.Mapper->GetMacrocellSize(), bspline ? 1 : 0);
    this->ExactFits = this->Caster.SetPolygons(scene.Polygons, this->Distance,
      fs::FiberRangeMap::FromDataRange(this->Pair->GetUsedRange1(), this->Pair->GetUsedRange2()));
    this->Settings.SegmentSize = scene.Mapper->GetSegmentSize();
    this->Settings.RefinementIterations = scene.Mapper->GetRefinementIterations();
    this->Settings.GuaranteedHits = scene.Mapper->GetGuaranteedHits();
    this->Settings.MinimumStep = scene.Mapper->GetMinimumStep();
    this->Settings.ExactDistance = scene.Mapper->GetExactDistance() && this->ExactFits;
    this->Settings.SkipEmptySpace = scene.Mapper->GetSkipEmptySpace();
    this->Settings.Filter =
      bspline ? fs::FiberRayCaster::Interpolation::CubicBSpline : fs::FiberRayCaster::Interpolation::Linear;
  }

  /// The renderer's camera as the caster's view: clip <- world <- dataset <- index.
  static fs::FiberRayCaster::View View(FiberScene& scene)
  {
    vtkImageData* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    int* size = scene.Window->GetSize();
    fs::FiberRayCaster::View view;
    view.Width = size[0];
    view.Height = size[1];
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    vtkNew<vtkMatrix4x4> worldToClip;
    worldToClip->DeepCopy(
      camera->GetCompositeProjectionTransformMatrix(scene.Renderer->GetTiledAspectRatio(), -1, 1));
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    vtkNew<vtkMatrix4x4> indexToDataset;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        indexToDataset->SetElement(r, c, direction->GetElement(r, c) * spacing[c]);
        view.IndexToDataset[3 * r + c] = direction->GetElement(r, c) * spacing[c];
      }
      indexToDataset->SetElement(r, 3, origin[r]);
    }
    int extent[6];
    image->GetExtent(extent);
    double first[3];
    image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
    for (int r = 0; r < 3; ++r)
    {
      indexToDataset->SetElement(r, 3, first[r]);
    }
    vtkNew<vtkMatrix4x4> indexToClip;
    vtkMatrix4x4::Multiply4x4(scene.Volume->GetMatrix(), indexToDataset, indexToClip);
    vtkMatrix4x4::Multiply4x4(worldToClip, indexToClip, indexToClip);
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        view.IndexToClip[4 * r + c] = indexToClip->GetElement(r, c);
      }
    }
    return view;
  }

  /// The volume property's material and the renderer's lights in dataset space (as the
  /// mapper's UpdateUniforms).
  static fs::FiberRayCaster::Material Material(FiberScene& scene)
  {
    fs::FiberRayCaster::Material material;
    vtkVolumeProperty* property = scene.Volume->GetProperty();
    material.Ambient = static_cast<float>(property->GetAmbient());
    material.Diffuse = static_cast<float>(property->GetDiffuse());
    material.Specular = static_cast<float>(property->GetSpecular());
    material.SpecularPower = static_cast<float>(std::max(1.0, property->GetSpecularPower()));
    vtkNew<vtkMatrix4x4> worldToDataset;
    vtkMatrix4x4::Invert(scene.Volume->GetMatrix(), worldToDataset);
    vtkLightCollection* lights = scene.Renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      if (!light->GetSwitch() || material.NumberOfLights >= fs::FiberRayCaster::MaximumNumberOfLights)
      {
        continue;
      }
      double position[3], focal[3];
      light->GetTransformedPosition(position);
      light->GetTransformedFocalPoint(focal);
      const double world[4] = { position[0] - focal[0], position[1] - focal[1], position[2] - focal[2], 0.0 };
      double dataset[4];
      worldToDataset->MultiplyPoint(world, dataset);
      const double length = std::sqrt(dataset[0] * dataset[0] + dataset[1] * dataset[1] + dataset[2] * dataset[2]);
      if (!(length > 0.0))
      {
        continue;
      }
      const double* diffuse = light->GetDiffuseColor();
      for (int c = 0; c < 3; ++c)
      {
        material.LightDirection[material.NumberOfLights][c] = static_cast<float>(dataset[c] / length);
        material.LightColor[material.NumberOfLights][c] = static_cast<float>(diffuse[c] * light->GetIntensity());
      }
      ++material.NumberOfLights;
    }
    return material;
  }

  double LastProcessMilliseconds = 0.0;

  fs::FiberRayCaster::Image Render(FiberScene& scene, int threads)
  {
    fs::FiberRayCaster::Image image;
    const fs::FiberRayCaster::View view = View(scene);
    const fs::FiberRayCaster::Material material = Material(scene);
    vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false), [&]() {
      const double start = ProcessMilliseconds();
      this->Caster.Render(view, this->Settings, material, image);
      this->LastProcessMilliseconds = ProcessMilliseconds() - start;
    });
    return image;
  }
};

/// The window's colour buffer (RGB, 8 bits) as it is.
std::vector<unsigned char> ColourBuffer(FiberScene& scene)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(scene.Window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkUnsignedCharArray* rgb = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + 3 * rgb->GetNumberOfTuples());
}

struct Agreement
{
  std::size_t OnlyGpu = 0, OnlyCpu = 0, Both = 0;
  double RmsVoxels = 0.0, P99Voxels = 0.0, MaxVoxels = 0.0;
  std::size_t ColourOff = 0; // pixels more than 2 levels apart in some channel
  int ColourMax = 0;
};

/// GLSL frame (in the window now) against the CPU frame of the same camera.
Agreement Compare(FiberScene& scene, const fs::FiberRayCaster::Image& cpu, double voxel, bool details)
{
  Agreement a;
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(scene.Window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToZBuffer();
  grab->Update();
  const std::vector<double> gpu = scene.DistancesFromDepth(grab->GetOutput()->GetPointData()->GetScalars());
  vtkNew<vtkFloatArray> cpuDepth;
  cpuDepth->SetArray(const_cast<float*>(cpu.Depth.data()), static_cast<vtkIdType>(cpu.Depth.size()), 1);
  const std::vector<double> mine = scene.DistancesFromDepth(cpuDepth);
  std::vector<double> errors;
  for (std::size_t i = 0; i < gpu.size(); ++i)
  {
    const bool g = std::isfinite(gpu[i]), c = std::isfinite(mine[i]);
    a.OnlyGpu += g && !c;
    a.OnlyCpu += c && !g;
    if (g && c)
    {
      ++a.Both;
      errors.push_back(std::abs(gpu[i] - mine[i]) / voxel);
    }
    if (details && (g != c || (g && std::abs(gpu[i] - mine[i]) > 1e-3 * voxel)))
    {
      const int width = scene.Window->GetSize()[0];
      std::printf("    pixel (%d, %d): GLSL %.6f, CPU %.6f (world units)\n", static_cast<int>(i % width),
        static_cast<int>(i / width), gpu[i], mine[i]);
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
  // Colour: the premultiplied CPU colour blended over the background as the GL blend does
  // (one, one minus source alpha), clamped and quantised.
  const std::vector<unsigned char> rgb = ColourBuffer(scene);
  double background[3];
  scene.Renderer->GetBackground(background);
  for (std::size_t i = 0; i < gpu.size(); ++i)
  {
    const float* c = &cpu.Color[4 * i];
    const double alpha = std::min(1.0f, std::max(0.0f, c[3]));
    for (int k = 0; k < 3; ++k)
    {
      const double value = std::min(1.0f, std::max(0.0f, c[k])) + (1.0 - alpha) * background[k];
      const int level = static_cast<int>(std::lround(255.0 * std::min(1.0, value)));
      const int diff = std::abs(level - rgb[3 * i + k]);
      a.ColourMax = std::max(a.ColourMax, diff);
      if (diff > 2)
      {
        ++a.ColourOff;
        break;
      }
    }
  }
  return a;
}

struct Row
{
  std::string Scene;
  std::string Mode;
  double Gpu = NAN, Cpu1 = NAN, Cpu2 = NAN, Cpu1Process = NAN, Cpu2Process = NAN;
  std::uint64_t Samples = 0;
  double LiveFraction = 0.0;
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
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--quick")
    {
      opt.Quick = true;
      opt.Frames = 1;
      opt.Image = 96;
    }
    else if (a == "--no-gpu")
    {
      opt.Gpu = false;
    }
    else if (a == "--details")
    {
      opt.Details = true;
    }
    else if (a == "--scene" && i + 1 < argc)
    {
      opt.Scene = argv[++i];
    }
    else if (a == "--minimum-step" && i + 1 < argc)
    {
      opt.MinimumStep = std::atof(argv[++i]);
    }
    else if (a == "--frames" && i + 1 < argc)
    {
      opt.Frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--image" && i + 1 < argc)
    {
      opt.Image = std::max(16, std::atoi(argv[++i]));
    }
    else
    {
      std::cerr << "usage: FiberCasterBenchmark [--quick] [--frames N] [--image N] [--no-gpu] [--scene TEXT] "
                   "[--minimum-step VOXELS] [--details]"
                << std::endl;
      return 2;
    }
  }
  vtkSMPTools::SetBackend("STDThread");

  struct SceneSpec
  {
    const char* Name;
    int Preset;
    int Dims;
    bool MatchNothing;
  };
  const std::vector<SceneSpec> specs = opt.Quick
    ? std::vector<SceneSpec>{ { "Molecular Orbital 32^3", vtkFiberTestVolume::MOLECULAR_ORBITAL, 32, false },
        { "Revolution 48^3", vtkFiberTestVolume::REVOLUTION, 48, false } }
    : std::vector<SceneSpec>{ { "Molecular Orbital 64^3", vtkFiberTestVolume::MOLECULAR_ORBITAL, 64, false },
        { "Revolution 128^3", vtkFiberTestVolume::REVOLUTION, 128, false },
        { "Molecular Orbital 64^3, a polygon matching nothing", vtkFiberTestVolume::MOLECULAR_ORBITAL, 64, true } };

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
      scene.Render(); // warm-up: input, textures, shader
      if (renderer == "none")
      {
        renderer = scene.Mapper->GetOpenGLRenderer();
      }
      CpuSide cpu;
      cpu.Prepare(scene);
      cpu.Render(scene, 2); // warm-up: live flags, caches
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
          const auto start = Clock::now();
          scene.Render();
          scene.Window->WaitForCompletion();
          gpuMs.push_back(MillisecondsSince(start));
        }
        else
        {
          scene.Renderer->ResetCameraClippingRange(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
        }
        const fs::FiberRayCaster::Image one = cpu.Render(scene, 1);
        cpu1Ms.push_back(one.Milliseconds);
        cpu1Process.push_back(cpu.LastProcessMilliseconds);
        const fs::FiberRayCaster::Image two = cpu.Render(scene, 2);
        cpu2Ms.push_back(two.Milliseconds);
        cpu2Process.push_back(cpu.LastProcessMilliseconds);
        row.Samples = two.Samples;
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
      row.LiveFraction = cpu.Caster.GetLiveFraction();
      rows.push_back(row);
      if (opt.Gpu && !spec.MatchNothing)
      {
        // Agreement at the starting camera, with the shader's manual trilinear (float, as the
        // caster) and with the texture unit's trilinear filtering.
        for (bool manual : { true, false })
        {
          scene.Mapper->SetManualTrilinear(manual);
          scene.Render();
          const fs::FiberRayCaster::Image frame = cpu.Render(scene, 2);
          const std::string name =
            std::string(spec.Name) + ", " + row.Mode + (manual ? ", manual trilinear" : ", hardware trilinear");
          if (opt.Details)
          {
            std::printf("  %s:\n", name.c_str());
          }
          agreements.push_back({ name, Compare(scene, frame, 2.0 / (spec.Dims - 1), opt.Details) });
        }
      }
    }
  }

  std::printf("\nFrame time at %dx%d, medians of %d interleaved frames (GLSL on %s; CPU: "
              "FiberRayCaster, vtkSMPTools STDThread, %d hardware threads)\n\n",
    opt.Image, opt.Image, opt.Frames, renderer.c_str(), static_cast<int>(std::thread::hardware_concurrency()));
  std::printf("| scene | steps | GLSL ms | CPU 1 thread ms | CPU 2 threads ms | 1->2 threads | GLSL / CPU 2 | "
              "CPU time 1 thread ms | CPU time 2 threads ms | samples | live macrocells | ns/sample (1 thread CPU "
              "time) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
  {
    std::printf("| %s | %s | %.1f | %.1f | %.1f | %.2fx | %.1fx | %.1f | %.1f | %llu | %.1f %% | %.1f |\n",
      r.Scene.c_str(), r.Mode.c_str(), r.Gpu, r.Cpu1, r.Cpu2, r.Cpu1 / r.Cpu2, r.Gpu / r.Cpu2, r.Cpu1Process,
      r.Cpu2Process, static_cast<unsigned long long>(r.Samples), 100.0 * r.LiveFraction,
      r.Samples ? 1e6 * r.Cpu1Process / r.Samples : NAN);
  }
  if (!agreements.empty())
  {
    std::printf("\nCPU frame vs GLSL frame, same camera (depths in voxels along the ray; colour: pixels more "
                "than 2 of 255 levels apart)\n\n");
    std::printf("| scene | GLSL only px | CPU only px | both px | rms depth diff | p99 | max | colour off px | "
                "colour max diff |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [name, a] : agreements)
    {
      std::printf("| %s | %zu | %zu | %zu | %.2e | %.2e | %.2e | %zu | %d |\n", name.c_str(), a.OnlyGpu, a.OnlyCpu,
        a.Both, a.RmsVoxels, a.P99Voxels, a.MaxVoxels, a.ColourOff, a.ColourMax);
    }
  }
  std::printf("\nFiberCasterBenchmark: done\n");
  return 0;
}
