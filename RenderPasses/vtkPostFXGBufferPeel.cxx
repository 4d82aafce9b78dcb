#include "vtkPostFXGBufferPeel.h"

#include "vtkOpaquePass.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferTargets.h"
#include "vtkPostFXOpenGL.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXStageTimer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

//------------------------------------------------------------------------------
vtkPostFXGBufferPeel::vtkPostFXGBufferPeel() = default;

//------------------------------------------------------------------------------
vtkPostFXGBufferPeel::~vtkPostFXGBufferPeel()
{
  if (this->PeelPass)
  {
    this->PeelPass->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPeel::Allocate(vtkOpenGLRenderWindow* renWin, int width, int height,
  int depthFormat, bool capture, bool resized)
{
  if (capture && !this->SecondViewDepthTexture)
  {
    this->SecondViewDepthTexture = vtkPostFXQuad::NewFloat32ScalarTarget(renWin, width, height);
    ++this->NumberOfCreations;
    this->Valid = false;
  }
  else if (!capture && this->SecondViewDepthTexture)
  {
    vtkPostFXQuad::ReleaseAndDelete(this->SecondViewDepthTexture, renWin);
    vtkPostFXQuad::ReleaseAndDelete(this->PeelDepthTexture, renWin);
  }
  if (this->PeelDepthTexture && depthFormat != this->PeelDepthFormat)
  {
    vtkPostFXQuad::ReleaseAndDelete(this->PeelDepthTexture, renWin);
  }
  if (capture && !this->PeelDepthTexture)
  {
    this->PeelDepthTexture = vtkPostFXGBufferTargets::NewDepthTexture(renWin);
    this->PeelDepthTexture->AllocateDepth(width, height, depthFormat);
    this->PeelDepthFormat = depthFormat;
    ++this->NumberOfCreations;
  }
  if (resized)
  {
    this->Valid = false; // a resized target's content is gone
  }
  // Resize() is a no-op when the size did not change.
  for (vtkTextureObject* tex : { this->SecondViewDepthTexture, this->PeelDepthTexture })
  {
    if (tex)
    {
      tex->Resize(width, height);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPeel::Render(
  const vtkRenderState* fboState, vtkPostFXGBufferTargets& targets, bool keep)
{
  if (keep && this->Valid)
  {
    return; // the texture keeps the last layer
  }
  this->Peel(fboState, targets);
  this->Valid = true;
  ++this->NumberOfPeels;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPeel::Peel(const vtkRenderState* fboState, vtkPostFXGBufferTargets& targets)
{
  // The opaque props again into the peel's own view-depth and depth targets
  // (attachment 2 and the depth are swapped for the pass), while the first
  // layer's view depth is read (so it is not attached): the mapper shaders
  // discard what is not behind it (vtkPostFXGBufferPeelFS.glsl), before
  // their lighting. No shader variant: postfxPeeling is 1 for this pass only.
  vtkPostFXStageTimer::Scope stage("gbuffer.peel");
  vtkOpenGLFramebufferObject* fbo = targets.GetFrameBuffer();
  vtkOpenGLState* ostate = fbo->GetContext()->GetState();
  fbo->AddColorAttachment(2, this->SecondViewDepthTexture);
  fbo->AddDepthAttachment(this->PeelDepthTexture);
  {
    vtkOpenGLState::ScopedglViewport vsaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglViewport(0, 0, targets.GetSize()[0], targets.GetSize()[1]);
    ostate->vtkglDepthMask(GL_TRUE);
    this->Peeling = true;
    targets.Activate(true, true); // the view depth alone
    ostate->vtkglClearDepth(1.0);
    ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
    const float background[4] = { targets.GetBackgroundDepthCode(), 0.f, 0.f, 0.f };
    glClearBufferfv(GL_COLOR, 2, background);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);

    if (!this->PeelPass)
    {
      this->PeelPass = vtkOpaquePass::New();
    }
    // For the whole pass: SetShaderParameters points each mapper's sampler at it.
    targets.GetViewDepthTexture()->Activate();
    this->PeelPass->Render(fboState);
    targets.GetViewDepthTexture()->Deactivate();
    this->Peeling = false;
  }
  fbo->AddColorAttachment(2, targets.GetViewDepthTexture());
  fbo->AddDepthAttachment(targets.GetDepthTexture());
  targets.Activate(false);
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPeel::SetShaderParameters(
  vtkShaderProgram* program, vtkPostFXGBufferTargets& targets)
{
  if (!program->IsUniformUsed("postfxPeeling"))
  {
    return;
  }
  // Outside the peel the sampler still needs a 2D texture that is not
  // drawn into: the second layer's, which the capture does not attach
  // (vtkPostFXGBufferPass::Capture activates it around the delegate).
  vtkTextureObject* read =
    this->Peeling ? targets.GetViewDepthTexture() : this->SecondViewDepthTexture;
  program->SetUniformi("postfxPeeling", this->Peeling ? 1 : 0);
  program->SetUniformi("postfxFirstLayer", read->GetTextureUnit());
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPeel::HoldsGraphicsResources() const
{
  return this->SecondViewDepthTexture || this->PeelDepthTexture;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPeel::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->PeelPass)
  {
    this->PeelPass->ReleaseGraphicsResources(w);
  }
  vtkPostFXQuad::ReleaseAndDelete(this->SecondViewDepthTexture, w);
  vtkPostFXQuad::ReleaseAndDelete(this->PeelDepthTexture, w);
}
