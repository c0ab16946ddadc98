// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberPolygonEditorItem
 * @brief Draws and edits fiber surface control polygons over a chart, in data units.
 *
 * One item manages every polygon of a vtkFiberPolygonSet (the model the mapper renders):
 * the selection is global, an edit can touch several polygons, and the event payload is the
 * whole set. The item is a child of a vtkChartXY (vtkFiberHistogramChart adds one itself) and
 * maps data <-> scene through the chart's bottom (value 1) and left (value 2) axes, so the
 * chart's zoom, pan and log axes apply to it. On a log axis a straight edge in data units
 * (what the renderer uses) is drawn as the curve it becomes.
 *
 * Interaction (positions in scene pixels; tolerances VertexTolerance / EdgeTolerance):
 * - left drag on a vertex: moves that vertex (it follows the cursor);
 * - left drag on an edge or inside a closed polygon: moves the whole polygon;
 * - left double-click on an edge: inserts a vertex there;
 * - right click on a vertex, or Delete / BackSpace with a selected vertex: removes it (never
 *   below 3 vertices for a closed polygon, 2 for an open one: a warning instead);
 * - Ctrl + wheel over a polygon (else on the selected one), or '+' / '-': scales it about its
 *   vertex centroid by ScaleStep per notch (shrink / grow);
 * - 'c': toggles the selected polygon open / closed;
 * - a press on empty space clears the selection; it and Shift + left drag anywhere are left
 *   to the chart (which pans); a plain wheel is left to the chart (which zooms).
 * Closed polygons are filled with their colour (even-odd rule, like the renderer's inside
 * test) at FillOpacity; the selected one is drawn on top, wider, with its vertices marked.
 *
 * Every change of the polygons, by the mouse or the API, fires PolygonsModifiedEvent with the
 * vtkFiberPolygonSet* as call data; a drag also fires StartInteractionEvent and
 * EndInteractionEvent (push expensive updates, e.g. a ParaView property, on the end); a
 * change of selection fires SelectionChangedEvent. The polygon set is shared, not copied:
 * give the same object to vtkFiberSurfaceVolumeMapper::SetPolygons and the next render
 * follows the edit (the mapper rebuilds only its distance texture).
 *
 * For a property widget, SetFromFiberPolygonProperties / GetFiberPolygonProperties convert
 * from and to the representation's properties FiberPolygons ((index, value1, value2)
 * triplets), FiberPolygonColors (RGBA per polygon) and FiberPolygonClosed (1/0 per polygon).
 */
#ifndef vtkFiberPolygonEditorItem_h
#define vtkFiberPolygonEditorItem_h

#include "FiberSurfacesEditorModule.h" // for export macro
#include "vtkCommand.h"                // for vtkCommand::UserEvent
#include "vtkContextItem.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#ifndef __VTK_WRAP__
#include <vector> // for std::vector
#endif

class vtkAxis;
class vtkChartXY;
class vtkDoubleArray;
class vtkFiberPolygonSet;
class vtkIntArray;

class FIBERSURFACESEDITOR_EXPORT vtkFiberPolygonEditorItem : public vtkContextItem
{
public:
  static vtkFiberPolygonEditorItem* New();
  vtkTypeMacro(vtkFiberPolygonEditorItem, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fired on every change of the polygons; call data: the vtkFiberPolygonSet*.
  enum
  {
    PolygonsModifiedEvent = vtkCommand::UserEvent + 5170
  };

  ///@{
  /// The polygons, in data units (shared, not copied; never null: null gives an empty set).
  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();
  ///@}

  ///@{
  /// The chart whose bottom and left axes map data to scene (not owned).
  void SetChart(vtkChartXY* chart);
  vtkChartXY* GetChart();
  ///@}

  ///@{
  /// Editing through the API: each fires PolygonsModifiedEvent. AddPolygon returns the new
  /// index (or -1 with a warning: null or non-finite vertices, too few for the kind).
  int AddPolygon(const double* xy, int count, bool closed, const double rgba[4]);
  void RemovePolygon(int polygon);
  void RemoveAllPolygons();
  void SetPolygonClosed(int polygon, bool closed);
  bool GetPolygonClosed(int polygon);
  void TogglePolygonClosed(int polygon);
  void SetPolygonColor(int polygon, double r, double g, double b, double a);
  void ScalePolygon(int polygon, double factor);
  ///@}

  ///@{
  /// From / to the representation's properties. `closed` and `colors` may be null or short
  /// (then: closed, and a default colour per index, with a warning when the counts differ).
  /// Returns false (with a warning, changing nothing) on malformed triplets.
  bool SetFromFiberPolygonProperties(
    vtkDoubleArray* triplets, vtkDoubleArray* colors, vtkIntArray* closed);
  void GetFiberPolygonProperties(
    vtkDoubleArray* triplets, vtkDoubleArray* colors, vtkIntArray* closed);
  ///@}
#ifndef __VTK_WRAP__
  bool SetFromFiberPolygonProperties(const std::vector<double>& triplets,
    const std::vector<double>& colors, const std::vector<int>& closed);
  void GetFiberPolygonProperties(
    std::vector<double>& triplets, std::vector<double>& colors, std::vector<int>& closed);
#endif

  ///@{
  /// The selected polygon (-1: none) and vertex of it (-1: the polygon as a whole).
  void SetSelection(int polygon, int vertex);
  vtkGetMacro(SelectedPolygon, int);
  vtkGetMacro(SelectedVertex, int);
  ///@}

  ///@{
  /// Pick distances in scene pixels (defaults 8 for vertices, 6 for edges).
  vtkSetClampMacro(VertexTolerance, double, 0.0, 100.0);
  vtkGetMacro(VertexTolerance, double);
  vtkSetClampMacro(EdgeTolerance, double, 0.0, 100.0);
  vtkGetMacro(EdgeTolerance, double);
  ///@}

  ///@{
  /// Scale factor per wheel notch or key press (default 1.1; '-' divides by it).
  vtkSetClampMacro(ScaleStep, double, 1.0001, 10.0);
  vtkGetMacro(ScaleStep, double);
  ///@}

  ///@{
  /// Outline widths (pixels), and the fill's opacity relative to the polygon colour's alpha
  /// (default 0.25; 1.4 times that for the selected polygon, at most 1).
  vtkSetClampMacro(LineWidth, float, 0.5f, 20.f);
  vtkGetMacro(LineWidth, float);
  vtkSetClampMacro(SelectedLineWidth, float, 0.5f, 20.f);
  vtkGetMacro(SelectedLineWidth, float);
  vtkSetClampMacro(FillOpacity, double, 0.0, 1.0);
  vtkGetMacro(FillOpacity, double);
  ///@}

  ///@{
  /// Off: the item still draws but lets every event through (default on).
  vtkSetMacro(Interactive, bool);
  vtkGetMacro(Interactive, bool);
  vtkBooleanMacro(Interactive, bool);
  ///@}

  ///@{
  /// Data units (value1, value2) <-> scene pixels through the chart's axes. False without a
  /// chart, with a degenerate axis, or (DataToScene) a value <= 0 on a log axis.
  bool DataToScene(const double data[2], double scene[2]);
  bool SceneToData(const double scene[2], double data[2]);
  ///@}

  bool Paint(vtkContext2D* painter) override;
  bool Hit(const vtkContextMouseEvent& mouse) override;
  bool MouseButtonPressEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseMoveEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseButtonReleaseEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseDoubleClickEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta) override;
  bool KeyPressEvent(const vtkContextKeyEvent& key) override;

protected:
  vtkFiberPolygonEditorItem();
  ~vtkFiberPolygonEditorItem() override;

  /// Fires PolygonsModifiedEvent and marks the scene for repainting.
  void PolygonsChanged();

private:
  vtkFiberPolygonEditorItem(const vtkFiberPolygonEditorItem&) = delete;
  void operator=(const vtkFiberPolygonEditorItem&) = delete;

  struct Pick;
  Pick PickAt(double x, double y);
  bool PlotRectangle(double rect[4]);
  bool RemoveVertexChecked(int polygon, int vertex);
  void SelectionChanged(int polygon, int vertex);

  vtkSmartPointer<vtkFiberPolygonSet> Polygons;
  vtkWeakPointer<vtkChartXY> Chart;
  int SelectedPolygon = -1;
  int SelectedVertex = -1;
  double VertexTolerance = 8.0;
  double EdgeTolerance = 6.0;
  double ScaleStep = 1.1;
  float LineWidth = 2.f;
  float SelectedLineWidth = 3.5f;
  double FillOpacity = 0.25;
  bool Interactive = true;

  struct DragState;
  DragState* Drag;
};

#endif
