// SPDX-License-Identifier: BSD-3-Clause
// Regression images (baselines in Testing/Baselines, inspected when made), empty-space
// skipping that must never change the result, depth compositing with polygonal geometry in
// both directions, and bad input that must be refused with a message.
#include "FiberRenderHelpers.h"
#include "FiberTestHelpers.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkUnsignedCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkShaderProperty.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

using fibertest::FiberScene;

namespace
{
// vtkTesting's image error: reruns give 0; see ChangedPolygonFailsTheBaseline for what a
// real change scores.
constexpr double ImageThreshold = 15.0;

void ExpectBaseline(FiberScene& scene, const std::string& name)
{
  scene.Render();
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/" + name + "-rendered.png");
  EXPECT_TRUE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(scene.MatchesBaseline(name, ImageThreshold)) << name;
}
}

TEST(FiberSurfaceRendering, PrismImage)
{
  FiberScene scene(vtkFiberTestVolume::PRISM, 48, 300, 300);
  ExpectBaseline(scene, "FiberPrism");
}

TEST(FiberSurfaceRendering, ChangedPolygonFailsTheBaseline)
{
  // The tolerance must catch a real change: the arrow head's notch vertex moved by 0.1 of
  // the 2-unit range (about 2 voxels).
  FiberScene scene(vtkFiberTestVolume::PRISM, 48, 300, 300);
  scene.Polygons->SetVertex(0, 2, 0.3, 0.0);
  scene.Render();
  EXPECT_FALSE(scene.MatchesBaseline("FiberPrism", ImageThreshold));
}

TEST(FiberSurfaceRendering, RevolutionImage)
{
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, 48, 300, 300);
  ExpectBaseline(scene, "FiberRevolution");
}

TEST(FiberSurfaceRendering, SpherePlaneImage)
{
  FiberScene scene(vtkFiberTestVolume::SPHERE_PLANE, 48, 300, 300);
  ExpectBaseline(scene, "FiberSpherePlane");
}

TEST(FiberSurfaceRendering, MolecularOrbitalThreePolygonsOneTranslucent)
{
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 48, 300, 300);
  ASSERT_EQ(scene.Polygons->GetNumberOfPolygons(), 3);
  ExpectBaseline(scene, "FiberMolecularOrbital");
}

TEST(FiberSurfaceRendering, OpenPolylineImage)
{
  // An open zigzag over the Prism range: the fiber surface is a folded wall.
  FiberScene scene(vtkFiberTestVolume::PRISM, 48, 300, 300);
  scene.Polygons->RemoveAllPolygons();
  const double zigzag[] = { -0.7, -0.6, -0.2, 0.5, 0.2, -0.5, 0.7, 0.6 };
  const double color[4] = { 0.9, 0.8, 0.2, 1.0 };
  scene.Polygons->AddPolygon(zigzag, 4, false, color);
  ExpectBaseline(scene, "FiberOpenPolyline");
}

TEST(FiberSurfaceRendering, CubicBSplineAgainstLinearImage)
{
  // Coarse data (12^3) where trilinear reconstruction shows its cell facets and the
  // B-spline is smooth (and slightly shrunk: it approximates rather than interpolates).
  FiberScene linear(vtkFiberTestVolume::SPHERE_PLANE, 12, 300, 300);
  ExpectBaseline(linear, "FiberSpherePlaneLinear12");
  FiberScene bspline(vtkFiberTestVolume::SPHERE_PLANE, 12, 300, 300);
  bspline.Mapper->SetInterpolationToCubicBSpline();
  ExpectBaseline(bspline, "FiberSpherePlaneBSpline12");
  // The outlines differ by a pixel or two, which vtkImageDifference forgives by design; that
  // the B-spline really is another surface is asserted on depths in
  // FiberSurfaceAccuracy.CubicBSplineAgainstReferenceTracer.
}

TEST(FiberSurfaceRendering, SceneLightsShadeTheSurface)
{
  // One scene light from the camera's right, then one from its left: the lit side of the
  // sphere-shell must follow it.
  auto sideBrightness = [](double side, double* left, double* right) {
    FiberScene scene(vtkFiberTestVolume::SPHERE_PLANE, 32, 160, 160);
    scene.Renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    double right3[3], forward[3], up[3];
    camera->GetViewUp(up);
    camera->GetDirectionOfProjection(forward);
    vtkMath::Cross(forward, up, right3);
    light->SetPosition(10 * side * right3[0], 10 * side * right3[1], 10 * side * right3[2]);
    light->SetFocalPoint(0, 0, 0);
    scene.Renderer->AddLight(light);
    scene.Render();
    const vtkSmartPointer<vtkDataArray> rgb = scene.CurrentBuffer(VTK_RGB);
    double sums[2] = { 0, 0 };
    for (int j = 0; j < 160; ++j)
      for (int i = 0; i < 160; ++i)
      {
        const vtkIdType id = j * 160 + i;
        // Light above the background's level (its RGB sum is 89).
        const double sum =
          rgb->GetComponent(id, 0) + rgb->GetComponent(id, 1) + rgb->GetComponent(id, 2);
        sums[i < 80 ? 0 : 1] += std::max(0.0, sum - 100.0);
      }
    *left = sums[0];
    *right = sums[1];
  };
  double left1, right1, left2, right2;
  sideBrightness(+1.0, &left1, &right1);
  sideBrightness(-1.0, &left2, &right2);
  // Moving the light from the right to the left moves the brightness with it (the surface
  // itself is not symmetric, so compare the two renders rather than the halves).
  EXPECT_GT(right1, 1.5 * right2);
  EXPECT_GT(left2, 1.5 * left1);
}

TEST(FiberSurfaceRendering, EditsCostOnlyWhatTheyChange)
{
  FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 32, 96, 96);
  scene.Render();
  const int sdf = scene.Mapper->GetDistanceFieldBuildCount();
  const int macrocells = scene.Mapper->GetMacrocellBuildCount();
  const vtkMTimeType mapperTime = scene.Mapper->GetMTime();
  const vtkMTimeType shaderTime = scene.Volume->GetShaderProperty()->GetShaderMTime();
  EXPECT_EQ(sdf, 1);
  EXPECT_EQ(macrocells, 1);

  // A camera move: nothing to rebuild.
  scene.Renderer->GetActiveCamera()->Azimuth(10.0);
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetDistanceFieldBuildCount(), sdf);
  EXPECT_EQ(scene.Mapper->GetMacrocellBuildCount(), macrocells);

  // A polygon edit, a colour change and uniform-only parameters: one SDF rebuild, no
  // macrocells, and neither the mapper nor the shader property modified (either would make
  // the base class rebuild the shader).
  double v[2];
  scene.Polygons->GetVertex(0, 1, v);
  scene.Polygons->SetVertex(0, 1, v[0] + 0.05, v[1]);
  scene.Polygons->SetColor(1, 0.2, 0.9, 0.2, 1.0);
  scene.Mapper->SetSegmentSize(0.5);
  scene.Mapper->SetGuaranteedHits(true);
  scene.Mapper->SetExactDistance(false);
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetDistanceFieldBuildCount(), sdf + 1);
  EXPECT_EQ(scene.Mapper->GetMacrocellBuildCount(), macrocells);
  EXPECT_EQ(scene.Mapper->GetMTime(), mapperTime);
  EXPECT_EQ(scene.Volume->GetShaderProperty()->GetShaderMTime(), shaderTime);

  // New data: the macrocells are rebuilt, with progress from 0 to 1 (the mapper is a
  // vtkAlgorithm: ParaView's progress observers see it).
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> progressObserver;
  progressObserver->SetClientData(&progress);
  progressObserver->SetCallback([](vtkObject*, unsigned long, void* data, void* call) {
    static_cast<std::vector<double>*>(data)->push_back(*static_cast<double*>(call));
  });
  scene.Mapper->AddObserver(vtkCommand::ProgressEvent, progressObserver);
  scene.Source->SetDimensions(24, 24, 24);
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetMacrocellBuildCount(), macrocells + 1);
  ASSERT_GE(progress.size(), 2u);
  EXPECT_EQ(progress.front(), 0.0);
  EXPECT_EQ(progress.back(), 1.0);
}

TEST(FiberSurfaceRendering, SkippingNeverChangesTheSurface)
{
  for (bool guaranteed : { false, true })
  {
    FiberScene scene(vtkFiberTestVolume::MOLECULAR_ORBITAL, 40, 160, 160);
    scene.Mapper->SetGuaranteedHits(guaranteed);
    scene.Mapper->SetSkipEmptySpace(true);
    scene.Render();
    const std::vector<double> skipped = scene.RenderedDistances();
    scene.Mapper->SetSkipEmptySpace(false);
    scene.Render();
    const std::vector<double> walked = scene.RenderedDistances();
    std::size_t hits = 0, differ = 0;
    for (std::size_t i = 0; i < walked.size(); ++i)
    {
      hits += std::isfinite(walked[i]);
      const bool same = std::isfinite(walked[i]) == std::isfinite(skipped[i]) &&
        (!std::isfinite(walked[i]) || std::abs(walked[i] - skipped[i]) < 1e-4);
      differ += !same;
    }
    EXPECT_GT(hits, 2000u);
    // Both sample the same grid; the only difference is where the refinement bracket ends
    // at the border of a skipped macrocell.
    EXPECT_EQ(differ, 0u) << (guaranteed ? "guaranteed" : "fixed") << " mode";
  }
}

TEST(FiberSurfaceRendering, DepthCompositesWithPolygonalGeometryBothWays)
{
  // A sphere that pokes through the Revolution vase: in some pixels the sphere is in front,
  // in others the fiber surface. The combined depth must be the nearer of the two.
  auto addSphere = [](FiberScene& scene) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.62, -0.2, -0.1);
    sphere->SetRadius(0.32);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(48);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.9, 0.9);
    scene.Renderer->AddActor(actor);
  };
  FiberScene surfaceOnly(vtkFiberTestVolume::REVOLUTION, 48, 200, 200);
  surfaceOnly.Render();
  const std::vector<double> surface = surfaceOnly.RenderedDistances();

  FiberScene sphereOnly(vtkFiberTestVolume::REVOLUTION, 48, 200, 200);
  sphereOnly.Polygons->RemoveAllPolygons();
  addSphere(sphereOnly);
  sphereOnly.Render();
  const std::vector<double> sphere = sphereOnly.RenderedDistances();

  FiberScene both(vtkFiberTestVolume::REVOLUTION, 48, 200, 200);
  addSphere(both);
  both.Render();
  const std::vector<double> combined = both.RenderedDistances();

  std::size_t sphereInFront = 0, surfaceInFront = 0, wrong = 0;
  for (std::size_t i = 0; i < combined.size(); ++i)
  {
    const double nearer = std::min(surface[i], sphere[i]);
    if (std::isfinite(surface[i]) && std::isfinite(sphere[i]))
    {
      (sphere[i] < surface[i] ? sphereInFront : surfaceInFront) += 1;
    }
    const bool ok =
      std::isfinite(nearer) ? std::abs(combined[i] - nearer) < 1e-3 : !std::isfinite(combined[i]);
    wrong += !ok;
  }
  EXPECT_GT(sphereInFront, 200u);
  EXPECT_GT(surfaceInFront, 200u);
  // Silhouette pixels where the two depths are within the depth buffer's resolution of
  // each other may go either way.
  EXPECT_LE(wrong, combined.size() / 500);
  both.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/FiberWithSphere-rendered.png");
  EXPECT_TRUE(both.MatchesBaseline("FiberWithSphere", ImageThreshold));
}

TEST(FiberSurfaceRendering, BadInputIsReportedAndNothingIsDrawn)
{
  FiberScene scene(vtkFiberTestVolume::PRISM, 16, 64, 64);
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  scene.Mapper->SetFiberArray2("nope");
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(messages->ErrorContains("no point array named 'nope'"));

  // Cell data only.
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(5, 5, 5);
  vtkNew<vtkDoubleArray> c1, c2;
  c1->SetName("f1");
  c2->SetName("f2");
  c1->SetNumberOfTuples(cells->GetNumberOfCells());
  c2->SetNumberOfTuples(cells->GetNumberOfCells());
  c1->FillValue(1.0);
  c2->FillValue(2.0);
  cells->GetCellData()->AddArray(c1);
  cells->GetCellData()->AddArray(c2);
  scene.Mapper->SetInputData(cells);
  scene.Mapper->SetFiberArray2("f2");
  scene.Render();
  EXPECT_TRUE(messages->ErrorContains("'f1' is a cell array, not a point array"));

  // A 3-component array.
  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(5, 5, 5);
  vtkNew<vtkDoubleArray> v, s;
  v->SetName("f1");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(125);
  v->FillValue(0.5);
  s->SetName("f2");
  s->SetNumberOfTuples(125);
  s->FillValue(0.5);
  vectors->GetPointData()->AddArray(v);
  vectors->GetPointData()->AddArray(s);
  scene.Mapper->SetInputData(vectors);
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(messages->ErrorContains("point array 'f1' has 3 components"));

  // Arrays shorter or longer than the grid, and empty (a broken reader): refused with both
  // lengths before anything reads them (the release build used to crash in the macrocells).
  for (const vtkIdType length : { vtkIdType(1000), vtkIdType(2 * 16 * 16 * 16), vtkIdType(0) })
  {
    vtkNew<vtkImageData> broken;
    broken->SetDimensions(16, 16, 16);
    vtkNew<vtkFloatArray> a1, a2;
    a1->SetName("f1");
    a2->SetName("f2");
    a1->SetNumberOfTuples(length);
    a2->SetNumberOfTuples(16 * 16 * 16);
    a1->FillValue(0.25f);
    a2->FillValue(0.5f);
    broken->GetPointData()->AddArray(a1);
    broken->GetPointData()->AddArray(a2);
    scene.Mapper->SetInputData(broken);
    scene.Render();
    EXPECT_FALSE(scene.Mapper->GetLastInputValid());
    EXPECT_TRUE(messages->ErrorContains("point array 'f1' holds " + std::to_string(length) +
      " values but the dataset has 4096 points"))
      << length;
  }
  // A grid whose point count overflows 32 bits, with 8-value arrays.
  vtkNew<vtkImageData> huge;
  huge->SetDimensions(2048, 2048, 2048);
  vtkNew<vtkFloatArray> h1, h2;
  h1->SetName("f1");
  h2->SetName("f2");
  h1->SetNumberOfTuples(8);
  h2->SetNumberOfTuples(8);
  h1->FillValue(0.0f);
  h2->FillValue(1.0f);
  huge->GetPointData()->AddArray(h1);
  huge->GetPointData()->AddArray(h2);
  scene.Mapper->SetInputData(huge);
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(messages->ErrorContains(
    "point array 'f1' holds 8 values but the dataset has 8589934592 points"));

  // A flat (1 x N x M) volume.
  vtkNew<vtkFiberTestVolume> flat;
  flat->SetDimensions(1, 8, 8);
  scene.Mapper->SetInputConnection(flat->GetOutputPort());
  scene.Render();
  EXPECT_TRUE(messages->ErrorContains("at least 2 points along each axis"));

  // Too many polygons: drawn up to the limit, with a warning naming the rest.
  scene.Mapper->SetInputConnection(scene.Source->GetOutputPort());
  scene.Polygons->RemoveAllPolygons();
  for (int p = 0; p < vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons + 2; ++p)
  {
    const double square[] = { -0.9 + 0.2 * p, -0.5, -0.8 + 0.2 * p, -0.5, -0.8 + 0.2 * p, 0.5,
      -0.9 + 0.2 * p, 0.5 };
    scene.Polygons->AddPolygon(square, 4, true);
  }
  scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastInputValid());
  EXPECT_TRUE(messages->WarningContains("polygons 4 to 5 are not drawn"));
  // One too many: the one left out is named alone.
  scene.Polygons->RemovePolygon(5);
  scene.Render();
  EXPECT_TRUE(
    messages->WarningContains("5 control polygons given; this mapper draws at most 4 (0 to 3), "
                              "polygon 4 is not drawn"));

  // An invalid polygon is reported (through the mapper) and simply not drawn.
  const double line[] = { -0.5, 0.0, 0.0, 0.0, 0.5, 0.0 };
  scene.Polygons->RemoveAllPolygons();
  scene.Polygons->AddPolygon(line, 3, true);
  scene.Render();
  EXPECT_TRUE(messages->WarningContains("polygon 0 is ignored: a closed polygon has zero area"));
}

TEST(FiberSurfaceRendering, ColorByAPointArrayThroughTheLookupTable)
{
  // Colour by f2 (= z on the Revolution vase) with a blue-to-red table over [-1, 1]: the
  // lighting scales red and blue alike and the specular term adds to both, so a pixel is
  // redder than blue exactly where the hit's z is above 0. The hit's z comes from the depth.
  FiberScene scene(vtkFiberTestVolume::REVOLUTION, 48, 240, 240);
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0); // blue to red
  table->SetSaturationRange(1.0, 1.0);
  table->SetValueRange(1.0, 1.0);
  table->SetTableRange(-1.0, 1.0);
  table->Build();
  scene.Mapper->SetColorArray("f2");
  scene.Mapper->SetColorLookupTable(table);
  scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastColorByArray());
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/FiberColorByF2.png");
  const std::vector<double> distances = scene.RenderedDistances();
  const vtkSmartPointer<vtkDataArray> rgb = scene.CurrentBuffer(VTK_RGB);
  const fibersurfaces::TracerCamera camera = scene.TracerCamera();
  std::size_t checked = 0, agreeing = 0;
  for (int j = 0; j < 240; ++j)
  {
    for (int i = 0; i < 240; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * 240 + i;
      if (!std::isfinite(distances[p]))
      {
        continue;
      }
      fibersurfaces::Vec3 o, d;
      camera.Ray(i + 0.5, j + 0.5, 240, 240, o, d);
      const double z = o[2] + distances[p] * d[2];
      if (std::abs(z) < 0.1)
      {
        continue;
      }
      const double redMinusBlue = rgb->GetComponent(p, 0) - rgb->GetComponent(p, 2);
      ++checked;
      agreeing += (redMinusBlue > 0.0) == (z > 0.0);
    }
  }
  std::printf("colour by f2: %zu pixels checked, %zu with the table's side of the range\n", checked,
    agreeing);
  EXPECT_GT(checked, 5000u);
  EXPECT_GE(agreeing, 0.995 * checked);

  // A missing array: a warning, and the polygons' colours.
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(scene.Mapper);
  scene.Mapper->SetColorArray("nothing");
  scene.Render();
  EXPECT_TRUE(messages->WarningContains("no point array"));
  EXPECT_FALSE(scene.Mapper->GetLastColorByArray());
  // Back to solid colour: the baseline of RevolutionImage (same scene at 300^2).
  scene.Mapper->SetColorArray(nullptr);
  scene.Window->SetSize(300, 300);
  ExpectBaseline(scene, "FiberRevolution");
}
