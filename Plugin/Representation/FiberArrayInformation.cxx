// SPDX-License-Identifier: BSD-3-Clause
#include "FiberArrayInformation.h"

#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"

namespace fibersurfaces
{
FieldArraysInfo DescribeFieldArrays(vtkPVDataInformation* info)
{
  FieldArraysInfo arrays;
  vtkPVDataSetAttributesInformation* pointInfo = info ? info->GetPointDataInformation() : nullptr;
  for (int i = 0; pointInfo && i < pointInfo->GetNumberOfArrays(); ++i)
  {
    vtkPVArrayInformation* array = pointInfo->GetArrayInformation(i);
    if (array && array->GetName())
    {
      FieldArrayInfo entry;
      entry.Name = array->GetName();
      entry.Components = array->GetNumberOfComponents();
      entry.Numeric = array->GetDataType() != VTK_STRING && array->GetDataType() != VTK_VARIANT;
      arrays.PointArrays.push_back(entry);
    }
  }
  vtkPVDataSetAttributesInformation* cellInfo = info ? info->GetCellDataInformation() : nullptr;
  for (int i = 0; cellInfo && i < cellInfo->GetNumberOfArrays(); ++i)
  {
    vtkPVArrayInformation* array = cellInfo->GetArrayInformation(i);
    if (array && array->GetName())
    {
      arrays.CellArrays.emplace_back(array->GetName());
    }
  }
  return arrays;
}
}
