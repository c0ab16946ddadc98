set(classes
  vtkFiberFrameCompositor
  vtkFiberSurfaceBlockMapper
  vtkFiberSurfaceVolumeMapper)

# GLSL lives in Shaders/*.glsl and is embedded as C strings at build time.
set(sources)
set(private_headers)
# One file per job: uniforms and limits, sampling (filters), range-space distance, traversal
# (the sample loop), hits (refinement and shading), the ray cast body, the depth output.
foreach (shader IN ITEMS FiberSurfaceDeclarations FiberSurfaceSampling FiberSurfaceDistance
    FiberSurfaceTraversal FiberSurfaceShading FiberSurfaceRayCast FiberSurfaceExit
    FiberSurfaceFrameComposite)
  vtk_encode_string(
    INPUT         "${PROJECT_SOURCE_DIR}/Shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT encoded_header
    SOURCE_OUTPUT encoded_source)
  list(APPEND sources "${encoded_source}")
  list(APPEND private_headers "${encoded_header}")
endforeach ()

vtk_module_add_module(FiberSurfaces::Mapper
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
