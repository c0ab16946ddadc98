// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberFiltersBenchmark: wall-clock tables for the two CPU builders the renderer waits on.
 *
 *  a. vtkFiberSignedDistanceField::Update() after a one-vertex polygon edit (what a drag in the
 *     range-space editor costs), for 1..4 polygons x 4..64 vertices at 64^2, 256^2, 1024^2.
 *  b. fibersurfaces::ComputeMacrocellRanges on an interleaved float pair, 64^3..512^3,
 *     macrocell edge n = 1, 2, 4, 8, with the input read rate (8 bytes per point).
 *
 * Prints markdown tables (median / min / max of N repetitions, std::chrono::steady_clock).
 * This is a measuring program, not a test: nothing here asserts on time. The targets are
 * printed next to their rows for the reader.
 *
 * Usage: FiberFiltersBenchmark [--quick] [--table sdf|macrocell] [--backend NAME] [--threads N]
 * (--help describes them).
 */
#include "FiberThreads.h"
#include "FiberBenchmarkHarness.h"
#include "FiberCLI.h"
#include "FiberMacrocellGrid.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace
{
using fiberbench::Clock;
using fiberbench::MillisecondsSince;
using fiberbench::Stats;
using fiberbench::Summarise;

constexpr double Pi = 3.14159265358979323846;

/// Deterministic and portable (std:: distributions are not): SplitMix64 -> [0, 1).
struct Random
{
  std::uint64_t State;
  explicit Random(std::uint64_t seed)
    : State(seed)
  {}
  double Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Next(); }
};

// ------------------------------------------------------------------------------------------
// a. Signed distance field rebuild
// ------------------------------------------------------------------------------------------

// Data ranges of the two fields; polygons are generated in normalised space and mapped to data
// units so that the builder's FiberRangeMap is exercised too.
const double SdfRange1[2] = { -2.0, 3.0 };
const double SdfRange2[2] = { 10.0, 50.0 };

/**
 * A concave star around a centre: vertices at evenly spaced angles (with jitter), radii
 * alternating between an outer and an inner value (with jitter). Simple, closed, inside
 * [0.05, 0.95]^2 of the normalised range. Returned in data units.
 */
std::vector<double> MakeStarPolygon(Random& rng, int vertices, double cx, double cy, double radius)
{
  std::vector<double> xy;
  xy.reserve(2 * vertices);
  const double phase = rng.Uniform(0.0, 2.0 * Pi);
  for (int k = 0; k < vertices; ++k)
  {
    const double angle = phase + 2.0 * Pi * (k + rng.Uniform(-0.3, 0.3)) / vertices;
    const double r = radius * ((k % 2 == 0) ? rng.Uniform(0.85, 1.0) : rng.Uniform(0.35, 0.6));
    const double u1 = cx + r * std::cos(angle);
    const double u2 = cy + r * std::sin(angle);
    xy.push_back(SdfRange1[0] + u1 * (SdfRange1[1] - SdfRange1[0]));
    xy.push_back(SdfRange2[0] + u2 * (SdfRange2[1] - SdfRange2[0]));
  }
  return xy;
}

struct SdfRow
{
  int Polygons, Vertices, Resolution;
  Stats Time;
  double ReportedMs; // median of LastBuildMilliseconds, as a cross-check
};

bool BenchmarkSdf(int polygons, int vertices, int resolution, int repetitions, SdfRow* row)
{
  Random rng(0x5DF0000ull + 1000ull * polygons + vertices);
  vtkNew<vtkFiberPolygonSet> set;
  // Four overlapping quadrant centres so that planes are not trivially far from everything.
  const double centres[4][2] = { { 0.32, 0.32 }, { 0.68, 0.34 }, { 0.35, 0.66 }, { 0.66, 0.67 } };
  for (int p = 0; p < polygons; ++p)
  {
    const std::vector<double> xy =
      MakeStarPolygon(rng, vertices, centres[p][0], centres[p][1], rng.Uniform(0.22, 0.28));
    set->AddPolygon(xy.data(), vertices, true);
  }

  vtkNew<vtkFiberSignedDistanceField> sdf;
  sdf->SetPolygons(set);
  sdf->SetRange1(SdfRange1[0], SdfRange1[1]);
  sdf->SetRange2(SdfRange2[0], SdfRange2[1]);
  sdf->SetResolution(resolution);
  // Warm-up: allocates the planes and starts the SMP thread pool.
  if (sdf->Update() != polygons)
  {
    std::fprintf(stderr, "SDF: expected %d valid polygons\n", polygons);
    return false;
  }

  // The edit: vertex 0 of the last polygon moves back and forth by 1e-3 of the range, so the
  // polygon set's MTime changes and every Update() really rebuilds every plane.
  double v0[2];
  set->GetVertex(polygons - 1, 0, v0);
  const double step = 1e-3 * (SdfRange1[1] - SdfRange1[0]);

  std::vector<double> ms, reported;
  for (int rep = 0; rep < repetitions; ++rep)
  {
    set->SetVertex(polygons - 1, 0, v0[0] + ((rep % 2 == 0) ? step : 0.0), v0[1]);
    const Clock::time_point start = Clock::now();
    const int valid = sdf->Update();
    ms.push_back(MillisecondsSince(start));
    reported.push_back(sdf->GetLastBuildMilliseconds());
    if (valid != polygons || sdf->GetLastBuildMilliseconds() <= 0.0)
    {
      std::fprintf(stderr, "SDF: Update() did not rebuild (valid %d, last build %g ms)\n", valid,
        sdf->GetLastBuildMilliseconds());
      return false;
    }
  }
  // Sanity: the texel at the first polygon's centre lies inside it (negative distance).
  const double inside = sdf->Sample(0, centres[0][0], centres[0][1]);
  if (!(inside < 0.0))
  {
    std::fprintf(stderr, "SDF: centre of polygon 0 is not inside (%g)\n", inside);
    return false;
  }
  row->Polygons = polygons;
  row->Vertices = vertices;
  row->Resolution = resolution;
  row->Time = Summarise(ms);
  row->ReportedMs = Summarise(reported).Median;
  return true;
}

bool RunSdfTable(bool quick)
{
  const std::vector<int> polygonCounts =
    quick ? std::vector<int>{ 1, 4 } : std::vector<int>{ 1, 2, 3, 4 };
  const std::vector<int> vertexCounts =
    quick ? std::vector<int>{ 8, 64 } : std::vector<int>{ 4, 8, 16, 32, 64 };
  const std::vector<int> resolutions =
    quick ? std::vector<int>{ 64, 256 } : std::vector<int>{ 64, 256, 1024 };

  std::printf("### SDF rebuild: vtkFiberSignedDistanceField::Update() after SetVertex\n\n");
  std::printf("Concave star polygons (deterministic seed), one plane per polygon. Target: 4 "
              "polygons x 8 vertices at 256^2 <= 2 ms.\n\n");
  std::printf("| polygons | vertices | resolution | reps | median ms | min ms | max ms | "
              "LastBuildMilliseconds (median) | note |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::fflush(stdout);
  for (int resolution : resolutions)
  {
    const int repetitions = quick ? 5 : (resolution <= 64 ? 201 : (resolution <= 256 ? 51 : 11));
    for (int polygons : polygonCounts)
    {
      for (int vertices : vertexCounts)
      {
        SdfRow row;
        if (!BenchmarkSdf(polygons, vertices, resolution, repetitions, &row))
        {
          return false;
        }
        std::string note;
        if (polygons == 4 && vertices == 8 && resolution == 256)
        {
          note = row.Time.Median <= 2.0 ? "**target <= 2 ms: met**" : "**target <= 2 ms: MISSED**";
        }
        std::printf("| %d | %d | %d^2 | %d | %.3f | %.3f | %.3f | %.3f | %s |\n", row.Polygons,
          row.Vertices, row.Resolution, row.Time.Count, row.Time.Median, row.Time.Min, row.Time.Max,
          row.ReportedMs, note.c_str());
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n");
  return true;
}

// ------------------------------------------------------------------------------------------
// b. Macrocell min/max grid
// ------------------------------------------------------------------------------------------

/// Smooth, non-constant, separable pair so that filling 512^3 stays cheap:
/// f1 = sin(x) + cos(y) + z-ramp, f2 = cos(x) * sin(y) + sin(z), over a few periods.
void FillPair(std::vector<float>& pair, int dim)
{
  std::vector<float> sx(dim), cx(dim), sy(dim), cy(dim), rz(dim), sz(dim);
  for (int i = 0; i < dim; ++i)
  {
    const double t = static_cast<double>(i) / std::max(1, dim - 1);
    sx[i] = static_cast<float>(std::sin(5.0 * t));
    cx[i] = static_cast<float>(std::cos(7.0 * t));
    sy[i] = static_cast<float>(std::sin(6.0 * t + 0.3));
    cy[i] = static_cast<float>(std::cos(4.0 * t));
    rz[i] = static_cast<float>(2.0 * t - 1.0);
    sz[i] = static_cast<float>(std::sin(3.0 * t + 1.0));
  }
  const std::size_t points = static_cast<std::size_t>(dim) * dim * dim;
  pair.resize(2 * points);
  float* data = pair.data();
  vtkSMPTools::For(0, dim, [&](vtkIdType zBegin, vtkIdType zEnd) {
    for (vtkIdType z = zBegin; z < zEnd; ++z)
    {
      for (int y = 0; y < dim; ++y)
      {
        float* row = data + 2 * ((static_cast<std::size_t>(z) * dim + y) * dim);
        for (int x = 0; x < dim; ++x)
        {
          row[2 * x] = sx[x] + cy[y] + rz[z];
          row[2 * x + 1] = cx[x] * sy[y] + sz[z];
        }
      }
    }
  });
}

/// Cheap consistency check of the output (not a correctness test: the unit tests do that):
/// every box non-empty and ordered, and the global box equals the data's global range.
bool CheckMacrocells(const std::vector<float>& pair, const std::vector<float>& out)
{
  float lo[2] = { std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity() };
  float hi[2] = { -lo[0], -lo[1] };
  for (std::size_t i = 0; i < pair.size(); i += 2)
  {
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], pair[i + c]);
      hi[c] = std::max(hi[c], pair[i + c]);
    }
  }
  float boxLo[2] = { lo[0] + 1.0f, lo[1] + 1.0f }, boxHi[2] = { hi[0] - 1.0f, hi[1] - 1.0f };
  for (std::size_t m = 0; m < out.size(); m += 4)
  {
    if (!(out[m] <= out[m + 1]) || !(out[m + 2] <= out[m + 3]))
    {
      return false;
    }
    boxLo[0] = std::min(boxLo[0], out[m]);
    boxHi[0] = std::max(boxHi[0], out[m + 1]);
    boxLo[1] = std::min(boxLo[1], out[m + 2]);
    boxHi[1] = std::max(boxHi[1], out[m + 3]);
  }
  return boxLo[0] == lo[0] && boxHi[0] == hi[0] && boxLo[1] == lo[1] && boxHi[1] == hi[1];
}

bool RunMacrocellTable(bool quick)
{
  const std::vector<int> dims =
    quick ? std::vector<int>{ 64, 128 } : std::vector<int>{ 64, 128, 256, 512 };
  const std::vector<int> cellSizes =
    quick ? std::vector<int>{ 2, 8 } : std::vector<int>{ 1, 2, 4, 8 };

  std::printf("### Macrocell grid: fibersurfaces::ComputeMacrocellRanges (float pair)\n\n");
  std::printf("Input read rate = 8 bytes per point (interleaved float pair) / median time. Target: "
              "256^3, n = 2 <= 60 ms (Wu et al. VIS 2016: 0.3 s on 6 threads).\n\n");
  std::printf("| volume | n | macrocells | input MB | reps | median ms | min ms | max ms | GB/s "
              "(median) | note |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::fflush(stdout);
  std::vector<float> pair;
  std::vector<float> out;
  for (int dim : dims)
  {
    FillPair(pair, dim);
    const int pointDims[3] = { dim, dim, dim };
    const double bytes = 8.0 * dim * dim * static_cast<double>(dim);
    const int repetitions =
      quick ? 3 : (dim <= 64 ? 51 : (dim <= 128 ? 21 : (dim <= 256 ? 11 : 5)));
    for (int n : cellSizes)
    {
      const fibersurfaces::MacrocellLayout layout =
        fibersurfaces::MacrocellLayout::Make(pointDims, n);
      out.assign(4 * layout.NumberOfMacrocells(), 0.0f);
      fibersurfaces::ComputeMacrocellRanges(pair.data(), layout, out.data()); // warm-up
      if (!CheckMacrocells(pair, out))
      {
        std::fprintf(stderr, "Macrocells: inconsistent output at %d^3, n = %d\n", dim, n);
        return false;
      }
      std::vector<double> ms;
      for (int rep = 0; rep < repetitions; ++rep)
      {
        const Clock::time_point start = Clock::now();
        fibersurfaces::ComputeMacrocellRanges(pair.data(), layout, out.data());
        ms.push_back(MillisecondsSince(start));
      }
      const Stats s = Summarise(ms);
      std::string note;
      if (dim == 256 && n == 2)
      {
        note = s.Median <= 60.0 ? "**target <= 60 ms: met**" : "**target <= 60 ms: MISSED**";
      }
      std::printf("| %d^3 | %d | %d x %d x %d | %.0f | %d | %.3f | %.3f | %.3f | %.2f | %s |\n",
        dim, n, layout.Cells[0], layout.Cells[1], layout.Cells[2], bytes / 1e6, s.Count, s.Median,
        s.Min, s.Max, bytes / (s.Median * 1e-3) / 1e9, note.c_str());
      std::fflush(stdout);
    }
  }
  std::printf("\n");
  return true;
}
}

int main(int argc, char* argv[])
{
  bool quick = false;
  std::string table;
  std::string backend;
  int threads = 0;
  CLI::App app(
    "Wall-clock tables of the two CPU builders the renderer waits on: the signed distance "
    "field after a one-vertex polygon edit, and the macrocell ranges. Markdown on stdout; "
    "nothing is asserted on time.",
    "FiberFiltersBenchmark");
  fibersurfaces::cli::Configure(app);
  app.add_flag("--quick", quick, "small sizes and few repetitions (the ctest smoke test)");
  app.add_option("--table", table, "print only one of the two tables")
    ->type_name("NAME")
    ->check(fibersurfaces::cli::OneOf({ "sdf", "macrocell" }));
  app
    .add_option("--backend", backend,
      "vtkSMPTools backend (Sequential, STDThread, ...); default: VTK_SMP_BACKEND_IN_USE when "
      "set, else STDThread (the library's compiled-in default may be Sequential, which would "
      "measure one thread)")
    ->type_name("NAME");
  app.add_option("--threads", threads, "vtkSMPTools::Initialize(N); 0: all cores")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(0, 4096));
  int exitCode = 0;
  if (!fibersurfaces::cli::ParseOrReport(app, argc, argv, &exitCode))
  {
    return exitCode;
  }
  if (!fibersurfaces::SetProcessSMPBackend(backend))
  {
    std::fprintf(stderr, "vtkSMPTools backend '%s' is not available\n", backend.c_str());
    return 2;
  }
  vtkSMPTools::Initialize(threads);

  std::printf("## FiberSurfaces Filters benchmark%s\n\n", quick ? " (--quick)" : "");
  std::printf("- VTK %s, vtkSMPTools backend: %s, threads: %d\n", vtkVersion::GetVTKVersion(),
    vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads());
  // Other processes skew the numbers: say how busy the machine was (Linux only).
  const std::string load = fiberbench::LoadAverage();
  if (!load.empty())
  {
    std::printf("- load average at start (/proc/loadavg): %s\n", load.c_str());
  }
  std::printf("- times: std::chrono::steady_clock wall time per call, median / min / max over "
              "`reps` repetitions after one warm-up call\n\n");
  std::fflush(stdout);

  if ((table != "macrocell" && !RunSdfTable(quick)) ||
    (table != "sdf" && !RunMacrocellTable(quick)))
  {
    std::fprintf(stderr, "FiberFiltersBenchmark: FAILED\n");
    return 1;
  }
  std::printf("FiberFiltersBenchmark: done\n");
  return 0;
}
