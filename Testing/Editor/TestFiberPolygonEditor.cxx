// SPDX-License-Identifier: BSD-3-Clause
// The control polygon editor (vtkFiberHistogramChart + vtkFiberPolygonEditorItem) driven by
// synthetic mouse and key events through a vtkContextView's interactor, as a user would.
// Expected polygon coordinates are computed here from the chart axes' screen <-> data
// mapping (axis end points and range), independently of the item's own mapping code.
#include "FiberTestHelpers.h"
#include "vtkFiberHistogramChart.h"
#include "vtkFiberJointHistogram.h"
#include "vtkFiberPolygonEditorItem.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkFiberTestVolume.h"

#include "vtkAxis.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkContextInteractorStyle.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlotHistogram2D.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include "vtkTooltipItem.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
constexpr int Width = 500, Height = 400;

// Two polygons over the Prism histogram (f = (x, y) over [-1, 1]^2): a square and a triangle.
const double Square[] = { -0.6, -0.6, 0.0, -0.6, 0.0, 0.0, -0.6, 0.0 };
const double Triangle[] = { 0.2, 0.2, 0.8, 0.3, 0.5, 0.8 };
const double Blue[4] = { 0.15, 0.45, 0.95, 1.0 };
const double Orange[4] = { 0.95, 0.45, 0.1, 1.0 };

/// Counts the events an object fires.
struct EventCounter
{
  int Modified = 0, Start = 0, End = 0, Selection = 0;
  void* LastCallData = nullptr;
  vtkNew<vtkCallbackCommand> Command;

  void Attach(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* client, void* call) {
      auto* self = static_cast<EventCounter*>(client);
      if (event == vtkFiberPolygonEditorItem::PolygonsModifiedEvent)
      {
        ++self->Modified;
        self->LastCallData = call;
      }
      self->Start += event == vtkCommand::StartInteractionEvent;
      self->End += event == vtkCommand::EndInteractionEvent;
      self->Selection += event == vtkCommand::SelectionChangedEvent;
    });
    object->AddObserver(vtkFiberPolygonEditorItem::PolygonsModifiedEvent, this->Command);
    object->AddObserver(vtkCommand::StartInteractionEvent, this->Command);
    object->AddObserver(vtkCommand::EndInteractionEvent, this->Command);
    object->AddObserver(vtkCommand::SelectionChangedEvent, this->Command);
  }
};

/// A chart of the Prism histogram in an offscreen context view, with events sent through the
/// view's interactor and context interactor style (the path a real mouse takes).
struct EditorScene
{
  vtkNew<vtkFiberTestVolume> Volume;
  vtkNew<vtkFiberJointHistogram> Histogram;
  vtkNew<vtkContextView> View;
  vtkNew<vtkGenericRenderWindowInteractor> Interactor; // makes no X calls of its own
  vtkNew<vtkContextInteractorStyle> Style;
  vtkNew<vtkFiberHistogramChart> Chart;
  vtkFiberPolygonEditorItem* Editor = nullptr;

  explicit EditorScene(bool withHistogram = true)
  {
    this->Volume->SetPresetToPrism();
    this->Volume->SetDimensions(32, 32, 32);
    this->Histogram->SetInputConnection(this->Volume->GetOutputPort());
    this->Histogram->SetNumberOfBins(32, 32);
    this->View->SetInteractor(this->Interactor);
    this->Style->SetScene(this->View->GetScene());
    this->Interactor->SetInteractorStyle(this->Style);
    vtkRenderWindow* window = this->View->GetRenderWindow();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(Width, Height);
    this->View->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    this->View->GetScene()->AddItem(this->Chart);
    this->Editor = this->Chart->GetPolygonEditor();
    this->Editor->AddPolygon(Square, 4, true, Blue);
    this->Editor->AddPolygon(Triangle, 3, true, Orange);
    this->Chart->SetFieldNames("f1", "f2");
    if (withHistogram)
    {
      this->Histogram->Update();
      this->Chart->SetHistogram(this->Histogram->GetOutput());
    }
    this->Render();
  }

  void Render() { this->View->Render(); }

  // The screen <-> data mapping of the chart's axes (linear axes).
  static double ToScreen(vtkAxis* axis, int c, double v)
  {
    const double p1 = axis->GetPoint1()[c], p2 = axis->GetPoint2()[c];
    return p1 + (v - axis->GetMinimum()) / (axis->GetMaximum() - axis->GetMinimum()) * (p2 - p1);
  }
  /// Data units per screen pixel along axis c (0: bottom, 1: left).
  double UnitsPerPixel(int c)
  {
    vtkAxis* axis = this->Axis(c);
    return (axis->GetMaximum() - axis->GetMinimum()) /
      (axis->GetPoint2()[c] - axis->GetPoint1()[c]);
  }
  vtkAxis* Axis(int c) { return this->Chart->GetAxis(c == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT); }
  /// The nearest whole pixel of data point (v1, v2).
  void Pixel(double v1, double v2, int& x, int& y)
  {
    x = static_cast<int>(std::lround(ToScreen(this->Axis(0), 0, v1)));
    y = static_cast<int>(std::lround(ToScreen(this->Axis(1), 1, v2)));
  }
  double ToData(int c, double screen)
  {
    vtkAxis* axis = this->Axis(c);
    return axis->GetMinimum() + (screen - axis->GetPoint1()[c]) * this->UnitsPerPixel(c);
  }

  void Send(
    unsigned long event, int x, int y, bool ctrl = false, bool shift = false, int repeat = 0)
  {
    this->Interactor->SetEventInformation(x, y, ctrl ? 1 : 0, shift ? 1 : 0, 0, repeat, nullptr);
    this->Interactor->InvokeEvent(event);
  }
  void Drag(int x0, int y0, int x1, int y1, bool shift = false, int steps = 4)
  {
    this->Send(vtkCommand::LeftButtonPressEvent, x0, y0, false, shift);
    for (int s = 1; s <= steps; ++s)
    {
      this->Send(vtkCommand::MouseMoveEvent, x0 + (x1 - x0) * s / steps, y0 + (y1 - y0) * s / steps,
        false, shift);
    }
    this->Send(vtkCommand::LeftButtonReleaseEvent, x1, y1, false, shift);
    this->Render();
  }
  void Click(int x, int y)
  {
    this->Send(vtkCommand::LeftButtonPressEvent, x, y);
    this->Send(vtkCommand::LeftButtonReleaseEvent, x, y);
  }
  void DoubleClick(int x, int y)
  {
    this->Click(x, y);
    this->Send(vtkCommand::LeftButtonPressEvent, x, y, false, false, 1);
    this->Send(vtkCommand::LeftButtonReleaseEvent, x, y, false, false, 1);
    this->Render();
  }
  void Key(char code, const char* symbol, int x, int y)
  {
    this->Interactor->SetEventInformation(x, y, 0, 0, code, 0, symbol);
    this->Interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    this->Render();
  }
  void Wheel(int x, int y, bool forward, bool ctrl = false)
  {
    this->Send(forward ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent,
      x, y, ctrl);
    this->Render();
  }
  void Vertex(int p, int v, double xy[2]) { this->Editor->GetPolygons()->GetVertex(p, v, xy); }
  /// Does the window show what Testing/Baselines/<name>.png shows (within `threshold`)?
  bool MatchesBaseline(const std::string& name, double threshold)
  {
    vtkNew<vtkTesting> testing;
    const std::string baseline = std::string(FIBERSURFACES_BASELINE_DIR) + "/" + name + ".png";
    if (!vtksys::SystemTools::FileExists(baseline, true))
    {
      // vtkTesting would quietly make the missing baseline from this image.
      ADD_FAILURE() << "missing baseline " << baseline;
      return false;
    }
    testing->AddArgument("-V");
    testing->AddArgument(baseline.c_str());
    testing->AddArgument("-T");
    testing->AddArgument(FIBERSURFACES_TEMPORARY_DIR);
    testing->SetRenderWindow(this->View->GetRenderWindow());
    const bool passed = testing->RegressionTest(threshold) == vtkTesting::PASSED;
    this->LastImageError = testing->GetImageDifference();
    return passed;
  }
  void SavePNG(const std::string& path)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->View->GetRenderWindow());
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(path.c_str());
    writer->Write();
  }
  /// The window's RGB at pixel (x, y), 0..255.
  std::array<double, 3> PixelAt(int x, int y)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->View->GetRenderWindow());
    grab->ReadFrontBufferOff();
    grab->Update();
    std::array<double, 3> rgb;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = grab->GetOutput()->GetScalarComponentAsDouble(x, y, 0, c);
    }
    return rgb;
  }
  double LastImageError = -1.0;
};

// A small fraction of a pixel, in data units: the expected positions are exact up to
// floating point.
double Tolerance(EditorScene& scene, int c)
{
  return 1e-6 * std::abs(scene.UnitsPerPixel(c));
}
} // namespace

TEST(FiberPolygonEditor, ChartShowsTheHistogramRangesInDataUnits)
{
  EditorScene scene;
  // ResetView: the Prism range [-1, 1] (the polygons lie inside) plus the 3% margin.
  EXPECT_NEAR(scene.Axis(0)->GetMinimum(), -1.06, 1e-9);
  EXPECT_NEAR(scene.Axis(0)->GetMaximum(), 1.06, 1e-9);
  EXPECT_NEAR(scene.Axis(1)->GetMinimum(), -1.06, 1e-9);
  EXPECT_STREQ(scene.Axis(0)->GetTitle().c_str(), "f1");
  // The plot rectangle is the scene minus the default margins (75, 60, 130, 45).
  EXPECT_FLOAT_EQ(scene.Axis(0)->GetPoint1()[0], 75.f);
  EXPECT_FLOAT_EQ(scene.Axis(0)->GetPoint2()[0], Width - 130.f);
  EXPECT_FLOAT_EQ(scene.Axis(1)->GetPoint1()[1], 60.f);
  EXPECT_FLOAT_EQ(scene.Axis(1)->GetPoint2()[1], Height - 45.f);
  // The item's mapping agrees with the axes'.
  const double data[2] = { 0.25, -0.5 };
  double screen[2];
  ASSERT_TRUE(scene.Editor->DataToScene(data, screen));
  EXPECT_NEAR(screen[0], EditorScene::ToScreen(scene.Axis(0), 0, 0.25), 1e-9);
  EXPECT_NEAR(screen[1], EditorScene::ToScreen(scene.Axis(1), 1, -0.5), 1e-9);
}

TEST(FiberPolygonEditor, DragVertex)
{
  EditorScene scene;
  EventCounter events;
  events.Attach(scene.Editor);
  int x, y;
  scene.Pixel(0.0, -0.6, x, y); // square vertex 1
  const double dx = 30, dy = 20;
  scene.Drag(x, y, x + 30, y + 20);

  // The vertex follows the cursor from where it was: v + delta * units per pixel.
  double v[2];
  scene.Vertex(0, 1, v);
  EXPECT_NEAR(v[0], 0.0 + dx * scene.UnitsPerPixel(0), Tolerance(scene, 0));
  EXPECT_NEAR(v[1], -0.6 + dy * scene.UnitsPerPixel(1), Tolerance(scene, 1));
  scene.Vertex(0, 0, v); // the others stay
  EXPECT_DOUBLE_EQ(v[0], -0.6);
  EXPECT_DOUBLE_EQ(v[1], -0.6);
  scene.Vertex(1, 0, v);
  EXPECT_DOUBLE_EQ(v[0], 0.2);
  EXPECT_EQ(scene.Editor->GetSelectedPolygon(), 0);
  EXPECT_EQ(scene.Editor->GetSelectedVertex(), 1);
  EXPECT_EQ(events.Modified, 4); // one per move
  EXPECT_EQ(events.LastCallData, scene.Editor->GetPolygons());
  EXPECT_EQ(events.Start, 1);
  EXPECT_EQ(events.End, 1);
}

TEST(FiberPolygonEditor, DragPolygonFromInsideAndFromAnEdge)
{
  EditorScene scene;
  int x, y;
  scene.Pixel(-0.3, -0.3, x, y); // inside the square
  scene.Drag(x, y, x - 15, y + 25);
  for (int v = 0; v < 4; ++v)
  {
    double xy[2];
    scene.Vertex(0, v, xy);
    EXPECT_NEAR(xy[0], Square[2 * v] - 15 * scene.UnitsPerPixel(0), Tolerance(scene, 0));
    EXPECT_NEAR(xy[1], Square[2 * v + 1] + 25 * scene.UnitsPerPixel(1), Tolerance(scene, 1));
  }
  double t[2];
  scene.Vertex(1, 0, t);
  EXPECT_DOUBLE_EQ(t[0], 0.2); // the triangle stays

  // On the triangle's first edge (not on a vertex): the triangle moves.
  scene.Pixel(0.5, 0.25, x, y);
  scene.Drag(x, y, x + 10, y - 10);
  for (int v = 0; v < 3; ++v)
  {
    double xy[2];
    scene.Vertex(1, v, xy);
    EXPECT_NEAR(xy[0], Triangle[2 * v] + 10 * scene.UnitsPerPixel(0), Tolerance(scene, 0));
    EXPECT_NEAR(xy[1], Triangle[2 * v + 1] - 10 * scene.UnitsPerPixel(1), Tolerance(scene, 1));
  }
}

TEST(FiberPolygonEditor, InsertVertexByDoubleClickOnAnEdge)
{
  EditorScene scene;
  int x, y;
  scene.Pixel(-0.3, -0.6, x, y); // the middle of the square's bottom edge (vertex 0 -> 1)
  scene.DoubleClick(x, y);
  auto* polygons = scene.Editor->GetPolygons();
  ASSERT_EQ(polygons->GetNumberOfVertices(0), 5);
  double v[2];
  scene.Vertex(0, 1, v);
  // The closest point of the (horizontal) edge to the clicked pixel.
  EXPECT_NEAR(v[0], scene.ToData(0, x), Tolerance(scene, 0));
  EXPECT_NEAR(v[1], -0.6, Tolerance(scene, 1));
  scene.Vertex(0, 2, v);
  EXPECT_DOUBLE_EQ(v[0], 0.0); // the old vertex 1 follows it
  EXPECT_EQ(scene.Editor->GetSelectedVertex(), 1);

  // The closing edge (vertex 3 -> 0) appends the vertex.
  scene.Pixel(-0.6, -0.2, x, y);
  scene.DoubleClick(x, y);
  ASSERT_EQ(polygons->GetNumberOfVertices(0), 6);
  scene.Vertex(0, 5, v);
  EXPECT_NEAR(v[0], -0.6, Tolerance(scene, 0));
  EXPECT_NEAR(v[1], scene.ToData(1, y), Tolerance(scene, 1));

  // A double click on empty space inserts nothing.
  scene.Pixel(0.9, -0.9, x, y);
  scene.DoubleClick(x, y);
  EXPECT_EQ(polygons->GetNumberOfVertices(0), 6);
  EXPECT_EQ(polygons->GetNumberOfVertices(1), 3);
}

TEST(FiberPolygonEditor, DeleteVertexByRightClickAndByKey)
{
  EditorScene scene;
  fibertest::MessageCollector* messages = fibertest::MessageCollector::New();
  messages->Attach(scene.Editor);
  auto* polygons = scene.Editor->GetPolygons();
  int x, y;
  scene.Pixel(0.0, 0.0, x, y); // square vertex 2
  scene.Send(vtkCommand::RightButtonPressEvent, x, y);
  scene.Send(vtkCommand::RightButtonReleaseEvent, x, y);
  ASSERT_EQ(polygons->GetNumberOfVertices(0), 3);
  double v[2];
  scene.Vertex(0, 2, v);
  EXPECT_DOUBLE_EQ(v[0], -0.6); // the old vertex 3
  EXPECT_DOUBLE_EQ(v[1], 0.0);

  // Now a triangle: a closed polygon keeps 3 vertices, with a warning.
  scene.Pixel(-0.6, -0.6, x, y);
  scene.Send(vtkCommand::RightButtonPressEvent, x, y);
  scene.Send(vtkCommand::RightButtonReleaseEvent, x, y);
  EXPECT_EQ(polygons->GetNumberOfVertices(0), 3);
  EXPECT_TRUE(messages->WarningContains("at least 3"));

  // Select the triangle's vertex 1 with a click, delete it with the Delete key after
  // adding a vertex (so that it may lose one).
  scene.Editor->GetPolygons()->InsertVertex(1, 3, 0.3, 0.7);
  scene.Pixel(0.8, 0.3, x, y);
  scene.Click(x, y);
  EXPECT_EQ(scene.Editor->GetSelectedPolygon(), 1);
  EXPECT_EQ(scene.Editor->GetSelectedVertex(), 1);
  scene.Key(127, "Delete", x, y);
  ASSERT_EQ(polygons->GetNumberOfVertices(1), 3);
  scene.Vertex(1, 1, v);
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 0.8);
  messages->Delete();
}

TEST(FiberPolygonEditor, WheelZoomsAboutTheCursorAndDragsFollowTheZoom)
{
  EditorScene scene;
  const int cx = 150, cy = 250; // somewhere inside the plot, off centre
  const double before[2] = { scene.ToData(0, cx), scene.ToData(1, cy) };
  const double upp[2] = { scene.UnitsPerPixel(0), scene.UnitsPerPixel(1) };
  scene.Wheel(cx, cy, true);                         // one notch in: ZoomStep 1.25
  EXPECT_NEAR(scene.ToData(0, cx), before[0], 1e-9); // the point under the cursor stays
  EXPECT_NEAR(scene.ToData(1, cy), before[1], 1e-9);
  EXPECT_NEAR(scene.UnitsPerPixel(0), upp[0] / 1.25, 1e-12);
  EXPECT_NEAR(scene.UnitsPerPixel(1), upp[1] / 1.25, 1e-12);

  // A drag after the zoom moves the vertex by the zoomed amount: 40 px at upp / 1.25.
  int x, y;
  scene.Pixel(-0.6, 0.0, x, y); // square vertex 3
  scene.Drag(x, y, x + 40, y - 12);
  double v[2];
  scene.Vertex(0, 3, v);
  EXPECT_NEAR(v[0], -0.6 + 40 * upp[0] / 1.25, Tolerance(scene, 0));
  EXPECT_NEAR(v[1], 0.0 - 12 * upp[1] / 1.25, Tolerance(scene, 1));

  // Zooming back out restores the scale; the polygons do not change.
  const auto triplets = scene.Editor->GetPolygons()->GetTriplets();
  scene.Wheel(cx, cy, false);
  EXPECT_NEAR(scene.UnitsPerPixel(0), upp[0], 1e-12);
  EXPECT_EQ(scene.Editor->GetPolygons()->GetTriplets(), triplets);
}

TEST(FiberPolygonEditor, ShiftDragPansTheViewNotThePolygon)
{
  EditorScene scene;
  const double lo = scene.Axis(0)->GetMinimum(), lo2 = scene.Axis(1)->GetMinimum();
  const double upp[2] = { scene.UnitsPerPixel(0), scene.UnitsPerPixel(1) };
  const auto triplets = scene.Editor->GetPolygons()->GetTriplets();
  int x, y;
  scene.Pixel(-0.3, -0.3, x, y); // inside the square
  scene.Drag(x, y, x + 20, y + 10, /*shift=*/true);
  EXPECT_EQ(scene.Editor->GetPolygons()->GetTriplets(), triplets);
  // The view moved with the cursor: what was under it is still under it.
  // (vtkChartXY pans through its float plot transform: exact to ~1e-9 here.)
  EXPECT_NEAR(scene.Axis(0)->GetMinimum(), lo - 20 * upp[0], 1e-7);
  EXPECT_NEAR(scene.Axis(1)->GetMinimum(), lo2 - 10 * upp[1], 1e-7);

  // A plain drag on empty space pans too.
  scene.Pixel(0.9, -0.9, x, y);
  const double lo3 = scene.Axis(0)->GetMinimum();
  scene.Drag(x, y, x - 10, y);
  EXPECT_NEAR(scene.Axis(0)->GetMinimum(), lo3 + 10 * upp[0], 1e-7);
  EXPECT_EQ(scene.Editor->GetPolygons()->GetTriplets(), triplets);
}

TEST(FiberPolygonEditor, ScaleAboutTheCentroidByCtrlWheelAndKeys)
{
  EditorScene scene;
  const double c[2] = { (0.2 + 0.8 + 0.5) / 3.0, (0.2 + 0.3 + 0.8) / 3.0 };
  int x, y;
  scene.Pixel(c[0], c[1], x, y); // inside the triangle
  const double lo = scene.Axis(0)->GetMinimum();
  scene.Wheel(x, y, true, /*ctrl=*/true);            // grow by ScaleStep 1.1
  EXPECT_DOUBLE_EQ(scene.Axis(0)->GetMinimum(), lo); // no zoom
  for (int v = 0; v < 3; ++v)
  {
    double xy[2];
    scene.Vertex(1, v, xy);
    EXPECT_NEAR(xy[0], c[0] + 1.1 * (Triangle[2 * v] - c[0]), 1e-12);
    EXPECT_NEAR(xy[1], c[1] + 1.1 * (Triangle[2 * v + 1] - c[1]), 1e-12);
  }
  // Select the square (click inside) and shrink it with '-' twice: factor 1 / 1.21.
  scene.Pixel(-0.3, -0.3, x, y);
  scene.Click(x, y);
  scene.Key('-', "minus", x, y);
  scene.Key('-', "minus", x, y);
  for (int v = 0; v < 4; ++v)
  {
    double xy[2];
    scene.Vertex(0, v, xy);
    EXPECT_NEAR(xy[0], -0.3 + (Square[2 * v] + 0.3) / 1.21, 1e-12);
    EXPECT_NEAR(xy[1], -0.3 + (Square[2 * v + 1] + 0.3) / 1.21, 1e-12);
  }
  // 'c' opens it (and an open polyline is not filled, so no inside pick any more).
  scene.Key('c', "c", x, y);
  EXPECT_FALSE(scene.Editor->GetPolygonClosed(0));
}

TEST(FiberPolygonEditor, PropertiesRoundTripAndUnchangedInputFiresNothing)
{
  EditorScene scene;
  EventCounter events;
  events.Attach(scene.Editor);
  vtkNew<vtkDoubleArray> triplets, colors;
  vtkNew<vtkIntArray> closed;
  scene.Editor->GetFiberPolygonProperties(triplets, colors, closed);
  ASSERT_EQ(triplets->GetNumberOfValues(), 3 * 7);
  EXPECT_EQ(triplets->GetValue(3 * 4), 1.0); // the triangle's first vertex has index 1
  EXPECT_EQ(triplets->GetValue(3 * 4 + 1), 0.2);
  ASSERT_EQ(colors->GetNumberOfValues(), 8);
  EXPECT_EQ(colors->GetValue(4), Orange[0]);
  ASSERT_EQ(closed->GetNumberOfValues(), 2);

  EXPECT_TRUE(scene.Editor->SetFromFiberPolygonProperties(triplets, colors, closed));
  EXPECT_EQ(events.Modified, 0);

  // (index, v1, v2): one open polyline of 2 vertices, as the representation would hold it.
  const std::vector<double> line = { 0, 0.1, 0.1, 0, 0.4, 0.9 };
  const std::vector<double> red = { 1, 0, 0, 0.5 };
  ASSERT_TRUE(scene.Editor->SetFromFiberPolygonProperties(line, red, { 0 }));
  EXPECT_EQ(events.Modified, 1);
  std::vector<double> t, c;
  std::vector<int> k;
  scene.Editor->GetFiberPolygonProperties(t, c, k);
  EXPECT_EQ(t, line);
  EXPECT_EQ(c, red);
  EXPECT_EQ(k, std::vector<int>{ 0 });

  fibertest::MessageCollector* messages = fibertest::MessageCollector::New();
  messages->Attach(scene.Editor);
  EXPECT_FALSE(scene.Editor->SetFromFiberPolygonProperties({ 0, 1 }, {}, {}));
  EXPECT_FALSE(scene.Editor->SetFromFiberPolygonProperties({ 1, 0, 0, 0, 1, 1 }, {}, {}));
  EXPECT_TRUE(messages->WarningContains("triplets"));
  EXPECT_TRUE(messages->WarningContains("must not go down"));
  scene.Editor->GetFiberPolygonProperties(t, c, k);
  EXPECT_EQ(t, line); // unchanged
  messages->Delete();
}

TEST(FiberPolygonEditor, ApiEditsFireOneEventEachAndKeepTheSelectionConsistent)
{
  EditorScene scene;
  EventCounter events;
  events.Attach(scene.Editor);
  const double third[] = { -0.9, 0.5, -0.5, 0.5, -0.7, 0.9 };
  EXPECT_EQ(scene.Editor->AddPolygon(third, 3, true, nullptr), 2);
  scene.Editor->SetSelection(2, 1);
  scene.Editor->SetPolygonColor(2, 0.1, 0.8, 0.1, 0.6);
  scene.Editor->SetPolygonColor(2, 0.1, 0.8, 0.1, 0.6); // unchanged: no event
  scene.Editor->TogglePolygonClosed(2);
  scene.Editor->ScalePolygon(2, 0.5);
  EXPECT_EQ(events.Modified, 4);
  // Removing a polygon before the selected one keeps the same polygon selected.
  scene.Editor->RemovePolygon(0);
  EXPECT_EQ(events.Modified, 5);
  EXPECT_EQ(scene.Editor->GetSelectedPolygon(), 1);
  EXPECT_EQ(scene.Editor->GetSelectedVertex(), 1);
  scene.Editor->RemovePolygon(1);
  EXPECT_EQ(scene.Editor->GetSelectedPolygon(), -1);
  EXPECT_EQ(scene.Editor->GetPolygons()->GetNumberOfPolygons(), 1);
  EXPECT_GE(events.Selection, 3);
  scene.Render();

  // PrintSelf of both classes (and of the shared polygon set) runs and names the state.
  std::ostringstream text;
  scene.Chart->PrintSelf(text, vtkIndent());
  EXPECT_NE(text.str().find("CountScale: log10(1 + count)"), std::string::npos);
  EXPECT_NE(text.str().find("SelectedPolygon: -1"), std::string::npos);
}

TEST(FiberPolygonEditor, BadInputWarnsAndNothingCrashes)
{
  fibertest::MessageCollector* messages = fibertest::MessageCollector::New();
  {
    // No histogram at all, and one without counts: an empty chart, warnings, no crash.
    EditorScene scene(/*withHistogram=*/false);
    messages->Attach(scene.Chart);
    messages->Attach(scene.Editor);
    vtkNew<vtkImageData> bare;
    bare->SetDimensions(4, 4, 1);
    scene.Chart->SetHistogram(bare);
    EXPECT_TRUE(messages->WarningContains("Count"));
    scene.Chart->SetHistogram(nullptr);
    scene.Render();

    // Too few vertices for a closed polygon; closing a 2-vertex polyline.
    const double two[] = { 0.0, 0.0, 0.5, 0.5 };
    EXPECT_EQ(scene.Editor->AddPolygon(two, 2, true, nullptr), -1);
    EXPECT_TRUE(messages->WarningContains("at least 3"));
    const int line = scene.Editor->AddPolygon(two, 2, false, nullptr);
    ASSERT_EQ(line, 2);
    messages->Warnings.clear();
    scene.Editor->SetPolygonClosed(line, true);
    EXPECT_FALSE(scene.Editor->GetPolygonClosed(line));
    EXPECT_TRUE(messages->WarningContains("stays open"));
    // A closed polygon of 2 vertices from properties: accepted as given (the mapper refuses
    // it), reported, and drawn without a fill.
    messages->Warnings.clear();
    EXPECT_TRUE(scene.Editor->SetFromFiberPolygonProperties({ 0, 0, 0, 0, 0.5, 0.5 }, {}, { 1 }));
    EXPECT_TRUE(messages->WarningContains("will not give a surface"));
    scene.Render();
    scene.Editor->SetSelection(7, 0);
    EXPECT_EQ(scene.Editor->GetSelectedPolygon(), -1);
    scene.Editor->RemovePolygon(5);
    EXPECT_TRUE(messages->WarningContains("no polygon 5"));
  }
  {
    // Every interaction with no polygons at all.
    EditorScene scene;
    scene.Editor->RemoveAllPolygons();
    EventCounter events;
    events.Attach(scene.Editor);
    scene.Drag(200, 200, 230, 220);
    scene.DoubleClick(200, 200);
    scene.Send(vtkCommand::RightButtonPressEvent, 200, 200);
    scene.Send(vtkCommand::RightButtonReleaseEvent, 200, 200);
    scene.Wheel(200, 200, true, /*ctrl=*/true);
    scene.Key(127, "Delete", 200, 200);
    scene.Key('-', "minus", 200, 200);
    EXPECT_EQ(events.Modified, 0);
    EXPECT_EQ(scene.Editor->GetPolygons()->GetNumberOfPolygons(), 0);
    scene.Editor->SetPolygons(nullptr); // an empty set, not a null one
    ASSERT_NE(scene.Editor->GetPolygons(), nullptr);
    scene.Render();
  }
  messages->Delete();
}

TEST(FiberPolygonEditor, LogAxisPlacesDecadesEvenlyAndResamplesTheHistogram)
{
  // A field spanning three decades: f1 = 10^(3 t) over the volume's x, f2 = y.
  vtkNew<vtkImageData> image;
  image->SetDimensions(64, 8, 2);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 64; ++i)
      {
        f1->InsertNextValue(std::pow(10.0, 3.0 * i / 63.0));
        f2->InsertNextValue(j / 7.0);
      }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputData(image);
  histogram->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f1");
  histogram->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f2");
  histogram->SetNumberOfBins(64, 8);
  histogram->Update();

  EditorScene scene(false);
  scene.Editor->RemoveAllPolygons();
  const double box[] = { 10.0, 0.2, 100.0, 0.2, 100.0, 0.8, 10.0, 0.8 };
  scene.Editor->AddPolygon(box, 4, true, Blue);
  scene.Chart->SetHistogram(histogram->GetOutput());
  scene.Chart->SetLogAxis1(true);
  scene.Render();
  vtkAxis* axis = scene.Axis(0);
  ASSERT_TRUE(axis->GetLogScaleActive());
  // Decades are equally far apart on screen, where the item draws the vertices.
  double s1[2], s10[2], s100[2];
  const double d1[2] = { 1.0, 0.5 }, d10[2] = { 10.0, 0.5 }, d100[2] = { 100.0, 0.5 };
  ASSERT_TRUE(scene.Editor->DataToScene(d1, s1));
  ASSERT_TRUE(scene.Editor->DataToScene(d10, s10));
  ASSERT_TRUE(scene.Editor->DataToScene(d100, s100));
  EXPECT_NEAR(s10[0] - s1[0], s100[0] - s10[0], 1e-6);
  EXPECT_GT(s10[0] - s1[0], 50.0);
  // A vertex dragged on a log axis follows the cursor on screen: 10 -> 10 * 10^(dx du).
  int x, y;
  scene.Pixel(1.0, 0.2, x, y); // the y pixel of the box's bottom edge
  x = static_cast<int>(std::lround(s10[0]));
  const double duPerPixel =
    (axis->GetMaximum() - axis->GetMinimum()) / (axis->GetPoint2()[0] - axis->GetPoint1()[0]);
  const double startScene = s10[0];
  scene.Drag(x, y, x + 25, y);
  double v[2];
  scene.Vertex(0, 0, v);
  EXPECT_NEAR(std::log10(v[0]), 1.0 + 25 * duPerPixel, 1e-9);
  (void)startScene;

  // The drawn image is uniform in log10(f1), from log10(min f1) = 0 to log10(max f1) = 3,
  // and each column shows the count of the linear bin (of the filter's 64) that holds the
  // column's value: the low decade's few bins are wide, the high decade's many are narrow.
  auto* plot = vtkPlotHistogram2D::SafeDownCast(scene.Chart->GetPlot(0));
  ASSERT_NE(plot, nullptr);
  vtkImageData* drawn = plot->GetInputImageData();
  ASSERT_NE(drawn, nullptr);
  int dims[3];
  drawn->GetDimensions(dims);
  EXPECT_EQ(dims[0], 256); // max(2 x 64 bins, 256) columns
  EXPECT_EQ(dims[1], 8);   // f2 stays linear: its 8 bins
  EXPECT_NEAR(drawn->GetOrigin()[0], 0.0, 1e-12);
  EXPECT_NEAR(drawn->GetOrigin()[0] + dims[0] * drawn->GetSpacing()[0], 3.0, 1e-12);
  vtkDataArray* counts = histogram->GetOutput()->GetPointData()->GetArray("Count");
  const double width = (1000.0 - 1.0) / 64;
  for (int i = 0; i < dims[0]; ++i)
  {
    const double value = std::pow(10.0, drawn->GetOrigin()[0] + (i + 0.5) * drawn->GetSpacing()[0]);
    const int bin = std::min(63, static_cast<int>((value - 1.0) / width));
    const double expected = std::log10(1.0 + counts->GetTuple1(3 * 64 + bin)); // row j = 3
    ASSERT_NEAR(drawn->GetPointData()->GetScalars()->GetTuple1(3 * dims[0] + i), expected, 1e-12)
      << "column " << i;
  }
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/EditorLogAxis-rendered.png");
  // A range that includes 0 cannot be logarithmic: a warning, the axis stays linear.
  fibertest::MessageCollector* messages = fibertest::MessageCollector::New();
  messages->Attach(scene.Chart);
  scene.Chart->SetLogAxis2(true);
  EXPECT_TRUE(messages->WarningContains("stays linear"));
  EXPECT_FALSE(scene.Axis(1)->GetLogScaleActive());
  scene.Render();
  messages->Delete();
}

TEST(FiberPolygonEditor, EditsReachTheMapperThroughTheEvent)
{
  // The editor and a fiber surface mapper share one polygon set; the editor's event
  // re-renders the 3D view. Each edit costs one distance-field build and changes the image.
  EditorScene scene;
  vtkNew<vtkFiberSurfaceVolumeMapper> mapper;
  mapper->SetInputConnection(scene.Volume->GetOutputPort());
  mapper->SetPolygons(scene.Chart->GetPolygons());
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(96, 96);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetPosition(0.0, -4.0, 2.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->ResetCamera();
  window->Render();
  const int builds = mapper->GetDistanceFieldBuildCount();

  auto grab = [&window]() {
    vtkNew<vtkWindowToImageFilter> filter;
    filter->SetInput(window);
    filter->ReadFrontBufferOff();
    filter->Update();
    vtkDataArray* rgb = filter->GetOutput()->GetPointData()->GetScalars();
    std::vector<double> pixels(rgb->GetNumberOfValues());
    for (vtkIdType i = 0; i < rgb->GetNumberOfValues(); ++i)
    {
      pixels[i] = rgb->GetVariantValue(i).ToDouble();
    }
    return pixels;
  };
  const std::vector<double> before = grab();

  vtkNew<vtkCallbackCommand> rerender;
  rerender->SetClientData(window.GetPointer());
  rerender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<vtkRenderWindow*>(client)->Render();
  });
  scene.Editor->AddObserver(vtkFiberPolygonEditorItem::PolygonsModifiedEvent, rerender);
  int x, y;
  scene.Pixel(-0.3, -0.3, x, y);
  scene.Drag(x, y, x + 60, y + 60, false, /*steps=*/1); // the square, by a quarter of the range
  EXPECT_EQ(mapper->GetDistanceFieldBuildCount(), builds + 1);
  const std::vector<double> after = grab();
  ASSERT_EQ(before.size(), after.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    changed += std::abs(before[i] - after[i]) > 16;
  }
  EXPECT_GT(changed, before.size() / 50) << "the render did not follow the edit";
}

TEST(FiberPolygonEditor, ClosedPolygonsAreTintedOpenOnesAreNot)
{
  // Inside a closed polygon the histogram shows through the polygon colour at FillOpacity
  // (times 1.4 when selected) times the colour's alpha; an open polyline has no fill.
  EditorScene scene;
  scene.Editor->SetSelection(-1, -1);
  int x, y;
  scene.Pixel(0.5, 0.42, x, y); // inside the triangle, away from its edges
  scene.Render();
  const auto tinted = scene.PixelAt(x, y);
  scene.Editor->SetVisible(false);
  scene.Render();
  const auto histogram = scene.PixelAt(x, y);
  scene.Editor->SetVisible(true);
  auto expectBlend = [&](const std::array<double, 3>& got, double a) {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(got[c], (1.0 - a) * histogram[c] + a * 255.0 * Orange[c], 2.5)
        << "channel " << c << ", alpha " << a;
    }
  };
  expectBlend(tinted, 0.25);
  scene.Editor->SetSelection(1, -1);
  scene.Render();
  expectBlend(scene.PixelAt(x, y), 0.35);
  scene.Editor->SetPolygonColor(1, Orange[0], Orange[1], Orange[2], 0.5);
  scene.Render();
  expectBlend(scene.PixelAt(x, y), 0.35 * 0.5);
  scene.Editor->SetPolygonClosed(1, false);
  scene.Render();
  expectBlend(scene.PixelAt(x, y), 0.0);
}

namespace
{
// vtkTesting's image error (vtkImageDifference, which forgives shifts of a pixel or two and
// small colour differences). Measured at 500x400 with Xvfb + llvmpipe against the baseline:
// reruns 0; the triangle's selected vertex moved along f1 by 0.01 / 0.02 / 0.05 / 0.1 data
// units (2 / 4 / 10 / 20 px): 0 / 5.9 / 33.9 / 51.1; a vase vertex moved by 0.05: 18.9; no
// selection 21.3; another vertex selected 39.2; the triangle open 26.0; linear counts 24.1;
// zoomed by 2 % 3.7; legend title font 12 -> 13 pt 3.5. Fill opacity 0.25 -> 0.15 and line
// width 2 -> 3 px score 0 (below what vtkImageDifference sees), so the fill is checked pixel
// by pixel in ClosedPolygonsAreTintedOpenOnesAreNot.
constexpr double EditorImageThreshold = 10.0;

/// The Revolution preset (f = (distance from the z axis, z): a histogram that grows with
/// f1 up to 1 and falls beyond), its vase polygon and a triangle, the triangle selected
/// with its vertex 2.
void ShowSelectedScene(EditorScene& scene)
{
  scene.Volume->SetPresetToRevolution();
  scene.Histogram->Update();
  const std::vector<double> triplets = { 0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7, 1,
    0.9, 0.3, 1, 1.3, 0.4, 1, 1.1, 0.8 };
  const std::vector<double> colors = { 0.25, 0.55, 0.9, 1.0, 0.95, 0.45, 0.1, 1.0 };
  ASSERT_TRUE(scene.Editor->SetFromFiberPolygonProperties(triplets, colors, { 1, 1 }));
  scene.Chart->SetHistogram(scene.Histogram->GetOutput());
  scene.Chart->SetTitle("Revolution (32^3 samples, 32x32 bins)");
  scene.Editor->SetSelection(1, 2);
  scene.Render();
}
} // namespace

TEST(FiberPolygonEditor, ChartImage)
{
  EditorScene scene;
  ShowSelectedScene(scene);
  scene.SavePNG(std::string(FIBERSURFACES_TEMPORARY_DIR) + "/EditorChart-rendered.png");
  EXPECT_TRUE(scene.MatchesBaseline("EditorChart", EditorImageThreshold))
    << "image error " << scene.LastImageError;
  std::cout << "EditorChart image error " << scene.LastImageError << std::endl;
}

TEST(FiberPolygonEditor, EditorImageToleranceCatchesAMovedVertex)
{
  // The triangle's selected vertex moved by 0.05 data units along f1 (1/28 of the f1 range,
  // about 10 pixels).
  EditorScene scene;
  ShowSelectedScene(scene);
  scene.Editor->GetPolygons()->SetVertex(1, 2, 1.1 + 0.05, 0.8);
  scene.Render();
  EXPECT_FALSE(scene.MatchesBaseline("EditorChart", EditorImageThreshold))
    << "image error " << scene.LastImageError;
  std::cout << "moved-vertex image error " << scene.LastImageError << std::endl;
}

TEST(FiberPolygonEditor, ADragHidesTheTooltip)
{
  // The tooltip of where a drag began stayed on screen after the drag (the editor takes the
  // mouse from the chart): the chart hides it when an editor drag starts and ends.
  EditorScene scene;
  vtkTooltipItem* tooltip = scene.Chart->GetTooltip();
  ASSERT_NE(tooltip, nullptr);
  tooltip->SetVisible(true);
  int x, y;
  scene.Pixel(0.0, -0.6, x, y); // square vertex 1
  scene.Drag(x, y, x + 20, y + 10);
  EXPECT_FALSE(tooltip->GetVisible());
}
