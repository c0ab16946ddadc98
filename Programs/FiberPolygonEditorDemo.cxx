// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberPolygonEditorDemo: try the control polygon editor by hand.
 *
 * Opens two windows: the joint histogram of a Fiber Test Volume with the preset's default
 * control polygons (vtkFiberHistogramChart + vtkFiberPolygonEditorItem), and the fiber
 * surfaces of the same volume, ray cast by vtkFiberSurfaceVolumeMapper. Both share one
 * vtkFiberPolygonSet; every edit in the chart re-renders the surface window.
 *
 * In the chart: drag a vertex, drag a polygon (inside or on an edge), double-click an edge to
 * insert a vertex, right-click a vertex (or Delete) to remove it, Ctrl + wheel or '+'/'-' to
 * grow/shrink, 'c' to open/close the selected polygon; wheel to zoom about the cursor, drag
 * empty space or Shift + drag to pan, 'r' to reset the view; 'a' adds a triangle, 'x'
 * removes the selected polygon, 'l' toggles a linear/log count scale, 'p' prints the
 * FiberPolygons / FiberPolygonColors / FiberPolygonClosed values for pvpython.
 *
 * --smoke PREFIX runs offscreen instead: one scripted vertex drag through the interactor,
 * then writes PREFIX-chart.png and PREFIX-surface.png and exits non-zero unless the edit
 * reached the mapper (one more distance-field build). Run it under an X server (xvfb-run).
 */
#include "FiberCLI.h"
#include "FiberTestFunctions.h"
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
#include "vtkIntArray.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
struct Demo
{
  vtkNew<vtkFiberTestVolume> Volume;
  vtkNew<vtkFiberJointHistogram> Histogram;
  vtkNew<vtkFiberPolygonSet> Polygons;
  vtkNew<vtkContextView> ChartView;
  vtkNew<vtkFiberHistogramChart> Chart;
  vtkNew<vtkFiberSurfaceVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> SurfaceWindow;
};

void WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  std::cout << "Wrote " << path << "\n";
}

void PrintProperties(vtkFiberPolygonEditorItem* editor)
{
  vtkNew<vtkDoubleArray> triplets, colors;
  vtkNew<vtkIntArray> closed;
  editor->GetFiberPolygonProperties(triplets, colors, closed);
  auto print = [](const char* name, vtkDataArray* values) {
    std::cout << "display." << name << " = [";
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      std::cout << (i ? ", " : "") << values->GetTuple1(i);
    }
    std::cout << "]\n";
  };
  print("FiberPolygons", triplets);
  print("FiberPolygonColors", colors);
  print("FiberPolygonClosed", closed);
}

/// Keys of the demo itself, before the chart sees them.
void OnKey(vtkObject* caller, unsigned long, void* client, void*)
{
  auto* demo = static_cast<Demo*>(client);
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  vtkFiberPolygonEditorItem* editor = demo->Chart->GetPolygonEditor();
  switch (interactor->GetKeyCode())
  {
    case 'a':
    {
      double r1[2], r2[2];
      demo->Chart->GetAxis(vtkAxis::BOTTOM)->GetUnscaledRange(r1);
      demo->Chart->GetAxis(vtkAxis::LEFT)->GetUnscaledRange(r2);
      const double cx = 0.5 * (r1[0] + r1[1]), cy = 0.5 * (r2[0] + r2[1]);
      const double sx = 0.1 * (r1[1] - r1[0]), sy = 0.1 * (r2[1] - r2[0]);
      const double triangle[] = { cx - sx, cy - sy, cx + sx, cy - sy, cx, cy + sy };
      editor->SetSelection(editor->AddPolygon(triangle, 3, true, nullptr), -1);
      break;
    }
    case 'x':
      if (editor->GetSelectedPolygon() >= 0)
      {
        editor->RemovePolygon(editor->GetSelectedPolygon());
      }
      break;
    case 'l':
      demo->Chart->SetCountScale(demo->Chart->GetCountScale() == vtkFiberHistogramChart::LOG_COUNT
          ? vtkFiberHistogramChart::LINEAR_COUNT
          : vtkFiberHistogramChart::LOG_COUNT);
      break;
    case 'p':
      PrintProperties(editor);
      break;
    default:
      return;
  }
  demo->ChartView->Render();
}
} // namespace

int main(int argc, char* argv[])
{
  std::string preset = "Molecular Orbital", smoke;
  int dims = 64, bins = 256;
  CLI::App app(
    "Opens the joint histogram of a Fiber Test Volume with its control polygons (drag, "
    "double-click, right-click, Ctrl+wheel; 'a' adds a triangle, 'x' removes the selected "
    "polygon, 'l' toggles the count scale, 'p' prints the polygons for pvpython) beside the "
    "fiber surfaces, which follow every edit.",
    "FiberPolygonEditorDemo");
  fibersurfaces::cli::Configure(app);
  std::string presets;
  for (int i = 0; i < fibersurfaces::NumberOfTestPresets; ++i)
  {
    presets += std::string(i ? ", " : "") + '"' +
      fibersurfaces::TestPresetName(static_cast<fibersurfaces::TestPreset>(i)) + '"';
  }
  app.add_option("--preset", preset, "test volume preset: " + presets)->type_name("NAME");
  app.add_option("--dims", dims, "grid points per axis")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(2, 512));
  app.add_option("--bins", bins, "histogram bins per axis")
    ->type_name("N")
    ->check(fibersurfaces::cli::WholeNumbers(1, 4096));
  app
    .add_option("--smoke", smoke,
      "offscreen: drag a vertex through the interactor, write PREFIX-chart.png and "
      "PREFIX-surface.png, and exit non-zero unless the edit reached the mapper")
    ->type_name("PREFIX");
  int exitCode = 0;
  if (!fibersurfaces::cli::ParseOrReport(app, argc, argv, &exitCode))
  {
    return exitCode;
  }

  fibersurfaces::TestPreset known;
  if (!fibersurfaces::TestPresetFromName(preset, &known))
  {
    std::cerr << "Error: unknown preset '" << preset << "'; known presets: " << presets << ".\n";
    return 2;
  }

  Demo demo;
  demo.Volume->SetPresetByName(preset.c_str());
  demo.Volume->SetDimensions(dims, dims, dims);
  demo.Volume->GetDefaultPolygons(demo.Polygons);
  demo.Histogram->SetInputConnection(demo.Volume->GetOutputPort());
  demo.Histogram->SetNumberOfBins(bins, bins);
  demo.Histogram->Update();

  // The chart, sharing the polygon set with the mapper.
  demo.Chart->SetPolygons(demo.Polygons);
  demo.Chart->SetFieldNames("f1", "f2");
  demo.Chart->SetHistogram(demo.Histogram->GetOutput());
  demo.Chart->SetTitle(preset + " (drag, double-click, right-click, Ctrl+wheel)");
  demo.ChartView->GetScene()->AddItem(demo.Chart);
  demo.ChartView->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkRenderWindow* chartWindow = demo.ChartView->GetRenderWindow();
  chartWindow->SetSize(700, 600);
  chartWindow->SetWindowName("Fiber surface control polygons");

  // The surface window.
  demo.Mapper->SetInputConnection(demo.Volume->GetOutputPort());
  demo.Mapper->SetPolygons(demo.Polygons);
  demo.Property->SetAmbient(0.25);
  demo.Property->SetDiffuse(0.75);
  demo.Property->SetSpecular(0.3);
  demo.Actor->SetMapper(demo.Mapper);
  demo.Actor->SetProperty(demo.Property);
  demo.Renderer->AddVolume(demo.Actor);
  demo.Renderer->SetBackground(0.1, 0.1, 0.15);
  demo.SurfaceWindow->AddRenderer(demo.Renderer);
  demo.SurfaceWindow->SetSize(600, 600);
  demo.SurfaceWindow->SetWindowName("Fiber surfaces");
  vtkCamera* camera = demo.Renderer->GetActiveCamera();
  camera->SetPosition(3.2, -4.0, 2.6);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  demo.Renderer->ResetCamera();

  // Every polygon edit re-renders the surfaces (only the distance texture is rebuilt).
  vtkNew<vtkCallbackCommand> rerender;
  rerender->SetClientData(demo.SurfaceWindow.GetPointer());
  rerender->SetCallback([](vtkObject*, unsigned long, void* window, void*) {
    static_cast<vtkRenderWindow*>(window)->Render();
  });
  demo.Chart->GetPolygonEditor()->AddObserver(
    vtkFiberPolygonEditorItem::PolygonsModifiedEvent, rerender);

  if (!smoke.empty())
  {
    // Offscreen: a vertex drag through a generic interactor and the context style.
    chartWindow->SetOffScreenRendering(1);
    demo.SurfaceWindow->SetOffScreenRendering(1);
    chartWindow->SetSize(500, 400);
    demo.SurfaceWindow->SetSize(200, 200); // llvmpipe: keep the CI run short
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    demo.ChartView->SetInteractor(interactor);
    vtkNew<vtkContextInteractorStyle> style;
    style->SetScene(demo.ChartView->GetScene());
    interactor->SetInteractorStyle(style);
    demo.ChartView->Render();
    demo.SurfaceWindow->Render();
    const int builds = demo.Mapper->GetDistanceFieldBuildCount();
    double vertex[2], screen[2];
    demo.Polygons->GetVertex(0, 0, vertex);
    if (!demo.Chart->GetPolygonEditor()->DataToScene(vertex, screen))
    {
      std::cerr << "Error: polygon 0's first vertex is not on the chart.\n";
      return 1;
    }
    const int x = static_cast<int>(std::lround(screen[0])),
              y = static_cast<int>(std::lround(screen[1]));
    interactor->SetEventInformation(x, y);
    interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
    interactor->SetEventInformation(x + 40, y + 30);
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
    demo.ChartView->Render();
    demo.Polygons->GetVertex(0, 0, vertex);
    std::cout << "Polygon 0 vertex 0 is now (" << vertex[0] << ", " << vertex[1]
              << "); distance field builds " << builds << " -> "
              << demo.Mapper->GetDistanceFieldBuildCount() << "\n";
    WritePNG(chartWindow, smoke + "-chart.png");
    WritePNG(demo.SurfaceWindow, smoke + "-surface.png");
    return demo.Mapper->GetDistanceFieldBuildCount() == builds + 1 ? 0 : 1;
  }

  vtkNew<vtkRenderWindowInteractor> surfaceInteractor;
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;
  surfaceInteractor->SetInteractorStyle(trackball);
  surfaceInteractor->SetRenderWindow(demo.SurfaceWindow);
  surfaceInteractor->Initialize();
  demo.SurfaceWindow->Render();

  vtkNew<vtkCallbackCommand> keys;
  keys->SetClientData(&demo);
  keys->SetCallback(OnKey);
  demo.ChartView->GetInteractor()->AddObserver(vtkCommand::KeyPressEvent, keys, 1.0);
  demo.ChartView->GetInteractor()->Initialize();
  demo.ChartView->Render();
  std::cout << "Edit the polygons in the chart window; 'p' prints them, 'q' quits.\n";
  demo.ChartView->GetInteractor()->Start();
  return 0;
}
