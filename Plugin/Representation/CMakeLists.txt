# The ParaView representation "Fiber Surface" (DESIGN.md section 3): a
# vtkImageVolumeRepresentation driving a vtkFiberSurfaceVolumeMapper.
vtk_module_add_module(FiberSurfaces::Representation
  CLASSES
    vtkFiberHistogramView
    vtkFiberSurfaceLODVolume
    vtkFiberSurfacePublished
    vtkFiberSurfaceRepresentation
    vtkSMFiberArrayListDomain
  SOURCES
    FiberArrayInformation.cxx
  HEADERS
    FiberArrayInformation.h)
