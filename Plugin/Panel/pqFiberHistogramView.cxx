// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberHistogramView.h"

#include "pqFiberPolygonChart.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"

#include "vtkCommand.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMViewProxy.h"

#include <QWidget>

#include <cstring>

namespace
{
/// Is `representation` a display shown as Fiber Surface?
bool IsFiberDisplay(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation ? representation->getProxy() : nullptr;
  if (!proxy || !proxy->GetProperty("FiberPolygons") || !proxy->GetProperty("Representation"))
  {
    return false;
  }
  const char* type = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  return type && std::strcmp(type, "Fiber Surface") == 0;
}
}

pqFiberHistogramView::pqFiberHistogramView(const QString& group, const QString& name,
  vtkSMProxy* viewProxy, pqServer* server, QObject* parentObject)
  : Superclass(fiberHistogramViewType(), group, name, vtkSMViewProxy::SafeDownCast(viewProxy),
      server, parentObject)
  , Connections(vtkEventQtSlotConnect::New())
{
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(
    &active, SIGNAL(sourceChanged(pqPipelineSource*)), this, SLOT(updateFiberDisplay()));
  QObject::connect(&active, SIGNAL(viewChanged(pqView*)), this, SLOT(updateFiberDisplay()));
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(
    model, SIGNAL(representationAdded(pqRepresentation*)), this, SLOT(updateFiberDisplay()));
  QObject::connect(
    model, SIGNAL(representationRemoved(pqRepresentation*)), this, SLOT(updateFiberDisplay()));
}

pqFiberHistogramView::~pqFiberHistogramView()
{
  this->Connections->Disconnect();
  this->Connections->Delete();
}

QWidget* pqFiberHistogramView::createWidget()
{
  auto host = new QWidget();
  host->setObjectName("FiberHistogramViewWidget");
  this->Chart = new pqFiberPolygonChart(host, host);
  this->Chart->setExtractButtonVisible(false);
  this->updateFiberDisplay();
  return host;
}

vtkSMProxy* pqFiberHistogramView::fiberDisplay() const
{
  return this->Chart ? this->Chart->representation() : nullptr;
}

pqFiberPolygonChart* pqFiberHistogramView::fiberChart() const
{
  return this->Chart;
}

void pqFiberHistogramView::updateFiberDisplay()
{
  if (!this->Chart)
  {
    return; // no widget yet
  }
  // The active source's display shown as Fiber Surface: in the active view when that is a
  // render view, else in any render view.
  pqDataRepresentation* found = nullptr;
  pqPipelineSource* source = pqActiveObjects::instance().activeSource();
  if (source)
  {
    pqView* activeView = pqActiveObjects::instance().activeView();
    for (int port = 0; port < source->getNumberOfOutputPorts() && !found; ++port)
    {
      pqOutputPort* output = source->getOutputPort(port);
      if (auto inActive = output->getRepresentation(activeView))
      {
        found = IsFiberDisplay(inActive) ? inActive : nullptr;
      }
      for (pqDataRepresentation* representation : output->getRepresentations(nullptr))
      {
        if (!found && qobject_cast<pqRenderView*>(representation->getView()) &&
          IsFiberDisplay(representation))
        {
          found = representation;
        }
      }
    }
  }
  // Follow a display changing its representation type (to or from Fiber Surface).
  this->Connections->Disconnect();
  if (source)
  {
    for (int port = 0; port < source->getNumberOfOutputPorts(); ++port)
    {
      for (pqDataRepresentation* representation :
        source->getOutputPort(port)->getRepresentations(nullptr))
      {
        if (vtkSMProperty* type = representation->getProxy()->GetProperty("Representation"))
        {
          this->Connections->Connect(type, vtkCommand::ModifiedEvent, this,
            SLOT(updateFiberDisplay()), nullptr, 0.0, Qt::QueuedConnection);
        }
      }
    }
  }
  this->Chart->setRepresentation(found ? found->getProxy() : nullptr);
}
