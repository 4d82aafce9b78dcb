#include "vtkPostFXQuad.h"

#include "vtkObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkPostFXOpenGL.h"

#include "vtkPostFXAOHalfResolutionReadFS.h"
#include "vtkPostFXAORandomMapFS.h"
#include "vtkPostFXGBufferDepthCodeFS.h"
#include "vtkPostFXGBufferReadFS.h"

namespace
{
// The snippets shaders share, each written once: a shader names one by its tag.
const struct
{
  const char* Tag;
  const char* Source;
} SharedSnippets[] = {
  { "//PostFX::GBufferRead::Dec", vtkPostFXGBufferReadFS },
  { "//PostFX::AOHalfResolutionRead::Dec", vtkPostFXAOHalfResolutionReadFS },
  { "//PostFX::AORandomMap::Dec", vtkPostFXAORandomMapFS },
  { "//PostFX::GBufferDepthCode::Dec", vtkPostFXGBufferDepthCodeFS },
};
}

//------------------------------------------------------------------------------
vtkPostFXQuad::vtkPostFXQuad() = default;
vtkPostFXQuad::~vtkPostFXQuad() = default;

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPostFXQuad::Use(
  vtkOpenGLRenderWindow* renWin, const char* fragmentSource, vtkObject* owner)
{
  std::string source = fragmentSource;
  for (const auto& snippet : SharedSnippets)
  {
    vtkShaderProgram::Substitute(source, snippet.Tag, snippet.Source);
  }

  if (this->Helper && (this->Source != source || this->Context != renWin))
  {
    this->Helper->ReleaseGraphicsResources(this->Context);
    this->Helper.reset();
  }
  if (!this->Helper)
  {
    this->Source = source;
    this->Context = renWin;
    ++this->NumberOfBuilds;
    this->Helper.reset(new vtkOpenGLQuadHelper(renWin,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), source.c_str(), ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->Helper->Program);
  }

  if (!this->Helper->Program || !this->Helper->Program->GetCompiled())
  {
    if (owner)
    {
      vtkErrorWithObjectMacro(owner, "A PostFX shader failed to compile; see the log above.");
    }
    return nullptr;
  }
  return this->Helper->Program;
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::Draw()
{
  if (this->Helper)
  {
    vtkPostFXStageTimer::CountFullScreenPass();
    this->Helper->Render();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Helper)
  {
    this->Helper->ReleaseGraphicsResources(w);
    this->Helper.reset();
  }
  this->Context = nullptr;
  this->Source.clear();
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::SetGBufferUniforms(vtkShaderProgram* program,
  const vtkPostFXMath::Projection& p, vtkTextureObject* depth, const int size[2])
{
  program->SetUniformi("gbufferDepth", depth->GetTextureUnit());
  SetProjectionUniforms(
    program, p, "projectionScaleDepth", "projectionCenter", "projectionParallel");
  float texel[2] = { 1.f / size[0], 1.f / size[1] };
  program->SetUniform2f("gbufferTexelSize", texel);
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::SetProjectionUniforms(vtkShaderProgram* program,
  const vtkPostFXMath::Projection& p, const char* scaleDepth, const char* center,
  const char* parallel)
{
  const float terms[4] = { static_cast<float>(p.XScale), static_cast<float>(p.YScale),
    static_cast<float>(p.DepthA), static_cast<float>(p.DepthB) };
  program->SetUniform4f(scaleDepth, terms);
  const float offset[2] = { static_cast<float>(p.XCenter), static_cast<float>(p.YCenter) };
  program->SetUniform2f(center, offset);
  program->SetUniformi(parallel, p.Parallel ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::DrawInto(vtkOpenGLFramebufferObject* fbo, vtkTextureObject* target)
{
  vtkOpenGLState* ostate = fbo->GetContext()->GetState();
  ostate->PushFramebufferBindings();
  fbo->Bind();
  fbo->AddColorAttachment(0, target);
  fbo->ActivateDrawBuffers(1);
  this->DrawWithoutTests(ostate, target->GetWidth(), target->GetHeight());
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::DrawWithoutTests(vtkOpenGLState* ostate, int width, int height)
{
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglViewport(0, 0, width, height);
  this->Draw();
}

//------------------------------------------------------------------------------
void vtkPostFXQuad::DrawOutput(const vtkRenderState* s)
{
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  int region[4];
  vtkPostFXGBufferPass::GetTargetRegion(s, region);

  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglScissor scissorBoxSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);

  ostate->vtkglViewport(region[0], region[1], region[2], region[3]);
  ostate->vtkglScissor(region[0], region[1], region[2], region[3]);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  if (s->GetRenderer()->Transparent())
  {
    // A renderer on an upper layer keeps the layers below where it draws
    // nothing. The captured color is premultiplied (cleared to 0, then drawn
    // with VTK's blending), so "over" is (1, 1 - alpha).
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  else
  {
    ostate->vtkglDisable(GL_BLEND);
  }
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  this->Draw();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXQuad::NewTarget(
  vtkOpenGLRenderWindow* renWin, int width, int height, int components)
{
  const bool color = components == 4;
  return NewFilteredTarget(renWin, width, height, color ? GL_RGBA16F : GL_R16F,
    color ? GL_RGBA : GL_RED, GL_HALF_FLOAT, color ? 4 : 1);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXQuad::NewFloat32Target(
  vtkOpenGLRenderWindow* renWin, int width, int height, int components)
{
  const bool pair = components == 2;
  return NewFilteredTarget(renWin, width, height, pair ? GL_RG32F : GL_R32F, pair ? GL_RG : GL_RED,
    GL_FLOAT, pair ? 2 : 1);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXQuad::NewFilteredTarget(vtkOpenGLRenderWindow* renWin, int width,
  int height, unsigned int internalFormat, unsigned int format, unsigned int type, int components)
{
  vtkTextureObject* tex = vtkTextureObject::New();
  tex->SetContext(renWin);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->SetMinificationFilter(vtkTextureObject::Linear);
  tex->SetMagnificationFilter(vtkTextureObject::Linear);
  tex->SetInternalFormat(internalFormat);
  tex->SetFormat(format);
  tex->SetDataType(type);
  tex->Allocate2D(width, height, components, VTK_FLOAT);
  return tex;
}
