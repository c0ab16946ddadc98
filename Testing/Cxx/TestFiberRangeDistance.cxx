// SPDX-License-Identifier: BSD-3-Clause
// vtkFiberRangeDistance: the signed range distance per polygon as arrays, against the
// distances computed here from the definition (normalised range space over the data's finite
// range), on images, point sets, cell arrays, composite data, with NaN and bad input.
#include "FiberRangeGeometry.h"
#include "FiberTestHelpers.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberRangeDistance.h"
#include "vtkFiberTestVolume.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fs = fibersurfaces;

namespace
{
/// f1 = x, f2 = y on [-1, 1]^3 (the Prism preset's fields), n points an axis.
vtkSmartPointer<vtkImageData> Prism(int n)
{
  vtkNew<vtkFiberTestVolume> source;
  source->SetPreset(vtkFiberTestVolume::PRISM);
  source->SetDimensions(n, n, n);
  source->SetOutputScalarType(VTK_DOUBLE);
  source->Update();
  return source->GetOutput();
}

const double Square[] = { -0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5 };
const double Polyline[] = { -0.6, -0.2, 0.0, 0.4, 0.6, -0.2 };

/// The expected value at data point (x, y) with both ranges [-1, 1].
double Expected(const std::vector<fs::Point2>& polygon, bool closed, double x, double y)
{
  const auto map = fs::FiberRangeMap::FromDataRange(
    std::array<double, 2>{ -1.0, 1.0 }.data(), std::array<double, 2>{ -1.0, 1.0 }.data());
  std::vector<fs::Point2> normalised;
  for (const fs::Point2& v : polygon)
  {
    normalised.push_back(map.Normalise(v));
  }
  const fs::Point2 u = map.Normalise(fs::Point2{ x, y });
  if (closed)
  {
    return fs::SignedDistance(normalised, true, u);
  }
  double best = HUGE_VAL, sign = 1.0;
  for (std::size_t s = 0; s + 1 < normalised.size(); ++s)
  {
    const double d2 = fs::SegmentDistanceSquared(u, normalised[s], normalised[s + 1]);
    if (d2 < best)
    {
      best = d2;
      const fs::Point2 q = fs::ClosestPointOnSegment(u, normalised[s], normalised[s + 1]);
      const bool end = q == normalised[s] || q == normalised[s + 1];
      sign = !end && fs::Orient(normalised[s], normalised[s + 1], u) < 0.0 ? -1.0 : 1.0;
    }
  }
  return sign * std::sqrt(best);
}
}

TEST(RangeDistance, ClosedAndOpenPolygonsOnAnImageMatchTheDefinition)
{
  auto image = Prism(17);
  vtkNew<vtkFiberRangeDistance> filter;
  filter->SetInputData(image);
  filter->GetPolygons()->AddPolygon(Square, 4, true);
  filter->GetPolygons()->AddPolygon(Polyline, 3, false);
  filter->Update();
  auto output = vtkImageData::SafeDownCast(filter->GetOutput());
  ASSERT_NE(output, nullptr);
  vtkDataArray* d0 = output->GetPointData()->GetArray("FiberDistance0");
  vtkDataArray* d1 = output->GetPointData()->GetArray("FiberDistance1");
  ASSERT_NE(d0, nullptr);
  ASSERT_NE(d1, nullptr);
  EXPECT_NE(output->GetPointData()->GetArray("f1"), nullptr) << "the input's arrays pass through";
  const auto square = filter->GetPolygons()->GetCleanVertices(0);
  const auto polyline = filter->GetPolygons()->GetCleanVertices(1);
  double worst = 0.0;
  int inside = 0, negative = 0;
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double x[3];
    output->GetPoint(i, x);
    worst = std::max(worst, std::abs(d0->GetComponent(i, 0) - Expected(square, true, x[0], x[1])));
    worst =
      std::max(worst, std::abs(d1->GetComponent(i, 0) - Expected(polyline, false, x[0], x[1])));
    const bool in = std::abs(x[0]) < 0.5 && std::abs(x[1]) < 0.5;
    inside += in ? 1 : 0;
    negative += in && d0->GetComponent(i, 0) < 0.0 ? 1 : 0;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(inside, 100);
  EXPECT_EQ(negative, inside) << "negative exactly inside the square";
  // A point on the square's edge (x = 0.5 is a grid point for 17 points on [-1, 1]).
  const int ijk[3] = { 12, 8, 8 }; // x = 0.5, y = 0
  EXPECT_NEAR(d0->GetComponent(image->ComputePointId(const_cast<int*>(ijk)), 0), 0.0, 1e-15);
}

TEST(RangeDistance, AnyDatasetCellArraysNaNAndCompositeRanges)
{
  // A point set (no grid) with NaN: NaN there, distances elsewhere over the finite range.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("a");
  f2->SetName("b");
  const double values[][2] = { { -1.0, -1.0 }, { 1.0, 1.0 }, { 0.0, 0.0 },
    { std::numeric_limits<double>::quiet_NaN(), 0.0 }, { 0.5, 0.25 } };
  for (const auto& v : values)
  {
    points->InsertNextPoint(v[0], v[1], 0.0);
    f1->InsertNextValue(v[0]);
    f2->InsertNextValue(v[1]);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(f1);
  cloud->GetPointData()->AddArray(f2);
  vtkNew<vtkFiberRangeDistance> filter;
  filter->SetInputData(cloud);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "a");
  filter->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "b");
  filter->GetPolygons()->AddPolygon(Square, 4, true);
  filter->Update();
  vtkDataArray* d =
    vtkDataSet::SafeDownCast(filter->GetOutput())->GetPointData()->GetArray("FiberDistance0");
  ASSERT_NE(d, nullptr);
  const auto square = filter->GetPolygons()->GetCleanVertices(0);
  EXPECT_NEAR(d->GetComponent(2, 0), Expected(square, true, 0.0, 0.0), 1e-12);
  EXPECT_LT(d->GetComponent(2, 0), 0.0);
  EXPECT_TRUE(std::isnan(d->GetComponent(3, 0)));
  EXPECT_NEAR(d->GetComponent(4, 0), Expected(square, true, 0.5, 0.25), 1e-12);

  // Cell arrays give cell distances.
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(3, 3, 2);
  vtkNew<vtkFloatArray> c1, c2;
  c1->SetName("c1");
  c2->SetName("c2");
  for (int c = 0; c < 4; ++c)
  {
    c1->InsertNextValue(-1.0f + c * 2.0f / 3.0f);
    c2->InsertNextValue(0.0f);
  }
  c2->SetValue(0, -1.0f);
  c2->SetValue(3, 1.0f);
  cells->GetCellData()->AddArray(c1);
  cells->GetCellData()->AddArray(c2);
  vtkNew<vtkFiberRangeDistance> onCells;
  onCells->SetInputData(cells);
  onCells->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "c1");
  onCells->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "c2");
  onCells->GetPolygons()->AddPolygon(Square, 4, true);
  onCells->Update();
  vtkDataArray* dc =
    vtkDataSet::SafeDownCast(onCells->GetOutput())->GetCellData()->GetArray("FiberDistance0");
  ASSERT_NE(dc, nullptr);
  EXPECT_EQ(dc->GetNumberOfTuples(), 4);

  // Two halves of the Prism volume: the ranges are the whole volume's, so each block's values
  // are the whole volume's at the same points.
  auto whole = Prism(9);
  vtkNew<vtkFiberRangeDistance> alone;
  alone->SetInputData(whole);
  alone->GetPolygons()->AddPolygon(Square, 4, true);
  alone->Update();
  vtkDataArray* reference =
    vtkDataSet::SafeDownCast(alone->GetOutput())->GetPointData()->GetArray("FiberDistance0");
  vtkNew<vtkPartitionedDataSet> halves;
  for (int h = 0; h < 2; ++h)
  {
    vtkNew<vtkImageData> half;
    half->ShallowCopy(whole);
    int extent[6] = { 0, 8, 0, 8, 0, 8 };
    extent[0] = h == 0 ? 0 : 4;
    extent[1] = h == 0 ? 4 : 8;
    half->SetExtent(extent);
    vtkNew<vtkDoubleArray> a1, a2;
    a1->SetName("f1");
    a2->SetName("f2");
    for (int k = 0; k <= 8; ++k)
      for (int j = 0; j <= 8; ++j)
        for (int i = extent[0]; i <= extent[1]; ++i)
        {
          int ijk[3] = { i, j, k };
          const vtkIdType id = whole->ComputePointId(ijk);
          a1->InsertNextValue(whole->GetPointData()->GetArray("f1")->GetComponent(id, 0));
          a2->InsertNextValue(whole->GetPointData()->GetArray("f2")->GetComponent(id, 0));
        }
    half->GetPointData()->Initialize();
    half->GetPointData()->AddArray(a1);
    half->GetPointData()->AddArray(a2);
    halves->SetPartition(h, half);
  }
  vtkNew<vtkFiberRangeDistance> blocks;
  blocks->SetInputData(halves);
  blocks->GetPolygons()->AddPolygon(Square, 4, true);
  blocks->Update();
  auto out = vtkPartitionedDataSet::SafeDownCast(blocks->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  double worst = 0.0;
  for (int h = 0; h < 2; ++h)
  {
    auto half = vtkImageData::SafeDownCast(out->GetPartition(h));
    vtkDataArray* d0 = half->GetPointData()->GetArray("FiberDistance0");
    ASSERT_NE(d0, nullptr);
    for (vtkIdType i = 0; i < half->GetNumberOfPoints(); ++i)
    {
      double x[3];
      half->GetPoint(i, x);
      worst = std::max(
        worst, std::abs(d0->GetComponent(i, 0) - reference->GetComponent(whole->FindPoint(x), 0)));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(RangeDistance, BadInputIsReported)
{
  vtkNew<vtkFiberRangeDistance> filter;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(filter);
  filter->SetInputData(Prism(5));
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
  filter->GetPolygons()->AddPolygon(Square, 4, true);
  filter->Update();
  EXPECT_TRUE(messages->ErrorContains("Array 1: the input has no point array named 'nope'"));

  vtkNew<vtkFiberRangeDistance> empty;
  vtkNew<fibertest::MessageCollector> warnings;
  warnings->Attach(empty);
  empty->SetInputData(Prism(5));
  empty->Update();
  EXPECT_TRUE(warnings->WarningContains("no polygons: no distance array is added"));

  vtkNew<vtkFiberRangeDistance> flat;
  vtkNew<fibertest::MessageCollector> invalid;
  invalid->Attach(flat);
  flat->SetInputData(Prism(5));
  const double line[] = { -0.5, -0.5, 0.0, 0.0, 0.5, 0.5 };
  flat->GetPolygons()->AddPolygon(line, 3, true);
  flat->Update();
  EXPECT_TRUE(invalid->WarningContains("polygon 0:"));
  vtkDataArray* d =
    vtkDataSet::SafeDownCast(flat->GetOutput())->GetPointData()->GetArray("FiberDistance0");
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(std::isnan(d->GetComponent(0, 0)));

  // The ParaView properties: triplets and flags.
  vtkNew<vtkFiberRangeDistance> properties;
  properties->SetInputData(Prism(5));
  for (double v : { 0.0, -0.5, -0.5, 0.0, 0.5, -0.5, 0.0, 0.5, 0.5, 0.0, -0.5, 0.5 })
  {
    properties->AddPolygonValue(v);
  }
  properties->AddPolygonClosed(1);
  properties->Update();
  EXPECT_EQ(properties->GetPolygons()->GetNumberOfPolygons(), 1);
  EXPECT_NE(
    vtkDataSet::SafeDownCast(properties->GetOutput())->GetPointData()->GetArray("FiberDistance0"),
    nullptr);
}
