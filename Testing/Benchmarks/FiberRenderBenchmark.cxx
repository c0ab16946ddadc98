// SPDX-License-Identifier: BSD-3-Clause
// Renderer benchmark: frame time against error, side by side for
//  - this mapper (vtkFiberSurfaceVolumeMapper): segment size, macrocell size, refinement,
//    guaranteed hits, trilinear vs cubic B-spline;
//  - VTK's stock ray caster (vtkOpenGLGPUVolumeRayCastMapper) with a 2D transfer function
//    that is opaque in a band of width w around each polygon boundary (Wu et al. 2016, Fig. 7);
//  - polygon-edit latency and frame time against volume size.
// Errors are DESIGN.md section 5 measures against the CPU reference tracer run on the very
// volume rendered (double precision, same reconstruction filter). Markdown tables go to
// stdout; with --json FILE one JSON object per measurement goes to FILE (BENCHMARKS.md lists
// the keys). Needs a display (xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"). Asserts
// nothing about time.
//
//   FiberRenderBenchmark [--quick] [--json FILE] [--image N] [--section NAME]...
//     sections: fiber, stock, edit (edit latency, volume scaling, memory), scaling (the CPU
//     backend against volume and image size), frame (frame time of the default settings;
//     not in the default set); default fiber, stock, edit, scaling
//     --frames N: timed frames per measurement (default 3, quick 1)
//     --dims N: the test presets' size in the frame section (default: 64, Revolution 128)
//     --still-only: the frame section with the mapper's default backend and still frames
//       only: no mapper API newer than the shader restructure (compare_frame_times.sh)
//     --backend gpu|cpu|both: the fiber mapper's backends to measure (default both:
//       methods fiber_mapper, the GLSL, and fiber_cpu)
//     --segments S1,S2,...: the fiber section's segment sizes (voxels)
//     --dataset NAME (e.g. "Marschner-Lobb", "Isabel speed t30/t31"): only those data sets
#include "FiberThreads.h"
#include "FiberBenchmarkHarness.h"
#include "FiberCLI.h"
#include "FiberRenderHelpers.h"

#include "vtkFloatArray.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkSMPTools.h"
#include "vtkShaderProperty.h"
#include "vtkXMLImageDataReader.h"
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using fibertest::CompareDepths;
using fibertest::DepthErrors;
using fibertest::FiberScene;
using fibertest::MakeOpaque;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
using fiberbench::Clock;
using fiberbench::Median;
using fiberbench::MillisecondsSince;
using fiberbench::ProcessCpuMilliseconds;
using fiberbench::ResidentMiB;

struct Options
{
  bool Quick = false;
  int Image = 192;
  std::string JsonPath;
  std::vector<std::string> Sections;
  std::vector<std::string> Datasets;
  std::vector<double> Segments; // overrides the fiber section's segment sizes
  int Frames = 3;               // timed frames per measurement (quick: 1 unless given)
  int FrameDims = 0;            // the frame section's preset size (0: per preset)
  double ReferenceStep = 0.01;  // the reference tracer's step in voxels (quick: 0.05 unless given)
  std::vector<double>
    MinimumSteps;              // guaranteed rows: the mapper's minimum steps (none: its default)
  bool GuaranteedOnly = false; // fiber section: only guaranteed mode at the default macrocell size
  bool StillOnly = false;      // frame section: no interactive frames (for older mappers)
  std::vector<std::string> BackendNames = { "gpu", "cpu" }; // --backend
  bool WantsDataset(const std::string& name) const
  {
    return this->Datasets.empty() ||
      std::find(this->Datasets.begin(), this->Datasets.end(), name) != this->Datasets.end();
  }
  bool Wants(const char* section) const
  {
    if (this->Sections.empty())
    {
      return std::strcmp(section, "frame") != 0; // opt-in: it is for before/after runs
    }
    return std::find(this->Sections.begin(), this->Sections.end(), section) != this->Sections.end();
  }
};

//------------------------------------------------------------------------------------------
// One measurement, written as one JSON line (null where a field does not apply).
struct Timing
{
  double Median = 0, Min = 0, Max = 0;
  int Frames = 0;
  double CpuMedian = 0; // process CPU time per frame, all threads (llvmpipe's included)
};

/// The timing of frames: wall times `ms`, and the process CPU times `cpu` (their median).
Timing Summarise(const std::vector<double>& ms, const std::vector<double>& cpu)
{
  const fiberbench::Stats s = fiberbench::Summarise(ms);
  return { s.Median, s.Min, s.Max, s.Count, Median(cpu) };
}

struct Record
{
  std::string Section; // fiber | stock | edit
  std::string Method;  // fiber_mapper | stock_2dtf
  std::string Dataset;
  int Dims[3] = { 0, 0, 0 };
  int Image = 0;
  int Polygons = 0;
  double Segment = NaN;   // voxels (fiber mapper)
  int Macrocell = -1;     // voxels per macrocell edge (fiber mapper)
  int Refine = -1;        // bool: secant/bisection refinement on (fiber mapper)
  int Guaranteed = -1;    // bool (fiber mapper)
  int Interactive = -1;   // bool: rendered as an interactive frame (frame section)
  int Threads = -1;       // SMP threads, where a row sets them (frame section)
  double MemoryMiB = NaN; // resident memory the backend's first frame added (edit section)
  std::string Interp = "linear";
  double Band = NaN;           // 2D TF band width, normalised range units (stock)
  double SampleDistance = NaN; // voxels (stock)
  int Frames = 0;
  double MsMedian = NaN, MsMin = NaN, MsMax = NaN;
  bool HasErrors = false;
  DepthErrors Errors;
  double ReferenceStep = NaN;
  double MinimumStep = NaN; // guaranteed rows: the mapper's minimum step, voxels
  double EditMs = NaN;      // CPU work an edit triggers (SDF rebuild + upload)
  double EditFrameMs = NaN; // polygon change -> end of the next frame
  int EditMacrocellBuilds = -1;
  double MacrocellBuildMs = NaN;
  double CoveragePercent = NaN;    // frame section: pixels with a hit in the still frame
  double CrossingsPerHitRay = NaN; // frame section: see BenchScene::CrossingsPerHitRay

  void SetTiming(const Timing& t)
  {
    this->Frames = t.Frames;
    this->MsMedian = t.Median;
    this->MsMin = t.Min;
    this->MsMax = t.Max;
  }
};

/// GL_RENDERER of the first scene (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), for the records.
std::string GLRenderer;

using Json = nlohmann::ordered_json; // keeps the keys in the order written

/// A measurement: null where it does not apply (NaN), else rounded to 6 significant digits,
/// the precision the records have always had (the committed results/*.jsonl).
Json Number(double value)
{
  if (!std::isfinite(value))
  {
    return nullptr;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return std::strtod(text, nullptr);
}

/// An int, or null where it does not apply.
Json Int(int value, bool present)
{
  return present ? Json(value) : Json(nullptr);
}

/// A bool stored as an int: -1 does not apply (null), else false or true.
Json Bool(int value)
{
  return value < 0 ? Json(nullptr) : Json(value != 0);
}

/// One record per measurement, one JSON object per line (BENCHMARKS.md lists the keys).
class JsonSink
{
public:
  void Open(const std::string& path)
  {
    if (!path.empty())
    {
      this->File.open(path, std::ios::out | std::ios::trunc);
      if (!this->File)
      {
        std::cerr << "FiberRenderBenchmark: cannot write " << path << std::endl;
        std::exit(1);
      }
    }
  }
  void Write(const Record& r)
  {
    if (!this->File.is_open())
    {
      return;
    }
    Json j;
    j["section"] = r.Section;
    j["method"] = r.Method;
    j["dataset"] = r.Dataset;
    j["dims"] = { r.Dims[0], r.Dims[1], r.Dims[2] };
    j["image"] = r.Image;
    j["polygons"] = r.Polygons;
    j["segment"] = Number(r.Segment);
    j["macrocell"] = Int(r.Macrocell, r.Macrocell > 0);
    j["refine"] = Bool(r.Refine);
    j["guaranteed"] = Bool(r.Guaranteed);
    j["interactive"] = Bool(r.Interactive);
    j["threads"] = Int(r.Threads, r.Threads > 0);
    j["memory_added_mib"] = Number(r.MemoryMiB);
    j["coverage_percent"] = Number(r.CoveragePercent);
    j["crossings_per_hit_ray"] = Number(r.CrossingsPerHitRay);
    j["interp"] = r.Interp;
    j["band"] = Number(r.Band);
    j["sample_distance"] = Number(r.SampleDistance);
    j["frames"] = r.Frames;
    j["ms_median"] = Number(r.MsMedian);
    j["ms_min"] = Number(r.MsMin);
    j["ms_max"] = Number(r.MsMax);
    j["rms_depth_err_vox"] = Number(r.HasErrors ? r.Errors.RmsVoxels : NaN);
    j["p99_depth_err_vox"] = Number(r.HasErrors ? r.Errors.P99Voxels : NaN);
    j["missed_px_frac"] = Number(r.HasErrors ? r.Errors.MissedFraction : NaN);
    j["false_px_frac"] = Number(r.HasErrors ? r.Errors.FalseFraction : NaN);
    j["wrong_surface_px_frac"] = Number(r.HasErrors ? r.Errors.WrongSurfaceFraction : NaN);
    j["reference_hits"] = Int(static_cast<int>(r.Errors.ReferenceHits), r.HasErrors);
    j["reference_step_vox"] = Number(r.ReferenceStep);
    j["minimum_step_vox"] = Number(r.MinimumStep);
    j["edit_ms"] = Number(r.EditMs);
    j["edit_frame_ms"] = Number(r.EditFrameMs);
    j["edit_macrocell_builds"] = Int(r.EditMacrocellBuilds, r.EditMacrocellBuilds >= 0);
    j["macrocell_build_ms"] = Number(r.MacrocellBuildMs);
    j["gl_renderer"] = GLRenderer;
    // A driver string that is not UTF-8 must not end the run: replace such bytes.
    this->File << j.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
    this->File.flush();
  }

private:
  std::ofstream File;
};

/// Renders one warm-up frame (shader and texture builds), then `frames` timed frames,
/// nudging the camera so every frame really draws. The camera alternates between two
/// positions 0.5 degree apart and the last timed frame is at the starting one, so the depth
/// buffer holds the frame of the current camera afterwards (read it without re-rendering,
/// see FiberScene::CurrentBuffer). When the warm-up frame takes longer than `slowMs`, one frame is
/// timed (the sweeps would otherwise take hours on a software renderer).
Timing TimeFrames(FiberScene& scene, int frames, double slowMs)
{
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->Azimuth(0.5);
  bool away = true; // the camera is 0.5 degree from its starting position
  const auto warm = Clock::now();
  scene.Render();
  if (GLRenderer.empty())
  {
    // vtkOpenGLRenderWindow::ReportCapabilities has a line "OpenGL renderer string: ...".
    const char* report = scene.Window->ReportCapabilities();
    const std::string text = report ? report : "";
    const std::string key = "OpenGL renderer string: ";
    const std::size_t at = text.find(key);
    GLRenderer = at == std::string::npos
      ? "unknown"
      : text.substr(at + key.size(), text.find('\n', at) - at - key.size());
    GLRenderer.erase(0, GLRenderer.find_first_not_of(' '));
  }
  if (MillisecondsSince(warm) > slowMs)
  {
    frames = 1;
  }
  std::vector<double> ms, cpu;
  for (int f = 0; f < frames; ++f)
  {
    // The last frame (f = frames - 1) renders at the starting position.
    const bool wantAway = (frames - 1 - f) % 2 == 1;
    if (wantAway != away)
    {
      camera->Azimuth(wantAway ? 0.5 : -0.5);
      away = wantAway;
    }
    const auto start = Clock::now();
    const double cpuStart = ProcessCpuMilliseconds();
    scene.Render();
    ms.push_back(MillisecondsSince(start));
    cpu.push_back(ProcessCpuMilliseconds() - cpuStart);
  }
  return Summarise(ms, cpu);
}

/// TimeFrames for each of the mapper's backends, their frames interleaved (A B A B ...): one
/// warm-up frame each, then `frames` timed frames each, the camera nudged as in TimeFrames.
/// The last frame drawn is the last backend's at the starting camera.
std::vector<Timing> TimeBackendsInterleaved(
  FiberScene& scene, const std::vector<int>& backends, int frames, double slowMs)
{
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->Azimuth(0.5);
  bool away = true;
  bool slow = false;
  for (int backend : backends)
  {
    scene.Mapper->SetBackend(backend);
    const auto warm = Clock::now();
    scene.Render();
    slow = slow || MillisecondsSince(warm) > slowMs;
  }
  if (slow)
  {
    frames = 1;
  }
  std::vector<std::vector<double>> ms(backends.size()), cpu(backends.size());
  for (int f = 0; f < frames; ++f)
  {
    const bool wantAway = (frames - 1 - f) % 2 == 1;
    if (wantAway != away)
    {
      camera->Azimuth(wantAway ? 0.5 : -0.5);
      away = wantAway;
    }
    for (std::size_t b = 0; b < backends.size(); ++b)
    {
      scene.Mapper->SetBackend(backends[b]);
      const auto start = Clock::now();
      const double cpuStart = ProcessCpuMilliseconds();
      scene.Render();
      ms[b].push_back(MillisecondsSince(start));
      cpu[b].push_back(ProcessCpuMilliseconds() - cpuStart);
    }
  }
  std::vector<Timing> timings;
  for (std::size_t b = 0; b < backends.size(); ++b)
  {
    timings.push_back(Summarise(ms[b], cpu[b]));
  }
  return timings;
}

const char* MethodOf(int backend)
{
  return backend == vtkFiberSurfaceVolumeMapper::BACKEND_CPU ? "fiber_cpu" : "fiber_mapper";
}

//------------------------------------------------------------------------------------------
// Data sets: every vtkFiberTestVolume preset, and the real pairs of ../shared/data.
struct Dataset
{
  std::string Name;
  int Preset = -1;                      // a vtkFiberTestVolume preset, or -1: real data
  vtkSmartPointer<vtkImageData> Volume; // real data (two float point arrays)
  std::string Array1 = "f1", Array2 = "f2";
  std::string PolygonText; // real data: the Data/*.fsp preset
};

std::string ReadText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return in ? text.str() : std::string();
}

bool FileExists(const std::string& path)
{
  return std::ifstream(path).good();
}

vtkSmartPointer<vtkDataArray> ReadField(
  const std::string& path, const char* array, int dims[3], double spacing[3])
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* values = image ? image->GetPointData()->GetArray(array) : nullptr;
  if (!values)
  {
    return nullptr;
  }
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  return values;
}

/// Pairs two single-field files into one float volume with point arrays name_suffixA/B,
/// scaled (uniformly, so the aspect of a non-unit spacing stays) and centred into [-1, 1]^3,
/// the box every scene's camera frames. Null with a message when a file is missing.
bool LoadPair(Dataset& d, const std::string& directory, const std::string& fileA,
  const std::string& fileB, const char* array, const std::string& suffixA,
  const std::string& suffixB, const std::string& polygonFile)
{
  const std::string pathA = directory + "/" + fileA, pathB = directory + "/" + fileB;
  int dimsA[3], dimsB[3];
  double spacing[3], spacingB[3];
  vtkSmartPointer<vtkDataArray> a =
    FileExists(pathA) ? ReadField(pathA, array, dimsA, spacing) : nullptr;
  vtkSmartPointer<vtkDataArray> b =
    FileExists(pathB) ? ReadField(pathB, array, dimsB, spacingB) : nullptr;
  if (!a || !b)
  {
    std::printf("> skipping %s: %s or %s (array %s) not found; the real data sets are not part of "
                "the repository (see BENCHMARKS.md)\n\n",
      d.Name.c_str(), pathA.c_str(), pathB.c_str(), array);
    return false;
  }
  if (!std::equal(dimsA, dimsA + 3, dimsB))
  {
    std::printf("> skipping %s: %s and %s have different grids\n\n", d.Name.c_str(), pathA.c_str(),
      pathB.c_str());
    return false;
  }
  d.PolygonText = ReadText(polygonFile);
  if (d.PolygonText.empty())
  {
    std::printf(
      "> skipping %s: polygon preset %s not found\n\n", d.Name.c_str(), polygonFile.c_str());
    return false;
  }
  double extent = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    extent = std::max(extent, (dimsA[c] - 1) * spacing[c]);
  }
  const double scale = 2.0 / extent;
  d.Volume = vtkSmartPointer<vtkImageData>::New();
  d.Volume->SetDimensions(dimsA);
  d.Volume->SetSpacing(spacing[0] * scale, spacing[1] * scale, spacing[2] * scale);
  d.Volume->SetOrigin(-0.5 * (dimsA[0] - 1) * spacing[0] * scale,
    -0.5 * (dimsA[1] - 1) * spacing[1] * scale, -0.5 * (dimsA[2] - 1) * spacing[2] * scale);
  d.Array1 = std::string(array) + suffixA;
  d.Array2 = std::string(array) + suffixB;
  for (const auto& pair : { std::make_pair(a, d.Array1), std::make_pair(b, d.Array2) })
  {
    // float32 for every method: it is what the GPU textures hold, and the reference tracer
    // reads the same float values in double precision.
    vtkNew<vtkFloatArray> values;
    values->SetName(pair.second.c_str());
    values->SetNumberOfTuples(pair.first->GetNumberOfTuples());
    for (vtkIdType i = 0; i < pair.first->GetNumberOfTuples(); ++i)
    {
      values->SetValue(i, static_cast<float>(pair.first->GetTuple1(i)));
    }
    d.Volume->GetPointData()->AddArray(values);
  }
  return true;
}

/// The scene of a data set: a FiberScene whose mapper renders the data set's volume with
/// its polygons, all opaque (depth comparisons need opaque polygons).
struct BenchScene
{
  FiberScene Scene;
  vtkImageData* Volume = nullptr;
  const Dataset& Data;
  BenchScene(const Dataset& d, int dims, int image, bool opaque = true)
    : Scene(d.Preset >= 0 ? d.Preset : static_cast<int>(vtkFiberTestVolume::PRISM),
        d.Preset >= 0 ? dims : 2, image, image)
    , Data(d)
  {
    if (d.Preset >= 0)
    {
      this->Scene.Source->Update();
      this->Volume = this->Scene.Source->GetOutput();
    }
    else
    {
      this->Volume = d.Volume;
      this->Scene.Mapper->SetInputData(d.Volume);
      this->Scene.Mapper->SetFiberArray1(d.Array1.c_str());
      this->Scene.Mapper->SetFiberArray2(d.Array2.c_str());
      std::string error;
      if (!this->Scene.Polygons->ReadFromString(d.PolygonText, &error))
      {
        std::cerr << "FiberRenderBenchmark: bad polygon preset for " << d.Name << ": " << error
                  << std::endl;
        std::exit(1);
      }
    }
    if (opaque)
    {
      MakeOpaque(this->Scene);
    }
  }
  double Voxel() const
  {
    const double* s = this->Volume->GetSpacing();
    return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
  }
  void FillRecord(Record& r) const
  {
    r.Dataset = this->Data.Name;
    this->Volume->GetDimensions(r.Dims);
    r.Image = this->Scene.Window->GetSize()[0];
    r.Polygons = this->Scene.Polygons->GetNumberOfPolygons();
  }

  /// The CPU reference tracer on this volume with this filter (as fibertest::TracerReference,
  /// for any array names).
  std::vector<double> Reference(double stepVoxels, fibersurfaces::FiberInterpolation interpolation)
  {
    vtkDataArray* a1 = this->Volume->GetPointData()->GetArray(this->Data.Array1.c_str());
    vtkDataArray* a2 = this->Volume->GetPointData()->GetArray(this->Data.Array2.c_str());
    const fibersurfaces::ImageSampler field(this->Volume, a1, a2, interpolation);
    fibersurfaces::ReferenceTracer tracer;
    tracer.Camera = this->Scene.TracerCamera();
    int* size = this->Scene.Window->GetSize();
    tracer.Width = size[0];
    tracer.Height = size[1];
    tracer.StepVoxels = stepVoxels;
    double r1[2], r2[2];
    a1->GetRange(r1);
    a2->GetRange(r2);
    tracer.RangeMap = fibersurfaces::FiberRangeMap::FromDataRange(r1, r2);
    tracer.SetPolygons(this->Scene.Polygons);
    return tracer.Trace(field, field.GetGrid()).Distance;
  }

  /// The mean number of surface crossings a ray that hits something meets, up to and with its
  /// first opaque one (where the compositing stops), from the reference tracer on an n x n
  /// subsample of the view's rays: what the per-hit work of a frame scales with.
  double CrossingsPerHitRay(int n, double stepVoxels)
  {
    vtkDataArray* a1 = this->Volume->GetPointData()->GetArray(this->Data.Array1.c_str());
    vtkDataArray* a2 = this->Volume->GetPointData()->GetArray(this->Data.Array2.c_str());
    const fibersurfaces::ImageSampler field(
      this->Volume, a1, a2, fibersurfaces::FiberInterpolation::Linear);
    fibersurfaces::ReferenceTracer tracer;
    tracer.Camera = this->Scene.TracerCamera();
    double r1[2], r2[2];
    a1->GetRange(r1);
    a2->GetRange(r2);
    tracer.RangeMap = fibersurfaces::FiberRangeMap::FromDataRange(r1, r2);
    tracer.SetPolygons(this->Scene.Polygons);
    const fibersurfaces::TracerGrid& grid = field.GetGrid();
    const double step = stepVoxels * grid.MinimumSpacing();
    std::size_t rays = 0, crossings = 0;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        fibersurfaces::Vec3 origin, direction;
        tracer.Camera.Ray(i + 0.5, j + 0.5, n, n, origin, direction);
        double t0, t1;
        if (!fibersurfaces::ReferenceTracer::ClipToGrid(grid, origin, direction, &t0, &t1))
        {
          continue;
        }
        int count = 0, polygon = -1;
        double t = t0, hit = 0.0;
        while (t < t1 && tracer.TraceRay(field, origin, direction, t, t1, step, &hit, &polygon))
        {
          ++count;
          double rgba[4];
          this->Scene.Polygons->GetColor(polygon, rgba);
          if (rgba[3] >= 1.0)
          {
            break;
          }
          t = hit + step;
        }
        rays += count > 0;
        crossings += count;
      }
    }
    return rays > 0 ? static_cast<double>(crossings) / rays : 0.0;
  }
};

//------------------------------------------------------------------------------------------
// VTK's stock GPU ray caster with a 2D transfer function over (f1, f2).
//
// The transfer function is an N x N RGBA float image over the two arrays' ranges (the stock
// mapper normalises each array over its finite range, as the fiber mapper does). Texel
// (i, j) is the range point u = ((i + 0.5) / N, (j + 0.5) / N); it is opaque, in its
// polygon's colour, where |d(u)| < w / 2 for some polygon's exact (unsigned) boundary
// distance d in normalised range space, and transparent elsewhere.
//
// The hit of a ray is the first sample at which the accumulated opacity reaches 0.5. The
// stock mapper does not write the depth buffer; in RenderToImage mode it writes a depth
// image, but VTK 9.2 records the first sample with any opacity (> 0) and converts it to
// depth without the texture's cell-to-point matrix (about half a voxel off near the volume's
// faces). For the error measurement only, two shader replacements on this volume fix both:
// the RenderToImage::Impl tag records the position where the composited alpha first reaches
// 0.5, and RenderToImage::Exit maps it with inverse(in_cellToPoint). Frames are timed in the
// normal mode, without these replacements and without RenderToImage.
/// The stock 2D-TF caster's setting with its least missed + false fraction per data set, as
/// the stock section measured it at 192^2 against the reference tracer
/// (results/render-full.jsonl; BENCHMARKS.md, Speed II, "At the stock caster's least error").
/// Band 0: not measured there. Its sample distance is in voxels, so it carries over to other
/// grid sizes of a preset.
struct StockSetting
{
  double Band = 0.0;
  double SampleDistance = 0.0;
};

StockSetting StockLeastErrorSetting(const std::string& dataset)
{
  if (dataset == "Revolution")
  {
    return { 0.0025, 0.1 };
  }
  if (dataset == "Marschner-Lobb")
  {
    return { 0.005, 0.05 };
  }
  if (dataset == "Molecular Orbital" || dataset == "Isabel speed t30/t31" ||
    dataset == "Viscous fingers t40/t60")
  {
    return { 0.0025, 0.05 };
  }
  return {};
}

struct StockVolume
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkImageData> Transfer;
  static constexpr int TransferResolution = 1024;

  explicit StockVolume(BenchScene& b)
  {
    this->Mapper->SetInputData(b.Volume);
    this->Mapper->SetScalarModeToUsePointFieldData();
    this->Mapper->SelectScalarArray(b.Data.Array1.c_str());
    this->Mapper->SetTransfer2DYAxisArray(b.Data.Array2.c_str());
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetImageSampleDistance(1.0);
    this->Mapper->SetBlendModeToComposite();
    this->Property->SetTransferFunctionModeTo2D();
    this->Property->SetInterpolationTypeToLinear(); // the default is nearest
    this->Property->ShadeOff();
    this->Transfer->SetDimensions(TransferResolution, TransferResolution, 1);
    this->Transfer->AllocateScalars(VTK_FLOAT, 4);
    this->Property->SetTransferFunction2D(this->Transfer);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Volume->VisibilityOff();
    b.Scene.Renderer->AddVolume(this->Volume);
  }

  void SetBand(BenchScene& b, double width)
  {
    vtkDataArray* a1 = b.Volume->GetPointData()->GetArray(b.Data.Array1.c_str());
    vtkDataArray* a2 = b.Volume->GetPointData()->GetArray(b.Data.Array2.c_str());
    double r1[2], r2[2];
    a1->GetFiniteRange(r1);
    a2->GetFiniteRange(r2);
    const auto map = fibersurfaces::FiberRangeMap::FromDataRange(r1, r2);
    struct Boundary
    {
      std::vector<fibersurfaces::Point2> Vertices;
      bool Closed;
      double Rgba[4];
    };
    std::vector<Boundary> boundaries;
    vtkFiberPolygonSet* polygons = b.Scene.Polygons;
    for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
    {
      if (!polygons->IsValid(p))
      {
        continue;
      }
      Boundary boundary;
      for (const auto& v : polygons->GetCleanVertices(p))
      {
        boundary.Vertices.push_back(map.Normalise(v));
      }
      boundary.Closed = polygons->GetClosed(p);
      polygons->GetColor(p, boundary.Rgba);
      boundaries.push_back(boundary);
    }
    const int n = TransferResolution;
    auto* rgba = static_cast<float*>(this->Transfer->GetScalarPointer());
    vtkSMPTools::For(0, n, [&](vtkIdType jBegin, vtkIdType jEnd) {
      for (vtkIdType j = jBegin; j < jEnd; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const fibersurfaces::Point2 u{ (i + 0.5) / n, (j + 0.5) / n };
          float* texel = rgba + 4 * (j * n + i);
          std::fill(texel, texel + 4, 0.0f);
          for (const Boundary& boundary : boundaries)
          {
            if (fibersurfaces::BoundaryDistance(boundary.Vertices, boundary.Closed, u) <
              0.5 * width)
            {
              for (int c = 0; c < 3; ++c)
              {
                texel[c] = static_cast<float>(boundary.Rgba[c]);
              }
              texel[3] = 1.0f;
              break;
            }
          }
        }
      }
    });
    this->Transfer->Modified();
  }

  std::vector<double> Distances(BenchScene& b)
  {
    vtkShaderProperty* shader = this->Volume->GetShaderProperty();
    shader->AddFragmentShaderReplacement("//VTK::RenderToImage::Impl", true,
      "if (!g_skip && l_updateDepth && g_fragColor.a >= 0.5)\n"
      "  {\n"
      "  l_opaqueFragPos = g_dataPos;\n"
      "  l_updateDepth = false;\n"
      "  }\n",
      false);
    shader->AddFragmentShaderReplacement("//VTK::RenderToImage::Exit", true,
      "if (l_opaqueFragPos == vec3(-1.0))\n"
      "  {\n"
      "  gl_FragData[1] = vec4(1.0);\n"
      "  }\n"
      "else\n"
      "  {\n"
      "  vec4 depthValue = in_projectionMatrix * in_modelViewMatrix * in_volumeMatrix[0] *\n"
      "    in_textureDatasetMatrix[0] * inverse(in_cellToPoint[0]) * vec4(l_opaqueFragPos, 1.0);\n"
      "  depthValue /= depthValue.w;\n"
      "  gl_FragData[1] = vec4(vec3(0.5 * (gl_DepthRange.far - gl_DepthRange.near) * depthValue.z "
      "+\n"
      "    0.5 * (gl_DepthRange.far + gl_DepthRange.near)), 1.0);\n"
      "  }\n",
      false);
    this->Mapper->SetDepthImageScalarTypeToFloat();
    this->Mapper->RenderToImageOn();
    b.Scene.Render();
    vtkNew<vtkImageData> depth;
    this->Mapper->GetDepthImage(depth);
    this->Mapper->RenderToImageOff();
    shader->ClearAllFragmentShaderReplacements();
    int dims[3];
    depth->GetDimensions(dims);
    int* size = b.Scene.Window->GetSize();
    vtkDataArray* z = depth->GetPointData()->GetScalars();
    if (!z || dims[0] != size[0] || dims[1] != size[1])
    {
      std::cerr << "FiberRenderBenchmark: stock mapper depth image is " << dims[0] << "x" << dims[1]
                << ", window " << size[0] << "x" << size[1] << std::endl;
      std::exit(1);
    }
    return b.Scene.DistancesFromDepth(z);
  }
};

//------------------------------------------------------------------------------------------
void PrintErrorHeader(const char* settings, const char* dashes)
{
  std::printf("| data | %s | ms median | ms min | ms max | rms_depth_err_vox | p99_depth_err_vox | "
              "missed_px_frac | of which wrong surface | false_px_frac |\n",
    settings);
  std::printf("|---|%s---|---|---|---|---|---|---|---|\n", dashes);
}

void PrintErrorRow(const Record& r, const std::string& settings)
{
  std::printf("| %s | %s | %.1f | %.1f | %.1f | %.2e | %.2e | %.5f | %.5f | %.5f |\n",
    r.Dataset.c_str(), settings.c_str(), r.MsMedian, r.MsMin, r.MsMax, r.Errors.RmsVoxels,
    r.Errors.P99Voxels, r.Errors.MissedFraction, r.Errors.WrongSurfaceFraction,
    r.Errors.FalseFraction);
}

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0)
{
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

struct Suite
{
  Options Opt;
  JsonSink Json;
  int Frames = 3;
  double SlowMs = 4000.0;
  std::vector<Record> Records;

  /// The fiber mapper's backends the fiber, frame and edit sections measure (--backend).
  std::vector<int> Backends() const
  {
    std::vector<int> backends;
    for (const std::string& name : this->Opt.BackendNames)
    {
      backends.push_back(name == "cpu" ? vtkFiberSurfaceVolumeMapper::BACKEND_CPU
                                       : vtkFiberSurfaceVolumeMapper::BACKEND_GPU);
    }
    return backends;
  }

  void Emit(const Record& r)
  {
    this->Json.Write(r);
    this->Records.push_back(r);
  }

  // Fixed-segment sweeps, guaranteed mode, refinement off, macrocell sizes, and the B-spline
  // against its own reference, on one data set.
  void FiberRows(
    BenchScene& b, const std::vector<double>& segments, bool macrocells, bool bspline, double step)
  {
    vtkFiberSurfaceVolumeMapper* mapper = b.Scene.Mapper;
    const int defaultRefinement = mapper->GetRefinementIterations();
    const int defaultMacrocell = mapper->GetMacrocellSize();
    const double voxel = b.Voxel();
    const std::vector<double> linear = b.Reference(step, fibersurfaces::FiberInterpolation::Linear);
    auto measure = [&](const std::vector<double>& reference, const char* interp, double segment,
                     bool guaranteed, bool refine, int macrocell) {
      mapper->SetInterpolation(std::strcmp(interp, "bspline") == 0
          ? vtkFiberSurfaceVolumeMapper::CUBIC_BSPLINE
          : vtkFiberSurfaceVolumeMapper::LINEAR);
      mapper->SetSegmentSize(segment);
      mapper->SetGuaranteedHits(guaranteed);
      mapper->SetRefinementIterations(refine ? defaultRefinement : 0);
      mapper->SetMacrocellSize(macrocell);
      // Both backends, their frames interleaved; each one's errors from its own frame.
      const std::vector<int> backends = this->Backends();
      const std::vector<Timing> timings =
        TimeBackendsInterleaved(b.Scene, backends, this->Frames, this->SlowMs);
      for (std::size_t k = 0; k < backends.size(); ++k)
      {
        Record r;
        r.Section = "fiber";
        r.Method = MethodOf(backends[k]);
        b.FillRecord(r);
        r.Segment = segment;
        r.Macrocell = macrocell;
        r.Refine = refine;
        r.Guaranteed = guaranteed;
        r.Interp = interp;
        r.ReferenceStep = step;
        r.MinimumStep = guaranteed ? mapper->GetMinimumStep() : NaN;
        r.SetTiming(timings[k]);
        mapper->SetBackend(backends[k]);
        b.Scene.Render();
        r.Errors = CompareDepths(b.Scene.CurrentDistances(), reference, voxel);
        r.HasErrors = true;
        r.MacrocellBuildMs = mapper->GetLastMacrocellMilliseconds();
        this->Emit(r);
        PrintErrorRow(r,
          std::string(r.Method) + " | " +
            (guaranteed ? (this->Opt.MinimumSteps.empty()
                              ? std::string("guaranteed")
                              : "guaranteed, minimum step " + Format("%g", r.MinimumStep))
                        : std::string("fixed")) +
            " | " + interp + " | " + Format("%g", segment) + " | " + (refine ? "on" : "off") +
            " | " + std::to_string(macrocell));
      }
    };
    const double defaultMinimumStep = mapper->GetMinimumStep();
    const std::vector<double> minimumSteps = this->Opt.MinimumSteps.empty()
      ? std::vector<double>{ defaultMinimumStep }
      : this->Opt.MinimumSteps;
    if (this->Opt.GuaranteedOnly)
    {
      // The guaranteed mode's accuracy at the default macrocell size, per minimum step, all
      // against one reference (a fine one is expensive).
      for (double minimum : minimumSteps)
      {
        mapper->SetMinimumStep(minimum);
        measure(linear, "linear", 0.25, true, true, defaultMacrocell);
      }
    }
    else
    {
      mapper->SetMinimumStep(minimumSteps.front());
      for (double segment : segments)
      {
        measure(linear, "linear", segment, false, true, defaultMacrocell);
      }
      measure(linear, "linear", 0.25, true, true, defaultMacrocell);
      for (double segment : { segments.front(), segments[segments.size() / 2] })
      {
        measure(linear, "linear", segment, false, false, defaultMacrocell);
      }
      if (macrocells)
      {
        for (bool guaranteed : { false, true })
        {
          for (int n : { 1, 2, 4, 8 })
          {
            if (n != defaultMacrocell || guaranteed)
            {
              measure(linear, "linear", guaranteed ? 0.25 : 0.1, guaranteed, true, n);
            }
          }
        }
      }
      if (bspline)
      {
        const std::vector<double> reference =
          b.Reference(step, fibersurfaces::FiberInterpolation::CubicBSpline);
        for (double segment : segments)
        {
          if (segment >= 0.02)
          {
            measure(reference, "bspline", segment, false, true, defaultMacrocell);
          }
        }
        measure(reference, "bspline", 0.25, true, true, defaultMacrocell);
      }
    }
    // Leave the mapper at its defaults.
    mapper->SetMinimumStep(defaultMinimumStep);
    mapper->SetInterpolation(vtkFiberSurfaceVolumeMapper::LINEAR);
    mapper->SetSegmentSize(0.25);
    mapper->SetGuaranteedHits(false);
    mapper->SetRefinementIterations(defaultRefinement);
    mapper->SetMacrocellSize(defaultMacrocell);
  }

  void StockRows(BenchScene& b, const std::vector<double>& bands,
    const std::vector<double>& samples, double step)
  {
    StockVolume stock(b);
    const double voxel = b.Voxel();
    const std::vector<double> reference =
      b.Reference(step, fibersurfaces::FiberInterpolation::Linear);
    b.Scene.Volume->VisibilityOff();
    stock.Volume->VisibilityOn();
    for (double band : bands)
    {
      stock.SetBand(b, band);
      for (double sample : samples)
      {
        stock.Mapper->SetSampleDistance(sample * voxel);
        Record r;
        r.Section = "stock";
        r.Method = "stock_2dtf";
        b.FillRecord(r);
        r.Band = band;
        r.SampleDistance = sample;
        r.ReferenceStep = step;
        const Timing t = TimeFrames(b.Scene, this->Frames, this->SlowMs);
        r.SetTiming(t);
        r.Errors = CompareDepths(stock.Distances(b), reference, voxel);
        r.HasErrors = true;
        this->Emit(r);
        PrintErrorRow(r, Format("%g | %g", band, sample));
      }
    }
    stock.Volume->VisibilityOff();
    b.Scene.Volume->VisibilityOn();
    b.Scene.Renderer->RemoveVolume(stock.Volume);
  }

  // Frame time of the default settings, fixed segments and guaranteed hits, per data set
  // (by default Molecular Orbital 64^3 with its 3 polygons, one translucent, Revolution 128^3
  // and the real pairs).
  /// Frames of two variants interleaved (0 1 0 1 ..., two warm-up frames first): `prepare`
  /// sets variant k up before frame f (f < 0: warm-up), `after` runs after each timed frame.
  std::array<Timing, 2> TimeTwoInterleaved(BenchScene& b,
    const std::function<void(int k, int f)>& prepare,
    const std::function<void(int k)>& after = nullptr)
  {
    std::vector<double> ms[2], cpu[2];
    for (int f = -2; f < 2 * this->Frames; ++f)
    {
      const int k = (f + 2) % 2;
      prepare(k, f);
      const auto start = Clock::now();
      const double cpuStart = ProcessCpuMilliseconds();
      b.Scene.Render();
      if (f >= 0)
      {
        ms[k].push_back(MillisecondsSince(start));
        cpu[k].push_back(ProcessCpuMilliseconds() - cpuStart);
        if (after)
        {
          after(k);
        }
      }
    }
    return { Summarise(ms[0], cpu[0]), Summarise(ms[1], cpu[1]) };
  }

  void FrameRows(const std::vector<Dataset>& datasets, int dims)
  {
    std::printf("## Frame time, default settings (segment 0.25, macrocell 8), %dx%d, the presets' "
                "own polygons\n\n",
      this->Opt.Image, this->Opt.Image);
    std::printf("Coverage: the share of pixels with a hit in the still frame; crossings: per ray "
                "that hits, up to its first opaque one (reference tracer, 64 x 64 of the view's "
                "rays, step 0.05 voxel).\n\n");
    std::printf(
      "| data | volume | polygons | coverage %% | crossings per hit ray | method | mode | ms "
      "median | ms min | ms max | frames | CPU ms median (all threads) | subsampling factors "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Dataset& d : datasets)
    {
      const bool standard = d.Preset == vtkFiberTestVolume::MOLECULAR_ORBITAL ||
        d.Preset == vtkFiberTestVolume::REVOLUTION || d.Preset < 0;
      if (this->Opt.Datasets.empty() ? !standard : !this->Opt.WantsDataset(d.Name))
      {
        continue;
      }
      const int size = dims > 0 ? dims : (d.Preset == vtkFiberTestVolume::REVOLUTION ? 128 : 64);
      BenchScene b(d, size, this->Opt.Image, /*opaque=*/false);
      b.Scene.Render();
      const std::vector<double> first = b.Scene.CurrentDistances();
      const double coverage = 100.0 *
        static_cast<double>(
          std::count_if(first.begin(), first.end(), [](double v) { return std::isfinite(v); })) /
        std::max<std::size_t>(first.size(), 1);
      const double crossings = b.CrossingsPerHitRay(64, 0.05);
      auto emit = [&](const char* method, const char* mode, bool guaranteed, bool interactive,
                    int threads, const Timing& t, const std::string& factors) {
        Record r;
        r.Section = "frame";
        r.Method = method;
        b.FillRecord(r);
        r.Segment = b.Scene.Mapper->GetSegmentSize();
        r.Macrocell = b.Scene.Mapper->GetMacrocellSize();
        r.Refine = true;
        r.Guaranteed = guaranteed;
        r.Interactive = interactive;
        r.Threads = threads;
        r.CoveragePercent = coverage;
        r.CrossingsPerHitRay = crossings;
        r.SetTiming(t);
        this->Emit(r);
        std::printf(
          "| %s | %dx%dx%d | %d | %.1f | %.2f | %s | %s | %.1f | %.1f | %.1f | %d | %.1f | %s |\n",
          r.Dataset.c_str(), r.Dims[0], r.Dims[1], r.Dims[2], r.Polygons, coverage, crossings,
          method, mode, r.MsMedian, r.MsMin, r.MsMax, r.Frames, t.CpuMedian, factors.c_str());
      };
      if (this->Opt.StillOnly)
      {
        // For mapper libraries older than SetBackend: the mapper's default backend, still frames.
        for (bool guaranteed : { false, true })
        {
          b.Scene.Mapper->SetGuaranteedHits(guaranteed);
          emit("fiber_mapper", guaranteed ? "guaranteed" : "fixed", guaranteed, false, -1,
            TimeFrames(b.Scene, this->Frames, 1e9), "");
        }
        continue;
      }
      const std::vector<int> backends = this->Backends();
      // Still frames of each backend, interleaved.
      for (bool guaranteed : { false, true })
      {
        b.Scene.Mapper->SetGuaranteedHits(guaranteed);
        const std::vector<Timing> t = TimeBackendsInterleaved(b.Scene, backends, this->Frames, 1e9);
        for (std::size_t k = 0; k < backends.size(); ++k)
        {
          emit(MethodOf(backends[k]), guaranteed ? "guaranteed" : "fixed", guaranteed, false, -1,
            t[k], "1");
        }
      }
      b.Scene.Mapper->SetGuaranteedHits(false);
      // The stock 2D-TF caster at its least error (StockLeastErrorSetting), its frames
      // interleaved with the CPU backend's still frames (the stock one, then the fiber one).
      const StockSetting least = StockLeastErrorSetting(d.Name);
      if (least.Band > 0.0 &&
        std::find(backends.begin(), backends.end(), vtkFiberSurfaceVolumeMapper::BACKEND_CPU) !=
          backends.end())
      {
        b.Scene.Mapper->SetBackendToCPU();
        StockVolume stock(b);
        stock.SetBand(b, least.Band);
        stock.Mapper->SetSampleDistance(least.SampleDistance * b.Voxel());
        const std::array<Timing, 2> t = this->TimeTwoInterleaved(b, [&](int fiber, int) {
          stock.Volume->SetVisibility(!fiber);
          b.Scene.Volume->SetVisibility(fiber);
        });
        stock.Volume->VisibilityOff();
        b.Scene.Volume->VisibilityOn();
        b.Scene.Renderer->RemoveVolume(stock.Volume);
        emit("stock_2dtf",
          Format("stock, band %g, sample %g voxel (interleaved)", least.Band, least.SampleDistance)
            .c_str(),
          false, false, -1, t[0], "1");
        emit("fiber_cpu", "fixed, still (interleaved with stock)", false, false, -1, t[1], "1");
      }
      // Still and interactive frames interleaved (S I S I ...), per backend: an interactive
      // frame is one at vtkRenderWindowInteractor's desired update rate while dragging (15/s).
      vtkCamera* camera = b.Scene.Renderer->GetActiveCamera();
      for (int backend : backends)
      {
        b.Scene.Mapper->SetBackend(backend);
        std::string factors;
        const std::array<Timing, 2> t = this->TimeTwoInterleaved(
          b,
          [&](int interactive, int f) {
            b.Scene.Window->SetDesiredUpdateRate(interactive ? 15.0 : 0.0001);
            camera->Azimuth(f % 4 < 2 ? 0.5 : -0.5);
          },
          [&](int interactive) {
            if (interactive)
            {
              factors += (factors.empty() ? "" : ",") +
                std::to_string(b.Scene.Mapper->GetLastSubsamplingFactor());
            }
          });
        b.Scene.Window->SetDesiredUpdateRate(0.0001);
        for (int interactive : { 0, 1 })
        {
          emit(MethodOf(backend),
            interactive ? "fixed, interactive (interleaved)" : "fixed, still (interleaved)", false,
            interactive, -1, t[interactive], interactive ? factors : "1");
        }
      }
      // The CPU backend on 1 and 2 threads, interleaved (vtkSMPTools::Initialize).
      if (std::find(backends.begin(), backends.end(), vtkFiberSurfaceVolumeMapper::BACKEND_CPU) !=
        backends.end())
      {
        b.Scene.Mapper->SetBackendToCPU();
        const std::array<Timing, 2> t = this->TimeTwoInterleaved(b, [&](int k, int f) {
          vtkSMPTools::Initialize(k + 1);
          camera->Azimuth(f % 4 < 2 ? 0.5 : -0.5);
        });
        vtkSMPTools::Initialize(0);
        for (int threads : { 1, 2 })
        {
          emit("fiber_cpu",
            threads == 1 ? "fixed, 1 thread (interleaved)" : "fixed, 2 threads (interleaved)",
            false, false, threads, t[threads - 1], "1");
        }
      }
    }
    std::printf("\n");
  }

  // Edit latency and frame time against volume size (Molecular Orbital, fixed image).
  void EditRows(const std::vector<int>& sizes)
  {
    std::printf("## Molecular Orbital, segment 0.25, %dx%d: polygon-edit latency, frame time and "
                "memory against volume size\n\n",
      this->Opt.Image, this->Opt.Image);
    std::printf("Edit: one vertex moves (vtkFiberPolygonSet::SetVertex), then one frame renders. "
                "\"edit CPU ms\" is the "
                "work the edit triggers (SDF rebuild + upload, or + the CPU caster's live flags: "
                "vtkFiberSurfaceVolumeMapper::GetLastDistanceFieldMilliseconds), the quantity of "
                "Wu et al.'s Table 1; "
                "\"edit to frame end\" is the wall time from the change to the end of the next "
                "frame; \"macrocell "
                "rebuilds\" counts macrocell grid builds during the edits (0: no per-voxel work). "
                "\"memory\" is the "
                "resident memory the first frame added (the packed float pair, 8 bytes per voxel, "
                "on both backends; "
                "llvmpipe's copy of the 3D texture on the GPU backend; the macrocells; the CPU "
                "caster's live flags and "
                "frame buffers).\n\n");
    std::printf("| method | volume | voxels | ms median | ms min | ms max | first load: macrocell "
                "build ms | edit CPU ms (median) | "
                "edit to frame end ms (median) | macrocell rebuilds | first frame added MiB |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    Dataset orbital{ "Molecular Orbital", vtkFiberTestVolume::MOLECULAR_ORBITAL };
    for (int dims : sizes)
    {
      for (int backend : this->Backends())
      {
        BenchScene b(orbital, dims, this->Opt.Image);
        b.Scene.Source->Update();
        Record r;
        r.Section = "edit";
        r.Method = MethodOf(backend);
        b.FillRecord(r);
        vtkFiberSurfaceVolumeMapper* mapper = b.Scene.Mapper;
        mapper->SetBackend(backend);
        r.Segment = mapper->GetSegmentSize();
        r.Macrocell = mapper->GetMacrocellSize();
        r.Refine = true;
        r.Guaranteed = false;
        const double before = ResidentMiB();
        b.Scene.Render();
        r.MemoryMiB = ResidentMiB() - before;
        const Timing t = TimeFrames(b.Scene, this->Frames, this->SlowMs);
        r.SetTiming(t);
        r.MacrocellBuildMs = mapper->GetLastMacrocellMilliseconds();
        const int macrocellBuilds = mapper->GetMacrocellBuildCount();
        const int edits = t.Frames >= 3 ? 3 : 1;
        std::vector<double> cpu, frame;
        for (int e = 0; e < edits; ++e)
        {
          double v[2];
          b.Scene.Polygons->GetVertex(0, 0, v);
          const auto start = Clock::now();
          b.Scene.Polygons->SetVertex(0, 0, v[0] + (e % 2 ? -0.01 : 0.01), v[1]);
          b.Scene.Render();
          frame.push_back(MillisecondsSince(start));
          cpu.push_back(mapper->GetLastDistanceFieldMilliseconds());
        }
        r.EditMs = Median(cpu);
        r.EditFrameMs = Median(frame);
        r.EditMacrocellBuilds = mapper->GetMacrocellBuildCount() - macrocellBuilds;
        this->Emit(r);
        std::printf("| %s | %d^3 | %.1fM | %.1f | %.1f | %.1f | %.1f | %.2f | %.1f | %d | %.0f |\n",
          r.Method.c_str(), dims, dims * static_cast<double>(dims) * dims / 1e6, r.MsMedian,
          r.MsMin, r.MsMax, r.MacrocellBuildMs, r.EditMs, r.EditFrameMs, r.EditMacrocellBuilds,
          r.MemoryMiB);
      }
    }
    std::printf("\n");
  }

  // Frame time of the CPU backend against volume size and image size (Molecular Orbital).
  void ScalingRows(const std::vector<int>& sizes, const std::vector<int>& images)
  {
    std::printf("## CPU backend: frame time against volume size and image size (Molecular Orbital, "
                "3 polygons, segment "
                "0.25, median of %d frames)\n\n| volume |",
      this->Frames);
    for (int image : images)
    {
      std::printf(" %dx%d ms |", image, image);
    }
    std::printf("\n|---|");
    for (std::size_t k = 0; k < images.size(); ++k)
    {
      std::printf("---|");
    }
    std::printf("\n");
    Dataset orbital{ "Molecular Orbital", vtkFiberTestVolume::MOLECULAR_ORBITAL };
    for (int dims : sizes)
    {
      BenchScene b(orbital, dims, images.front());
      b.Scene.Mapper->SetBackendToCPU();
      std::printf("| %d^3 |", dims);
      for (int image : images)
      {
        b.Scene.Window->SetSize(image, image);
        Record r;
        r.Section = "scaling";
        r.Method = "fiber_cpu";
        b.FillRecord(r);
        r.Segment = b.Scene.Mapper->GetSegmentSize();
        r.Macrocell = b.Scene.Mapper->GetMacrocellSize();
        r.Refine = true;
        r.Guaranteed = false;
        r.SetTiming(TimeFrames(b.Scene, this->Frames, this->SlowMs));
        this->Emit(r);
        std::printf(" %.1f |", r.MsMedian);
      }
      std::printf("\n");
    }
    std::printf("\n");
  }

  // The goals of issue #6, reported (not asserted).
  void PrintGoals()
  {
    std::printf("## Goals (reported, not asserted)\n\n");
    std::printf("Equal error: per data set, the fastest setting of each method with missed_px_frac "
                "+ false_px_frac <= 0.5 %%. "
                "\"lenient\" counts the stock mapper's wrong-surface pixels (hit more than 1 voxel "
                "from the reference, "
                "i.e. the band's early hit) as hits with a large depth error instead of misses. "
                "The last column is the "
                "stock mapper's smallest missed + false fraction over all its settings.\n\n");
    std::printf(
      "| data | fiber mapper: fastest ms | its setting | stock 2D TF: fastest ms | its setting | "
      "speed-up (goal >= 4) "
      "| stock, lenient: fastest ms | its setting | stock: least missed + false (ms) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::vector<std::string> datasets;
    for (const Record& r : this->Records)
    {
      if (r.Section == "stock" &&
        std::find(datasets.begin(), datasets.end(), r.Dataset) == datasets.end())
      {
        datasets.push_back(r.Dataset);
      }
    }
    auto setting = [](const Record* r) -> std::string {
      if (!r)
      {
        return "none reaches 0.5 %";
      }
      if (r->Section == "stock")
      {
        return Format("band %g, sample %g vox", r->Band, r->SampleDistance);
      }
      return std::string(r->Guaranteed ? "guaranteed" : "fixed") +
        Format(", segment %g, macrocell %g", r->Segment, r->Macrocell) +
        (r->Refine ? "" : ", no refinement");
    };
    auto ms = [](const Record* r) { return r ? Format("%.1f", r->MsMedian) : std::string("-"); };
    for (const std::string& name : datasets)
    {
      // 0: fiber mapper (trilinear), 1: stock, 2: stock lenient
      const Record* best[3] = { nullptr, nullptr, nullptr };
      const Record* leastError = nullptr;
      auto error = [](const Record& r, bool lenient) {
        return r.Errors.MissedFraction - (lenient ? r.Errors.WrongSurfaceFraction : 0.0) +
          r.Errors.FalseFraction;
      };
      for (const Record& r : this->Records)
      {
        if (r.Dataset != name ||
          !(r.Section == "stock" || (r.Section == "fiber" && r.Interp == "linear")))
        {
          continue;
        }
        const bool stock = r.Section == "stock";
        if (stock && (!leastError || error(r, false) < error(*leastError, false)))
        {
          leastError = &r;
        }
        for (int m : { 0, 1, 2 })
        {
          if ((m == 0) == stock || error(r, m == 2) > 0.005)
          {
            continue;
          }
          if (!best[m] || r.MsMedian < best[m]->MsMedian)
          {
            best[m] = &r;
          }
        }
      }
      std::string ratio = "-";
      if (best[0] && best[1])
      {
        ratio = Format("%.2f", best[1]->MsMedian / best[0]->MsMedian);
      }
      else if (best[0])
      {
        ratio = "stock never reaches it";
      }
      const std::string least = leastError
        ? Format("%.2f %% (%.1f ms)", 100.0 * error(*leastError, false), leastError->MsMedian)
        : "-";
      std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
        ms(best[0]).c_str(), setting(best[0]).c_str(), ms(best[1]).c_str(),
        setting(best[1]).c_str(), ratio.c_str(), ms(best[2]).c_str(), setting(best[2]).c_str(),
        least.c_str());
    }
    // Issues 11 and 14: at the least error the stock caster reaches on a data set, how much
    // faster is each fiber method's fastest setting that reaches it too?
    std::printf("\nAt the stock mapper's least error: per data set, the stock mapper's setting "
                "with the least missed + "
                "false (wrong-surface pixels count as missed), and the fastest setting of each "
                "fiber method (trilinear) "
                "with no more error. Goal: speed-up >= 4.\n\n");
    std::printf("| data | stock: least missed + false | stock ms | method | fastest ms at that "
                "error | its setting | "
                "speed-up |\n|---|---|---|---|---|---|---|\n");
    for (const std::string& name : datasets)
    {
      auto error = [](const Record& r) { return r.Errors.MissedFraction + r.Errors.FalseFraction; };
      const Record* stock = nullptr;
      std::vector<std::string> methods;
      for (const Record& r : this->Records)
      {
        if (r.Dataset != name)
        {
          continue;
        }
        if (r.Section == "stock" && (!stock || error(r) < error(*stock)))
        {
          stock = &r;
        }
        if (r.Section == "fiber" &&
          std::find(methods.begin(), methods.end(), r.Method) == methods.end())
        {
          methods.push_back(r.Method);
        }
      }
      for (const std::string& method : methods)
      {
        const Record* best = nullptr;
        for (const Record& r : this->Records)
        {
          if (stock && r.Dataset == name && r.Section == "fiber" && r.Method == method &&
            r.Interp == "linear" && error(r) <= error(*stock) &&
            (!best || r.MsMedian < best->MsMedian))
          {
            best = &r;
          }
        }
        std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
          stock ? Format("%.2f %%", 100.0 * error(*stock)).c_str() : "-", ms(stock).c_str(),
          method.c_str(), ms(best).c_str(), best ? setting(best).c_str() : "none reaches it",
          best && stock ? Format("%.1f", stock->MsMedian / best->MsMedian).c_str() : "-");
      }
    }
    std::printf("\n| edit goal | volume | edit CPU ms | <= 5 ms |\n|---|---|---|---|\n");
    std::map<std::string, const Record*> previous; // per method
    std::vector<std::string> scaling;
    for (const Record& r : this->Records)
    {
      if (r.Section != "edit")
      {
        continue;
      }
      std::printf("| edit (%s) | %d^3 | %.2f | %s |\n", r.Method.c_str(), r.Dims[0], r.EditMs,
        r.EditMs <= 5.0 ? "met" : "missed");
      if (const Record* p = previous[r.Method])
      {
        const double ratio = r.MsMedian / p->MsMedian;
        scaling.push_back(Format("| %g^3 -> %g^3 | ", p->Dims[0], r.Dims[0]) + r.Method +
          Format(" | %.2f | ", ratio) + (ratio <= 1.5 ? "met |" : "missed |"));
      }
      previous[r.Method] = &r;
    }
    std::printf(
      "\n| scaling goal | method | frame time ratio at 8x voxels | <= 1.5x |\n|---|---|---|---|\n");
    for (const std::string& row : scaling)
    {
      std::printf("%s\n", row.c_str());
    }
    std::printf("\n");
  }
};
}

int main(int argc, char* argv[])
{
  Suite suite;
  Options& opt = suite.Opt;
  CLI::App app(
    "Frame time against error for the fiber mapper (GLSL and CPU backends) and VTK's stock "
    "2D-transfer-function ray caster, edit latency, memory and scaling. Markdown tables on "
    "stdout; --json adds one JSON object per measurement. Needs a display (xvfb-run).",
    "FiberRenderBenchmark");
  namespace cli = fibersurfaces::cli;
  cli::Configure(app);
  std::string backend = "both";
  app.add_flag("--quick", opt.Quick, "small sizes, one frame per measurement (what ctest runs)");
  app.add_option("--json", opt.JsonPath, "write one JSON record per measurement")
    ->type_name("FILE");
  app.add_option("--image", opt.Image, "image width and height in pixels (quick: 64 unless given)")
    ->type_name("N")
    ->check(cli::WholeNumbers(16, 8192));
  app.add_option("--section", opt.Sections, "measure only this section (default all but frame)")
    ->type_name("NAME")
    ->allow_extra_args(false)
    ->check(cli::OneOf({ "fiber", "stock", "edit", "scaling", "frame" }));
  app
    .add_option("--dataset", opt.Datasets,
      "only this data set (e.g. \"Molecular Orbital\", \"Isabel speed t30/t31\")")
    ->type_name("NAME")
    ->allow_extra_args(false);
  app.add_option("--segments", opt.Segments, "the fiber section's segment sizes in voxels")
    ->type_name("S1,S2,...")
    ->delimiter(',')
    ->allow_extra_args(false)
    ->check(cli::Numbers(1e-3, 64.0));
  app.add_option("--frames", opt.Frames, "timed frames per measurement (quick: 1 unless given)")
    ->type_name("N")
    ->check(cli::WholeNumbers(1, 1000));
  app
    .add_option("--dims", opt.FrameDims, "the frame section's preset size (0: 64, Revolution 128)")
    ->type_name("N")
    ->check(cli::WholeNumbers(0, 2048));
  app
    .add_option("--reference-step", opt.ReferenceStep,
      "fixed step of the reference tracer that the fiber and stock sections' errors are "
      "measured against (quick: 0.05 unless given)")
    ->type_name("VOXELS")
    ->check(cli::Numbers(1e-5, 1.0));
  app
    .add_option("--minimum-step", opt.MinimumSteps,
      "the fiber section's guaranteed-mode minimum step in voxels "
      "(vtkFiberSurfaceVolumeMapper::SetMinimumStep; default: the mapper's); with "
      "--guaranteed-only each one is measured, else the first")
    ->type_name("M1,M2,...")
    ->delimiter(',')
    ->allow_extra_args(false)
    ->check(cli::Numbers(1e-6, 1.0));
  app.add_flag("--guaranteed-only", opt.GuaranteedOnly,
    "fiber section: only guaranteed mode at the default macrocell size (with a fine "
    "--reference-step)");
  app.add_option("--backend", backend, "the fiber mapper's backends to measure")
    ->type_name("NAME")
    ->check(cli::OneOf({ "gpu", "cpu", "both" }));
  app.add_flag("--still-only", opt.StillOnly,
    "frame section: still frames with the mapper's default backend only (for mapper libraries "
    "older than SetBackend, see compare_frame_times.sh)");
  int exitCode = 0;
  if (!cli::ParseOrReport(app, argc, argv, &exitCode))
  {
    return exitCode;
  }
  opt.BackendNames = backend == "both" ? std::vector<std::string>{ "gpu", "cpu" }
                                       : std::vector<std::string>{ backend };
  const bool imageGiven = app.count("--image");
  if (opt.Quick && !imageGiven)
  {
    opt.Image = 64;
  }
  if (opt.Quick && !app.count("--reference-step"))
  {
    opt.ReferenceStep = 0.05;
  }
  // Debian's VTK defaults to the Sequential backend; use threads unless told otherwise.
  fibersurfaces::SetProcessSMPBackend(); // threads unless VTK_SMP_BACKEND_IN_USE says otherwise
  suite.Json.Open(opt.JsonPath);
  suite.Frames = opt.Quick && !app.count("--frames") ? 1 : opt.Frames;
  suite.SlowMs = opt.Quick ? 1000.0 : 4000.0;
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // rows appear as they are measured
  std::printf("# FiberRenderBenchmark%s: %dx%d images, median/min/max of %d frames (1 when a frame "
              "takes > %g s), "
              "SMP %s x %d\n\n",
    opt.Quick ? " (quick)" : "", opt.Image, opt.Image, suite.Frames, suite.SlowMs / 1000.0,
    vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("load average at start (/proc/loadavg): %s\n\n", fiberbench::LoadAverage().c_str());

  // The data sets.
  const char* shared = std::getenv("FIBERSURFACES_SHARED_DATA");
  const std::string sharedDir = shared && *shared ? shared : FIBERSURFACES_SHARED_DATA_DIR;
  const std::string presetDir = FIBERSURFACES_DATA_DIR;
  std::vector<Dataset> datasets;
  for (int p = vtkFiberTestVolume::PRISM; p <= vtkFiberTestVolume::TURBULENCE; ++p)
  {
    vtkNew<vtkFiberTestVolume> source;
    source->SetPreset(p);
    datasets.push_back(Dataset{ source->GetPresetName(), p });
  }
  {
    Dataset isabel{ "Isabel speed t30/t31" };
    if (LoadPair(isabel, sharedDir, "isabel_30.vti", "isabel_31.vti", "velocityMag", "_t30", "_t31",
          presetDir + "/IsabelSpeedChange.fsp"))
    {
      datasets.push_back(isabel);
    }
    Dataset fingers{ "Viscous fingers t40/t60" };
    if (LoadPair(fingers, sharedDir, "viscous_fingers_t40.vti", "viscous_fingers_t60.vti",
          "ImageFile", "_t40", "_t60", presetDir + "/ViscousFingersChange.fsp"))
    {
      datasets.push_back(fingers);
    }
  }
  auto isHard = [](const Dataset& d) {
    return d.Preset == vtkFiberTestVolume::MARSCHNER_LOBB ||
      d.Preset == vtkFiberTestVolume::MOLECULAR_ORBITAL;
  };
  const int presetDims = opt.Quick ? 24 : 64;
  const double step = opt.ReferenceStep;

  // 1. This mapper.
  if (opt.Wants("fiber"))
  {
    std::printf("## Fiber surface mapper: speed against error (reference: CPU tracer, step %g "
                "voxel; test presets %d^3)\n\n",
      step, presetDims);
    PrintErrorHeader("method | mode | filter | segment (voxel) | refinement | macrocell",
      "---|---|---|---|---|---|");
    for (const Dataset& d : datasets)
    {
      if (!opt.WantsDataset(d.Name))
      {
        continue;
      }
      if (opt.Quick && !isHard(d) && d.Preset >= 0 && opt.Datasets.empty())
      {
        continue; // quick: two presets and the real data
      }
      BenchScene b(d, presetDims, opt.Image);
      std::vector<double> segments;
      if (opt.Quick)
      {
        segments = { 0.4, 0.1 };
      }
      else if (isHard(d))
      {
        segments = { 0.8, 0.4, 0.2, 0.1, 0.05, 0.025, 0.012, 0.006, 0.003 };
      }
      else
      {
        segments = { 0.8, 0.4, 0.1, 0.025, 0.012 };
      }
      if (!opt.Segments.empty())
      {
        segments = opt.Segments;
      }
      const bool macrocells = !opt.Quick
        ? (isHard(d) || d.Preset == vtkFiberTestVolume::TURBULENCE || d.Preset < 0)
        : d.Preset == vtkFiberTestVolume::MOLECULAR_ORBITAL;
      const bool bspline =
        opt.Quick ? d.Preset == vtkFiberTestVolume::MOLECULAR_ORBITAL : d.Preset >= 0;
      suite.FiberRows(b, segments, macrocells, bspline, step);
    }
    std::printf("\n");
  }

  // 2. The stock ray caster with a 2D transfer function.
  if (opt.Wants("stock"))
  {
    std::printf("## Stock vtkOpenGLGPUVolumeRayCastMapper, 2D transfer function: band of width w "
                "(normalised range units) "
                "opaque around each polygon boundary; hit = accumulated opacity >= 0.5 (reference "
                "as above)\n\n");
    PrintErrorHeader("band w | sample distance (voxel)", "---|---|");
    for (const Dataset& d : datasets)
    {
      if (!opt.WantsDataset(d.Name))
      {
        continue;
      }
      if (opt.Quick ? !(d.Preset == vtkFiberTestVolume::MOLECULAR_ORBITAL || d.Preset < 0)
                    : !(isHard(d) || d.Preset == vtkFiberTestVolume::REVOLUTION || d.Preset < 0))
      {
        continue;
      }
      BenchScene b(d, presetDims, opt.Image);
      const std::vector<double> bands = opt.Quick
        ? std::vector<double>{ 0.01 }
        : std::vector<double>{ 0.04, 0.02, 0.01, 0.005, 0.0025 };
      const std::vector<double> samples = opt.Quick
        ? std::vector<double>{ 0.5, 0.1 }
        : std::vector<double>{ 1.0, 0.5, 0.25, 0.1, 0.05 };
      suite.StockRows(b, bands, samples, step);
    }
    std::printf("\n");
  }

  // 0. Frame time of the default settings (fixed segments and guaranteed hits), with the
  // presets' own polygons and colours: the before/after measure of shader changes
  // (Testing/Benchmarks/compare_frame_times.sh runs it against two builds of the mapper).
  if (opt.Wants("frame"))
  {
    suite.FrameRows(datasets, opt.FrameDims);
  }

  // 3./4. Edit latency and scaling.
  if (opt.Wants("edit"))
  {
    suite.EditRows(opt.Quick ? std::vector<int>{ 16, 32 } : std::vector<int>{ 64, 128, 256, 512 });
  }
  if (opt.Wants("scaling") &&
    std::find(opt.BackendNames.begin(), opt.BackendNames.end(), "cpu") != opt.BackendNames.end())
  {
    suite.ScalingRows(
      opt.Quick ? std::vector<int>{ 16, 32 } : std::vector<int>{ 64, 128, 256, 512 },
      opt.Quick ? std::vector<int>{ 32, 64 } : std::vector<int>{ 192, 400, 800 });
  }
  suite.PrintGoals();
  std::printf("OpenGL renderer: %s\n\n", GLRenderer.c_str());
  std::printf("FiberRenderBenchmark: done\n");
  return 0;
}
