#include "vtkPostFXBloomPass.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXLuminanceBound.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkPostFXOpenGL.h"

#include "vtkPostFXBloomBrightnessTestFS.h"
#include "vtkPostFXBloomCompositeFS.h"
#include "vtkPostFXBloomDownsampleFS.h"
#include "vtkPostFXBloomPrefilterFS.h"
#include "vtkPostFXBloomUpsampleFS.h"
#include "vtkPostFXSeedBloomFS.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkPostFXBloomPass);

namespace
{
void ReleaseLevels(std::vector<vtkTextureObject*>& levels, vtkWindow* w)
{
  for (vtkTextureObject* tex : levels)
  {
    if (w)
    {
      tex->ReleaseGraphicsResources(w);
    }
    tex->Delete();
  }
  levels.clear();
}

void Texel(vtkTextureObject* tex, float texel[2])
{
  texel[0] = 1.f / tex->GetWidth();
  texel[1] = 1.f / tex->GetHeight();
}
}

//------------------------------------------------------------------------------
vtkPostFXBloomPass::vtkPostFXBloomPass()
  : SeedQuad(new vtkPostFXQuad)
  , PrefilterQuad(new vtkPostFXQuad)
  , BrightnessTestQuad(new vtkPostFXQuad)
  , DownsampleQuad(new vtkPostFXQuad)
  , UpsampleQuad(new vtkPostFXQuad)
  , CompositeQuad(new vtkPostFXQuad)
{}

//------------------------------------------------------------------------------
vtkPostFXBloomPass::~vtkPostFXBloomPass()
{
  if (this->ChainFrameBuffer || !this->Down.empty() || this->BrightQuery)
  {
    vtkErrorMacro("vtkPostFXBloomPass destroyed before ReleaseGraphicsResources() was called.");
  }
  ReleaseLevels(this->Down, nullptr);
  ReleaseLevels(this->Up, nullptr);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == Seed ? "Seed" : "MipChain") << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Knee: " << this->Knee << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "SeedTapSpacing: " << this->SeedTapSpacing << "\n";
  os << indent << "UseLuminanceBound: " << (this->UseLuminanceBound ? "On" : "Off") << "\n";
  os << indent << "LastLuminanceBound: " << this->LastLuminanceBound << "\n";
  os << indent << "NumberOfFramesDarkByBound: " << this->NumberOfFramesDarkByBound << "\n";
  os << indent << "FuseWithAO: " << (this->FuseWithAO ? "On" : "Off") << "\n";
  os << indent << "NumberOfFusedFrames: " << this->NumberOfFusedFrames << "\n";
  os << indent << "NumberOfSkippedChains: " << this->NumberOfSkippedChains << " of "
     << this->NumberOfCountedChains << "\n";
}

//------------------------------------------------------------------------------
int vtkPostFXBloomPass::GetNumberOfShaderBuilds() const
{
  int builds = 0;
  for (auto* quad : { this->SeedQuad.get(), this->PrefilterQuad.get(),
         this->BrightnessTestQuad.get(), this->DownsampleQuad.get(), this->UpsampleQuad.get(),
         this->CompositeQuad.get() })
  {
    builds += quad->GetNumberOfBuilds();
  }
  return builds;
}

//------------------------------------------------------------------------------
int vtkPostFXBloomPass::GetNumberOfLevels(int width, int height) const
{
  // Each level doubles the spread: 2^levels half-resolution texels should
  // cover Radius of the smaller side. Stop while the smallest level has at
  // least 2 texels.
  const int side = std::max(1, std::min(width, height));
  const int wanted = static_cast<int>(std::lround(std::log2(std::max(this->Radius * side, 1.0))));
  const int possible = std::max(1, static_cast<int>(std::floor(std::log2(side))) - 1);
  return std::min(std::max(wanted, 1), possible);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  if (this->Method == Seed)
  {
    this->RenderSeed(s, renWin);
  }
  else
  {
    this->RenderMipChain(s, renWin);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderSeed(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  vtkPostFXStageTimer::Scope stage("bloom.seed");
  vtkShaderProgram* program = this->SeedQuad->Use(renWin, vtkPostFXSeedBloomFS, this);
  if (!program)
  {
    return;
  }
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  vtkTextureObject* depth = this->GBuffer->GetDepthTexture();
  color->Activate();
  depth->Activate();
  program->SetUniformi("sceneColor", color->GetTextureUnit());
  program->SetUniformi("sceneDepth", depth->GetTextureUnit());
  program->SetUniformf("tapSpacing", static_cast<float>(this->SeedTapSpacing));
  program->SetUniformf("strength", static_cast<float>(this->Strength));

  this->SeedQuad->DrawOutput(s);

  depth->Deactivate();
  color->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::AllocateChain(
  vtkOpenGLRenderWindow* renWin, int width, int height, int levels)
{
  if (!this->ChainFrameBuffer)
  {
    this->ChainFrameBuffer = vtkOpenGLFramebufferObject::New();
    this->ChainFrameBuffer->SetContext(renWin);
  }
  if (!this->BrightQuery)
  {
    glGenQueries(1, &this->BrightQuery);
  }
  const bool sameChain = static_cast<int>(this->Down.size()) == levels && levels > 0 &&
    static_cast<int>(this->Down[0]->GetWidth()) == std::max(1, width / 2) &&
    static_cast<int>(this->Down[0]->GetHeight()) == std::max(1, height / 2);
  if (sameChain)
  {
    return;
  }
  ReleaseLevels(this->Down, renWin);
  ReleaseLevels(this->Up, renWin);
  for (int i = 0; i < levels; ++i)
  {
    const int w = std::max(1, width >> (i + 1)), h = std::max(1, height >> (i + 1));
    this->Down.push_back(vtkPostFXQuad::NewTarget(renWin, w, h, 4));
    if (i + 1 < levels)
    {
      this->Up.push_back(vtkPostFXQuad::NewTarget(renWin, w, h, 4));
    }
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::CollectQuery(bool wait)
{
  if (!this->QueryPending || !this->BrightQuery)
  {
    return;
  }
  GLuint available = 0;
  glGetQueryObjectuiv(this->BrightQuery, GL_QUERY_RESULT_AVAILABLE, &available);
  if (!available && !wait)
  {
    return;
  }
  GLuint anyBright = 0;
  glGetQueryObjectuiv(this->BrightQuery, GL_QUERY_RESULT, &anyBright);
  this->QueryPending = false;
  this->NothingBrightLastFrame = anyBright == 0;
  ++this->NumberOfCountedChains;
  this->NumberOfSkippedChains += anyBright ? 0 : 1;
}

//------------------------------------------------------------------------------
bool vtkPostFXBloomPass::NeedsCapture(const vtkRenderState* s)
{
  this->DarkByBound = false;
  if (this->Method == MipChain)
  {
    // Only a delegate that draws nothing but the props is bounded by them.
    this->LastLuminanceBound = vtkPostFXLuminanceBound::DrawsOnlyProps(this->DelegatePass)
      ? vtkPostFXLuminanceBound::Compute(
          s->GetRenderer(), s->GetPropArray(), s->GetPropArrayCount())
      : std::numeric_limits<double>::infinity();
    // The extraction keeps luminance above Threshold x (1 - Knee); the margin
    // covers the GPU's rounding of the shading the bound follows.
    const double kept = this->Threshold * (1.0 - this->Knee);
    this->DarkByBound = this->UseLuminanceBound && this->LastLuminanceBound < 0.999 * kept;
  }
  if (this->DarkByBound)
  {
    ++this->NumberOfFramesDarkByBound;
    // A frame the bound cannot prove dark then runs the whole chain at once
    // (no frame of lag): forget any older test's answer.
    this->QueryPending = false;
    this->NothingBrightLastFrame = false;
    return false;
  }
  auto* ao = vtkPostFXSSAOPass::SafeDownCast(this->DelegatePass);
  if (this->Method == MipChain && this->FuseWithAO && ao && ao->CanFuseBloom(s))
  {
    // The AO pass draws the chain and adds it in its composite.
    ao->SetFusedBloom(this);
    this->Fused = true;
    return false;
  }
  if (this->Method != MipChain || !vtkPostFXEffectPass::SafeDownCast(this->DelegatePass))
  {
    return true;
  }
  this->CollectQuery(false);
  // Capture unless the last answer we have says nothing was bright.
  return this->QueryPending || !this->NothingBrightLastFrame;
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderedWithoutCapture(const vtkRenderState* s)
{
  if (this->DarkByBound)
  {
    return; // nothing can bloom: nothing to test either
  }
  if (this->Fused)
  {
    this->Fused = false;
    ++this->NumberOfFusedFrames;
    // Cleared by the AO pass when it composited; also when it could not.
    vtkPostFXSSAOPass::SafeDownCast(this->DelegatePass)->SetFusedBloom(nullptr);
    return;
  }
  // The delegate drew straight to the window. Test this frame's scene color,
  // held by the inner effect's G-buffer, so the next frame knows whether to
  // capture. Without a fresh inner capture, capture next frame to find out.
  vtkPostFXGBufferPass* scene = this->GetSceneGBuffer();
  if (!scene->IsValid() || scene->GetNumberOfCaptures() == this->LastInnerCapture)
  {
    this->NothingBrightLastFrame = false;
    return;
  }
  this->LastInnerCapture = scene->GetNumberOfCaptures();
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  int size[2];
  scene->GetSize(size);
  this->AllocateChain(renWin, size[0], size[1], this->GetNumberOfLevels(size[0], size[1]));
  this->TestBrightness(renWin, scene->GetColorTexture());
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::Extract(
  vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, vtkTextureObject* occlusion)
{
  vtkPostFXStageTimer::Scope stage("bloom.extract");
  vtkOpenGLState* ostate = renWin->GetState();
  // The discarded blocks must read as black: clear first. Up[0] is cleared too:
  // when the chain is skipped the composite reads it.
  {
    vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
    ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
    ostate->PushFramebufferBindings();
    this->ChainFrameBuffer->Bind();
    for (vtkTextureObject* target : { this->Down[0], this->Up.empty() ? nullptr : this->Up[0] })
    {
      if (target)
      {
        vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
        vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
        ostate->vtkglDisable(GL_SCISSOR_TEST);
        this->ChainFrameBuffer->AddColorAttachment(0, target);
        this->ChainFrameBuffer->ActivateDrawBuffers(1);
        ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
      }
    }
    ostate->PopFramebufferBindings();
  }
  std::string source = vtkPostFXBloomPrefilterFS;
  vtkShaderProgram::Substitute(source, "POSTFX_DARKEN_BY_OCCLUSION", occlusion ? "1" : "0");
  if (vtkShaderProgram* program = this->PrefilterQuad->Use(renWin, source.c_str(), this))
  {
    color->Activate();
    program->SetUniformi("sceneColor", color->GetTextureUnit());
    if (occlusion)
    {
      occlusion->Activate();
      program->SetUniformi("occlusionMap", occlusion->GetTextureUnit());
    }
    program->SetUniformf("threshold", static_cast<float>(this->Threshold));
    program->SetUniformf("knee", static_cast<float>(this->Knee * this->Threshold));
    glBeginQuery(GL_ANY_SAMPLES_PASSED, this->BrightQuery);
    this->PrefilterQuad->DrawInto(this->ChainFrameBuffer, this->Down[0]);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    this->QueryPending = true;
    if (occlusion)
    {
      occlusion->Deactivate();
    }
    color->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::TestBrightness(
  vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, vtkTextureObject* occlusion)
{
  vtkPostFXStageTimer::Scope stage("bloom.test");
  // A fragment per 4x4 block, nothing written: a sixteenth of the fragments of
  // the extraction, none of its clears or its writes (docs/benchmarks/profiles.md).
  const int block = 4;
  std::string source = vtkPostFXBloomBrightnessTestFS;
  vtkShaderProgram::Substitute(source, "POSTFX_BLOCK", std::to_string(block));
  vtkShaderProgram::Substitute(source, "POSTFX_DARKEN_BY_OCCLUSION", occlusion ? "1" : "0");
  vtkShaderProgram* program = this->BrightnessTestQuad->Use(renWin, source.c_str(), this);
  if (!program)
  {
    return;
  }
  color->Activate();
  program->SetUniformi("sceneColor", color->GetTextureUnit());
  if (occlusion)
  {
    occlusion->Activate();
    program->SetUniformi("occlusionMap", occlusion->GetTextureUnit());
  }
  program->SetUniformf("kneeStart", static_cast<float>(this->Threshold * (1.0 - this->Knee)));
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->ChainFrameBuffer->Bind();
  this->ChainFrameBuffer->AddColorAttachment(0, this->Down[0]); // bound, never written
  this->ChainFrameBuffer->ActivateDrawBuffers(1);
  {
    vtkOpenGLState::ScopedglColorMask colorMaskSaver(ostate);
    ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, this->BrightQuery);
    // ceil(size / 4) fits the half-resolution level for any size of 2 or more.
    this->BrightnessTestQuad->DrawWithoutTests(ostate,
      (static_cast<int>(color->GetWidth()) + block - 1) / block,
      (static_cast<int>(color->GetHeight()) + block - 1) / block);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
  }
  this->QueryPending = true;
  ostate->PopFramebufferBindings();
  if (occlusion)
  {
    occlusion->Deactivate();
  }
  color->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::CollectStatistics()
{
  if (this->ChainFrameBuffer && this->ChainFrameBuffer->GetContext())
  {
    this->ChainFrameBuffer->GetContext()->MakeCurrent();
    this->CollectQuery(true);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderMipChain(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  int size[2];
  this->GBuffer->GetSize(size);
  const int levels = this->GetNumberOfLevels(size[0], size[1]);
  this->AllocateChain(renWin, size[0], size[1], levels);
  this->CollectQuery(false); // last frame's answer, if the GPU has it already
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  vtkTextureObject* depth = this->GBuffer->GetDepthTexture();

  // 1. Extract the light above the threshold into level 0, counting whether
  //    any pixel passed.
  this->Extract(renWin, color);

  // 2. and 3. Down and up the chain, only if the GPU found bright pixels.
  this->RenderChain(renWin, levels);

  // 4. Composite: scene + Strength x mean of the levels, with the scene depth.
  vtkPostFXStageTimer::Scope stage("bloom.composite");
  if (vtkShaderProgram* program = this->CompositeQuad->Use(renWin, vtkPostFXBloomCompositeFS, this))
  {
    vtkTextureObject* accumulated = levels > 1 ? this->Up[0] : this->Down[0];
    color->Activate();
    depth->Activate();
    accumulated->Activate();
    program->SetUniformi("sceneColor", color->GetTextureUnit());
    program->SetUniformi("sceneDepth", depth->GetTextureUnit());
    program->SetUniformi("bloom", accumulated->GetTextureUnit());
    program->SetUniformf("strength", static_cast<float>(this->Strength / levels));
    this->CompositeQuad->DrawOutput(s);
    accumulated->Deactivate();
    depth->Deactivate();
    color->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderChain(vtkOpenGLRenderWindow* renWin, int levels)
{
  // Down and up the chain, only if the GPU found bright pixels.
  glBeginConditionalRender(this->BrightQuery, GL_QUERY_WAIT);
  if (vtkShaderProgram* program =
        this->DownsampleQuad->Use(renWin, vtkPostFXBloomDownsampleFS, this))
  {
    vtkPostFXStageTimer::Scope stage("bloom.down");
    for (int i = 1; i < levels; ++i)
    {
      float texel[2];
      Texel(this->Down[i - 1], texel);
      this->Down[i - 1]->Activate();
      program->SetUniformi("sourceLevel", this->Down[i - 1]->GetTextureUnit());
      program->SetUniform2f("sourceTexel", texel);
      this->DownsampleQuad->DrawInto(this->ChainFrameBuffer, this->Down[i]);
      this->Down[i - 1]->Deactivate();
    }
  }
  if (vtkShaderProgram* program = this->UpsampleQuad->Use(renWin, vtkPostFXBloomUpsampleFS, this))
  {
    vtkPostFXStageTimer::Scope stage("bloom.up");
    for (int i = levels - 2; i >= 0; --i)
    {
      vtkTextureObject* lower = (i + 1 == levels - 1) ? this->Down[i + 1] : this->Up[i + 1];
      float texel[2];
      Texel(lower, texel);
      this->Down[i]->Activate();
      lower->Activate();
      program->SetUniformi("currentLevel", this->Down[i]->GetTextureUnit());
      program->SetUniformi("lowerLevel", lower->GetTextureUnit());
      program->SetUniform2f("lowerTexel", texel);
      this->UpsampleQuad->DrawInto(this->ChainFrameBuffer, this->Up[i]);
      lower->Deactivate();
      this->Down[i]->Deactivate();
    }
  }
  glEndConditionalRender();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXBloomPass::RenderFusedChain(vtkOpenGLRenderWindow* renWin,
  vtkTextureObject* color, vtkTextureObject* occlusion, double& strength, bool sceneUnchanged,
  vtkRenderer* renderer)
{
  const int width = static_cast<int>(color->GetWidth());
  const int height = static_cast<int>(color->GetHeight());
  const int levels = this->GetNumberOfLevels(width, height);
  this->AllocateChain(renWin, width, height, levels);
  this->CollectQuery(false); // last frame's answer, if the GPU has it already
  // An unchanged frame over an answer of "nothing bright": the same answer
  // again, without the test (the common redraw of a still view). The AO's
  // signature covers camera, props and size; the color also depends on the
  // lights and on this pass's threshold.
  vtkMTimeType inputsTime = this->GetMTime();
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    inputsTime = std::max(inputsTime, light->GetMTime());
  }
  if (sceneUnchanged && !this->QueryPending && this->NothingBrightLastFrame &&
    inputsTime == this->LastTestInputsTime)
  {
    ++this->NumberOfReusedBrightnessTests;
    return nullptr;
  }
  this->LastTestInputsTime = inputsTime;
  // As unfused: after a frame known to have nothing bright, only the test runs.
  const bool add = this->QueryPending || !this->NothingBrightLastFrame;
  if (!add)
  {
    this->TestBrightness(renWin, color, occlusion);
    return nullptr;
  }
  this->Extract(renWin, color, occlusion);
  this->RenderChain(renWin, levels);
  strength = this->Strength / levels;
  return levels > 1 ? this->Up[0] : this->Down[0];
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::ReleaseEffectResources(vtkWindow* w)
{
  for (auto* quad : { this->SeedQuad.get(), this->PrefilterQuad.get(),
         this->BrightnessTestQuad.get(), this->DownsampleQuad.get(), this->UpsampleQuad.get(),
         this->CompositeQuad.get() })
  {
    quad->ReleaseGraphicsResources(w);
  }
  if (this->BrightQuery)
  {
    static_cast<vtkOpenGLRenderWindow*>(w)->MakeCurrent();
    glDeleteQueries(1, &this->BrightQuery);
    this->BrightQuery = 0;
    this->QueryPending = false;
  }
  vtkPostFXQuad::ReleaseAndDelete(this->ChainFrameBuffer, w);
  ReleaseLevels(this->Down, w);
  ReleaseLevels(this->Up, w);
}
