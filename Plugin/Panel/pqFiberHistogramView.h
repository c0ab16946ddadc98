// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberHistogramView
 * @brief The "Fiber Histogram View": the joint histogram of the active Fiber Surface display
 * with its polygons, edited with the mouse, in a view of the layout.
 *
 * The design card asks for polygons edited in a chart view; the properties panel's chart is
 * about 290 pixels wide. This view shows the same pqFiberPolygonChart (chart, buttons, status
 * line) at the size of its frame, for the display of the active source that is shown as
 * Fiber Surface in a render view (the active view's, else any). Edits go into the display's
 * properties, and property changes from anywhere (Python, the panel, undo) come back, so the
 * view, the panel and the render view stay linked both ways. The histogram is computed where
 * the data is and fetched (pqFiberJointHistogramFetcher), so the view works in client-server
 * mode as the panel does.
 */
#ifndef pqFiberHistogramView_h
#define pqFiberHistogramView_h

#include "pqView.h"

#include <QPointer>

class pqFiberPolygonChart;
class pqRepresentation;
class vtkEventQtSlotConnect;
class vtkSMProxy;

class pqFiberHistogramView : public pqView
{
  Q_OBJECT
  typedef pqView Superclass;

public:
  /// The view type (its proxy's XML name).
  static QString fiberHistogramViewType() { return "FiberHistogramView"; }

  /// The constructor paraview_plugin_add_proxy's interface calls.
  pqFiberHistogramView(const QString& group, const QString& name, vtkSMProxy* viewProxy,
    pqServer* server, QObject* parent = nullptr);
  ~pqFiberHistogramView() override;

  /// The display the view shows (null: none).
  vtkSMProxy* fiberDisplay() const;
  /// The chart (for tests).
  pqFiberPolygonChart* fiberChart() const;

protected:
  QWidget* createWidget() override;

private Q_SLOTS:
  /// Finds the Fiber Surface display of the active source.
  void updateFiberDisplay();

private:
  Q_DISABLE_COPY(pqFiberHistogramView)

  QPointer<pqFiberPolygonChart> Chart;
  vtkEventQtSlotConnect* Connections;
};

#endif
