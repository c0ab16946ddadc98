// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceLODVolume.h"

#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderer.h"

vtkStandardNewMacro(vtkFiberSurfaceLODVolume);

vtkFiberSurfaceLODVolume::vtkFiberSurfaceLODVolume()
{
  this->FXAACallback->SetCallback(&vtkFiberSurfaceLODVolume::RunDeferredFXAA);
  this->FXAACallback->SetClientData(this);
}

vtkFiberSurfaceLODVolume::~vtkFiberSurfaceLODVolume()
{
  if (this->FXAARenderer && this->FXAAObserver)
  {
    this->FXAARenderer->RemoveObserver(this->FXAAObserver);
  }
}

void vtkFiberSurfaceLODVolume::SetFiberMapper(vtkFiberSurfaceVolumeMapper* mapper)
{
  this->FiberMapper = mapper; // read at each render, not a change of this prop
}

bool vtkFiberSurfaceLODVolume::FXAAReaches(vtkViewport* viewport)
{
  auto* renderer = vtkOpenGLRenderer::SafeDownCast(viewport);
  return renderer && this->FiberMapper && this->GetVisibility() && renderer->GetUseFXAA() &&
    !renderer->GetSelector() && !renderer->GetUseSSAO() && !renderer->GetUseShadows() &&
    !renderer->GetUseHiddenLineRemoval() &&
    (!this->EnableLOD || this->SelectLOD() == this->HighLODId);
}

bool vtkFiberSurfaceLODVolume::DrawsWithOpaqueGeometry(vtkViewport* viewport)
{
  return this->FXAAReaches(viewport) && this->FiberMapper->GetAllPolygonsOpaque();
}

void vtkFiberSurfaceLODVolume::DeferFXAA(vtkRenderer* renderer)
{
  renderer->SetUseFXAA(false); // this frame only: RunDeferredFXAA turns it back on
  if (this->FXAARenderer != renderer || !this->FXAAObserver)
  {
    if (this->FXAARenderer && this->FXAAObserver)
    {
      this->FXAARenderer->RemoveObserver(this->FXAAObserver);
    }
    this->FXAARenderer = renderer;
    this->FXAAObserver = renderer->AddObserver(vtkCommand::EndEvent, this->FXAACallback);
  }
}

void vtkFiberSurfaceLODVolume::RunDeferredFXAA(vtkObject* caller, unsigned long, void* self, void*)
{
  auto* actor = static_cast<vtkFiberSurfaceLODVolume*>(self);
  auto* renderer = vtkOpenGLRenderer::SafeDownCast(caller);
  if (!renderer || !actor->LastDeferredFXAA || renderer->GetUseFXAA())
  {
    return;
  }
  // The renderer's own steps (vtkOpenGLRenderer::UpdateGeometry), on the finished frame.
  actor->FXAAFilter->UpdateConfiguration(renderer->GetFXAAOptions());
  actor->FXAAFilter->Execute(renderer);
  renderer->SetUseFXAA(true);
}

int vtkFiberSurfaceLODVolume::RenderOpaqueGeometry(vtkViewport* viewport)
{
  int drawn = this->Superclass::RenderOpaqueGeometry(viewport);
  this->DrawnInOpaquePass = this->DrawsWithOpaqueGeometry(viewport);
  this->LastDrawnWithOpaqueGeometry = this->DrawnInOpaquePass;
  // Translucent polygons stay in the volume pass, after the renderer's FXAA: smooth the
  // finished frame instead, as ParaView does under MPI.
  this->LastDeferredFXAA = !this->DrawnInOpaquePass && this->FXAAReaches(viewport);
  if (this->LastDeferredFXAA)
  {
    this->DeferFXAA(vtkRenderer::SafeDownCast(viewport));
  }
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
  os << indent << "LastDeferredFXAA: " << this->LastDeferredFXAA << "\n";
}
