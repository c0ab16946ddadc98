// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberPolygonEditorWidget.h"

#include "pqFiberPolygonChart.h"

#include "QVTKRenderWidget.h"
#include "vtkFiberHistogramChart.h"

namespace
{
/// The chart's size in the panel: at least this wide (it grows with the dock), this high.
constexpr int ChartMinimumWidth = 250;
constexpr int ChartHeight = 280;
}

pqFiberPolygonEditorWidget::pqFiberPolygonEditorWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup*, QWidget* parentObject)
  : Superclass(smproxy, parentObject)
  , Chart(new pqFiberPolygonChart(this, this))
{
  this->setShowLabel(false);
  this->setChangeAvailableAsChangeFinished(true);
  // ParaView's properties dock is about 280 pixels wide by default: the chart grows with the
  // dock from a small minimum width, at a fixed height (the panel is one of many in the dock).
  QVTKRenderWidget* view = this->Chart->widget();
  view->setMinimumWidth(ChartMinimumWidth);
  view->setFixedHeight(ChartHeight);
  view->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  // Much tighter than the stand-alone chart's margins: the panel is narrow. Left: the f2
  // labels and title; right: the colour legend and its labels; top: the legend's title.
  this->Chart->chart()->SetPlotMargins(50.f, 46.f, 66.f, 28.f);
  QObject::connect(this->Chart, &pqFiberPolygonChart::polygonsEdited, this,
    &pqFiberPolygonEditorWidget::changeAvailable);
  // The group's properties are the proxy's FiberPolygons, FiberPolygonColors and
  // FiberPolygonClosed (the same names in the XML).
  this->Chart->setRepresentation(smproxy);
}

pqFiberPolygonEditorWidget::~pqFiberPolygonEditorWidget() = default;

vtkFiberHistogramChart* pqFiberPolygonEditorWidget::chart() const
{
  return this->Chart->chart();
}

vtkImageData* pqFiberPolygonEditorWidget::histogram() const
{
  return this->Chart->histogram();
}
