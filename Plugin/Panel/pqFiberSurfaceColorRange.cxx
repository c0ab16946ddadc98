// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberSurfaceColorRange.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqServerManagerModel.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVRepresentedDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"

#include <cmath>
#include <string>

namespace
{
QString Number(double value)
{
  return QString::number(value, 'g', 4);
}

/// The first and last control point of a colour map (its range).
bool MapRange(vtkSMProxy* lut, double range[2])
{
  vtkSMProperty* points = lut ? lut->GetProperty("RGBPoints") : nullptr;
  if (!points)
  {
    return false;
  }
  vtkSMPropertyHelper helper(points);
  const unsigned int count = helper.GetNumberOfElements();
  if (count < 4)
  {
    return false;
  }
  range[0] = helper.GetAsDouble(0);
  range[1] = helper.GetAsDouble(count - 4);
  return true;
}
}

pqFiberSurfaceColorRange::pqFiberSurfaceColorRange(QObject* parentObject)
  : Superclass(parentObject)
{
  this->Timer.setSingleShot(true);
  this->Timer.setInterval(0);
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqFiberSurfaceColorRange::update);
}

pqFiberSurfaceColorRange::~pqFiberSurfaceColorRange()
{
  this->Connections->Disconnect();
}

void pqFiberSurfaceColorRange::setRepresentation(vtkSMProxy* representation)
{
  if (this->Representation == representation)
  {
    return;
  }
  this->Connections->Disconnect();
  if (this->Display)
  {
    QObject::disconnect(this->Display, nullptr, this, nullptr);
  }
  this->Representation = representation;
  this->Display = nullptr;
  if (representation)
  {
    // What the range depends on: the colour array and map, the polygons (and their opacity:
    // a hidden polygon draws nothing) and the data.
    for (const char* name : { "ColorArrayName", "LookupTable", "FiberPolygons",
           "FiberPolygonColors", "FiberPolygonClosed", "FiberArray1", "FiberArray2", "Opacity" })
    {
      if (vtkSMProperty* property = representation->GetProperty(name))
      {
        this->Connections->Connect(
          property, vtkCommand::ModifiedEvent, this, SLOT(scheduleUpdate()));
      }
    }
    pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
    this->Display = model ? model->findItem<pqDataRepresentation*>(representation) : nullptr;
    if (this->Display)
    {
      QObject::connect(this->Display, &pqDataRepresentation::dataUpdated, this,
        &pqFiberSurfaceColorRange::scheduleUpdate);
    }
  }
  this->scheduleUpdate();
}

void pqFiberSurfaceColorRange::setSuspended(bool suspended)
{
  this->Suspended = suspended;
  if (!suspended && this->Pending)
  {
    this->scheduleUpdate();
  }
}

void pqFiberSurfaceColorRange::scheduleUpdate()
{
  this->Pending = true;
  if (!this->Suspended)
  {
    this->Timer.start();
  }
}

void pqFiberSurfaceColorRange::update()
{
  this->Pending = false;
  vtkSMProxy* representation = this->Representation;
  if (!representation || !representation->GetProperty("ColorArrayName") ||
    !vtkSMPVRepresentationProxy::GetUsingScalarColoring(representation))
  {
    this->setDescription(QString());
    return;
  }
  vtkSMPropertyHelper colorArray(representation, "ColorArrayName");
  const std::string name = colorArray.GetInputArrayNameToProcess();
  const QString array = QString::fromStdString(name);
  if (colorArray.GetInputArrayAssociation() != vtkDataObject::POINT)
  {
    this->setDescription(
      tr("Color By %1: a cell array does not colour fiber surfaces.").arg(array));
    return;
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(representation, "LookupTable", true).GetAsProxy();
  double mapRange[2] = { 0.0, 0.0 };
  if (!lut || !MapRange(lut, mapRange))
  {
    this->setDescription(QString());
    return;
  }
  // A fresh gather, on every rank: the proxy's cached represented-data information follows
  // data updates only, not polygon edits.
  vtkNew<vtkPVRepresentedDataInformation> info;
  representation->GatherInformation(info);
  vtkPVArrayInformation* values = info->GetNumberOfPoints() > 0
    ? info->GetArrayInformation(name.c_str(), vtkDataObject::POINT)
    : nullptr;
  double surfaces[2] = { 0.0, -1.0 };
  if (values)
  {
    values->GetComponentRange(0, surfaces);
  }
  if (!(surfaces[0] <= surfaces[1]))
  {
    this->setDescription(tr("Color By %1: %2 to %3. No fiber surface is drawn, so the map keeps "
                            "its range.")
                           .arg(array, Number(mapRange[0]), Number(mapRange[1])));
    return;
  }
  const bool automatic = vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode", true).GetAsInt() !=
    vtkSMTransferFunctionManager::NEVER;
  if (!automatic)
  {
    this->setDescription(tr("Color By %1: a custom range, %2 to %3 (the map does not rescale "
                            "automatically); the fiber surfaces' values span %4 to %5.")
                           .arg(array, Number(mapRange[0]), Number(mapRange[1]),
                             Number(surfaces[0]), Number(surfaces[1])));
    return;
  }
  double wanted[2] = { surfaces[0], surfaces[1] };
  if (wanted[1] <= wanted[0])
  {
    // One value on every surface: a colour map needs a span.
    wanted[1] = wanted[0] + std::max(std::abs(wanted[0]), 1.0) * 1e-6;
  }
  if (mapRange[0] != wanted[0] || mapRange[1] != wanted[1])
  {
    vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, wanted[0], wanted[1], false);
    if (vtkSMProxy* opacity = vtkSMPropertyHelper(lut, "ScalarOpacityFunction", true).GetAsProxy())
    {
      vtkSMTransferFunctionProxy::RescaleTransferFunction(opacity, wanted[0], wanted[1], false);
    }
    lut->UpdateVTKObjects();
    if (this->Display)
    {
      this->Display->renderViewEventually();
    }
  }
  this->setDescription(tr("Color By %1: the range over the fiber surfaces, %2 to %3 (Rescale to "
                          "Data Range gives the whole volume's, until the next edit).")
                         .arg(array, Number(surfaces[0]), Number(surfaces[1])));
}

void pqFiberSurfaceColorRange::setDescription(const QString& description)
{
  if (this->Description != description)
  {
    this->Description = description;
    Q_EMIT this->descriptionChanged(description);
  }
}
