// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberFrameCompositor.h"

#include <algorithm>

#include "FiberSurfaceFrameComposite.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkFiberFrameCompositor);

vtkFiberFrameCompositor::vtkFiberFrameCompositor() = default;

vtkFiberFrameCompositor::~vtkFiberFrameCompositor() = default;

void vtkFiberFrameCompositor::UseTextures(vtkTextureObject* color, vtkTextureObject* depth)
{
  this->Color = color;
  this->Depth = depth;
}

void vtkFiberFrameCompositor::UploadFrame(
  vtkOpenGLRenderWindow* window, int width, int height, const float* rgba, const float* depth)
{
  for (auto* texture : { &this->UploadedColor, &this->UploadedDepth })
  {
    if (!*texture)
    {
      *texture = vtkSmartPointer<vtkTextureObject>::New();
    }
    (*texture)->SetContext(window);
  }
  this->UploadedColor->Create2DFromRaw(width, height, 4, VTK_FLOAT, const_cast<float*>(rgba));
  this->UploadedDepth->Create2DFromRaw(width, height, 1, VTK_FLOAT, const_cast<float*>(depth));
  this->UseTextures(this->UploadedColor, this->UploadedDepth);
}

void vtkFiberFrameCompositor::Draw(vtkOpenGLRenderWindow* window, const int viewport[4],
  const float scale[2], const float offset[2], const int region[4])
{
  if (!this->Color || !this->Depth)
  {
    return;
  }
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), FiberSurfaceFrameComposite,
      ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro(<< "Could not build the fiber frame composite shader.");
    return;
  }
  for (vtkTextureObject* texture : { this->Color, this->Depth })
  {
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->Activate();
  }
  program->SetUniformi("fiber_frameColor", this->Color->GetTextureUnit());
  program->SetUniformi("fiber_frameDepth", this->Depth->GetTextureUnit());
  program->SetUniform2f("fiber_frameScale", scale);
  program->SetUniform2f("fiber_frameOffset", offset);

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (region)
  {
    // Within the viewport: the scissor must not reach beyond it.
    const int x0 = std::max(viewport[0], region[0]);
    const int y0 = std::max(viewport[1], region[1]);
    const int x1 = std::min(viewport[0] + viewport[2], region[0] + region[2]);
    const int y1 = std::min(viewport[1] + viewport[3], region[1] + region[3]);
    state->vtkglScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
  }
  else
  {
    state->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  }
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_LEQUAL);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_CULL_FACE);
  this->Quad->Render();
  this->Depth->Deactivate();
  this->Color->Deactivate();
}

void vtkFiberFrameCompositor::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
  for (auto* texture : { &this->UploadedColor, &this->UploadedDepth })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(window);
      *texture = nullptr;
    }
  }
  this->Color = nullptr;
  this->Depth = nullptr;
}

void vtkFiberFrameCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Frame: " << (this->Color ? "set" : "none") << "\n";
}
