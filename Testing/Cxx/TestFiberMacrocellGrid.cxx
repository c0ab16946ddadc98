// SPDX-License-Identifier: BSD-3-Clause
#include "FiberMacrocellGrid.h"
#include "FiberTestHelpers.h"
#include "vtkFiberMacrocellGrid.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace fs = fibersurfaces;

namespace
{
std::vector<float> RandomPair(const int dims[3], unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  std::vector<float> pair(2 * static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (float& v : pair)
  {
    v = value(rng);
  }
  return pair;
}

/// Brute force: every point that a trilinear sample inside the macrocell can read.
void BruteForce(const std::vector<float>& pair, const int dims[3], int n, const int m[3],
  float out[4], int halo = 0)
{
  const float inf = std::numeric_limits<float>::infinity();
  out[0] = out[2] = inf;
  out[1] = out[3] = -inf;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const int ijk[3] = { i, j, k };
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
          // Point p belongs to macrocell m if it is a corner of one of its cells, or the
          // axis has a single point.
          const int first = std::max(0, std::min(m[a] * n, dims[a] - 1) - halo);
          const int last = std::min((m[a] + 1) * n + halo, dims[a] - 1);
          inside = inside && ijk[a] >= first && ijk[a] <= last;
        }
        if (!inside)
          continue;
        const std::size_t id = (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
        const float v1 = pair[2 * id], v2 = pair[2 * id + 1];
        if (!std::isnan(v1))
        {
          out[0] = std::min(out[0], v1);
          out[1] = std::max(out[1], v1);
        }
        if (!std::isnan(v2))
        {
          out[2] = std::min(out[2], v2);
          out[3] = std::max(out[3], v2);
        }
      }
}

void CheckAgainstBruteForce(const std::vector<float>& pair, const int dims[3], int n, int halo = 0)
{
  const auto layout = fs::MacrocellLayout::Make(dims, n, halo);
  std::vector<float> out(4 * layout.NumberOfMacrocells());
  fs::ComputeMacrocellRanges(pair.data(), layout, out.data());
  for (int mz = 0; mz < layout.Cells[2]; ++mz)
    for (int my = 0; my < layout.Cells[1]; ++my)
      for (int mx = 0; mx < layout.Cells[0]; ++mx)
      {
        const int m[3] = { mx, my, mz };
        float expected[4];
        BruteForce(pair, dims, n, m, expected, halo);
        const float* got =
          &out[4 * ((static_cast<std::size_t>(mz) * layout.Cells[1] + my) * layout.Cells[0] + mx)];
        for (int c = 0; c < 4; ++c)
        {
          ASSERT_EQ(got[c], expected[c])
            << "dims " << dims[0] << "x" << dims[1] << "x" << dims[2] << " n " << n << " macrocell "
            << mx << "," << my << "," << mz << " component " << c;
        }
      }
}
}

TEST(MacrocellGrid, LayoutCounts)
{
  const int dims[3] = { 9, 10, 1 };
  const auto layout = fs::MacrocellLayout::Make(dims, 2);
  EXPECT_EQ(layout.Cells[0], 4); // 8 cells -> 4 macrocells
  EXPECT_EQ(layout.Cells[1], 5); // 9 cells -> 5 (the last covers one cell)
  EXPECT_EQ(layout.Cells[2], 1); // a single point still gets one macrocell
  int first, last;
  layout.PointRange(1, 4, &first, &last);
  EXPECT_EQ(first, 8);
  EXPECT_EQ(last, 9);
}

TEST(MacrocellGrid, MatchesBruteForceForAnyDimsAndSize)
{
  const int cases[][3] = { { 8, 8, 8 }, { 9, 7, 5 }, { 1, 6, 7 }, { 5, 1, 1 }, { 1, 1, 1 },
    { 2, 2, 2 }, { 17, 3, 4 } };
  unsigned seed = 1;
  for (const auto& dims : cases)
  {
    const std::vector<float> pair = RandomPair(dims, seed++);
    for (int n = 1; n <= 5; ++n)
    {
      CheckAgainstBruteForce(pair, dims, n);
    }
    CheckAgainstBruteForce(pair, dims, 64); // one macrocell for everything
    // The B-spline's halo: one more point on each side.
    CheckAgainstBruteForce(pair, dims, 2, 1);
    CheckAgainstBruteForce(pair, dims, 3, 1);
  }
}

TEST(MacrocellGrid, NaNsAreIgnoredAndAllNaNIsEmpty)
{
  const int dims[3] = { 5, 5, 5 };
  std::vector<float> pair = RandomPair(dims, 42);
  pair[2 * 7] = std::numeric_limits<float>::quiet_NaN();
  pair[2 * 60 + 1] = std::numeric_limits<float>::quiet_NaN();
  CheckAgainstBruteForce(pair, dims, 2);

  std::vector<float> allNaN(pair.size(), std::numeric_limits<float>::quiet_NaN());
  const auto layout = fs::MacrocellLayout::Make(dims, 2);
  std::vector<float> out(4 * layout.NumberOfMacrocells());
  fs::ComputeMacrocellRanges(allNaN.data(), layout, out.data());
  EXPECT_EQ(out[0], std::numeric_limits<float>::infinity());
  EXPECT_EQ(out[1], -std::numeric_limits<float>::infinity());
}

TEST(MacrocellGrid, FilterOutputInDataUnits)
{
  vtkNew<vtkImageData> image;
  image->SetExtent(2, 8, 0, 4, 0, 2); // 7 x 5 x 3, extent not starting at 0
  image->SetOrigin(10.0, 20.0, 30.0);
  image->SetSpacing(0.5, 1.0, 2.0);
  vtkNew<vtkIntArray> a;
  a->SetName("a");
  vtkNew<vtkDoubleArray> b;
  b->SetName("b");
  const vtkIdType n = image->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    a->InsertNextValue(static_cast<int>(i));
    b->InsertNextValue(-0.5 * i);
  }
  image->GetPointData()->AddArray(a);
  image->GetPointData()->AddArray(b);

  vtkNew<vtkFiberMacrocellGrid> grid;
  grid->SetInputData(image);
  grid->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "a");
  grid->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "b");
  grid->SetMacrocellSize(2);
  grid->Update();
  vtkImageData* out = grid->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4); // 3 macrocells + 1
  EXPECT_EQ(dims[1], 3);
  EXPECT_EQ(dims[2], 2);
  double origin[3];
  out->GetOrigin(origin);
  EXPECT_DOUBLE_EQ(origin[0], 11.0); // first point of the input extent
  EXPECT_DOUBLE_EQ(out->GetSpacing()[2], 4.0);
  vtkDataArray* ranges = out->GetCellData()->GetArray("MacrocellRange");
  ASSERT_NE(ranges, nullptr);
  ASSERT_EQ(ranges->GetNumberOfTuples(), 3 * 2 * 1);
  // Macrocell (0,0,0) covers points i in 0..2, j in 0..2, k in 0..2 (all z).
  double r[4];
  ranges->GetTuple(0, r);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 2 + 2 * 7 + 2 * 35);
  EXPECT_EQ(r[2], -0.5 * (2 + 2 * 7 + 2 * 35));
  EXPECT_EQ(r[3], 0.0);
}

TEST(MacrocellGrid, FilterLeavesNonFiniteValuesOut)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 2, 2); // one macrocell of size 2
  vtkNew<vtkDoubleArray> a, b;
  a->SetName("a");
  b->SetName("b");
  const double inf = std::numeric_limits<double>::infinity();
  const double values[12] = { 1, 2, inf, 4, -inf, 6, NAN, 8, 9, 10, 11, 0.5 };
  for (double v : values)
  {
    a->InsertNextValue(v);
    b->InsertNextValue(inf);
  }
  image->GetPointData()->AddArray(a);
  image->GetPointData()->AddArray(b);
  vtkNew<vtkFiberMacrocellGrid> grid;
  grid->SetInputData(image);
  grid->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "a");
  grid->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "b");
  grid->Update();
  double r[4];
  grid->GetOutput()->GetCellData()->GetArray("MacrocellRange")->GetTuple(0, r);
  EXPECT_EQ(r[0], 0.5);
  EXPECT_EQ(r[1], 11.0);
  EXPECT_EQ(r[2], inf); // no finite value of b: an empty box
  EXPECT_EQ(r[3], -inf);
}

TEST(MacrocellGrid, FilterRefusesBadArrays)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("v");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(27);
  vectors->FillValue(1.0f);
  image->GetPointData()->AddArray(vectors);
  vtkNew<vtkFiberMacrocellGrid> grid;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(grid);
  grid->SetInputData(image);
  grid->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "v");
  grid->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "v");
  grid->Update();
  EXPECT_TRUE(messages->ErrorContains("has 3 components"));
  grid->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "missing");
  grid->Update();
  EXPECT_TRUE(messages->ErrorContains(
    "Array 1 for the macrocells: the input has no point array named 'missing'"));
}

namespace
{
/// Trilinear interpolation of component c of an interleaved pair at index-space point p.
double Trilinear(const std::vector<float>& pair, const int dims[3], const double p[3], int c)
{
  int base[3];
  double w[3];
  for (int a = 0; a < 3; ++a)
  {
    base[a] = std::min(dims[a] - 2, std::max(0, static_cast<int>(std::floor(p[a]))));
    w[a] = p[a] - base[a];
  }
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    double weight = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      weight *= d[a] ? w[a] : 1.0 - w[a];
    }
    const std::size_t id =
      (static_cast<std::size_t>(base[2] + d[2]) * dims[1] + base[1] + d[1]) * dims[0] + base[0] +
      d[0];
    sum += weight * pair[2 * id + c];
  }
  return sum;
}
}

TEST(MacrocellGrid, SpeedBoundHoldsForTrilinearMotionInAnyDirection)
{
  const int dims[3] = { 9, 7, 6 };
  const std::vector<float> pair = RandomPair(dims, 99);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // The halo (the cubic B-spline's layout) bounds over more cells, so the trilinear motion too.
  for (const int halo : { 0, 1 })
    for (int n : { 1, 2, 3 })
    {
      const auto layout = fs::MacrocellLayout::Make(dims, n, halo);
      std::vector<float> bound(layout.NumberOfMacrocells());
      fs::ComputeMacrocellSpeedBounds(pair.data(), layout, bound.data());
      double tightest = 0.0;
      for (int trial = 0; trial < 4000; ++trial)
      {
        const int m[3] = { static_cast<int>(unit(rng) * layout.Cells[0]),
          static_cast<int>(unit(rng) * layout.Cells[1]),
          static_cast<int>(unit(rng) * layout.Cells[2]) };
        int lo[3], hi[3];
        double p[3], q[3], s[3];
        double norm = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          layout.PointRange(a, m[a], &lo[a], &hi[a]);
          s[a] = gauss(rng);
          norm += s[a] * s[a];
        }
        norm = std::sqrt(norm);
        const double step = 1e-4;
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
          s[a] /= norm;
          p[a] = lo[a] + unit(rng) * (hi[a] - lo[a]);
          q[a] = p[a] + step * s[a];
          inside = inside && q[a] >= lo[a] && q[a] <= hi[a];
        }
        if (!inside)
          continue;
        const double du1 = Trilinear(pair, dims, q, 0) - Trilinear(pair, dims, p, 0);
        const double du2 = Trilinear(pair, dims, q, 1) - Trilinear(pair, dims, p, 1);
        const double speed = std::hypot(du1, du2) / step;
        const float g =
          bound[(static_cast<std::size_t>(m[2]) * layout.Cells[1] + m[1]) * layout.Cells[0] + m[0]];
        ASSERT_LE(speed, g * (1 + 1e-6)) << "macrocell size " << n << ", halo " << halo;
        tightest = std::max(tightest, speed / g);
      }
      // The bound is not vacuous: some motion comes within a factor 3 of it.
      EXPECT_GT(tightest, 0.33) << "macrocell size " << n << ", halo " << halo;
    }
}

// u = (x, y) moves at hypot(s_x, s_y) <= 1 along a unit direction s, 1 in the xy plane; a sum
// of the squared per-axis slopes of both fields would say sqrt(2).
TEST(MacrocellGrid, SpeedBoundIsExactForOrthogonalLinearFields)
{
  const int dims[3] = { 9, 7, 6 };
  std::vector<float> pair(2 * dims[0] * dims[1] * dims[2]);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const std::size_t id = (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
        pair[2 * id] = static_cast<float>(i);
        pair[2 * id + 1] = static_cast<float>(j);
      }
  for (const int halo : { 0, 1 })
    for (int n : { 1, 2, 4 })
    {
      const auto layout = fs::MacrocellLayout::Make(dims, n, halo);
      std::vector<float> bound(layout.NumberOfMacrocells());
      fs::ComputeMacrocellSpeedBounds(pair.data(), layout, bound.data());
      for (float g : bound)
      {
        EXPECT_GE(g, 1.0f);
        EXPECT_LE(g, 1.0f + 1e-6f) << "macrocell size " << n << ", halo " << halo;
      }
    }
}

// One macrocell of three cells in a row (a flat z axis): f1 rises by 1 across the first cell
// only, f2 = x' y' (local coordinates) in the last cell only, whose gradient (y', x') reaches
// sqrt(2) at its far corner. Trilinear bounds are the cells' own, so the bound is sqrt(2); per-axis
// maxima over the macrocell would mix the two cells' slopes (their Gram bound is 1.618, their sum
// of squares sqrt(3)).
TEST(MacrocellGrid, SpeedBoundTakesEachCellsOwnSlopes)
{
  const int dims[3] = { 4, 2, 1 };
  const float f1[4] = { 0, 1, 1, 1 };
  std::vector<float> pair(2 * 8);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i)
    {
      pair[2 * (j * 4 + i)] = f1[i];
      pair[2 * (j * 4 + i) + 1] = (i == 3 && j == 1) ? 1.0f : 0.0f;
    }
  const auto layout = fs::MacrocellLayout::Make(dims, 3);
  ASSERT_EQ(layout.NumberOfMacrocells(), 1u);
  float bound = 0.0f;
  fs::ComputeMacrocellSpeedBounds(pair.data(), layout, &bound);
  EXPECT_GE(bound, std::sqrt(2.0f));
  EXPECT_LE(bound, std::sqrt(2.0f) * (1.0f + 1e-6f));
}
