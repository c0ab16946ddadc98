// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberPolygonChart.h"

#include "pqFiberJointHistogramFetcher.h"
#include "pqFiberSurfaceColorRange.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "vtkDataObject.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqView.h"
#include "pqServerManagerModel.h"

#include "QVTKRenderWidget.h"
#include "vtkAxis.h"
#include "vtkCommand.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkFiberHistogramChart.h"
#include "vtkFiberPolygonEditorItem.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkRenderer.h"
#include "vtkSMDoubleVectorProperty.h"
#include "vtkSMIntVectorProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
constexpr int HistogramBins = 256;
/// The mapper draws at most this many polygons.
constexpr int MaximumPolygons = vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons;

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

class pqFiberPolygonChart::pqInternals
{
public:
  QPointer<QVTKRenderWidget> View;
  vtkNew<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkContextView> ContextView;
  vtkNew<vtkFiberHistogramChart> Chart;
  vtkNew<vtkEventQtSlotConnect> EditorConnections;
  vtkNew<vtkEventQtSlotConnect> PropertyConnections;
  vtkSmartPointer<vtkImageData> Histogram;
  pqFiberJointHistogramFetcher Fetcher;
  QString Status;
  QPointer<QLabel> StatusLabel;
  QPointer<QToolButton> Add;
  QPointer<QToolButton> Remove;
  QPointer<QToolButton> Color;
  QPointer<QCheckBox> Closed;
  QPointer<QToolButton> Reset;
  QPointer<QToolButton> Refresh;
  QPointer<QToolButton> Extract;
  /// The two arrays the last histogram was made of: the arrays the display draws.
  std::string ArrayNames[2];

  QTimer HistogramTimer;
  QTimer PropertiesTimer;
  QTimer RenderTimer;
  QPointer<pqPipelineSource> InputSource;
  QPointer<pqDataRepresentation> Display;
  vtkWeakPointer<vtkSMProxy> Representation;
  /// Reads what the representation draws where its data is (FiberSurfacePublished).
  vtkSmartPointer<vtkSMProxy> Published;

  vtkSMProperty* Triplets = nullptr;
  vtkSMProperty* Colors = nullptr;
  vtkSMProperty* ClosedFlags = nullptr;

  /// Color By over the drawn surfaces, and the line that says which range the map has.
  pqFiberSurfaceColorRange ColorRange;
  QPointer<QLabel> ColorRangeLabel;

  /// True between an editor drag's start and end: the views render interactive frames.
  bool Dragging = false;

  /// True while the chart is being set from the properties (its events are not echoed back)
  /// or the properties from the chart (their events are not echoed into the chart).
  bool SettingChart = false;
  bool SettingProperties = false;
};

pqFiberPolygonChart::pqFiberPolygonChart(QWidget* host, QObject* parentObject)
  : Superclass(parentObject)
  , Internals(new pqInternals())
{
  auto& internals = *this->Internals;
  // The chart in a QVTKRenderWidget, as ParaView's 2D transfer function editor does.
  internals.View = new QVTKRenderWidget(host);
  internals.View->setObjectName("FiberHistogramView");
  internals.View->setEnableHiDPI(true);
  internals.View->setRenderWindow(internals.Window);
  internals.View->setFocusPolicy(Qt::StrongFocus);
  // The chart lays itself out from the scene size of its last render. Render on every resize,
  // or a widget resized while out of sight would map mouse events with the plot rectangle of
  // an older size.
  internals.View->installEventFilter(this);
  internals.ContextView->SetRenderWindow(internals.Window);
  internals.ContextView->SetInteractor(internals.View->interactor());
  internals.ContextView->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  internals.Chart->SetFieldNames("FiberArray1", "FiberArray2");
  internals.ContextView->GetScene()->AddItem(internals.Chart);

  auto layout = new QVBoxLayout(host);
  layout->setMargin(0);
  layout->addWidget(internals.View, 1);
  // Two rows of three tool buttons (text only, as wide as their text, sharing the row): one
  // row of push buttons made the properties panel about 500 pixels wide.
  auto buttons = new QGridLayout();
  buttons->setSpacing(4);
  auto makeButton = [host](const char* name, const QString& text, const QString& tip) {
    auto button = new QToolButton(host);
    button->setObjectName(name);
    button->setText(text);
    button->setToolTip(tip);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    return button;
  };
  internals.Add =
    makeButton("AddPolygon", tr("Add"), tr("Add a triangle in the middle of the view"));
  internals.Remove =
    makeButton("RemovePolygon", tr("Remove"), tr("Remove the selected polygon (or the last one)"));
  internals.Color =
    makeButton("PolygonColor", tr("Color..."), tr("Colour and opacity of the selected polygon"));
  internals.Closed = new QCheckBox(tr("Closed"), host);
  internals.Closed->setObjectName("PolygonClosed");
  internals.Closed->setToolTip(tr("Closed polygon (checked) or open polyline"));
  internals.Reset =
    makeButton("ResetView", tr("Fit"), tr("Fit the axes to the histogram and the polygons (r)"));
  internals.Refresh = makeButton(
    "RefreshHistogram", tr("Refresh"), tr("Recompute the joint histogram on the server"));
  buttons->addWidget(internals.Add, 0, 0);
  buttons->addWidget(internals.Remove, 0, 1);
  buttons->addWidget(internals.Color, 0, 2);
  buttons->addWidget(internals.Closed, 1, 0);
  buttons->addWidget(internals.Reset, 1, 1);
  buttons->addWidget(internals.Refresh, 1, 2);
  internals.Extract = makeButton("ExtractFiberSurface", tr("Extract Mesh"),
    tr("Add an Extract Fiber Surface filter of this display's input with the polygons shown "
       "(press Apply): the surfaces as triangles, with their areas and enclosed volumes"));
  buttons->addWidget(internals.Extract, 2, 0, 1, 3);
  for (int column = 0; column < 3; ++column)
  {
    buttons->setColumnStretch(column, 1);
  }
  layout->addLayout(buttons);
  internals.StatusLabel = new QLabel(host);
  internals.StatusLabel->setObjectName("Status");
  internals.StatusLabel->setWordWrap(true);
  layout->addWidget(internals.StatusLabel);
  internals.ColorRangeLabel = new QLabel(host);
  internals.ColorRangeLabel->setObjectName("ColorRange");
  internals.ColorRangeLabel->setWordWrap(true);
  internals.ColorRangeLabel->setVisible(false);
  layout->addWidget(internals.ColorRangeLabel);
  QObject::connect(&internals.ColorRange, &pqFiberSurfaceColorRange::descriptionChanged, this,
    [this](const QString& text) {
      this->Internals->ColorRangeLabel->setText(text);
      this->Internals->ColorRangeLabel->setVisible(!text.isEmpty());
    });
  QObject::connect(internals.Add, &QToolButton::clicked, this, &pqFiberPolygonChart::addPolygon);
  QObject::connect(
    internals.Remove, &QToolButton::clicked, this, &pqFiberPolygonChart::removePolygon);
  QObject::connect(
    internals.Color, &QToolButton::clicked, this, &pqFiberPolygonChart::choosePolygonColor);
  QObject::connect(
    internals.Closed, &QCheckBox::clicked, this, &pqFiberPolygonChart::setPolygonClosed);
  QObject::connect(internals.Reset, &QToolButton::clicked, this, &pqFiberPolygonChart::resetView);
  QObject::connect(
    internals.Refresh, &QToolButton::clicked, this, &pqFiberPolygonChart::updateHistogram);
  QObject::connect(
    internals.Extract, &QToolButton::clicked, this, &pqFiberPolygonChart::extractSurfaces);
  QObject::connect(
    this, &pqFiberPolygonChart::polygonsChanged, this, &pqFiberPolygonChart::updateButtons);

  // Coalescing timers: several property changes in a row (Python sets the three one by
  // one) give one chart update; several data updates give one histogram.
  for (QTimer* timer :
    { &internals.HistogramTimer, &internals.PropertiesTimer, &internals.RenderTimer })
  {
    timer->setSingleShot(true);
    timer->setInterval(0);
  }
  QObject::connect(
    &internals.HistogramTimer, &QTimer::timeout, this, &pqFiberPolygonChart::updateHistogram);
  QObject::connect(&internals.PropertiesTimer, &QTimer::timeout, this,
    &pqFiberPolygonChart::updateChartFromProperties);
  QObject::connect(&internals.RenderTimer, &QTimer::timeout, this, &pqFiberPolygonChart::renderNow);

  // Chart -> properties.
  vtkFiberPolygonEditorItem* editor = internals.Chart->GetPolygonEditor();
  internals.EditorConnections->Connect(
    editor, vtkFiberPolygonEditorItem::PolygonsModifiedEvent, this, SLOT(onPolygonsModified()));
  internals.EditorConnections->Connect(
    editor, vtkCommand::SelectionChangedEvent, this, SIGNAL(polygonsChanged()));
  internals.EditorConnections->Connect(
    editor, vtkCommand::StartInteractionEvent, this, SLOT(onDragStarted()));
  internals.EditorConnections->Connect(
    editor, vtkCommand::EndInteractionEvent, this, SLOT(onDragEnded()));
  this->setStatus(tr("No Fiber Surface display."));
}

pqFiberPolygonChart::~pqFiberPolygonChart()
{
  this->Internals->EditorConnections->Disconnect();
  this->Internals->PropertyConnections->Disconnect();
}

void pqFiberPolygonChart::setExtractButtonVisible(bool visible)
{
  this->Internals->Extract->setVisible(visible);
}

QVTKRenderWidget* pqFiberPolygonChart::widget() const
{
  return this->Internals->View;
}

vtkFiberHistogramChart* pqFiberPolygonChart::chart() const
{
  return this->Internals->Chart;
}

vtkImageData* pqFiberPolygonChart::histogram() const
{
  return this->Internals->Histogram;
}

vtkSMProxy* pqFiberPolygonChart::representation() const
{
  return this->Internals->Representation;
}

QString pqFiberPolygonChart::status() const
{
  return this->Internals->Status;
}

void pqFiberPolygonChart::setStatus(const QString& status)
{
  if (this->Internals->Status != status)
  {
    this->Internals->Status = status;
    if (this->Internals->StatusLabel)
    {
      this->Internals->StatusLabel->setText(status);
    }
    Q_EMIT this->statusChanged(status);
  }
}

void pqFiberPolygonChart::setRepresentation(vtkSMProxy* smproxy)
{
  auto& internals = *this->Internals;
  if (internals.Representation == smproxy)
  {
    return;
  }
  internals.PropertyConnections->Disconnect();
  if (internals.InputSource)
  {
    QObject::disconnect(internals.InputSource, nullptr, this, nullptr);
  }
  if (internals.Display)
  {
    QObject::disconnect(internals.Display, nullptr, this, nullptr);
  }
  internals.Representation = smproxy;
  internals.Published = nullptr;
  internals.Fetcher.Release();
  internals.InputSource = nullptr;
  internals.Display = nullptr;
  internals.Triplets = smproxy ? smproxy->GetProperty("FiberPolygons") : nullptr;
  internals.Colors = smproxy ? smproxy->GetProperty("FiberPolygonColors") : nullptr;
  internals.ClosedFlags = smproxy ? smproxy->GetProperty("FiberPolygonClosed") : nullptr;
  if (smproxy)
  {
    // Properties -> chart.
    for (vtkSMProperty* property : { internals.Triplets, internals.Colors, internals.ClosedFlags })
    {
      if (property)
      {
        internals.PropertyConnections->Connect(
          property, vtkCommand::ModifiedEvent, this, SLOT(schedulePropertiesToChart()));
      }
    }
    // The histogram follows the arrays and the input's data.
    for (const char* name : { "FiberArray1", "FiberArray2" })
    {
      if (vtkSMProperty* property = smproxy->GetProperty(name))
      {
        internals.PropertyConnections->Connect(
          property, vtkCommand::ModifiedEvent, this, SLOT(scheduleHistogramUpdate()));
      }
    }
    pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
    // The published default polygon changes when the representation re-executes (new data,
    // other arrays): refresh the chart from the properties then.
    internals.Display = model ? model->findItem<pqDataRepresentation*>(smproxy) : nullptr;
    if (internals.Display)
    {
      QObject::connect(internals.Display, &pqDataRepresentation::dataUpdated, this,
        &pqFiberPolygonChart::schedulePropertiesToChart);
    }
    if (smproxy->GetProperty("Input"))
    {
      auto input = vtkSMPropertyHelper(smproxy, "Input").GetAsProxy();
      internals.InputSource = model ? model->findItem<pqPipelineSource*>(input) : nullptr;
      if (internals.InputSource)
      {
        QObject::connect(internals.InputSource, SIGNAL(dataUpdated(pqPipelineSource*)), this,
          SLOT(scheduleHistogramUpdate()));
      }
    }
  }
  internals.ColorRange.setRepresentation(smproxy);
  this->updateChartFromProperties();
  this->scheduleHistogramUpdate();
}

bool pqFiberPolygonChart::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Internals->View && event->type() == QEvent::Resize)
  {
    this->scheduleRender();
  }
  // The wheel belongs to the chart once it has focus (a click on it) or with a modifier, as
  // in ParaView's transfer function editors; otherwise it scrolls the properties panel that
  // the chart sits in. An ignored wheel event goes on to the parent widgets.
  if (watched == this->Internals->View && event->type() == QEvent::Wheel)
  {
    auto wheel = static_cast<QWheelEvent*>(event);
    const Qt::KeyboardModifiers modifiers =
      Qt::ControlModifier | Qt::ShiftModifier | Qt::AltModifier;
    if (!this->Internals->View->hasFocus() && !(wheel->modifiers() & modifiers))
    {
      wheel->ignore();
      return true;
    }
  }
  return this->Superclass::eventFilter(watched, event);
}

void pqFiberPolygonChart::scheduleHistogramUpdate()
{
  this->Internals->HistogramTimer.start();
}

void pqFiberPolygonChart::schedulePropertiesToChart()
{
  if (!this->Internals->SettingProperties)
  {
    this->Internals->PropertiesTimer.start();
  }
}

void pqFiberPolygonChart::scheduleRender()
{
  this->Internals->RenderTimer.start();
}

void pqFiberPolygonChart::renderNow()
{
  if (this->Internals->View && this->Internals->View->isVisible())
  {
    this->Internals->Window->Render();
  }
}

void pqFiberPolygonChart::resetView()
{
  this->Internals->Chart->ResetView();
  this->scheduleRender();
}

void pqFiberPolygonChart::updateHistogram()
{
  auto& internals = *this->Internals;
  vtkSmartPointer<vtkImageData> histogram;
  std::string names[2], error = "no Fiber Surface display";
  if (internals.Representation)
  {
    histogram = internals.Fetcher.Fetch(internals.Representation, HistogramBins, names, error);
  }
  internals.Histogram = histogram;
  internals.Chart->SetHistogram(histogram);
  internals.ArrayNames[0] = histogram ? names[0] : std::string();
  internals.ArrayNames[1] = histogram ? names[1] : std::string();
  if (histogram)
  {
    internals.Chart->SetFieldNames(names[0], names[1]);
    this->setStatus(tr("Joint histogram of %1 and %2 (log10(1 + count)). Drag vertices or "
                       "polygons; double-click an edge to add a vertex, right-click a vertex "
                       "to remove it, Ctrl+wheel to scale.")
                      .arg(QString::fromStdString(names[0]))
                      .arg(QString::fromStdString(names[1])));
  }
  else
  {
    this->setStatus(tr("No histogram: %1").arg(QString::fromStdString(error)));
  }
  // The default box depends on the ranges.
  this->updateChartFromProperties();
  internals.Chart->ResetView();
  this->scheduleRender();
}

void pqFiberPolygonChart::updateChartFromProperties()
{
  auto& internals = *this->Internals;
  std::vector<double> triplets = DoubleElements(internals.Triplets);
  std::vector<double> colors = DoubleElements(internals.Colors);
  std::vector<int> closed = IntElements(internals.ClosedFlags);
  if (triplets.empty() && internals.Representation)
  {
    // Exactly the polygon the representation draws for an empty list, as it publishes it
    // (FiberDefaultPolygon, placed on the whole dataset's histogram), read where the data is
    // through a data-server proxy: the display's own information properties would be read
    // from the client's object, which in client-server mode has no data. A first drag
    // writes it, edited, into FiberPolygons.
    if (!internals.Published)
    {
      vtkSMSessionProxyManager* pxm = internals.Representation->GetSessionProxyManager();
      internals.Published.TakeReference(pxm->NewProxy("misc", "FiberSurfacePublished"));
      if (internals.Published)
      {
        vtkSMPropertyHelper(internals.Published, "Representation").Set(internals.Representation);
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
  Q_EMIT this->polygonsChanged();
  this->scheduleRender();
}

void pqFiberPolygonChart::onPolygonsModified()
{
  if (!this->Internals->SettingChart)
  {
    this->pushPropertiesFromChart();
  }
  Q_EMIT this->polygonsChanged();
  this->scheduleRender();
}

void pqFiberPolygonChart::pushPropertiesFromChart()
{
  auto& internals = *this->Internals;
  if (!internals.Representation)
  {
    return;
  }
  std::vector<double> triplets, colors;
  std::vector<int> closed;
  internals.Chart->GetPolygonEditor()->GetFiberPolygonProperties(triplets, colors, closed);
  internals.SettingProperties = true;
  bool changed = SetDoubleElements(internals.Triplets, triplets);
  changed = SetDoubleElements(internals.Colors, colors) || changed;
  changed = SetIntElements(internals.ClosedFlags, closed) || changed;
  internals.SettingProperties = false;
  if (!changed)
  {
    return;
  }
  // Representation properties take effect at once: push them and render the views the
  // representation is in. While a drag goes on, an interactive frame now (subsampled by the
  // mapper to fit ParaView's interactive frame time, as a camera drag is); the still frame
  // follows when the drag ends.
  internals.Representation->UpdateVTKObjects();
  if (internals.Display)
  {
    pqView* view = internals.Display->getView();
    if (internals.Dragging && view && view->getViewProxy())
    {
      view->getViewProxy()->InteractiveRender();
    }
    else
    {
      internals.Display->renderViewEventually();
    }
  }
  Q_EMIT this->polygonsEdited();
}

void pqFiberPolygonChart::onDragStarted()
{
  this->Internals->Dragging = true;
  this->Internals->ColorRange.setSuspended(true);
}

void pqFiberPolygonChart::onDragEnded()
{
  auto& internals = *this->Internals;
  internals.Dragging = false;
  internals.ColorRange.setSuspended(false);
  if (internals.Display)
  {
    internals.Display->renderViewEventually(); // the full-resolution frame
  }
}

void pqFiberPolygonChart::updateButtons()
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
  internals.Extract->setEnabled(count > 0 && internals.Display && internals.Histogram);
}

void pqFiberPolygonChart::extractSurfaces()
{
  auto& internals = *this->Internals;
  pqOutputPort* input = internals.Display ? internals.Display->getOutputPortFromInput() : nullptr;
  std::vector<double> triplets, colors;
  std::vector<int> closed;
  internals.Chart->GetPolygonEditor()->GetFiberPolygonProperties(triplets, colors, closed);
  if (!input || internals.ArrayNames[0].empty() || triplets.empty())
  {
    this->setStatus(
      tr("Extract Mesh needs a Fiber Surface display with a histogram and a polygon."));
    return;
  }
  // What fibersurfaces.extract(display) makes in pvpython: the display's input, the arrays
  // it draws and the polygons the chart shows (the published default while FiberPolygons is
  // empty). Like any new filter it waits for Apply.
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqPipelineSource* filter = builder->createFilter(
    "filters", "ExtractFiberSurface", input->getSource(), input->getPortNumber());
  if (!filter)
  {
    this->setStatus(
      tr("Extract Mesh: the plugin's Extract Fiber Surface filter is not available."));
    return;
  }
  vtkSMProxy* proxy = filter->getProxy();
  vtkSMPropertyHelper(proxy, "FiberArray1")
    .SetInputArrayToProcess(
      vtkDataObject::FIELD_ASSOCIATION_POINTS, internals.ArrayNames[0].c_str());
  vtkSMPropertyHelper(proxy, "FiberArray2")
    .SetInputArrayToProcess(
      vtkDataObject::FIELD_ASSOCIATION_POINTS, internals.ArrayNames[1].c_str());
  SetDoubleElements(proxy->GetProperty("FiberPolygons"), triplets);
  SetIntElements(proxy->GetProperty("FiberPolygonClosed"), closed);
  proxy->UpdateVTKObjects();
}

void pqFiberPolygonChart::addPolygon()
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
  this->scheduleRender();
}

void pqFiberPolygonChart::removePolygon()
{
  vtkFiberPolygonEditorItem* editor = this->Internals->Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  if (count > 0)
  {
    editor->RemovePolygon(selected >= 0 ? selected : count - 1);
  }
  this->scheduleRender();
}

void pqFiberPolygonChart::choosePolygonColor()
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
  const QColor color = QColorDialog::getColor(initial, this->Internals->View,
    tr("Fiber Polygon Colour"), QColorDialog::ShowAlphaChannel | QColorDialog::DontUseNativeDialog);
  if (color.isValid())
  {
    editor->SetPolygonColor(target, color.redF(), color.greenF(), color.blueF(), color.alphaF());
    this->scheduleRender();
  }
}

void pqFiberPolygonChart::setPolygonClosed(bool closed)
{
  vtkFiberPolygonEditorItem* editor = this->Internals->Chart->GetPolygonEditor();
  const int count = editor->GetPolygons()->GetNumberOfPolygons();
  const int selected = editor->GetSelectedPolygon();
  const int target = selected >= 0 ? selected : (count == 1 ? 0 : -1);
  if (target >= 0)
  {
    editor->SetPolygonClosed(target, closed);
    this->scheduleRender();
  }
}
