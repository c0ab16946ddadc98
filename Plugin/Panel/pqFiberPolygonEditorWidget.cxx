// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberPolygonEditorWidget.h"

#include "pqFiberJointHistogramFetcher.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"

#include "QVTKRenderWidget.h"
#include "vtkAxis.h"
#include "vtkCommand.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkFiberHistogramChart.h"
#include "vtkFiberPolygonEditorItem.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkFieldData.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkRenderer.h"
#include "vtkSMDoubleVectorProperty.h"
#include "vtkSMIntVectorProperty.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
/// The mapper draws at most this many polygons.
constexpr int MaximumPolygons = vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons;
const int HistogramBins = 256;
/// The chart's size in the panel: at least this wide (it grows with the dock), this high.
const int ChartMinimumWidth = 250;
const int ChartHeight = 280;

std::vector<double> DoubleElements(vtkSMProperty* property)
{
  auto dvp = vtkSMDoubleVectorProperty::SafeDownCast(property);
  std::vector<double> values;
  if (dvp && dvp->GetNumberOfElements() > 0)
  {
    values.assign(dvp->GetElements(), dvp->GetElements() + dvp->GetNumberOfElements());
  }
  return values;
}

std::vector<int> IntElements(vtkSMProperty* property)
{
  auto ivp = vtkSMIntVectorProperty::SafeDownCast(property);
  std::vector<int> values;
  if (ivp && ivp->GetNumberOfElements() > 0)
  {
    values.assign(ivp->GetElements(), ivp->GetElements() + ivp->GetNumberOfElements());
  }
  return values;
}

/// Sets `property` only when the value differs (no ModifiedEvent, no re-render otherwise).
bool SetDoubleElements(vtkSMProperty* property, const std::vector<double>& values)
{
  auto dvp = vtkSMDoubleVectorProperty::SafeDownCast(property);
  if (!dvp || DoubleElements(dvp) == values)
  {
    return false;
  }
  if (values.empty())
  {
    dvp->SetNumberOfElements(0);
  }
  else
  {
    dvp->SetElements(values.data(), static_cast<unsigned int>(values.size()));
  }
  return true;
}

bool SetIntElements(vtkSMProperty* property, const std::vector<int>& values)
{
  auto ivp = vtkSMIntVectorProperty::SafeDownCast(property);
  if (!ivp || IntElements(ivp) == values)
  {
    return false;
  }
  if (values.empty())
  {
    ivp->SetNumberOfElements(0);
  }
  else
  {
    ivp->SetElements(values.data(), static_cast<unsigned int>(values.size()));
  }
  return true;
}
}

class pqFiberPolygonEditorWidget::pqInternals
{
public:
  QPointer<QVTKRenderWidget> View;
  vtkNew<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkContextView> ContextView;
  vtkNew<vtkFiberHistogramChart> Chart;
  vtkNew<vtkEventQtSlotConnect> Connections;
  vtkSmartPointer<vtkImageData> Histogram;
  pqFiberJointHistogramFetcher Fetcher;
  std::string ArrayNames[2];

  QPointer<QLabel> Status;
  QPointer<QToolButton> Add;
  QPointer<QToolButton> Remove;
  QPointer<QToolButton> Color;
  QPointer<QCheckBox> Closed;
  QPointer<QToolButton> Reset;
  QPointer<QToolButton> Refresh;

  QTimer HistogramTimer;
  QTimer PropertiesTimer;
  QTimer RenderTimer;
  QPointer<pqPipelineSource> InputSource;
  /// Reads what the representation draws where its data is (FiberSurfacePublished).
  vtkSmartPointer<vtkSMProxy> Published;

  vtkSMProperty* Triplets = nullptr;
  vtkSMProperty* Colors = nullptr;
  vtkSMProperty* ClosedFlags = nullptr;

  /// True while the chart is being set from the properties (its events are not echoed back)
  /// or the properties from the chart (their events are not echoed into the chart).
  bool SettingChart = false;
  bool SettingProperties = false;
  /// The chart shows the representation's default box (FiberPolygons is empty).
  bool ShowingDefault = false;
};

pqFiberPolygonEditorWidget::pqFiberPolygonEditorWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup* smgroup, QWidget* parentObject)
  : Superclass(smproxy, parentObject)
  , Internals(new pqInternals())
{
  auto& internals = *this->Internals;
  this->setShowLabel(false);
  this->setChangeAvailableAsChangeFinished(true);

  // The group names its properties by function; the proxy's names are the same in the XML.
  internals.Triplets = smgroup ? smgroup->GetProperty("FiberPolygons") : nullptr;
  internals.Colors = smgroup ? smgroup->GetProperty("FiberPolygonColors") : nullptr;
  internals.ClosedFlags = smgroup ? smgroup->GetProperty("FiberPolygonClosed") : nullptr;
  if (!internals.Triplets)
  {
    internals.Triplets = smproxy->GetProperty("FiberPolygons");
  }
  if (!internals.Colors)
  {
    internals.Colors = smproxy->GetProperty("FiberPolygonColors");
  }
  if (!internals.ClosedFlags)
  {
    internals.ClosedFlags = smproxy->GetProperty("FiberPolygonClosed");
  }

  // The chart in a QVTKRenderWidget, as ParaView's 2D transfer function editor does.
  internals.View = new QVTKRenderWidget(this);
  internals.View->setObjectName("FiberHistogramView");
  internals.View->setEnableHiDPI(true);
  internals.View->setRenderWindow(internals.Window);
  // ParaView's properties dock is about 280 pixels wide by default: the chart grows with the
  // dock from a small minimum width, at a fixed height (the panel is one of many in the dock).
  internals.View->setMinimumWidth(ChartMinimumWidth);
  internals.View->setFixedHeight(ChartHeight);
  internals.View->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  internals.View->setFocusPolicy(Qt::StrongFocus);
  // The chart lays itself out from the scene size of its last render. Render on every resize,
  // or a widget resized while scrolled out of sight (the dock lays out its contents more than
  // once) would map mouse events with the plot rectangle of an older size.
  internals.View->installEventFilter(this);
  internals.ContextView->SetRenderWindow(internals.Window);
  internals.ContextView->SetInteractor(internals.View->interactor());
  internals.ContextView->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  internals.Chart->SetFieldNames("FiberArray1", "FiberArray2");
  // Much tighter than the stand-alone chart's margins: the panel is narrow. Left: the f2
  // labels and title; right: the colour legend and its labels; top: the legend's title.
  internals.Chart->SetPlotMargins(50.f, 46.f, 66.f, 28.f);
  internals.ContextView->GetScene()->AddItem(internals.Chart);

  auto layout = new QVBoxLayout(this);
  layout->setMargin(0);
  layout->addWidget(internals.View, 1);

  // Two rows of three tool buttons (text only, as wide as their text, sharing the row):
  // one row of push buttons made the panel about 500 pixels wide.
  auto buttons = new QGridLayout();
  buttons->setSpacing(4);
  auto makeButton = [this](const char* name, const QString& text, const QString& tip) {
    auto button = new QToolButton(this);
    button->setObjectName(name);
    button->setText(text);
    button->setToolTip(tip);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    return button;
  };
  internals.Add = makeButton("AddPolygon", tr("Add"), tr("Add a triangle in the middle of the view"));
  internals.Remove =
    makeButton("RemovePolygon", tr("Remove"), tr("Remove the selected polygon (or the last one)"));
  internals.Color =
    makeButton("PolygonColor", tr("Color..."), tr("Colour and opacity of the selected polygon"));
  internals.Closed = new QCheckBox(tr("Closed"), this);
  internals.Closed->setObjectName("PolygonClosed");
  internals.Closed->setToolTip(tr("Closed polygon (checked) or open polyline"));
  internals.Reset = makeButton("ResetView", tr("Fit"), tr("Fit the axes to the histogram and the polygons (r)"));
  internals.Refresh =
    makeButton("RefreshHistogram", tr("Refresh"), tr("Recompute the joint histogram on the server"));
  buttons->addWidget(internals.Add, 0, 0);
  buttons->addWidget(internals.Remove, 0, 1);
  buttons->addWidget(internals.Color, 0, 2);
  buttons->addWidget(internals.Closed, 1, 0);
  buttons->addWidget(internals.Reset, 1, 1);
  buttons->addWidget(internals.Refresh, 1, 2);
  for (int column = 0; column < 3; ++column)
  {
    buttons->setColumnStretch(column, 1);
  }
  layout->addLayout(buttons);

  internals.Status = new QLabel(this);
  internals.Status->setObjectName("Status");
  internals.Status->setWordWrap(true);
  internals.Status->setText(tr("Drag vertices or polygons; double-click an edge to add a vertex, "
                               "right-click a vertex to remove it, Ctrl+wheel to scale."));
  layout->addWidget(internals.Status);

  QObject::connect(internals.Add, &QToolButton::clicked, this, &pqFiberPolygonEditorWidget::addPolygon);
  QObject::connect(
    internals.Remove, &QToolButton::clicked, this, &pqFiberPolygonEditorWidget::removePolygon);
  QObject::connect(
    internals.Color, &QToolButton::clicked, this, &pqFiberPolygonEditorWidget::choosePolygonColor);
  QObject::connect(
    internals.Closed, &QCheckBox::clicked, this, &pqFiberPolygonEditorWidget::setPolygonClosed);
  QObject::connect(internals.Reset, &QToolButton::clicked, this, &pqFiberPolygonEditorWidget::resetView);
  QObject::connect(
    internals.Refresh, &QToolButton::clicked, this, &pqFiberPolygonEditorWidget::updateHistogram);

  // Coalescing timers: several property changes in a row (Python sets the three one by
  // one) give one chart update; several data updates give one histogram.
  for (QTimer* timer : { &internals.HistogramTimer, &internals.PropertiesTimer, &internals.RenderTimer })
  {
    timer->setSingleShot(true);
    timer->setInterval(0);
  }
  QObject::connect(&internals.HistogramTimer, &QTimer::timeout, this,
    &pqFiberPolygonEditorWidget::updateHistogram);
  QObject::connect(&internals.PropertiesTimer, &QTimer::timeout, this,
    &pqFiberPolygonEditorWidget::updateChartFromProperties);
  QObject::connect(
    &internals.RenderTimer, &QTimer::timeout, this, &pqFiberPolygonEditorWidget::renderChart);

  // Chart -> properties.
  vtkFiberPolygonEditorItem* editor = internals.Chart->GetPolygonEditor();
  internals.Connections->Connect(
    editor, vtkFiberPolygonEditorItem::PolygonsModifiedEvent, this, SLOT(onPolygonsModified()));
  internals.Connections->Connect(
    editor, vtkCommand::SelectionChangedEvent, this, SLOT(onSelectionChanged()));

  // Properties -> chart.
  for (vtkSMProperty* property : { internals.Triplets, internals.Colors, internals.ClosedFlags })
  {
    if (property)
    {
      internals.Connections->Connect(
        property, vtkCommand::ModifiedEvent, this, SLOT(schedulePropertiesToChart()));
    }
  }
  // The histogram follows the arrays and the input's data.
  for (const char* name : { "FiberArray1", "FiberArray2" })
  {
    if (vtkSMProperty* property = smproxy->GetProperty(name))
    {
      internals.Connections->Connect(
        property, vtkCommand::ModifiedEvent, this, SLOT(scheduleHistogramUpdate()));
    }
  }
  // The published default polygon changes when the representation re-executes (new data,
  // other arrays): refresh the chart from the properties then.
  pqServerManagerModel* smModel = pqApplicationCore::instance()->getServerManagerModel();
  if (auto representation = smModel ? smModel->findItem<pqDataRepresentation*>(smproxy) : nullptr)
  {
    QObject::connect(representation, &pqDataRepresentation::dataUpdated, this,
      &pqFiberPolygonEditorWidget::schedulePropertiesToChart);
  }
  if (smproxy->GetProperty("Input"))
  {
    auto input = vtkSMPropertyHelper(smproxy, "Input").GetAsProxy();
    pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
    internals.InputSource = model ? model->findItem<pqPipelineSource*>(input) : nullptr;
    if (internals.InputSource)
    {
      QObject::connect(internals.InputSource, SIGNAL(dataUpdated(pqPipelineSource*)), this,
        SLOT(scheduleHistogramUpdate()));
    }
  }

  this->updateChartFromProperties();
  this->updateButtons();
  this->scheduleHistogramUpdate();
}

pqFiberPolygonEditorWidget::~pqFiberPolygonEditorWidget()
{
  this->Internals->Connections->Disconnect();
}

vtkFiberHistogramChart* pqFiberPolygonEditorWidget::chart() const
{
  return this->Internals->Chart;
}

vtkImageData* pqFiberPolygonEditorWidget::histogram() const
{
  return this->Internals->Histogram;
}

bool pqFiberPolygonEditorWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Internals->View && event->type() == QEvent::Resize)
  {
    this->Internals->RenderTimer.start();
  }
  return this->Superclass::eventFilter(watched, event);
}

void pqFiberPolygonEditorWidget::scheduleHistogramUpdate()
{
  this->Internals->HistogramTimer.start();
}

void pqFiberPolygonEditorWidget::schedulePropertiesToChart()
{
  if (!this->Internals->SettingProperties)
  {
    this->Internals->PropertiesTimer.start();
  }
}

void pqFiberPolygonEditorWidget::renderChart()
{
  if (this->isVisible())
  {
    this->Internals->Window->Render();
  }
}

void pqFiberPolygonEditorWidget::updateHistogram()
{
  auto& internals = *this->Internals;
  std::string names[2], error;
  vtkSmartPointer<vtkImageData> histogram =
    internals.Fetcher.Fetch(this->proxy(), HistogramBins, names, error);
  internals.Histogram = histogram;
  internals.Chart->SetHistogram(histogram);
  if (histogram)
  {
    internals.ArrayNames[0] = names[0];
    internals.ArrayNames[1] = names[1];
    internals.Chart->SetFieldNames(names[0], names[1]);
    internals.Status->setText(tr("Joint histogram of %1 and %2 (log10(1 + count)). Drag vertices "
                                 "or polygons; double-click an edge to add a vertex, right-click "
                                 "a vertex to remove it, Ctrl+wheel to scale.")
                                .arg(QString::fromStdString(names[0]))
                                .arg(QString::fromStdString(names[1])));
  }
  else
  {
    internals.Status->setText(tr("No histogram: %1").arg(QString::fromStdString(error)));
  }
  // The default box depends on the ranges.
  this->updateChartFromProperties();
  internals.Chart->ResetView();
  internals.RenderTimer.start();
}

void pqFiberPolygonEditorWidget::updateChartFromProperties()
{
  auto& internals = *this->Internals;
  std::vector<double> triplets = DoubleElements(internals.Triplets);
  std::vector<double> colors = DoubleElements(internals.Colors);
  std::vector<int> closed = IntElements(internals.ClosedFlags);
  internals.ShowingDefault = triplets.empty();
  if (internals.ShowingDefault)
  {
    // Exactly the polygon the representation draws for an empty list, as it publishes it
    // (FiberDefaultPolygon, placed on the whole dataset's histogram), read where the data is
    // through a data-server proxy: the display's own information properties would be read
    // from the client's object, which in client-server mode has no data. A first drag
    // writes it, edited, into FiberPolygons.
    if (!internals.Published)
    {
      vtkSMSessionProxyManager* pxm = this->proxy()->GetSessionProxyManager();
      internals.Published.TakeReference(pxm->NewProxy("misc", "FiberSurfacePublished"));
      if (internals.Published)
      {
        vtkSMPropertyHelper(internals.Published, "Representation").Set(this->proxy());
        internals.Published->UpdateVTKObjects();
      }
    }
    if (vtkSMProperty* published =
          internals.Published ? internals.Published->GetProperty("FiberDefaultPolygon") : nullptr)
    {
      internals.Published->UpdatePropertyInformation(published);
      std::vector<double> box = DoubleElements(published);
      const bool known = box.size() == 12 &&
        std::all_of(box.begin(), box.end(), [](double v) { return std::isfinite(v); });
      if (known)
      {
        triplets = box;
      }
    }
  }
  internals.SettingChart = true;
  internals.Chart->GetPolygonEditor()->SetFromFiberPolygonProperties(triplets, colors, closed);
  internals.SettingChart = false;
  this->updateButtons();
  internals.RenderTimer.start();
}

void pqFiberPolygonEditorWidget::onPolygonsModified()
{
  if (!this->Internals->SettingChart)
  {
    this->pushPropertiesFromChart();
  }
  this->updateButtons();
}

void pqFiberPolygonEditorWidget::onSelectionChanged()
{
  this->updateButtons();
}

void pqFiberPolygonEditorWidget::pushPropertiesFromChart()
{
  auto& internals = *this->Internals;
  std::vector<double> triplets, colors;
  std::vector<int> closed;
  internals.Chart->GetPolygonEditor()->GetFiberPolygonProperties(triplets, colors, closed);
  internals.SettingProperties = true;
  bool changed = SetDoubleElements(internals.Triplets, triplets);
  changed = SetDoubleElements(internals.Colors, colors) || changed;
  changed = SetIntElements(internals.ClosedFlags, closed) || changed;
  internals.SettingProperties = false;
  internals.ShowingDefault = triplets.empty();
  if (!changed)
  {
    return;
  }
  // Representation properties take effect at once: push them and render the view the
  // representation is in (changeFinished also makes the properties panel render).
  this->proxy()->UpdateVTKObjects();
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  if (auto representation = model ? model->findItem<pqDataRepresentation*>(this->proxy()) : nullptr)
  {
    representation->renderViewEventually();
  }
  Q_EMIT this->changeAvailable();
}

void pqFiberPolygonEditorWidget::updateButtons()
{
  auto& internals = *this->Internals;
  vtkFiberPolygonEditorItem* editor = internals.Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  internals.Add->setEnabled(count < MaximumPolygons);
  internals.Remove->setEnabled(count > 0);
  internals.Color->setEnabled(selected >= 0 || count == 1);
  const int target = selected >= 0 ? selected : (count == 1 ? 0 : -1);
  internals.Closed->setEnabled(target >= 0);
  internals.Closed->setChecked(target >= 0 ? editor->GetPolygonClosed(target) : true);
}

void pqFiberPolygonEditorWidget::addPolygon()
{
  auto& internals = *this->Internals;
  vtkFiberPolygonEditorItem* editor = internals.Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  if (count >= MaximumPolygons)
  {
    return;
  }
  double r1[2], r2[2];
  internals.Chart->GetAxis(vtkAxis::BOTTOM)->GetUnscaledRange(r1);
  internals.Chart->GetAxis(vtkAxis::LEFT)->GetUnscaledRange(r2);
  const double c1 = 0.5 * (r1[0] + r1[1]), c2 = 0.5 * (r2[0] + r2[1]);
  const double h1 = 0.15 * (r1[1] - r1[0]), h2 = 0.15 * (r2[1] - r2[0]);
  const double triangle[6] = { c1 - h1, c2 - h2, c1 + h1, c2 - h2, c1, c2 + h2 };
  double rgba[4];
  vtkFiberPolygonSet::GetDefaultColor(count, rgba);
  const int added = editor->AddPolygon(triangle, 3, true, rgba);
  if (added >= 0)
  {
    editor->SetSelection(added, -1);
  }
  internals.RenderTimer.start();
}

void pqFiberPolygonEditorWidget::removePolygon()
{
  vtkFiberPolygonEditorItem* editor = this->Internals->Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  if (count > 0)
  {
    editor->RemovePolygon(selected >= 0 ? selected : count - 1);
  }
  this->Internals->RenderTimer.start();
}

void pqFiberPolygonEditorWidget::choosePolygonColor()
{
  vtkFiberPolygonEditorItem* editor = this->Internals->Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  const int target = selected >= 0 ? selected : (count == 1 ? 0 : -1);
  if (target < 0)
  {
    return;
  }
  double rgba[4];
  editor->GetPolygons()->GetColor(target, rgba);
  const QColor initial = QColor::fromRgbF(rgba[0], rgba[1], rgba[2], rgba[3]);
  const QColor color = QColorDialog::getColor(initial, this, tr("Fiber Polygon Colour"),
    QColorDialog::ShowAlphaChannel | QColorDialog::DontUseNativeDialog);
  if (color.isValid())
  {
    editor->SetPolygonColor(target, color.redF(), color.greenF(), color.blueF(), color.alphaF());
    this->Internals->RenderTimer.start();
  }
}

void pqFiberPolygonEditorWidget::setPolygonClosed(bool closed)
{
  vtkFiberPolygonEditorItem* editor = this->Internals->Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  const int target = selected >= 0 ? selected : (count == 1 ? 0 : -1);
  if (target >= 0)
  {
    editor->SetPolygonClosed(target, closed);
    this->Internals->RenderTimer.start();
  }
}

void pqFiberPolygonEditorWidget::resetView()
{
  this->Internals->Chart->ResetView();
  this->Internals->RenderTimer.start();
}
