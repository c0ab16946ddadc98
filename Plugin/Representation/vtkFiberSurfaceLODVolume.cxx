// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceLODVolume.h"

#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkFiberSurfaceLODVolume);

vtkFiberSurfaceLODVolume::vtkFiberSurfaceLODVolume() = default;
vtkFiberSurfaceLODVolume::~vtkFiberSurfaceLODVolume() = default;

void vtkFiberSurfaceLODVolume::SetFiberMapper(vtkFiberSurfaceVolumeMapper* mapper)
{
  this->FiberMapper = mapper; // read at each render, not a change of this prop
}

bool vtkFiberSurfaceLODVolume::DrawsWithOpaqueGeometry(vtkViewport* viewport)
{
  auto* renderer = vtkRenderer::SafeDownCast(viewport);
  return renderer && this->FiberMapper && this->GetVisibility() && renderer->GetUseFXAA() &&
    !renderer->GetSelector() && !renderer->GetUseSSAO() && !renderer->GetUseShadows() &&
    !renderer->GetUseHiddenLineRemoval() &&
    (!this->EnableLOD || this->SelectLOD() == this->HighLODId) &&
    this->FiberMapper->GetAllPolygonsOpaque();
}

int vtkFiberSurfaceLODVolume::RenderOpaqueGeometry(vtkViewport* viewport)
{
  int drawn = this->Superclass::RenderOpaqueGeometry(viewport);
  this->DrawnInOpaquePass = this->DrawsWithOpaqueGeometry(viewport);
  this->LastDrawnWithOpaqueGeometry = this->DrawnInOpaquePass;
  if (this->DrawnInOpaquePass)
  {
    drawn += this->Superclass::RenderVolumetricGeometry(viewport);
  }
  return drawn;
}

int vtkFiberSurfaceLODVolume::RenderVolumetricGeometry(vtkViewport* viewport)
{
  if (this->DrawnInOpaquePass)
  {
    this->DrawnInOpaquePass = false; // drawn already, before FXAA
    return 0;
  }
  return this->Superclass::RenderVolumetricGeometry(viewport);
}

void vtkFiberSurfaceLODVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberMapper: " << this->FiberMapper.Get() << "\n";
  os << indent << "LastDrawnWithOpaqueGeometry: " << this->LastDrawnWithOpaqueGeometry << "\n";
}
