//VTK::System::Dec
//VTK::Output::Dec
// Fiber surfaces: draws a frame rendered elsewhere (at reduced resolution during
// interaction, or by the CPU backend) into the renderer's viewport, with its depth, so that
// the surfaces occlude and are occluded by the rest of the scene exactly as a full frame's.
// vtkFiberFrameCompositor draws it as a full-screen quad; each output pixel takes the frame
// pixel its ray went through (nearest: depths must not be blended).
in vec2 texCoord;                 // [0, 1] over the viewport
uniform sampler2D fiber_frameColor; // premultiplied RGBA
uniform sampler2D fiber_frameDepth; // window depth in .r, 1 where nothing was hit
uniform vec2 fiber_frameScale;      // viewport texCoord -> frame texture coordinate
uniform vec2 fiber_frameOffset;

void main()
{
  vec2 uv = texCoord * fiber_frameScale + fiber_frameOffset;
  vec4 color = texture(fiber_frameColor, uv);
  float depth = texture(fiber_frameDepth, uv).r;
  if (color.a <= 0.0 || depth >= 1.0)
  {
    discard;
  }
  gl_FragData[0] = color;
  gl_FragDepth = depth;
}
