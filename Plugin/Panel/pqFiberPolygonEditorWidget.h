// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberPolygonEditorWidget
 * @brief The "Fiber Polygons" panel of the Fiber Surface representation: the joint histogram
 * of the two fields with the control polygons over it, editable with the mouse.
 *
 * A property-group widget (panel_widget="fiber_polygon_editor") for FiberPolygons,
 * FiberPolygonColors and FiberPolygonClosed. The chart, its buttons and the two-way link with
 * the properties are a pqFiberPolygonChart, the same as the "Fiber Histogram View"'s; this
 * widget sizes it for ParaView's properties dock and turns each edit into changeAvailable
 * (changeFinished follows), so the view renders at once, as for any display property.
 */
#ifndef pqFiberPolygonEditorWidget_h
#define pqFiberPolygonEditorWidget_h

#include "pqPropertyWidget.h"

class pqFiberPolygonChart;
class vtkFiberHistogramChart;
class vtkImageData;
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

private:
  Q_DISABLE_COPY(pqFiberPolygonEditorWidget)

  pqFiberPolygonChart* Chart;
};

#endif
