#include "vtkPostFXBloomStage.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXBoundTexture.h"
#include "vtkPostFXConstants.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXLuminanceBound.h"
#include "vtkPostFXOpenGL.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkPostFXBloomBrightnessTestFS.h"
#include "vtkPostFXBloomDownsampleFS.h"
#include "vtkPostFXBloomPrefilterFS.h"
#include "vtkPostFXBloomUpsampleFS.h"
#include "vtkPostFXSeedBloomFS.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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
vtkPostFXBloomStage::vtkPostFXBloomStage()
  : SeedQuad(new vtkPostFXQuad)
  , PrefilterQuad(new vtkPostFXQuad)
  , BrightnessTestQuad(new vtkPostFXQuad)
  , DownsampleQuad(new vtkPostFXQuad)
  , UpsampleQuad(new vtkPostFXQuad)
{
}

//------------------------------------------------------------------------------
vtkPostFXBloomStage::~vtkPostFXBloomStage()
{
  ReleaseLevels(this->Down, nullptr);
  ReleaseLevels(this->Up, nullptr);
}

//------------------------------------------------------------------------------
bool vtkPostFXBloomStage::HoldsGraphicsResources() const
{
  return this->ChainFrameBuffer || !this->Down.empty() || this->BrightQuery;
}

//------------------------------------------------------------------------------
int vtkPostFXBloomStage::GetNumberOfShaderBuilds() const
{
  int builds = 0;
  for (auto* quad : { this->SeedQuad.get(), this->PrefilterQuad.get(),
         this->BrightnessTestQuad.get(), this->DownsampleQuad.get(), this->UpsampleQuad.get() })
  {
    builds += quad->GetNumberOfBuilds();
  }
  return builds;
}

//------------------------------------------------------------------------------
int vtkPostFXBloomStage::GetNumberOfLevels(int width, int height, double radius)
{
  // Each level doubles the spread: 2^levels half-resolution texels should
  // cover the radius of the smaller side. Stop while the smallest level has
  // at least 2 texels.
  const int side = std::max(1, std::min(width, height));
  const int wanted = static_cast<int>(std::lround(std::log2(std::max(radius * side, 1.0))));
  const int possible = std::max(1, static_cast<int>(std::floor(std::log2(side))) - 1);
  return std::min(std::max(wanted, 1), possible);
}

//------------------------------------------------------------------------------
bool vtkPostFXBloomStage::IsDarkByBound(
  const vtkPostFXFrame& frame, vtkRenderPass* scene, const vtkPostFXBloomSettings& settings)
{
  if (!settings.MipChain)
  {
    return false;
  }
  // Only a scene pass that draws nothing but the props is bounded by them.
  const vtkRenderState* s = frame.State;
  this->Count.LastLuminanceBound = scene && vtkPostFXLuminanceBound::DrawsOnlyProps(scene)
    ? vtkPostFXLuminanceBound::Compute(s->GetRenderer(), s->GetPropArray(), s->GetPropArrayCount())
    : std::numeric_limits<double>::infinity();
  // The extraction keeps luminance above Threshold x (1 - Knee).
  const double kept = settings.Threshold * (1.0 - settings.Knee);
  const bool dark = settings.UseLuminanceBound &&
    this->Count.LastLuminanceBound < vtkPostFXConstants::LuminanceBoundMargin * kept;
  if (dark)
  {
    ++this->Count.FramesDarkByBound;
    // A frame the bound cannot prove dark then runs the whole chain at once
    // (no frame of lag): forget any older test's answer.
    this->QueryPending = false;
    this->NothingBrightLastFrame = false;
  }
  return dark;
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::AllocateChain(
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
void vtkPostFXBloomStage::CollectQuery(bool wait)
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
  ++this->Count.CountedChains;
  this->Count.SkippedChains += anyBright ? 0 : 1;
}

//------------------------------------------------------------------------------
bool vtkPostFXBloomStage::LastTestFoundNothingBright()
{
  this->CollectQuery(false);
  return !this->QueryPending && this->NothingBrightLastFrame;
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::CollectStatistics()
{
  if (this->ChainFrameBuffer && this->ChainFrameBuffer->GetContext())
  {
    this->ChainFrameBuffer->GetContext()->MakeCurrent();
    this->CollectQuery(true);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::Extract(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color,
  vtkTextureObject* occlusion, const vtkPostFXBloomSettings& settings, vtkObject* owner)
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
  if (vtkShaderProgram* program = this->PrefilterQuad->Use(renWin, source.c_str(), owner))
  {
    vtkPostFXBoundTexture scene(program, "sceneColor", color);
    vtkPostFXBoundTexture ao(program, "occlusionMap", occlusion);
    program->SetUniformf("threshold", static_cast<float>(settings.Threshold));
    program->SetUniformf("knee", static_cast<float>(settings.Knee * settings.Threshold));
    glBeginQuery(GL_ANY_SAMPLES_PASSED, this->BrightQuery);
    this->PrefilterQuad->DrawInto(this->ChainFrameBuffer, this->Down[0]);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    this->QueryPending = true;
  }
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::Test(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color,
  vtkTextureObject* occlusion, const vtkPostFXBloomSettings& settings, vtkObject* owner)
{
  vtkPostFXStageTimer::Scope stage("bloom.test");
  // A fragment per block, nothing written: a fraction of the fragments of the
  // extraction, none of its clears or its writes.
  const int block = vtkPostFXConstants::BrightnessTestBlock;
  std::string source = vtkPostFXBloomBrightnessTestFS;
  vtkShaderProgram::Substitute(source, "POSTFX_BLOCK", std::to_string(block));
  vtkShaderProgram::Substitute(source, "POSTFX_DARKEN_BY_OCCLUSION", occlusion ? "1" : "0");
  vtkShaderProgram* program = this->BrightnessTestQuad->Use(renWin, source.c_str(), owner);
  if (!program)
  {
    return;
  }
  vtkPostFXBoundTexture scene(program, "sceneColor", color);
  vtkPostFXBoundTexture ao(program, "occlusionMap", occlusion);
  program->SetUniformf(
    "kneeStart", static_cast<float>(settings.Threshold * (1.0 - settings.Knee)));
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->ChainFrameBuffer->Bind();
  this->ChainFrameBuffer->AddColorAttachment(0, this->Down[0]); // bound, never written
  this->ChainFrameBuffer->ActivateDrawBuffers(1);
  {
    vtkOpenGLState::ScopedglColorMask colorMaskSaver(ostate);
    ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, this->BrightQuery);
    // ceil(size / block) fits the half-resolution level for any size of 2 or more.
    this->BrightnessTestQuad->DrawWithoutTests(ostate,
      (static_cast<int>(color->GetWidth()) + block - 1) / block,
      (static_cast<int>(color->GetHeight()) + block - 1) / block);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
  }
  this->QueryPending = true;
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::TestBrightness(const vtkPostFXFrame& frame, vtkTextureObject* color,
  const vtkPostFXBloomSettings& settings, vtkObject* owner)
{
  const int width = static_cast<int>(color->GetWidth());
  const int height = static_cast<int>(color->GetHeight());
  this->AllocateChain(
    frame.Window, width, height, GetNumberOfLevels(width, height, settings.Radius));
  this->Test(frame.Window, color, nullptr, settings, owner);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::RenderChain(vtkOpenGLRenderWindow* renWin, int levels, vtkObject* owner)
{
  // Down and up the chain, only if the GPU found bright pixels.
  glBeginConditionalRender(this->BrightQuery, GL_QUERY_WAIT);
  if (vtkShaderProgram* program =
        this->DownsampleQuad->Use(renWin, vtkPostFXBloomDownsampleFS, owner))
  {
    vtkPostFXStageTimer::Scope stage("bloom.down");
    for (int i = 1; i < levels; ++i)
    {
      float texel[2];
      Texel(this->Down[i - 1], texel);
      vtkPostFXBoundTexture source(program, "sourceLevel", this->Down[i - 1]);
      program->SetUniform2f("sourceTexel", texel);
      this->DownsampleQuad->DrawInto(this->ChainFrameBuffer, this->Down[i]);
    }
  }
  if (vtkShaderProgram* program = this->UpsampleQuad->Use(renWin, vtkPostFXBloomUpsampleFS, owner))
  {
    vtkPostFXStageTimer::Scope stage("bloom.up");
    for (int i = levels - 2; i >= 0; --i)
    {
      vtkTextureObject* lower = (i + 1 == levels - 1) ? this->Down[i + 1] : this->Up[i + 1];
      float texel[2];
      Texel(lower, texel);
      vtkPostFXBoundTexture current(program, "currentLevel", this->Down[i]);
      vtkPostFXBoundTexture below(program, "lowerLevel", lower);
      program->SetUniform2f("lowerTexel", texel);
      this->UpsampleQuad->DrawInto(this->ChainFrameBuffer, this->Up[i]);
    }
  }
  glEndConditionalRender();
}

//------------------------------------------------------------------------------
vtkPostFXBloomStage::Bloom vtkPostFXBloomStage::Run(const vtkPostFXFrame& frame,
  vtkTextureObject* color, vtkTextureObject* occlusion, Extraction extraction,
  bool sceneUnchanged, const vtkPostFXBloomSettings& settings, vtkObject* owner)
{
  const int width = static_cast<int>(color->GetWidth());
  const int height = static_cast<int>(color->GetHeight());
  const int levels = GetNumberOfLevels(width, height, settings.Radius);
  this->AllocateChain(frame.Window, width, height, levels);
  this->CollectQuery(false); // last frame's answer, if the GPU has it already
  Bloom bloom;
  if (extraction == Extraction::AfterAnyBright)
  {
    // An unchanged frame over an answer of "nothing bright": the same answer
    // again, without the test (the common redraw of a still view). The
    // caller vouches for camera, props and size; the color also depends on
    // the lights and on the settings.
    vtkMTimeType inputsTime = settings.MTime;
    vtkLightCollection* lights = frame.Renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      inputsTime = std::max(inputsTime, light->GetMTime());
    }
    if (sceneUnchanged && !this->QueryPending && this->NothingBrightLastFrame &&
      inputsTime == this->LastTestInputsTime)
    {
      ++this->Count.ReusedBrightnessTests;
      return bloom;
    }
    this->LastTestInputsTime = inputsTime;
    if (!this->QueryPending && this->NothingBrightLastFrame)
    {
      this->Test(frame.Window, color, occlusion, settings, owner);
      return bloom;
    }
  }
  this->Extract(frame.Window, color, occlusion, settings, owner);
  this->RenderChain(frame.Window, levels, owner);
  bloom.Texture = levels > 1 ? this->Up[0] : this->Down[0];
  bloom.Strength = settings.Strength / levels;
  return bloom;
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::DrawSeed(const vtkPostFXFrame& frame, vtkTextureObject* color,
  vtkTextureObject* depth, const vtkPostFXBloomSettings& settings, vtkObject* owner)
{
  vtkPostFXStageTimer::Scope stage("bloom.seed");
  vtkShaderProgram* program = this->SeedQuad->Use(frame.Window, vtkPostFXSeedBloomFS, owner);
  if (!program)
  {
    return;
  }
  vtkPostFXBoundTexture scene(program, "sceneColor", color);
  vtkPostFXBoundTexture sceneDepth(program, "sceneDepth", depth);
  program->SetUniformf("tapSpacing", static_cast<float>(settings.SeedTapSpacing));
  program->SetUniformf("strength", static_cast<float>(settings.Strength));
  this->SeedQuad->DrawOutput(frame.State);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomStage::ReleaseGraphicsResources(vtkWindow* w)
{
  for (auto* quad : { this->SeedQuad.get(), this->PrefilterQuad.get(),
         this->BrightnessTestQuad.get(), this->DownsampleQuad.get(), this->UpsampleQuad.get() })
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
