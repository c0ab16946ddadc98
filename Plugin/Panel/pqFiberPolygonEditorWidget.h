// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberPolygonEditorWidget
 * @brief The "Fiber Polygons" panel of the Fiber Surface representation: the joint histogram
 * of the two fields with the control polygons over it, editable with the mouse.
 *
 * A property-group widget (panel_widget="fiber_polygon_editor") for FiberPolygons,
 * FiberPolygonColors and FiberPolygonClosed. It embeds a vtkFiberHistogramChart (with its
 * vtkFiberPolygonEditorItem) in a QVTKRenderWidget, and keeps both sides in step:
 * - an edit in the chart (drag, insert, delete, scale, the buttons) writes the three
 *   properties straight into the proxy, updates the representation and asks for
 *   changeAvailable (changeFinished follows), so the view renders at once, as for any
 *   display property;
 * - a change of the properties from elsewhere (Python, undo, a state file) reaches the chart
 *   through the properties' ModifiedEvent, coalesced into one update per event-loop turn.
 * The editor fires nothing for unchanged input, so the two directions cannot loop.
 *
 * While FiberPolygons is empty the chart shows the default box the representation draws, as
 * the representation publishes it (the information property FiberDefaultPolygon), without
 * writing it; the first edit (a drag of one of its vertices, say) makes it explicit.
 *
 * The histogram is computed on the server over the representation's resolved FiberArray1/2
 * and moved to the client (pqFiberJointHistogramFetcher), so the panel also works against a
 * remote or MPI server. It is recomputed when either array property or the input's data
 * changes, and by the refresh button.
 */
#ifndef pqFiberPolygonEditorWidget_h
#define pqFiberPolygonEditorWidget_h

#include "pqPropertyWidget.h"

#include <memory> // for std::unique_ptr

class vtkFiberHistogramChart;
class vtkImageData;
class vtkObject;
class vtkSMPropertyGroup;

class pqFiberPolygonEditorWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqFiberPolygonEditorWidget(
    vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFiberPolygonEditorWidget() override;

  /// The chart (for tests and scripts).
  vtkFiberHistogramChart* chart() const;
  /// The histogram last fetched from the server, or null.
  vtkImageData* histogram() const;

public Q_SLOTS:
  /// Recomputes the histogram on the server now.
  void updateHistogram();
  /// Copies the three properties into the chart now.
  void updateChartFromProperties();
  /// Adds a triangle in the middle of the visible range.
  void addPolygon();
  /// Removes the selected polygon (or the last one).
  void removePolygon();
  /// Asks for the selected polygon's colour and opacity (QColorDialog).
  void choosePolygonColor();
  /// Opens / closes the selected polygon.
  void setPolygonClosed(bool closed);
  /// Fits the chart's axes to the histogram and the polygons.
  void resetView();

protected:
  /// Renders the chart when its widget is resized (see the constructor).
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void scheduleHistogramUpdate();
  void schedulePropertiesToChart();
  void onPolygonsModified();
  void onSelectionChanged();
  void renderChart();

private:
  Q_DISABLE_COPY(pqFiberPolygonEditorWidget)

  void pushPropertiesFromChart();
  void updateButtons();

  class pqInternals;
  std::unique_ptr<pqInternals> Internals;
};

#endif
