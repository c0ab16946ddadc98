// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceLODVolume
 * @brief ParaView's volume actor for the Fiber Surface representation: opaque fiber surfaces
 * are drawn with the opaque geometry, so that the render view's FXAA reaches them.
 *
 * vtkOpenGLRenderer runs FXAA after the opaque and translucent polygonal geometry and before
 * the volumes ("volumes don't need AA"). A fiber surface is a surface, not a volume: where its
 * polygons are all opaque, this actor draws it in RenderOpaqueGeometry (through the same
 * vtkPVLODVolume chain: CanRender, the LOD prop, the mapper) and skips it in
 * RenderVolumetricGeometry. The mapper writes its depth, so geometry drawn after it is
 * occluded as by any opaque prop, and its rays stop at the opaque geometry drawn before it.
 *
 * It stays in the volume pass (as before) when a polygon is translucent (opaque geometry drawn
 * later would cover the translucent layers), when the renderer does not use FXAA (nothing to
 * gain; under MPI ParaView smooths the composited image instead), while picking or selecting,
 * with SSAO, shadows or hidden-line removal (passes that re-render the opaque geometry or need
 * its G-buffer), and while the outline LOD is shown.
 *
 * Translucent frames: where the renderer would use FXAA but a polygon is translucent, this
 * actor turns the renderer's FXAA off for the frame and runs it itself at the renderer's
 * EndEvent, on the finished image (volumes included), with the renderer's FXAA options, and
 * turns the renderer's FXAA back on. That is what ParaView does under MPI
 * (vtkSynchronizedRenderers smooths the composited image once), so one process and N ranks
 * smooth the same picture. Not while picking or selecting, nor with SSAO, shadows or
 * hidden-line removal.
 */
#ifndef vtkFiberSurfaceLODVolume_h
#define vtkFiberSurfaceLODVolume_h

#include "FiberSurfacesRepresentationModule.h" // for export macro
#include "vtkPVLODVolume.h"
#include "vtkCallbackCommand.h"  // for vtkNew<vtkCallbackCommand>
#include "vtkNew.h"              // for vtkNew
#include "vtkOpenGLFXAAFilter.h" // for vtkNew<vtkOpenGLFXAAFilter>
#include "vtkWeakPointer.h"      // for vtkWeakPointer

class vtkFiberSurfaceVolumeMapper;
class vtkRenderer;

class FIBERSURFACESREPRESENTATION_EXPORT vtkFiberSurfaceLODVolume : public vtkPVLODVolume
{
public:
  static vtkFiberSurfaceLODVolume* New();
  vtkTypeMacro(vtkFiberSurfaceLODVolume, vtkPVLODVolume);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mapper whose polygons decide whether every drawn surface is opaque (the
  /// representation's; the block mapper shares its polygons).
  void SetFiberMapper(vtkFiberSurfaceVolumeMapper* mapper);

  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderVolumetricGeometry(vtkViewport* viewport) override;

  /// Whether the last frame drew the fiber surfaces with the opaque geometry.
  bool GetLastDrawnWithOpaqueGeometry() const { return this->LastDrawnWithOpaqueGeometry; }
  /// Whether the last frame's FXAA ran at the renderer's EndEvent (translucent polygons).
  bool GetLastDeferredFXAA() const { return this->LastDeferredFXAA; }

protected:
  vtkFiberSurfaceLODVolume();
  ~vtkFiberSurfaceLODVolume() override;

private:
  vtkFiberSurfaceLODVolume(const vtkFiberSurfaceLODVolume&) = delete;
  void operator=(const vtkFiberSurfaceLODVolume&) = delete;

  /// Should this frame draw the surfaces in the opaque pass (see the class comment)?
  /// May the frame be drawn, or FXAA deferred, in this renderer: FXAA on, no selection,
  /// SSAO, shadows or hidden-line removal, the full-resolution mapper shown.
  bool FXAAReaches(vtkViewport* viewport);
  bool DrawsWithOpaqueGeometry(vtkViewport* viewport);
  /// Turns the renderer's FXAA off for this frame and runs it at the renderer's EndEvent.
  void DeferFXAA(vtkRenderer* renderer);
  static void RunDeferredFXAA(vtkObject* caller, unsigned long, void* self, void*);

  vtkWeakPointer<vtkFiberSurfaceVolumeMapper> FiberMapper;
  bool DrawnInOpaquePass = false; // this frame's, until its volume pass
  bool LastDrawnWithOpaqueGeometry = false;
  bool LastDeferredFXAA = false;
  vtkNew<vtkOpenGLFXAAFilter> FXAAFilter;
  vtkNew<vtkCallbackCommand> FXAACallback;
  vtkWeakPointer<vtkRenderer> FXAARenderer; // observed until its EndEvent
  unsigned long FXAAObserver = 0;
};

#endif
