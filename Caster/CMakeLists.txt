# The CPU ray casting of fiber surfaces, without OpenGL: the march both CPU tracers share
# (FiberRayMarch.h, DESIGN.md section 6), the CPU backend (FiberRayCaster: macrocell DDA,
# threads, shading, compositing of a frame) and its double-precision twin, the tests' oracle
# (FiberReferenceTracer). Plain C++ that the tests drive without a window.
vtk_module_add_module(FiberSurfaces::Caster
  SOURCES
    FiberRayCaster.cxx
    FiberReferenceTracer.cxx
  HEADERS
    FiberRayCaster.h
    FiberRayMarch.h
    FiberReferenceTracer.h)
