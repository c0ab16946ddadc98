// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberPolygonEditorWidget.h"

#include "pqFiberPolygonChart.h"

#include "QVTKRenderWidget.h"
#include "vtkFiberHistogramChart.h"

#include <QAbstractButton>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QStringList>
#include <QTimer>

#include <algorithm>

namespace
{
/// The chart's size in the panel: at least this wide (it grows with the dock), this high.
constexpr int ChartMinimumWidth = 250;
constexpr int ChartHeight = 280;
}

pqFiberPolygonEditorWidget::pqFiberPolygonEditorWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup*, QWidget* parentObject)
  : Superclass(smproxy, parentObject)
  , Body(new QWidget(this))
  , Chart(new pqFiberPolygonChart(this->Body, this))
{
  this->setShowLabel(false);
  this->setChangeAvailableAsChangeFinished(true);
  this->Body->setObjectName("Body");
  // The chart, its buttons and lines sit in Body, which the panel keeps within the visible
  // part of the properties dock: other display widgets can make the dock's contents wider
  // than the dock (ParaView's Coloring row needs 304 pixels, the default dock shows 260), and
  // the part beyond would be cut off until scrolled. Body grows with the dock from the
  // chart's minimum; the rest of a wider row stays empty.
  auto row = new QHBoxLayout(this);
  row->setMargin(0);
  row->setSpacing(0);
  row->addWidget(this->Body, 1);
  row->addStretch(0);
  // ParaView's properties dock is about 290 pixels wide by default: the chart grows with the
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

QScrollArea* pqFiberPolygonEditorWidget::scrollArea() const
{
  for (QWidget* w = this->parentWidget(); w; w = w->parentWidget())
  {
    if (auto area = qobject_cast<QScrollArea*>(w))
    {
      return area;
    }
  }
  return nullptr;
}

void pqFiberPolygonEditorWidget::showEvent(QShowEvent* event)
{
  this->Superclass::showEvent(event);
  QScrollArea* area = this->scrollArea();
  if (area && area->viewport() != this->Viewport)
  {
    if (this->Viewport)
    {
      this->Viewport->removeEventFilter(this);
    }
    this->Viewport = area->viewport();
    this->Viewport->installEventFilter(this);
  }
  this->fitToViewport();
}

void pqFiberPolygonEditorWidget::resizeEvent(QResizeEvent* event)
{
  this->Superclass::resizeEvent(event);
  this->fitToViewport();
}

bool pqFiberPolygonEditorWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Viewport && event->type() == QEvent::Resize)
  {
    // After the layouts have settled: the contents widget follows the viewport.
    QTimer::singleShot(0, this, &pqFiberPolygonEditorWidget::fitToViewport);
  }
  return this->Superclass::eventFilter(watched, event);
}

int pqFiberPolygonEditorWidget::visibleWidth() const
{
  QScrollArea* area = this->scrollArea();
  if (!area || !area->widget() || !area->widget()->isAncestorOf(this))
  {
    return -1;
  }
  // Where this widget starts in the contents, which the viewport shows from x = 0 unless
  // scrolled; keep the same margin on the right as the panel keeps on the left.
  const int left = this->mapTo(area->widget(), QPoint(0, 0)).x();
  return area->viewport()->width() - 2 * left;
}

void pqFiberPolygonEditorWidget::fitToViewport()
{
  const int visible = this->visibleWidth();
  const int maximum = visible > 0 ? std::max(visible, ChartMinimumWidth) : QWIDGETSIZE_MAX;
  if (this->Body->maximumWidth() != maximum)
  {
    this->Body->setMaximumWidth(maximum);
  }
}

QString pqFiberPolygonEditorWidget::layoutProblems() const
{
  // What a user would see cut: a button or check box narrower than its text needs, a label
  // that cannot wrap and is too narrow, the panel reaching beyond the visible dock.
  QStringList problems;
  for (QWidget* child : this->Body->findChildren<QWidget*>())
  {
    if (!child->isVisible())
    {
      continue;
    }
    if (auto button = qobject_cast<QAbstractButton*>(child))
    {
      if (button->width() < button->sizeHint().width())
      {
        problems << QString("%1 is %2 pixels wide for a text that needs %3")
                      .arg(button->objectName())
                      .arg(button->width())
                      .arg(button->sizeHint().width());
      }
    }
    else if (auto label = qobject_cast<QLabel*>(child))
    {
      if (!label->wordWrap() && label->width() < label->sizeHint().width())
      {
        problems << QString("%1 is cut").arg(label->objectName());
      }
    }
  }
  const int visible = this->visibleWidth();
  if (visible > 0 && this->Body->width() > std::max(visible, ChartMinimumWidth))
  {
    problems << QString("the panel is %1 pixels wide where the dock shows %2")
                  .arg(this->Body->width())
                  .arg(visible);
  }
  return problems.join("; ");
}
