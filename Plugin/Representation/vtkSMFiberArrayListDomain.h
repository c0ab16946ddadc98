// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMFiberArrayListDomain
 * @brief The array list of FiberArray1/FiberArray2 (and of the filters' Array1/Array2), whose
 * defaults are the two arrays the representation draws.
 *
 * ParaView's own vtkSMArrayListDomain gives both properties the same default (the first
 * array) when the data has no `f1`/`f2`, while the representation then drew another array:
 * the GUI, traces and state files said one thing and the image another. This domain lists
 * the same arrays but sets each property's default by the rule of FiberFieldArrays.h, on the
 * input's data information: `f1` and `f2`, else the first two different single-component
 * point arrays. Without data information (an input not updated yet) the name is left empty,
 * which the representation and the filters read as "choose by the rule", never as a
 * placeholder array name.
 *
 * XML: `<FiberArrayListDomain name="array_list" attribute_type="Scalars" fiber_array="2">`
 * with the required properties `Input` (function "Input") and, for the second array, the
 * first array's property (function "FirstArray").
 */
#ifndef vtkSMFiberArrayListDomain_h
#define vtkSMFiberArrayListDomain_h

#include "FiberSurfacesRepresentationModule.h" // for export macro
#include "vtkSMArrayListDomain.h"

class FIBERSURFACESREPRESENTATION_EXPORT vtkSMFiberArrayListDomain : public vtkSMArrayListDomain
{
public:
  static vtkSMFiberArrayListDomain* New();
  vtkTypeMacro(vtkSMFiberArrayListDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Sets the property (a 5-element SetInputArrayToProcess property) to the rule's choice.
  int SetDefaultValues(vtkSMProperty* property, bool useUncheckedValues) override;

  /// 1 or 2: which of the two fields the property names.
  vtkGetMacro(FiberArray, int);

protected:
  vtkSMFiberArrayListDomain();
  ~vtkSMFiberArrayListDomain() override;

  int ReadXMLAttributes(vtkSMProperty* property, vtkPVXMLElement* element) override;

private:
  vtkSMFiberArrayListDomain(const vtkSMFiberArrayListDomain&) = delete;
  void operator=(const vtkSMFiberArrayListDomain&) = delete;

  int FiberArray = 1;
};

#endif
