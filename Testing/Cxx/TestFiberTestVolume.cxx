// SPDX-License-Identifier: BSD-3-Clause
#include "FiberTestFunctions.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberTestVolume.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = fibersurfaces;

TEST(TestVolume, ClosedFormsOfTheSimplePresets)
{
  const double p[3] = { 0.3, -0.4, 0.5 };
  double f[2];
  fs::EvaluateTestPreset(fs::TestPreset::Prism, p, f);
  EXPECT_EQ(f[0], 0.3);
  EXPECT_EQ(f[1], -0.4);
  fs::EvaluateTestPreset(fs::TestPreset::Revolution, p, f);
  EXPECT_DOUBLE_EQ(f[0], 0.5);
  EXPECT_EQ(f[1], 0.5);
  fs::EvaluateTestPreset(fs::TestPreset::SpherePlane, p, f);
  EXPECT_DOUBLE_EQ(f[0], 0.5);
  EXPECT_EQ(f[1], 0.3);
  // Marschner-Lobb at the origin: (1 - 0 + 0.25 * (1 + cos(12 pi))) / 2.5 = 1.5 / 2.5.
  const double origin[3] = { 0, 0, 0 };
  fs::EvaluateTestPreset(fs::TestPreset::MarschnerLobb, origin, f);
  EXPECT_NEAR(f[0], 0.6, 1e-12);
  EXPECT_NEAR(f[1], 0.6, 1e-12);
}

TEST(TestVolume, EveryPresetSamplesItsFunctionAndShipsValidPolygons)
{
  for (int preset = 0; preset < fs::NumberOfTestPresets; ++preset)
  {
    vtkNew<vtkFiberTestVolume> source;
    source->SetPreset(preset);
    source->SetDimensions(9, 7, 5);
    source->Update();
    vtkImageData* image = source->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    ASSERT_EQ(dims[0], 9);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[0], -1.0);
    EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 2.0 / 6.0);
    vtkDataArray* f1 = image->GetPointData()->GetArray("f1");
    vtkDataArray* f2 = image->GetPointData()->GetArray("f2");
    ASSERT_NE(f1, nullptr);
    ASSERT_NE(f2, nullptr);
    EXPECT_EQ(f1->GetDataType(), VTK_FLOAT);
    for (vtkIdType id : { vtkIdType(0), vtkIdType(100), image->GetNumberOfPoints() - 1 })
    {
      double p[3], f[2];
      image->GetPoint(id, p);
      fs::EvaluateTestPreset(static_cast<fs::TestPreset>(preset), p, f);
      EXPECT_NEAR(f1->GetTuple1(id), f[0], 1e-6 * (1 + std::abs(f[0])));
      EXPECT_NEAR(f2->GetTuple1(id), f[1], 1e-6 * (1 + std::abs(f[1])));
    }
    // Non-trivial fields: both have a real range.
    EXPECT_GT(f1->GetRange()[1] - f1->GetRange()[0], 1e-3) << source->GetPresetName();
    EXPECT_GT(f2->GetRange()[1] - f2->GetRange()[0], 1e-3) << source->GetPresetName();

    vtkNew<vtkFiberPolygonSet> polygons;
    source->GetDefaultPolygons(polygons);
    ASSERT_GE(polygons->GetNumberOfPolygons(), 1) << source->GetPresetName();
    for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
    {
      EXPECT_TRUE(polygons->IsValid(p)) << source->GetPresetName() << " polygon " << p;
    }
  }
}

TEST(TestVolume, MolecularOrbitalHasThreePolygonsOneTranslucent)
{
  vtkNew<vtkFiberTestVolume> source;
  source->SetPresetToMolecularOrbital();
  vtkNew<vtkFiberPolygonSet> polygons;
  source->GetDefaultPolygons(polygons);
  ASSERT_EQ(polygons->GetNumberOfPolygons(), 3);
  int translucent = 0;
  for (int p = 0; p < 3; ++p)
  {
    double rgba[4];
    polygons->GetColor(p, rgba);
    translucent += rgba[3] < 1.0;
  }
  EXPECT_EQ(translucent, 1);
}

TEST(TestVolume, NamesDoubleOutputThinAxesAndSubExtents)
{
  vtkNew<vtkFiberTestVolume> source;
  EXPECT_TRUE(source->SetPresetByName("sphere-plane"));
  EXPECT_EQ(source->GetPreset(), vtkFiberTestVolume::SPHERE_PLANE);
  EXPECT_STREQ(source->GetPresetName(), "Sphere-Plane");
  fs::TestPreset preset;
  EXPECT_TRUE(fs::TestPresetFromName("MarschnerLobb", &preset));
  EXPECT_EQ(preset, fs::TestPreset::MarschnerLobb);
  EXPECT_FALSE(fs::TestPresetFromName("Klein bottle", &preset));

  source->SetOutputScalarType(VTK_DOUBLE);
  source->SetDimensions(1, 4, 3);
  source->Update();
  vtkImageData* image = source->GetOutput();
  EXPECT_EQ(image->GetPointData()->GetArray("f1")->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(image->GetOrigin()[0], 0.0); // a single-point axis sits at 0
  EXPECT_EQ(image->GetNumberOfPoints(), 12);

  // Only the requested piece is generated.
  source->SetDimensions(8, 8, 8);
  source->UpdateInformation();
  const int piece[6] = { 0, 7, 0, 7, 4, 7 };
  source->UpdateExtent(piece);
  int extent[6];
  source->GetOutput()->GetExtent(extent);
  EXPECT_EQ(extent[4], 4);
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 8 * 8 * 4);
  double p[3], f[2];
  source->GetOutput()->GetPoint(0, p);
  EXPECT_NEAR(p[2], -1.0 + 4 * 2.0 / 7, 1e-12);
  fs::EvaluateTestPreset(fs::TestPreset::SpherePlane, p, f);
  EXPECT_NEAR(source->GetOutput()->GetPointData()->GetArray("f1")->GetTuple1(0), f[0], 1e-12);
}
