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

#include <QPointer>
#include <QString>

class QScrollArea;
class pqFiberPolygonChart;
class vtkFiberHistogramChart;
class vtkImageData;
class vtkSMPropertyGroup;

class pqFiberPolygonEditorWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;
  /// What a user would see cut at the dock's present width, one phrase per widget ("" when
  /// nothing is): read by the GUI test at two dock widths.
  Q_PROPERTY(QString layoutProblems READ layoutProblems)

public:
  pqFiberPolygonEditorWidget(
    vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFiberPolygonEditorWidget() override;

  /// The chart (for tests and scripts).
  vtkFiberHistogramChart* chart() const;
  /// The histogram last fetched from the server, or null.
  vtkImageData* histogram() const;

  QString layoutProblems() const;

protected:
  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  /// Follows the properties dock's viewport (its width is the visible width).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  Q_DISABLE_COPY(pqFiberPolygonEditorWidget)

  /// The properties panel's scroll area this widget sits in, or null.
  QScrollArea* scrollArea() const;
  /// The width of the dock's visible part available to this widget, or -1 outside one.
  int visibleWidth() const;
  /// Keeps Body within the visible part of the dock.
  void fitToViewport();

  QWidget* Body;
  pqFiberPolygonChart* Chart;
  QPointer<QWidget> Viewport;
};

#endif
