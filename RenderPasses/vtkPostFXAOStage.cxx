#include "vtkPostFXAOStage.h"

#include "vtkPostFXAOTemporalStage.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPostFXBoundTexture.h"
#include "vtkPostFXConstants.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXMath.h"
#include "vtkPostFXOpenGL.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <string>

#include "vtkPostFXAOAccumulateFS.h"
#include "vtkPostFXAOBlurFS.h"
#include "vtkPostFXAOFS.h"
#include "vtkPostFXAOUpsampleFS.h"
#include "vtkPostFXCrytekAOFS.h"
#include "vtkPostFXDepthOnlyAOFS.h"
#include "vtkPostFXHemisphereAOFS.h"
#include "vtkPostFXHorizonAOFS.h"

namespace
{
namespace K = vtkPostFXConstants;

// One row per method, in vtkPostFXSSAOPass::MethodType order (docs/design.md,
// "Adding an AO method"); the presets are in vtkPostFXConstants.h.
constexpr vtkPostFXAOStage::MethodRow Methods[] = {
  { vtkPostFXSSAOPass::Crytek, "Crytek", "crytek", &vtkPostFXCrytekAOFS, true, false,
    { { K::SeedSamples, 1 }, { K::SeedSamples, 1 }, { K::SeedSamples, 1 },
      { K::SeedSamples, 1 } } },
  { vtkPostFXSSAOPass::DepthOnly, "DepthOnly", "depth", &vtkPostFXDepthOnlyAOFS, false, false,
    { { K::SeedSamples, 1 }, { K::SeedSamples, 1 }, { K::SeedSamples, 1 },
      { K::SeedSamples, 1 } } },
  { vtkPostFXSSAOPass::Hemisphere, "Hemisphere", "hemisphere", &vtkPostFXHemisphereAOFS, true, true,
    { { K::HemisphereLow[0], K::HemisphereLow[1] },
      { K::HemisphereMedium[0], K::HemisphereMedium[1] },
      { K::HemisphereHigh[0], K::HemisphereHigh[1] },
      { K::HemisphereUltra[0], K::HemisphereUltra[1] } } },
  { vtkPostFXSSAOPass::Horizon, "Horizon", "horizon", &vtkPostFXHorizonAOFS, true, true,
    { { K::HorizonLow[0], K::HorizonLow[1] }, { K::HorizonMedium[0], K::HorizonMedium[1] },
      { K::HorizonHigh[0], K::HorizonHigh[1] }, { K::HorizonUltra[0], K::HorizonUltra[1] } } },
};
constexpr int NumberOfMethods = static_cast<int>(sizeof(Methods) / sizeof(Methods[0]));

constexpr bool RowsInOrder(int i = 0)
{
  return i == NumberOfMethods || (Methods[i].Method == i && RowsInOrder(i + 1));
}
static_assert(RowsInOrder(), "the rows of Methods are in MethodType order");
static_assert(NumberOfMethods == vtkPostFXSSAOPass::Horizon + 1,
  "one row per MethodType; the Method clamp in the header ends at the last one");
static_assert(K::RandomMapSize == vtkPostFXSSAOPass::RandomMapSize &&
    K::RandomMapSeed == vtkPostFXSSAOPass::RandomMapSeed,
  "the public constants of vtkPostFXSSAOPass are these");
}

//------------------------------------------------------------------------------
int vtkPostFXAOStage::GetNumberOfMethods()
{
  return NumberOfMethods;
}

//------------------------------------------------------------------------------
const vtkPostFXAOStage::MethodRow* vtkPostFXAOStage::GetMethod(int method)
{
  return method >= 0 && method < NumberOfMethods ? &Methods[method] : nullptr;
}

//------------------------------------------------------------------------------
vtkPostFXAOStage::vtkPostFXAOStage()
  : OcclusionQuad(new vtkPostFXQuad)
  , BlurQuad(new vtkPostFXQuad)
  , AccumulateQuad(new vtkPostFXQuad)
  , UpsampleQuad(new vtkPostFXQuad)
  , Temporal(new vtkPostFXAOTemporalStage)
{
}

//------------------------------------------------------------------------------
vtkPostFXAOStage::~vtkPostFXAOStage() = default;

//------------------------------------------------------------------------------
bool vtkPostFXAOStage::HoldsGraphicsResources() const
{
  return this->FrameBuffer || this->OcclusionTexture || this->RandomMap;
}

//------------------------------------------------------------------------------
int vtkPostFXAOStage::GetNumberOfTemporalFrames() const
{
  return this->Current.Temporal ? this->Temporal->GetHistoryLength() : 0;
}

//------------------------------------------------------------------------------
int vtkPostFXAOStage::GetNumberOfShaderBuilds() const
{
  return this->OcclusionQuad->GetNumberOfBuilds() + this->BlurQuad->GetNumberOfBuilds() +
    this->AccumulateQuad->GetNumberOfBuilds() + this->UpsampleQuad->GetNumberOfBuilds() +
    this->Temporal->GetNumberOfShaderBuilds();
}

//------------------------------------------------------------------------------
vtkPostFXAOStage::Signature vtkPostFXAOStage::CurrentSignature(
  const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings)
{
  Signature signature;
  const vtkPostFXMath::Projection& p = frame.Projection;
  signature.Camera.assign(frame.WorldToView, frame.WorldToView + 16);
  signature.Camera.insert(signature.Camera.end(),
    { p.XScale, p.YScale, p.DepthA, p.DepthB, p.XCenter, p.YCenter, p.Parallel ? 1.0 : 0.0 });
  signature.Settings = settings.MTime;
  signature.Size[0] = frame.Region[2];
  signature.Size[1] = frame.Region[3];
  const vtkRenderState* s = frame.State;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility())
    {
      signature.Props.emplace_back(prop, prop->GetRedrawMTime());
    }
  }
  signature.AnyOpaque = frame.AnySurfaceForAO;
  return signature;
}

//------------------------------------------------------------------------------
bool vtkPostFXAOStage::IsUnchangedFrame(const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings)
{
  return this->Valid && CurrentSignature(frame, settings) == this->LastSignature;
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::Skip(const vtkPostFXFrame& frame)
{
  this->SkippedFrameSize[0] = frame.Region[2];
  this->SkippedFrameSize[1] = frame.Region[3];
  this->Valid = false;
  ++this->NumberOfSkipped;
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  if (!this->FrameBuffer)
  {
    this->FrameBuffer = vtkOpenGLFramebufferObject::New();
    this->FrameBuffer->SetContext(renWin);
  }
  if (!this->RandomMap)
  {
    const std::vector<float> vectors =
      vtkPostFXMath::RandomUnitVectors(K::RandomMapSize, K::RandomMapSeed);
    this->RandomMap = vtkTextureObject::New();
    this->RandomMap->SetContext(renWin);
    this->RandomMap->SetWrapS(vtkTextureObject::Repeat);
    this->RandomMap->SetWrapT(vtkTextureObject::Repeat);
    this->RandomMap->SetMinificationFilter(vtkTextureObject::Nearest);
    this->RandomMap->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->RandomMap->Create2DFromRaw(
      K::RandomMapSize, K::RandomMapSize, 2, VTK_FLOAT, const_cast<float*>(vectors.data()));
  }
  // Occlusion with the depth code of its pixel beside it (occlusionOutput in
  // vtkPostFXGBufferReadFS.glsl): the blur, average and upsample read both at once.
  if (!this->OcclusionTexture)
  {
    this->OcclusionTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
  }
  if (this->Current.Blur && !this->BlurredTexture)
  {
    this->BlurredTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
    this->HalfBlurredTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
  }
  if (this->Accumulates() && !this->AverageTexture)
  {
    this->AverageTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
    this->PreviousAverageTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
  }
  if (static_cast<int>(this->OcclusionTexture->GetWidth()) != width ||
    static_cast<int>(this->OcclusionTexture->GetHeight()) != height)
  {
    this->Valid = false;
  }
  this->OcclusionTexture->Resize(width, height);
  if (this->BlurredTexture)
  {
    this->BlurredTexture->Resize(width, height);
    this->HalfBlurredTexture->Resize(width, height);
  }
  if (this->AverageTexture)
  {
    this->AverageTexture->Resize(width, height);
    this->PreviousAverageTexture->Resize(width, height);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::SetGBufferReadUniforms(
  vtkShaderProgram* program, const vtkPostFXFrame& frame, vtkTextureObject* depth, int stride)
{
  int size[2];
  frame.Scene->GetSize(size);
  vtkPostFXQuad::SetGBufferUniforms(program, frame.Projection, depth, size);
  program->SetUniformi("occlusionStride", stride);
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::Clear()
{
  vtkPostFXStageTimer::Scope stage("ao.clear");
  vtkTextureObject* target = this->AveragedOcclusion();
  vtkOpenGLState* ostate = target->GetContext()->GetState();
  vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  ostate->PushFramebufferBindings();
  this->FrameBuffer->Bind();
  this->FrameBuffer->AddColorAttachment(0, target);
  this->FrameBuffer->ActivateDrawBuffers(1);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXAOStage::FrameOcclusion() const
{
  return this->Current.Blur ? this->BlurredTexture : this->OcclusionTexture;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXAOStage::AveragedOcclusion() const
{
  if (this->Current.Temporal && this->Temporal->GetResult())
  {
    return this->Temporal->GetResult();
  }
  return this->Accumulates() && this->AverageTexture ? this->AverageTexture
                                                     : this->FrameOcclusion();
}

//------------------------------------------------------------------------------
vtkPostFXOcclusion vtkPostFXAOStage::Run(
  const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings, vtkObject* owner)
{
  this->SkippedFrameSize[0] = this->SkippedFrameSize[1] = 0;
  this->Current = settings;
  this->LastFrame = frame;
  this->LastFrame.State = nullptr; // not kept past the frame
  int size[2];
  frame.Scene->GetSize(size);
  const int stride = this->Stride();
  size[0] = (size[0] + stride - 1) / stride;
  size[1] = (size[1] + stride - 1) / stride;
  this->AllocateTargets(frame.Window, size[0], size[1]);

  Signature signature = CurrentSignature(frame, settings);
  const bool unchanged = this->Valid && signature == this->LastSignature;
  const bool refine = unchanged && signature.AnyOpaque && this->Accumulates() &&
    this->NumberOfAccumulatedFrames < settings.MaximumAccumulatedFrames;
  const bool reused = unchanged && settings.ReuseUnchanged && !refine;
  if (reused)
  {
    ++this->NumberOfReused;
  }
  else if (!signature.AnyOpaque)
  {
    // Translucent geometry neither occludes nor is occluded: nothing to compute.
    this->NumberOfAccumulatedFrames = 0;
    this->Clear();
    ++this->NumberOfSkipped;
  }
  else
  {
    if (!refine)
    {
      this->NumberOfAccumulatedFrames = 0; // a change (or no progressive mode): start again
    }
    // Only the camera may change under a temporal history: a moved or edited
    // prop, new settings or a frame with nothing to occlude start it again.
    this->TemporalReset = !this->Valid || !this->LastSignature.AnyOpaque ||
      signature.Settings != this->LastSignature.Settings ||
      signature.Props != this->LastSignature.Props;
    this->Compute(frame, owner);
    if (settings.Blur)
    {
      this->BlurOcclusion(frame, owner);
    }
    if (settings.Temporal)
    {
      this->BlendWithHistory(frame, refine, owner);
    }
    else if (this->Accumulates())
    {
      this->Accumulate(frame, owner);
    }
    ++this->NumberOfComputations;
  }
  this->LastSignature = std::move(signature);
  this->Valid = true;
  vtkPostFXOcclusion result;
  result.Texture = this->AveragedOcclusion();
  result.Stride = stride;
  result.Radius = settings.Radius;
  result.Reused = reused;
  return result;
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::Compute(const vtkPostFXFrame& frame, vtkObject* owner)
{
  // One entry shader for all methods, with the method's occlusionAt().
  const MethodRow& row = Methods[this->Current.Method];
  std::string source = vtkPostFXAOFS;
  vtkShaderProgram::Substitute(source, "//PostFX::AOMethod::Dec", *row.Shader);
  vtkShaderProgram::Substitute(source, "POSTFX_AO_READS_NORMALS", row.ReadsNormals ? "1" : "0");
  // The sample counts are compile-time: a program per count (a setting, not
  // a per-frame value), whose loops the compiler can unroll.
  vtkShaderProgram::Substitute(
    source, "POSTFX_DIRECTION_COUNT", std::to_string(this->Current.Directions));
  vtkShaderProgram::Substitute(source, "POSTFX_STEP_COUNT", std::to_string(this->Current.Steps));
  vtkTextureObject* second =
    this->Current.SecondLayer ? frame.Scene->GetSecondViewDepthTexture() : nullptr;
  vtkShaderProgram::Substitute(source, "POSTFX_SECOND_LAYER", second ? "1" : "0");
  // The volumes' traced occlusion is put in place here (and after the blur when it runs).
  vtkTextureObject* volumeOcclusion = frame.Scene->GetVolumeOcclusionTexture();
  vtkShaderProgram::Substitute(
    source, "POSTFX_AO_READS_VOLUME_OCCLUSION", volumeOcclusion ? "1" : "0");
  vtkPostFXStageTimer::Scope stage("ao.occlusion");
  vtkShaderProgram* program = this->OcclusionQuad->Use(frame.Window, source.c_str(), owner);
  if (!program)
  {
    return;
  }
  vtkTextureObject* depth = frame.Scene->GetViewDepthTexture();
  // Only the method's samplers take a texture unit.
  const bool randomMap = program->IsUniformUsed("randomMap");
  depth->Activate();
  SetGBufferReadUniforms(program, frame, depth, this->Stride());
  vtkPostFXBoundTexture normals(
    program, "gbufferNormal", row.ReadsNormals ? frame.Scene->GetNormalTexture() : nullptr);
  vtkPostFXBoundTexture random(program, "randomMap", randomMap ? this->RandomMap : nullptr);
  vtkPostFXBoundTexture secondLayer(program, "gbufferSecondDepth", second);
  vtkPostFXBoundTexture volumes(program, "gbufferVolumeOcclusion", volumeOcclusion);
  int size[2] = { static_cast<int>(this->OcclusionTexture->GetWidth()),
    static_cast<int>(this->OcclusionTexture->GetHeight()) };
  this->SetMethodUniforms(program, frame, size);
  this->OcclusionQuad->DrawInto(this->FrameBuffer, this->OcclusionTexture);
  depth->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::SetMethodUniforms(
  vtkShaderProgram* program, const vtkPostFXFrame& frame, const int size[2])
{
  // The entry shader's uniforms, then those of the method's file: each
  // program is given only the uniforms it declares.
  program->SetUniformf("radius", static_cast<float>(this->Current.Radius));
  program->SetUniformf("intensity", static_cast<float>(this->Current.Intensity));
  // New noise for each frame averaged, progressive or temporal; 0 for a frame
  // alone (or the first of a history), so that it is the plain frame.
  program->SetUniformi("frameIndex",
    this->Current.Temporal
      ? this->Temporal->GetNoiseIndex(frame, size[0], size[1], this->TemporalReset)
      : this->NumberOfAccumulatedFrames);
  auto setFloat = [program](const char* name, double value) {
    return !program->IsUniformUsed(name) || program->SetUniformf(name, static_cast<float>(value));
  };
  auto setPair = [program](const char* name, double x, double y) {
    const float pair[2] = { static_cast<float>(x), static_cast<float>(y) };
    return !program->IsUniformUsed(name) || program->SetUniform2f(name, pair);
  };
  setFloat("bias", this->Current.Bias);
  setFloat("scale", this->Current.Scale);
  setFloat("falloff", K::RadiusFalloff);
  setPair("viewportPixels", size[0], size[1]);
  setPair("randomTiling", static_cast<double>(size[0]) / K::RandomMapSize,
    static_cast<double>(size[1]) / K::RandomMapSize);
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::BlurOcclusion(const vtkPostFXFrame& frame, vtkObject* owner)
{
  // The volumes' traced occlusion has little noise and sharp detail (the
  // shells at their silhouettes): it is put in place after the blur.
  vtkTextureObject* volumeOcclusion = frame.Scene->GetVolumeOcclusionTexture();
  std::string source = vtkPostFXAOBlurFS;
  vtkShaderProgram::Substitute(
    source, "POSTFX_BLUR_READS_VOLUME_OCCLUSION", volumeOcclusion ? "1" : "0");
  vtkShaderProgram* program = this->BlurQuad->Use(frame.Window, source.c_str(), owner);
  if (!program)
  {
    return;
  }
  vtkPostFXBoundTexture volumes(program, "gbufferVolumeOcclusion", volumeOcclusion);
  if (volumeOcclusion)
  {
    program->SetUniformf("intensity", static_cast<float>(this->Current.Intensity));
  }
  // The depths come with the occlusion; the G-buffer uniforms give their meaning.
  vtkTextureObject* depth = frame.Scene->GetViewDepthTexture();
  depth->Activate();
  SetGBufferReadUniforms(program, frame, depth, this->Stride());
  program->SetUniformf("radius", static_cast<float>(this->Current.Radius));

  // Along x into the half-blurred target, then along y into the final one.
  const int axes[2][2] = { { 1, 0 }, { 0, 1 } };
  vtkTextureObject* sources[2] = { this->OcclusionTexture, this->HalfBlurredTexture };
  vtkTextureObject* targets[2] = { this->HalfBlurredTexture, this->BlurredTexture };
  static const char* const stages[2] = { "ao.blur-x", "ao.blur-y" };
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkPostFXStageTimer::Scope stage(stages[pass]);
    vtkPostFXBoundTexture source(program, "occlusionMap", sources[pass]);
    program->SetUniform2i("blurAxis", axes[pass]);
    if (volumeOcclusion)
    {
      program->SetUniformi("joinVolumeOcclusion", pass);
    }
    this->BlurQuad->DrawInto(this->FrameBuffer, targets[pass]);
  }
  depth->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::Accumulate(const vtkPostFXFrame& frame, vtkObject* owner)
{
  vtkPostFXStageTimer::Scope stage("ao.accumulate");
  vtkShaderProgram* program =
    this->AccumulateQuad->Use(frame.Window, vtkPostFXAOAccumulateFS, owner);
  if (!program)
  {
    return;
  }
  // Ping-pong: the last average is read while the new one is written.
  std::swap(this->AverageTexture, this->PreviousAverageTexture);
  vtkPostFXBoundTexture current(program, "frameOcclusion", this->FrameOcclusion());
  vtkPostFXBoundTexture previous(program, "previousAverage", this->PreviousAverageTexture);
  program->SetUniformf("frameWeight", 1.f / (this->NumberOfAccumulatedFrames + 1));
  this->AccumulateQuad->DrawInto(this->FrameBuffer, this->AverageTexture);
  ++this->NumberOfAccumulatedFrames;
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::BlendWithHistory(const vtkPostFXFrame& frame, bool still, vtkObject* owner)
{
  vtkPostFXAOTemporalStage::Input input;
  input.FrameBuffer = this->FrameBuffer;
  input.Occlusion = this->FrameOcclusion();
  input.Neighbourhood = this->OcclusionTexture;
  input.Stride = this->Stride();
  input.Radius = this->Current.Radius;
  input.Feedback = this->Current.TemporalFeedback;
  input.Reset = this->TemporalReset;
  input.StillFrames = still ? this->NumberOfAccumulatedFrames + 1 : 0;
  this->Temporal->Run(frame, input, owner);
  if (still)
  {
    ++this->NumberOfAccumulatedFrames;
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXAOStage::Upsample(vtkObject* owner)
{
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(this->OcclusionTexture->GetContext());
  vtkShaderProgram* program = this->UpsampleQuad->Use(renWin, vtkPostFXAOUpsampleFS, owner);
  if (!program)
  {
    return nullptr;
  }
  int size[2];
  this->LastFrame.Scene->GetSize(size);
  if (!this->UpsampledTexture)
  {
    this->UpsampledTexture = vtkPostFXQuad::NewScalarTarget(renWin, size[0], size[1]);
  }
  this->UpsampledTexture->Resize(size[0], size[1]);
  vtkTextureObject* depth = this->LastFrame.Scene->GetViewDepthTexture();
  depth->Activate();
  SetGBufferReadUniforms(program, this->LastFrame, depth, this->Stride());
  vtkPostFXBoundTexture low(program, "lowOcclusion", this->AveragedOcclusion());
  program->SetUniformf("upsampleRadius", static_cast<float>(this->Current.Radius));
  this->UpsampleQuad->DrawInto(this->FrameBuffer, this->UpsampledTexture);
  depth->Deactivate();
  return this->UpsampledTexture;
}

//------------------------------------------------------------------------------
bool vtkPostFXAOStage::ReadOcclusion(vtkImageData* image, vtkObject* owner)
{
  if (image && this->SkippedFrameSize[0] > 0)
  {
    image->SetDimensions(this->SkippedFrameSize[0], this->SkippedFrameSize[1], 1);
    vtkNew<vtkFloatArray> none;
    none->SetName("Occlusion");
    none->SetNumberOfTuples(
      static_cast<vtkIdType>(this->SkippedFrameSize[0]) * this->SkippedFrameSize[1]);
    none->Fill(0.0);
    image->GetPointData()->SetScalars(none);
    return true;
  }
  vtkTextureObject* occlusion = this->OcclusionTexture ? this->AveragedOcclusion() : nullptr;
  if (!image || !occlusion || !occlusion->GetContext() || !this->LastFrame.Scene ||
    !this->LastFrame.Scene->IsValid())
  {
    return false;
  }
  occlusion->GetContext()->MakeCurrent();
  if (this->Current.HalfResolution && !(occlusion = this->Upsample(owner)))
  {
    return false;
  }
  const int width = static_cast<int>(occlusion->GetWidth());
  const int height = static_cast<int>(occlusion->GetHeight());
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> values;
  values->SetName("Occlusion");
  values->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  occlusion->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, values->GetPointer(0));
  occlusion->Deactivate();
  image->GetPointData()->SetScalars(values);
  return true;
}

//------------------------------------------------------------------------------
void vtkPostFXAOStage::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Valid = false;
  for (auto* quad : { this->OcclusionQuad.get(), this->BlurQuad.get(), this->AccumulateQuad.get(),
         this->UpsampleQuad.get() })
  {
    quad->ReleaseGraphicsResources(w);
  }
  this->Temporal->ReleaseGraphicsResources(w);
  vtkPostFXQuad::ReleaseAndDelete(this->FrameBuffer, w);
  for (vtkTextureObject** tex :
    { &this->RandomMap, &this->OcclusionTexture, &this->BlurredTexture, &this->HalfBlurredTexture,
      &this->AverageTexture, &this->PreviousAverageTexture, &this->UpsampledTexture })
  {
    vtkPostFXQuad::ReleaseAndDelete(*tex, w);
  }
}
