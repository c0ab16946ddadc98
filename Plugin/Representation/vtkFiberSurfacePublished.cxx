// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfacePublished.h"

#include "vtkCompositeRepresentation.h"
#include "vtkFiberSurfaceRepresentation.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkFiberSurfacePublished);

vtkFiberSurfacePublished::vtkFiberSurfacePublished()
{
  std::fill(this->NoRanges, this->NoRanges + 4, std::nan(""));
  std::fill(this->NoPolygon, this->NoPolygon + 12, std::nan(""));
}

vtkFiberSurfacePublished::~vtkFiberSurfacePublished() = default;

void vtkFiberSurfacePublished::SetRepresentation(vtkObject* representation)
{
  this->Representation = representation;
}

vtkFiberSurfaceRepresentation* vtkFiberSurfacePublished::Fiber()
{
  vtkObject* object = this->Representation;
  if (auto composite = vtkCompositeRepresentation::SafeDownCast(object))
  {
    object = composite->GetActiveRepresentation();
  }
  return vtkFiberSurfaceRepresentation::SafeDownCast(object);
}

const char* vtkFiberSurfacePublished::GetResolvedFiberArray1()
{
  vtkFiberSurfaceRepresentation* fiber = this->Fiber();
  return fiber ? fiber->GetResolvedFiberArray1() : "";
}

const char* vtkFiberSurfacePublished::GetResolvedFiberArray2()
{
  vtkFiberSurfaceRepresentation* fiber = this->Fiber();
  return fiber ? fiber->GetResolvedFiberArray2() : "";
}

double* vtkFiberSurfacePublished::GetFiberRanges()
{
  vtkFiberSurfaceRepresentation* fiber = this->Fiber();
  return fiber ? fiber->GetFiberRanges() : this->NoRanges;
}

double* vtkFiberSurfacePublished::GetFiberDefaultPolygon()
{
  vtkFiberSurfaceRepresentation* fiber = this->Fiber();
  return fiber ? fiber->GetFiberDefaultPolygon() : this->NoPolygon;
}

double* vtkFiberSurfacePublished::GetFiberNoDataCounts()
{
  vtkFiberSurfaceRepresentation* fiber = this->Fiber();
  return fiber ? fiber->GetFiberNoDataCounts() : this->NoCounts;
}

void vtkFiberSurfacePublished::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Representation: " << this->Representation.Get() << "\n";
}
