// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberArrayInformation.h
 * @brief ParaView's data information as the fiber field rule sees it (FiberFieldArrays.h), so
 * that the client side (the FiberArray domains, the panel) chooses and checks arrays exactly
 * as the representation and the filters do on the data.
 */
#ifndef FiberArrayInformation_h
#define FiberArrayInformation_h

#include "FiberFieldArrays.h"
#include "FiberSurfacesRepresentationModule.h" // for export macro

class vtkPVDataInformation;

namespace fibersurfaces
{
/// The point and cell arrays `info` lists (for composite data: those of any block).
FIBERSURFACESREPRESENTATION_EXPORT FieldArraysInfo DescribeFieldArrays(vtkPVDataInformation* info);
}

#endif
