//VTK::System::Dec
// Fiber surface fragment code, injected into vtkOpenGLGPUVolumeRayCastMapper's shader.
