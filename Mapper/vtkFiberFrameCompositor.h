// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberFrameCompositor
 * @brief Draws a fiber-surface frame rendered elsewhere, colour and depth, into a viewport.
 *
 * vtkFiberSurfaceVolumeMapper renders some frames outside the current framebuffer: at reduced
 * resolution while the user interacts, or on the CPU. This helper puts such a frame into the
 * scene: a full-screen quad over the renderer's viewport whose fragments take the frame's
 * premultiplied colour and write the frame's window depth, under the depth test, so that the
 * surfaces occlude and are occluded by opaque geometry exactly as a directly drawn frame.
 * Pixels where the frame has nothing (alpha 0 or depth 1) are discarded and keep the scene.
 *
 * The frame comes either as two textures drawn by OpenGL (UseTextures) or as arrays in memory
 * (UploadFrame). Output pixel centre t in [0, 1]^2 of the viewport samples the frame at
 * t * scale + offset, with nearest filtering (depths must not be blended).
 */
#ifndef vtkFiberFrameCompositor_h
#define vtkFiberFrameCompositor_h

#include "FiberSurfacesMapperModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class FIBERSURFACESMAPPER_EXPORT vtkFiberFrameCompositor : public vtkObject
{
public:
  static vtkFiberFrameCompositor* New();
  vtkTypeMacro(vtkFiberFrameCompositor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The frame is these two textures: premultiplied RGBA and window depth in the first
  /// channel (a depth texture, or a float texture). They are used, not owned.
  void UseTextures(vtkTextureObject* color, vtkTextureObject* depth);

  /// The frame is these arrays, width x height pixels, rows from the bottom: premultiplied
  /// RGBA floats and window depths (1 where nothing was hit). Uploaded to textures it owns.
  void UploadFrame(
    vtkOpenGLRenderWindow* window, int width, int height, const float* rgba, const float* depth);

  /// Draws the frame over the viewport (x, y, width, height in window pixels) of the
  /// currently bound draw framebuffer; only inside `region` (x, y, width, height in window
  /// pixels) when given: where the frame has hits, so that a software rasteriser shades no
  /// fragment elsewhere.
  void Draw(vtkOpenGLRenderWindow* window, const int viewport[4], const float scale[2],
    const float offset[2], const int region[4] = nullptr);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkFiberFrameCompositor();
  ~vtkFiberFrameCompositor() override;

private:
  vtkFiberFrameCompositor(const vtkFiberFrameCompositor&) = delete;
  void operator=(const vtkFiberFrameCompositor&) = delete;

  vtkTextureObject* Color = nullptr; // the frame in use
  vtkTextureObject* Depth = nullptr;
  vtkSmartPointer<vtkTextureObject> UploadedColor;
  vtkSmartPointer<vtkTextureObject> UploadedDepth;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
};

#endif
