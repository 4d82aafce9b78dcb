#include "vtkPostFXGBufferFromDepthStage.h"

#include "vtkCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXBoundTexture.h"
#include "vtkPostFXGBufferTargets.h"
#include "vtkPostFXMath.h"
#include "vtkPostFXOpenGL.h"
#include "vtkPostFXQuad.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkPostFXGBufferFromDepthFS.h"

//------------------------------------------------------------------------------
vtkPostFXGBufferFromDepthStage::vtkPostFXGBufferFromDepthStage() = default;

//------------------------------------------------------------------------------
vtkPostFXGBufferFromDepthStage::~vtkPostFXGBufferFromDepthStage() = default;

//------------------------------------------------------------------------------
void vtkPostFXGBufferFromDepthStage::Draw(vtkOpenGLRenderer* ren, vtkOpenGLRenderWindow* renWin,
  vtkPostFXGBufferTargets& targets, vtkObject* owner)
{
  if (!this->Quad)
  {
    this->Quad.reset(new vtkPostFXQuad);
  }
  vtkShaderProgram* program = this->Quad->Use(renWin, vtkPostFXGBufferFromDepthFS, owner);
  if (!program)
  {
    return; // reported; the geometry stays cleared: no AO, the scene still shows
  }
  const vtkPostFXMath::Projection projection = vtkPostFXMath::ProjectionFromMatrix(
    ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));

  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLFramebufferObject* fbo = targets.GetFrameBuffer();
  vtkTextureObject* depth = targets.GetDepthTexture();
  const int* size = targets.GetSize();
  // The depth is read here: it must not be an attachment at the same time.
  fbo->RemoveDepthAttachment();
  const unsigned int closed = GL_NONE;
  // Four entries, as the targets' own draws (see vtkPostFXGBufferTargets::Activate).
  unsigned int buffers[4] = { closed, targets.GetNormalTexture() ? GL_COLOR_ATTACHMENT1 : closed,
    GL_COLOR_ATTACHMENT2, closed };
  ostate->vtkDrawBuffers(4, buffers, fbo);
  {
    vtkPostFXBoundTexture windowDepth(program, "windowDepth", depth);
    vtkPostFXQuad::SetGBufferUniforms(program, projection, depth, size);
    program->SetUniformi("postfxParallel", targets.IsParallel() ? 1 : 0);
    program->SetUniform2f("postfxDepthTerms", targets.GetDepthTerms());
    this->Quad->DrawWithoutTests(ostate, size[0], size[1]);
  }
  fbo->AddDepthAttachment(depth);
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferFromDepthStage::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(w);
  }
}
