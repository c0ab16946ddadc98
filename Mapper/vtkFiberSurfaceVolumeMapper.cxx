// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceVolumeMapper.h"

#include "FiberSurfaceFS.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkFiberSurfaceVolumeMapper);

vtkFiberSurfaceVolumeMapper::vtkFiberSurfaceVolumeMapper() = default;
vtkFiberSurfaceVolumeMapper::~vtkFiberSurfaceVolumeMapper() = default;

void vtkFiberSurfaceVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberShaderBytes: " << std::char_traits<char>::length(FiberSurfaceFS) << "\n";
}
