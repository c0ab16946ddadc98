// SPDX-License-Identifier: BSD-3-Clause
// vtkFiberSurfaceExtract: the mesh of the Revolution vase (f = (r, z)) against the closed form
// (vertex distances to the true surface, surface area, enclosed volume) at 32^3, 64^3 and
// 128^3; two polygons with their ids; an open polyline; a point set (vtkContourFilter path);
// composite input summing to the whole volume's measures; bad input.
#include "FiberRangeGeometry.h"
#include "FiberTestHelpers.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceExtract.h"
#include "vtkFiberTestVolume.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace fs = fibersurfaces;

namespace
{
// The Revolution vase of Data/Revolution.fsp, (r, z).
const double Vase[] = { 0.25, -0.7, 0.6, -0.7, 0.8, 0.1, 0.35, 0.7 };

vtkSmartPointer<vtkImageData> Revolution(int n)
{
  vtkNew<vtkFiberTestVolume> source;
  source->SetPreset(vtkFiberTestVolume::REVOLUTION);
  source->SetDimensions(n, n, n);
  source->SetOutputScalarType(VTK_DOUBLE);
  source->Update();
  return source->GetOutput();
}

/// Pappus: the surface of revolution of the polygon's boundary about z and the volume of
/// revolution of its inside.
void VaseMeasures(double* area, double* volume)
{
  *area = 0.0;
  double moment = 0.0; // integral of r over the polygon
  for (int i = 0; i < 4; ++i)
  {
    const double r0 = Vase[2 * i], z0 = Vase[2 * i + 1];
    const double r1 = Vase[(2 * i + 2) % 8], z1 = Vase[(2 * i + 3) % 8];
    *area += M_PI * (r0 + r1) * std::hypot(r1 - r0, z1 - z0);
    moment += (r0 * z1 - r1 * z0) * (r0 + r1) / 6.0;
  }
  *volume = 2.0 * M_PI * std::abs(moment);
}

double Field(vtkFieldData* data, const char* name, int p)
{
  vtkDataArray* array = data->GetArray(name);
  return array && p < array->GetNumberOfTuples() ? array->GetComponent(p, 0) : NAN;
}
}

TEST(SurfaceExtract, RevolutionVaseMatchesTheClosedForm)
{
  double trueArea, trueVolume;
  VaseMeasures(&trueArea, &trueVolume);
  std::vector<fs::Point2> vase;
  for (int i = 0; i < 4; ++i)
  {
    vase.push_back({ Vase[2 * i], Vase[2 * i + 1] });
  }
  for (int n : { 32, 64, 128 })
  {
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(Revolution(n));
    extract->GetPolygons()->AddPolygon(Vase, 4, true);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    ASSERT_GT(mesh->GetNumberOfCells(), 1000);
    // Vertex distance to the surface, in voxels, measured in (r, z) (f is the identity there).
    const double voxel = 2.0 / (n - 1);
    double sum = 0.0, worst = 0.0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double x[3];
      mesh->GetPoint(i, x);
      const double d = fs::BoundaryDistance(vase, true, { std::hypot(x[0], x[1]), x[2] }) / voxel;
      sum += d * d;
      worst = std::max(worst, d);
    }
    const double rms = std::sqrt(sum / mesh->GetNumberOfPoints());
    const double area = Field(mesh->GetFieldData(), "SurfaceArea", 0);
    const double volume = Field(mesh->GetFieldData(), "EnclosedVolume", 0);
    std::cout << n << "^3: " << mesh->GetNumberOfCells() << " triangles, vertex distance rms "
              << rms << " max " << worst << " voxel; area " << area << " (closed form " << trueArea
              << ", " << 100.0 * (area / trueArea - 1.0) << " %), volume " << volume << " ("
              << trueVolume << ", " << 100.0 * (volume / trueVolume - 1.0) << " %)" << std::endl;
    EXPECT_LT(rms, 0.05);
    EXPECT_LT(worst, 0.5);
    // Measured: area -2.3, -1.5, -0.7 % (the mesh cuts the vase's corners, a first-order loss),
    // volume -0.58, -0.17, -0.05 %.
    EXPECT_NEAR(area / trueArea, 1.0, n == 32 ? 0.03 : n == 64 ? 0.02 : 0.01);
    EXPECT_NEAR(volume / trueVolume, 1.0, n == 32 ? 0.01 : n == 64 ? 0.005 : 0.001);
    EXPECT_NE(mesh->GetPointData()->GetNormals(), nullptr);
    EXPECT_NE(mesh->GetPointData()->GetArray("f1"), nullptr) << "the fields at the vertices";
    vtkDataArray* ids = mesh->GetCellData()->GetArray("PolygonId");
    ASSERT_NE(ids, nullptr);
    EXPECT_EQ(ids->GetRange()[0], 0.0);
    EXPECT_EQ(ids->GetRange()[1], 0.0);
  }
}

TEST(SurfaceExtract, SeveralPolygonsOpenPolylinesPointSetsAndBlocks)
{
  auto image = Revolution(40);
  vtkNew<vtkFiberSurfaceExtract> two;
  two->SetInputData(image);
  two->GetPolygons()->AddPolygon(Vase, 4, true);
  const double ring[] = { 0.1, -0.3, 0.2, -0.3, 0.2, 0.3, 0.1, 0.3 };
  two->GetPolygons()->AddPolygon(ring, 4, true);
  // Ends beyond the data's z range: no wall where the side function's sign jumps (past the
  // end points) lies inside the volume, so the mesh is the cylinder r = 0.9 alone.
  const double open[] = { 0.9, -1.5, 0.9, 1.5 };
  two->GetPolygons()->AddPolygon(open, 2, false);
  two->Update();
  vtkPolyData* mesh = two->GetOutput();
  vtkDataArray* ids = mesh->GetCellData()->GetArray("PolygonId");
  ASSERT_NE(ids, nullptr);
  int counts[3] = { 0, 0, 0 };
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
  {
    ++counts[static_cast<int>(ids->GetComponent(c, 0))];
  }
  EXPECT_GT(counts[0], 500);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 500) << "the open polyline's cylinder r = 0.9";
  // The cylinder r = 0.9, |z| <= 1: 2 pi r h.
  EXPECT_NEAR(Field(mesh->GetFieldData(), "SurfaceArea", 2) / (2.0 * M_PI * 0.9 * 2.0), 1.0, 0.01);
  EXPECT_TRUE(std::isnan(Field(mesh->GetFieldData(), "EnclosedVolume", 2)));
  // The ring: an annulus revolved, 2 pi * 0.15 * (0.1 * 0.6).
  EXPECT_NEAR(
    Field(mesh->GetFieldData(), "EnclosedVolume", 1) / (2.0 * M_PI * 0.15 * 0.06), 1.0, 0.05);

  // Not an image (a structured grid of the same points): vtkContourFilter's path gives the
  // same measures.
  vtkNew<vtkStructuredGrid> grid;
  grid->SetDimensions(image->GetDimensions());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, image->GetPoint(i));
  }
  grid->SetPoints(points);
  grid->GetPointData()->ShallowCopy(image->GetPointData());
  vtkNew<vtkFiberSurfaceExtract> general;
  general->SetInputData(grid);
  general->GetPolygons()->AddPolygon(Vase, 4, true);
  general->Update();
  EXPECT_NEAR(Field(general->GetOutput()->GetFieldData(), "SurfaceArea", 0) /
      Field(mesh->GetFieldData(), "SurfaceArea", 0),
    1.0, 0.01);
  EXPECT_NEAR(Field(general->GetOutput()->GetFieldData(), "EnclosedVolume", 0) /
      Field(mesh->GetFieldData(), "EnclosedVolume", 0),
    1.0, 1e-6);
  EXPECT_NE(general->GetOutput()->GetPointData()->GetNormals(), nullptr);

  // Two halves: the measures add up to the whole volume's.
  vtkNew<vtkPartitionedDataSet> halves;
  for (int h = 0; h < 2; ++h)
  {
    vtkNew<vtkImageData> half;
    int voi[6] = { h == 0 ? 0 : 19, h == 0 ? 19 : 39, 0, 39, 0, 39 };
    half->DeepCopy(image);
    half->Crop(voi);
    halves->SetPartition(h, half);
  }
  vtkNew<vtkFiberSurfaceExtract> blocks;
  blocks->SetInputData(halves);
  blocks->GetPolygons()->AddPolygon(Vase, 4, true);
  blocks->Update();
  vtkNew<vtkFiberSurfaceExtract> whole;
  whole->SetInputData(image);
  whole->GetPolygons()->AddPolygon(Vase, 4, true);
  whole->Update();
  EXPECT_NEAR(Field(blocks->GetOutput()->GetFieldData(), "SurfaceArea", 0),
    Field(whole->GetOutput()->GetFieldData(), "SurfaceArea", 0), 1e-9);
  EXPECT_NEAR(Field(blocks->GetOutput()->GetFieldData(), "EnclosedVolume", 0),
    Field(whole->GetOutput()->GetFieldData(), "EnclosedVolume", 0), 1e-9);
}

TEST(SurfaceExtract, BadInputIsReported)
{
  vtkNew<vtkFiberSurfaceExtract> extract;
  extract->SetInputData(Revolution(8));
  extract->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
  extract->GetPolygons()->AddPolygon(Vase, 4, true);
  extract->Update();
  EXPECT_EQ(extract->GetOutput()->GetNumberOfCells(), 0);
  vtkNew<vtkFiberSurfaceExtract> none;
  none->SetInputData(Revolution(8));
  none->Update();
  EXPECT_EQ(none->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(none->GetOutput()->GetFieldData()->GetArray("SurfaceArea")->GetNumberOfTuples(), 0);
}
