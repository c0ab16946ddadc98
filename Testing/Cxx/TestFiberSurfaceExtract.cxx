// SPDX-License-Identifier: BSD-3-Clause
// vtkFiberSurfaceExtract: the mesh of the Revolution vase (f = (r, z)) against the closed form
// (vertex distances to the true surface, surface area, enclosed volume) at 32^3, 64^3 and
// 128^3; two polygons with their ids; an open polyline; a point set (vtkContourFilter path);
// composite input summing to the whole volume's measures; the regions inside closed polygons;
// a tetrahedral mesh; the mesh's depth against the ray caster's in the same camera; bad input.
#include "FiberCasterScene.h"
#include "FiberClosedForms.h"
#include "FiberDepthErrors.h"
#include "FiberRangeGeometry.h"
#include "FiberTestHelpers.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceExtract.h"
#include "vtkFiberTestVolume.h"

#include "vtkCellData.h"
#include "vtkCellLocator.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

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

std::vector<fs::Point2> VaseVertices()
{
  std::vector<fs::Point2> vase;
  for (int i = 0; i < 4; ++i)
  {
    vase.push_back({ Vase[2 * i], Vase[2 * i + 1] });
  }
  return vase;
}

/// Pappus' area and volume of the vase revolved about z.
void VaseMeasures(double* area, double* volume)
{
  fibertest::RevolvedMeasures(VaseVertices(), area, volume);
}

/// rms and largest distance, in voxels of 2 / (n - 1), of the mesh's vertices to the vase's
/// surface.
std::pair<double, double> VertexDistances(vtkPolyData* mesh, int n)
{
  return fibertest::RevolutionVertexDistances(mesh->GetPoints(), VaseVertices(), 2.0 / (n - 1));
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
  for (int n : { 32, 64, 128 })
  {
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(Revolution(n));
    extract->GetPolygons()->AddPolygon(Vase, 4, true);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    ASSERT_GT(mesh->GetNumberOfCells(), 1000);
    const auto [rms, worst] = VertexDistances(mesh, n);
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

TEST(SurfaceExtract, OpenPolylinesEndAtTheirEndPointsFibers)
{
  // The open polyline r = 0.9, |z| <= 0.5 inside the volume: its side function jumps sign on
  // the disks z = +-0.5 on one side of the cylinder (a wall of about 2 pi 0.81 = 5.1 beside
  // the cylinder's 2 pi 0.9 = 5.65), which the filter removes. Both orientations.
  for (bool reversed : { false, true })
  {
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(Revolution(48));
    const double up[] = { 0.9, -0.5, 0.9, 0.5 };
    const double down[] = { 0.9, 0.5, 0.9, -0.5 };
    extract->GetPolygons()->AddPolygon(reversed ? down : up, 2, false);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    const double area = Field(mesh->GetFieldData(), "SurfaceArea", 0);
    // Over the triangles' vertices.
    double worst = 0.0, zMin = HUGE_VAL, zMax = -HUGE_VAL;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType count;
      const vtkIdType* ids;
      mesh->GetCellPoints(c, count, ids);
      for (vtkIdType k = 0; k < count; ++k)
      {
        double x[3];
        mesh->GetPoint(ids[k], x);
        worst = std::max(worst, std::abs(std::hypot(x[0], x[1]) - 0.9));
        zMin = std::min(zMin, x[2]);
        zMax = std::max(zMax, x[2]);
      }
    }
    std::cout << (reversed ? "downwards" : "upwards") << ": area " << area << " (cylinder "
              << 2.0 * M_PI * 0.9 << "), z " << zMin << " to " << zMax << ", off r = 0.9 by "
              << worst << std::endl;
    // Measured: area -2.1 % (triangles across the end points' fibers go with the wall: the
    // mesh stops under a voxel short of z = +-0.5), z -0.489 to 0.489. Untrimmed (Contour at 0 of
    // the distance), the walls make the area 8.52, +51 %.
    EXPECT_NEAR(area / (2.0 * M_PI * 0.9), 1.0, 0.03);
    EXPECT_LT(worst, 0.01) << "every vertex on the cylinder r = 0.9";
    EXPECT_NEAR(zMin, -0.5, 2.0 / 47);
    EXPECT_NEAR(zMax, 0.5, 2.0 / 47);
  }
}

TEST(SurfaceExtract, BentOpenPolylinesKeepTheirCorners)
{
  // An L, (0.9, -0.5) - (0.9, 0.3) - (0.5, 0.3): the cylinder r = 0.9 over z in [-0.5, 0.3]
  // and the annulus z = 0.3 between r = 0.5 and 0.9; nothing of the walls beyond its ends.
  const double el[] = { 0.9, -0.5, 0.9, 0.3, 0.5, 0.3 };
  const double trueArea = 2.0 * M_PI * 0.9 * 0.8 + M_PI * (0.81 - 0.25);
  for (int n : { 48, 96 })
  {
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(Revolution(n));
    extract->GetPolygons()->AddPolygon(el, 3, false);
    extract->Update();
    const double area = Field(extract->GetOutput()->GetFieldData(), "SurfaceArea", 0);
    std::cout << "L " << n << "^3: area " << area << " (closed form " << trueArea << ")"
              << std::endl;
    // Measured: -2.0 %, -1.1 % (the ends, first order; the corner is kept).
    EXPECT_NEAR(area / trueArea, 1.0, n == 48 ? 0.03 : 0.015);
  }
}

TEST(SurfaceExtract, RegionsHoldTheInsideOfClosedPolygons)
{
  auto image = Revolution(40);
  vtkNew<vtkFiberSurfaceExtract> extract;
  extract->SetInputData(image);
  extract->GetPolygons()->AddPolygon(Vase, 4, true);
  const double open[] = { 0.9, -1.5, 0.9, 1.5 };
  extract->GetPolygons()->AddPolygon(open, 2, false);
  extract->Update();
  EXPECT_EQ(extract->GetRegions()->GetNumberOfCells(), 0) << "off by default";
  extract->ExtractRegionsOn();
  extract->Update();
  vtkUnstructuredGrid* regions = extract->GetRegions();
  ASSERT_GT(regions->GetNumberOfCells(), 1000);
  vtkDataArray* ids = regions->GetCellData()->GetArray("PolygonId");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetRange()[0], 0.0);
  EXPECT_EQ(ids->GetRange()[1], 0.0) << "an open polyline has no inside";
  // Every point of the region lies where the distance is at most 0, and its cells' volumes
  // add up to EnclosedVolume.
  vtkDataArray* distance = regions->GetPointData()->GetArray("FiberDistance0");
  ASSERT_NE(distance, nullptr);
  EXPECT_LE(distance->GetRange()[1], 1e-12);
  vtkDataArray* volumes = regions->GetCellData()->GetArray("Volume");
  ASSERT_NE(volumes, nullptr);
  double sum = 0.0;
  for (vtkIdType c = 0; c < volumes->GetNumberOfTuples(); ++c)
  {
    sum += volumes->GetComponent(c, 0);
  }
  EXPECT_NEAR(sum / Field(extract->GetOutput()->GetFieldData(), "EnclosedVolume", 0), 1.0, 1e-9);
}

TEST(SurfaceExtract, TetrahedralMeshMatchesTheClosedForm)
{
  // The Revolution volume cut into tetrahedra (5 or 6 per voxel): vtkContourFilter's path on
  // linear cells, against the same closed forms as the image.
  double trueArea, trueVolume;
  VaseMeasures(&trueArea, &trueVolume);
  for (int n : { 32, 64 })
  {
    vtkNew<vtkDataSetTriangleFilter> tetrahedra;
    tetrahedra->SetInputData(Revolution(n));
    tetrahedra->Update();
    vtkUnstructuredGrid* grid = tetrahedra->GetOutput();
    ASSERT_GT(grid->GetNumberOfCells(), 5 * (n - 1) * (n - 1) * (n - 1) - 1);
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(grid);
    extract->GetPolygons()->AddPolygon(Vase, 4, true);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    ASSERT_GT(mesh->GetNumberOfCells(), 1000);
    const auto [rms, worst] = VertexDistances(mesh, n);
    const double area = Field(mesh->GetFieldData(), "SurfaceArea", 0);
    const double volume = Field(mesh->GetFieldData(), "EnclosedVolume", 0);
    std::cout << "tetrahedra " << n << "^3: " << grid->GetNumberOfCells() << " cells, "
              << mesh->GetNumberOfCells() << " triangles, vertex distance rms " << rms << " max "
              << worst << " voxel; area " << 100.0 * (area / trueArea - 1.0) << " %, volume "
              << 100.0 * (volume / trueVolume - 1.0) << " %" << std::endl;
    // Measured: rms 0.035, 0.021 voxel, worst 0.37, 0.56 (a corner of the vase: linear
    // interpolation on a tetrahedron's edge across the distance's kink); area -2.1, -1.3 %,
    // volume -0.57, -0.17 %.
    EXPECT_LT(rms, 0.05);
    EXPECT_LT(worst, 0.75);
    EXPECT_NEAR(area / trueArea, 1.0, n == 32 ? 0.04 : 0.02);
    EXPECT_NEAR(volume / trueVolume, 1.0, n == 32 ? 0.01 : 0.005);
    EXPECT_NE(mesh->GetPointData()->GetNormals(), nullptr);
  }
}

TEST(SurfaceExtract, MeshDepthMatchesTheRayCast)
{
  // The extracted mesh and the CPU ray caster seen through the same camera: per pixel, the
  // distance along the pixel's ray to the mesh (the first triangle hit) against the caster's
  // depth, and both against the closed form (the cones and cylinders of the revolved vase).
  for (int n : { 64, 128 })
  {
    fibertest::CasterScene scene(vtkFiberTestVolume::REVOLUTION, n, 192, 192);
    scene.Settings.GuaranteedHits = true;
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputData(scene.Image);
    extract->SetPolygons(scene.Polygons);
    extract->ComputeVolumesOff();
    extract->Update();
    vtkNew<vtkCellLocator> locator;
    locator->SetDataSet(extract->GetOutput());
    locator->BuildLocator();
    std::vector<double> mesh(static_cast<std::size_t>(scene.Width) * scene.Height,
      std::numeric_limits<double>::infinity());
    for (int j = 0; j < scene.Height; ++j)
    {
      for (int i = 0; i < scene.Width; ++i)
      {
        fs::Vec3 origin, direction;
        scene.Camera.Ray(i + 0.5, j + 0.5, scene.Width, scene.Height, origin, direction);
        double end[3], t, x[3], pcoords[3];
        int subId;
        for (int k = 0; k < 3; ++k)
        {
          end[k] = origin[k] + 100.0 * direction[k];
        }
        double start[3] = { origin[0], origin[1], origin[2] };
        if (locator->IntersectWithLine(start, end, 1e-9, t, x, pcoords, subId))
        {
          mesh[static_cast<std::size_t>(j) * scene.Width + i] = 100.0 * t;
        }
      }
    }
    const std::vector<double> closedForm = fibertest::RevolutionReference(scene);
    const std::vector<double> rayCast = scene.Distances(scene.Render());
    const std::string size = std::to_string(n) + "^3";
    const fibertest::DepthErrors meshVsCast =
      fibertest::CompareDepths(mesh, rayCast, scene.Voxel());
    const fibertest::DepthErrors meshVsTruth =
      fibertest::CompareDepths(mesh, closedForm, scene.Voxel());
    const fibertest::DepthErrors castVsTruth =
      fibertest::CompareDepths(rayCast, closedForm, scene.Voxel());
    fibertest::Report("mesh vs ray cast " + size, meshVsCast);
    fibertest::Report("mesh vs closed form " + size, meshVsTruth);
    fibertest::Report("ray cast vs closed form " + size, castVsTruth);
    // Measured at 64^3 / 128^3: the mesh against the ray cast, rms 0.080 / 0.045 voxel, p99
    // 0.41 / 0.13, and 2.9 % / 1.7 % of the pixels on another surface or none (grazing rays
    // past the vase's corner circles, which the mesh cuts: a first-order error, halving with
    // the voxel); the same against the closed form. The ray cast against the closed form:
    // rms 0.011 / 0.006, p99 0.034 / 0.016, 0.05 % / 0.03 % missed.
    EXPECT_GT(meshVsCast.ReferenceHits, 7500u);
    EXPECT_LT(meshVsCast.RmsVoxels, n == 64 ? 0.1 : 0.06);
    EXPECT_LT(meshVsCast.P99Voxels, n == 64 ? 0.5 : 0.2);
    EXPECT_LT(meshVsCast.MissedFraction, n == 64 ? 0.04 : 0.025);
    EXPECT_LT(meshVsCast.FalseFraction, 0.002);
    EXPECT_LT(meshVsTruth.RmsVoxels, n == 64 ? 0.1 : 0.06);
    EXPECT_LT(castVsTruth.RmsVoxels, meshVsTruth.RmsVoxels / 4.0)
      << "direct ray casting locates the surface more exactly than its mesh";
  }
}

TEST(SurfaceExtract, NaNIsNoData)
{
  // A slab of NaN in f1 (no data): no vertex there and none with a NaN coordinate or field; the
  // rest of the vase is kept.
  auto image = Revolution(40);
  vtkDataArray* f1 = image->GetPointData()->GetArray("f1");
  vtkIdType blanked = 0;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    if (x[0] > 0.3)
    {
      f1->SetComponent(i, 0, std::numeric_limits<double>::quiet_NaN());
      ++blanked;
    }
  }
  ASSERT_GT(blanked, 1000);
  vtkNew<vtkFiberSurfaceExtract> extract;
  extract->SetInputData(image);
  extract->GetPolygons()->AddPolygon(Vase, 4, true);
  extract->Update();
  vtkPolyData* mesh = extract->GetOutput();
  ASSERT_GT(mesh->GetNumberOfCells(), 500);
  double bounds[6];
  mesh->GetBounds(bounds);
  EXPECT_LE(bounds[1], 0.3) << "nothing where f1 has no value";
  vtkDataArray* values = mesh->GetPointData()->GetArray("f1");
  ASSERT_NE(values, nullptr);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    ASSERT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]));
    ASSERT_TRUE(std::isfinite(values->GetComponent(i, 0)));
  }
  EXPECT_TRUE(std::isfinite(Field(mesh->GetFieldData(), "SurfaceArea", 0)));
  EXPECT_TRUE(std::isfinite(Field(mesh->GetFieldData(), "EnclosedVolume", 0)));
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
