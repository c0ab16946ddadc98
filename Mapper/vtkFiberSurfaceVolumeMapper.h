// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceVolumeMapper
 * @brief GPU ray casting of fiber surfaces of bivariate image data.
 */
#ifndef vtkFiberSurfaceVolumeMapper_h
#define vtkFiberSurfaceVolumeMapper_h

#include "FiberSurfacesMapperModule.h" // for export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

class FIBERSURFACESMAPPER_EXPORT vtkFiberSurfaceVolumeMapper : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkFiberSurfaceVolumeMapper* New();
  vtkTypeMacro(vtkFiberSurfaceVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkFiberSurfaceVolumeMapper();
  ~vtkFiberSurfaceVolumeMapper() override;

private:
  vtkFiberSurfaceVolumeMapper(const vtkFiberSurfaceVolumeMapper&) = delete;
  void operator=(const vtkFiberSurfaceVolumeMapper&) = delete;
};

#endif
