// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMFiberArrayListDomain.h"

#include "FiberArrayInformation.h"

#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMStringVectorProperty.h"

#include <string>

vtkStandardNewMacro(vtkSMFiberArrayListDomain);

vtkSMFiberArrayListDomain::vtkSMFiberArrayListDomain() = default;
vtkSMFiberArrayListDomain::~vtkSMFiberArrayListDomain() = default;

int vtkSMFiberArrayListDomain::ReadXMLAttributes(vtkSMProperty* property, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(property, element))
  {
    return 0;
  }
  int which = 1;
  if (element->GetScalarAttribute("fiber_array", &which) && (which == 1 || which == 2))
  {
    this->FiberArray = which;
  }
  return 1;
}

int vtkSMFiberArrayListDomain::SetDefaultValues(vtkSMProperty* property, bool useUncheckedValues)
{
  auto svp = vtkSMStringVectorProperty::SafeDownCast(property);
  if (!svp || svp->GetNumberOfElements() != 5)
  {
    return this->Superclass::SetDefaultValues(property, useUncheckedValues);
  }
  const fibersurfaces::FieldArraysInfo arrays =
    fibersurfaces::DescribeFieldArrays(this->GetInputDataInformation("Input"));
  std::string names[2];
  if (this->FiberArray == 2)
  {
    if (vtkSMProperty* first = this->GetRequiredProperty("FirstArray"))
    {
      vtkSMPropertyHelper helper(first);
      helper.SetUseUnchecked(useUncheckedValues);
      const char* name = helper.GetInputArrayNameToProcess();
      names[0] = name ? name : "";
    }
  }
  fibersurfaces::ChooseFiberArrays(fibersurfaces::FieldCandidates(arrays), names);
  vtkSMPropertyHelper helper(property);
  helper.SetUseUnchecked(useUncheckedValues);
  helper.SetInputArrayToProcess(
    vtkDataObject::FIELD_ASSOCIATION_POINTS, names[this->FiberArray - 1].c_str());
  return 1;
}

void vtkSMFiberArrayListDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberArray: " << this->FiberArray << "\n";
}
