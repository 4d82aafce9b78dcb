#include "vtkPostFXSSAOPass.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXMath.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXStageTimer.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkPostFXOpenGL.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "vtkPostFXAOAccumulateFS.h"
#include "vtkPostFXAOBlurFS.h"
#include "vtkPostFXAOCompositeFS.h"
#include "vtkPostFXAOFS.h"
#include "vtkPostFXAOUpsampleFS.h"
#include "vtkPostFXCrytekAOFS.h"
#include "vtkPostFXDepthOnlyAOFS.h"
#include "vtkPostFXHemisphereAOFS.h"
#include "vtkPostFXHorizonAOFS.h"

namespace
{
// The AO methods, one row each in MethodType order: what the pass needs to know
// about a method, and the list that the examples and tests iterate through the
// static API (docs/design.md, "Adding an AO method").
struct AOMethod
{
  int Method;                  // the MethodType of the row (checked below)
  const char* Name;            // GetMethodName, PrintSelf, benchmark rows
  const char* CommandLineName; // postfx-view --ao
  const char* const* Shader;   // its occlusionAt() and uniforms, for vtkPostFXAOFS.glsl
  bool ReadsNormals;           // false: only the G-buffer's view depth is captured
  bool UsesQuality;            // whether Quality and the custom sample counts apply
  int Presets[4][2];           // (directions or slices, steps) at Low, Medium, High, Ultra
};

constexpr AOMethod Methods[] = {
  { vtkPostFXSSAOPass::Crytek, "Crytek", "crytek", &vtkPostFXCrytekAOFS, true, false,
    // The seed's 16 samples at every quality (docs/algorithms.md, the seed).
    { { 16, 1 }, { 16, 1 }, { 16, 1 }, { 16, 1 } } },
  { vtkPostFXSSAOPass::DepthOnly, "DepthOnly", "depth", &vtkPostFXDepthOnlyAOFS, false, false,
    // The seed's 16 neighbours at every quality (docs/algorithms.md, the seed).
    { { 16, 1 }, { 16, 1 }, { 16, 1 }, { 16, 1 } } },
  { vtkPostFXSSAOPass::Hemisphere, "Hemisphere", "hemisphere", &vtkPostFXHemisphereAOFS, true, true,
    { { 4, 2 },     // Low: preset search 2026-12-13 (0.85x k32), docs/algorithms.md
      { 4, 3 },     // Medium: preset search 2026-12-13 (0.9x k32), docs/algorithms.md
      { 4, 6 },     // High: preset search 2026-12-13 (0.95x k32), docs/algorithms.md
      { 8, 8 } } }, // Ultra: preset search 2026-12-13 (2x k32), docs/algorithms.md
  { vtkPostFXSSAOPass::Horizon, "Horizon", "horizon", &vtkPostFXHorizonAOFS, true, true,
    { { 2, 2 },      // Low: preset search 2026-12-13 (0.85x k32), docs/algorithms.md
      { 1, 6 },      // Medium: preset search 2026-12-13 (0.9x k32), docs/algorithms.md
      { 2, 6 },      // High: preset search 2026-12-13 (0.95x k32), docs/algorithms.md
      { 3, 16 } } }, // Ultra: preset search 2026-12-13 (2x k32), docs/algorithms.md
};
constexpr int NumberOfMethods = static_cast<int>(sizeof(Methods) / sizeof(Methods[0]));

constexpr bool RowsInEnumOrder(int i = 0)
{
  return i == NumberOfMethods || (Methods[i].Method == i && RowsInEnumOrder(i + 1));
}
static_assert(NumberOfMethods == vtkPostFXSSAOPass::Horizon + 1,
  "one row per MethodType; the Method clamp in the header ends at the last one");
static_assert(RowsInEnumOrder(), "the rows of Methods are in MethodType order");

bool EqualIgnoringCase(const char* a, const char* b)
{
  for (; *a && *b; ++a, ++b)
  {
    if (std::tolower(static_cast<unsigned char>(*a)) !=
      std::tolower(static_cast<unsigned char>(*b)))
    {
      return false;
    }
  }
  return *a == *b;
}

// Whether the prop puts a surface into the G-buffer: opaque geometry, or a
// volume whose blend mode has a first surface along the ray (see
// vtkPostFXGBufferPass). Translucent polygons and MIP-like volumes do not.
bool HasSurfaceForAO(vtkProp* prop)
{
  // vtkVolume reports opaque geometry whatever its blend mode: ask its mapper.
  if (vtkVolume* volume = vtkVolume::SafeDownCast(prop))
  {
    vtkVolumeMapper* mapper = vtkVolumeMapper::SafeDownCast(volume->GetMapper());
    return mapper &&
      (mapper->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND ||
        mapper->GetBlendMode() == vtkVolumeMapper::ISOSURFACE_BLEND);
  }
  return prop->HasOpaqueGeometry() != 0;
}
}

vtkStandardNewMacro(vtkPostFXSSAOPass);

//------------------------------------------------------------------------------
vtkPostFXSSAOPass::vtkPostFXSSAOPass()
  : OcclusionQuad(new vtkPostFXQuad)
  , BlurQuad(new vtkPostFXQuad)
  , CompositeQuad(new vtkPostFXQuad)
  , FusedBloomCompositeQuad(new vtkPostFXQuad)
  , AccumulateQuad(new vtkPostFXQuad)
  , UpsampleQuad(new vtkPostFXQuad)
{}

//------------------------------------------------------------------------------
vtkPostFXSSAOPass::~vtkPostFXSSAOPass()
{
  if (this->EffectFrameBuffer || this->OcclusionTexture || this->RandomMap)
  {
    vtkErrorMacro("vtkPostFXSSAOPass destroyed before ReleaseGraphicsResources() was called.");
  }
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetNumberOfMethods()
{
  return NumberOfMethods;
}

//------------------------------------------------------------------------------
const char* vtkPostFXSSAOPass::GetMethodName(int method)
{
  return method >= 0 && method < NumberOfMethods ? Methods[method].Name : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkPostFXSSAOPass::GetMethodCommandLineName(int method)
{
  return method >= 0 && method < NumberOfMethods ? Methods[method].CommandLineName : nullptr;
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetMethodFromName(const char* name)
{
  for (int method = 0; name && method < NumberOfMethods; ++method)
  {
    if (EqualIgnoringCase(name, Methods[method].Name) ||
      EqualIgnoringCase(name, Methods[method].CommandLineName))
    {
      return method;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::GetMethodUsesQuality(int method)
{
  return method >= 0 && method < NumberOfMethods && Methods[method].UsesQuality;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const qualities[] = { "Low", "Medium", "High", "Ultra" };
  os << indent << "Method: " << Methods[this->Method].Name << "\n";
  os << indent << "Quality: " << qualities[this->Quality] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
  os << indent << "VolumeOpacityThreshold: " << this->VolumeOpacityThreshold << "\n";
  os << indent << "CustomSampleCounts: " << this->CustomSampleCounts[0] << ", "
     << this->CustomSampleCounts[1] << (this->CustomSampleCounts[0] ? "" : " (the preset)") << "\n";
  os << indent << "Blur: " << (this->Blur ? "On" : "Off") << "\n";
  os << indent << "OutputMode: " << (this->OutputMode == Composite ? "Composite" : "OcclusionOnly")
     << "\n";
  os << indent << "ReuseUnchangedOcclusion: " << (this->ReuseUnchangedOcclusion ? "On" : "Off")
     << "\n";
  os << indent << "Progressive: " << (this->Progressive ? "On" : "Off") << "\n";
  os << indent << "HalfResolution: " << (this->HalfResolution ? "On" : "Off") << "\n";
  os << indent << "SecondDepthLayer: " << (this->SecondDepthLayer ? "On" : "Off") << "\n";
  os << indent << "MaximumAccumulatedFrames: " << this->MaximumAccumulatedFrames << "\n";
  os << indent << "NumberOfAccumulatedFrames: " << this->NumberOfAccumulatedFrames << "\n";
  os << indent << "NumberOfOcclusionComputations: " << this->NumberOfOcclusionComputations << "\n";
  os << indent << "NumberOfReusedOcclusions: " << this->NumberOfReusedOcclusions << "\n";
  os << indent << "NumberOfSkippedOcclusions: " << this->NumberOfSkippedOcclusions << "\n";
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::SetCustomSampleCounts(int directions, int steps)
{
  const bool preset = directions <= 0 && steps <= 0;
  const int counts[2] = { preset ? 0 : std::min(std::max(directions, 1), 64),
    preset ? 0 : std::min(std::max(steps, 1), 64) };
  if (counts[0] != this->CustomSampleCounts[0] || counts[1] != this->CustomSampleCounts[1])
  {
    this->CustomSampleCounts[0] = counts[0];
    this->CustomSampleCounts[1] = counts[1];
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::GetSampleCounts(int& directions, int& steps) const
{
  const AOMethod& row = Methods[this->Method];
  const bool custom = row.UsesQuality && this->CustomSampleCounts[0] > 0;
  directions = custom ? this->CustomSampleCounts[0] : row.Presets[this->Quality][0];
  steps = custom ? this->CustomSampleCounts[1] : row.Presets[this->Quality][1];
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetInputs() const
{
  return vtkPostFXGBufferPass::Color | vtkPostFXGBufferPass::ViewDepth |
    (Methods[this->Method].ReadsNormals ? vtkPostFXGBufferPass::Normals : 0) |
    (this->ReadsSecondLayer() ? vtkPostFXGBufferPass::SecondViewDepth : 0);
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetNumberOfShaderBuilds() const
{
  return this->OcclusionQuad->GetNumberOfBuilds() + this->BlurQuad->GetNumberOfBuilds() +
    this->CompositeQuad->GetNumberOfBuilds() + this->FusedBloomCompositeQuad->GetNumberOfBuilds() +
    this->AccumulateQuad->GetNumberOfBuilds() +
    this->UpsampleQuad->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
vtkPostFXSSAOPass::Signature vtkPostFXSSAOPass::CurrentSignature(const vtkRenderState* s)
{
  Signature signature;
  signature.Camera = s->GetRenderer()->GetActiveCamera()->GetMTime();
  // The G-buffer's settings (inputs, geometry source) shape the occlusion too.
  signature.Settings = std::max(this->GetMTime(), this->GetSceneGBuffer()->GetMTime());
  this->GBuffer->GetSize(signature.Size);
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility())
    {
      signature.Props.emplace_back(prop, prop->GetRedrawMTime());
      signature.AnyOpaque = signature.AnyOpaque || HasSurfaceForAO(prop);
    }
  }
  return signature;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::WarnAboutVolumesWithoutSurface(const vtkRenderState* s)
{
  for (int i = 0; i < s->GetPropArrayCount() && !this->WarnedVolumeBlendMode; ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility() && vtkVolume::SafeDownCast(prop) && !HasSurfaceForAO(prop))
    {
      vtkWarningMacro("A volume in MIP, MinIP, average, additive or slice blend mode has no "
                      "surface: it gets no ambient occlusion and casts none (composite or "
                      "isosurface blending get AO). Reported once.");
      this->WarnedVolumeBlendMode = true;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::IsUnchangedFrame(const vtkRenderState* s)
{
  // RenderEffect's test, before the capture (which gives the G-buffer the
  // region's size).
  Signature signature = this->CurrentSignature(s);
  int region[4];
  vtkPostFXGBufferPass::GetTargetRegion(s, region);
  signature.Size[0] = region[2];
  signature.Size[1] = region[3];
  return this->OcclusionValid && signature == this->LastSignature;
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::NeedsCapture(const vtkRenderState* s)
{
  this->SkippedFrameSize[0] = this->SkippedFrameSize[1] = 0;
  this->WarnAboutVolumesWithoutSurface(s);
  if (this->ReadsSecondLayer() && this->ReuseUnchangedOcclusion && this->IsUnchangedFrame(s))
  {
    // Same scene, camera and size as the last frame: so is the second layer
    // (reused or refined occlusion alike). With reuse off every frame is
    // computed as if it changed (what the benchmarks time): peel it too.
    this->GetSceneGBuffer()->KeepSecondLayerOnce();
  }
  if (this->OutputMode == OcclusionOnly)
  {
    return true; // the view must show the (empty) occlusion, not the scene
  }
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility() && HasSurfaceForAO(prop))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::RenderedWithoutCapture(const vtkRenderState* s)
{
  // Translucent geometry neither occludes nor is occluded: nothing to compute,
  // and nothing to capture either.
  int region[4];
  vtkPostFXGBufferPass::GetTargetRegion(s, region);
  this->SkippedFrameSize[0] = region[2];
  this->SkippedFrameSize[1] = region[3];
  this->OcclusionValid = false;
  ++this->NumberOfSkippedOcclusions;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  if (!this->EffectFrameBuffer)
  {
    this->EffectFrameBuffer = vtkOpenGLFramebufferObject::New();
    this->EffectFrameBuffer->SetContext(renWin);
  }
  if (!this->RandomMap)
  {
    const std::vector<float> vectors =
      vtkPostFXMath::RandomUnitVectors(RandomMapSize, RandomMapSeed);
    this->RandomMap = vtkTextureObject::New();
    this->RandomMap->SetContext(renWin);
    this->RandomMap->SetWrapS(vtkTextureObject::Repeat);
    this->RandomMap->SetWrapT(vtkTextureObject::Repeat);
    this->RandomMap->SetMinificationFilter(vtkTextureObject::Nearest);
    this->RandomMap->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->RandomMap->Create2DFromRaw(
      RandomMapSize, RandomMapSize, 2, VTK_FLOAT, const_cast<float*>(vectors.data()));
  }
  // Occlusion with the depth code of its pixel beside it (occlusionOutput in
  // vtkPostFXGBufferReadFS.glsl): the blur, average and upsample read both at once.
  if (!this->OcclusionTexture)
  {
    this->OcclusionTexture = vtkPostFXQuad::NewFloat32Target(renWin, width, height, 2);
  }
  if (this->Blur && !this->BlurredTexture)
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
    this->OcclusionValid = false;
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
void vtkPostFXSSAOPass::GetOcclusionSize(int size[2]) const
{
  this->GBuffer->GetSize(size);
  const int stride = this->OcclusionStride();
  size[0] = (size[0] + stride - 1) / stride;
  size[1] = (size[1] + stride - 1) / stride;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::SetGBufferReadUniforms(vtkShaderProgram* program, vtkTextureObject* depth)
{
  int size[2];
  this->GBuffer->GetSize(size);
  vtkPostFXQuad::SetGBufferUniforms(program, this->Projection, depth, size);
  program->SetUniformi("occlusionStride", this->OcclusionStride());
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::ClearOcclusion()
{
  vtkPostFXStageTimer::Scope stage("ao.clear");
  vtkTextureObject* target = this->AveragedOcclusion();
  vtkOpenGLState* ostate = target->GetContext()->GetState();
  vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  ostate->PushFramebufferBindings();
  this->EffectFrameBuffer->Bind();
  this->EffectFrameBuffer->AddColorAttachment(0, target);
  this->EffectFrameBuffer->ActivateDrawBuffers(1);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXSSAOPass::FrameOcclusion() const
{
  return this->Blur ? this->BlurredTexture : this->OcclusionTexture;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXSSAOPass::AveragedOcclusion() const
{
  return this->Accumulates() && this->AverageTexture ? this->AverageTexture
                                                     : this->FrameOcclusion();
}

namespace
{
vtkPostFXMath::Projection CurrentProjection(const vtkRenderState* s)
{
  vtkRenderer* ren = s->GetRenderer();
  vtkMatrix4x4* viewToClip =
    ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  return vtkPostFXMath::ProjectionFromMatrix(viewToClip);
}
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  if (!(this->Radius > 0.0) && !this->WarnedZeroRadius)
  {
    vtkWarningMacro("Radius is " << this->Radius << ": ambient occlusion has no effect.");
    this->WarnedZeroRadius = true;
  }
  int size[2];
  this->GetOcclusionSize(size);
  this->AllocateTargets(renWin, size[0], size[1]);
  this->Projection = CurrentProjection(s);

  Signature signature = this->CurrentSignature(s);
  const bool unchanged = this->OcclusionValid && signature == this->LastSignature;
  const bool refine = unchanged && signature.AnyOpaque && this->Accumulates() &&
    this->NumberOfAccumulatedFrames < this->MaximumAccumulatedFrames;
  const bool reused = unchanged && this->ReuseUnchangedOcclusion && !refine;
  if (reused)
  {
    ++this->NumberOfReusedOcclusions;
  }
  else if (!signature.AnyOpaque)
  {
    // Translucent geometry neither occludes nor is occluded: nothing to compute.
    this->NumberOfAccumulatedFrames = 0;
    this->ClearOcclusion();
    ++this->NumberOfSkippedOcclusions;
  }
  else
  {
    if (!refine)
    {
      this->NumberOfAccumulatedFrames = 0; // a change (or no progressive mode): start again
    }
    this->ComputeOcclusion(renWin);
    if (this->Blur)
    {
      this->BlurOcclusion(renWin);
    }
    if (this->Accumulates())
    {
      this->AccumulateOcclusion(renWin);
    }
    ++this->NumberOfOcclusionComputations;
  }
  this->LastSignature = std::move(signature);
  this->OcclusionValid = true;
  // A bloom over this pass: its chain from this frame's result, added in the
  // composite (the extraction darkens the scene color by the occlusion, as
  // the composite does).
  vtkPostFXBloomPass* bloom = this->FusedBloom;
  this->FusedBloom = nullptr;
  double bloomStrength = 0.0;
  vtkTextureObject* bloomTexture = bloom
    ? bloom->RenderFusedChain(renWin, this->GBuffer->GetColorTexture(), this->AveragedOcclusion(),
        bloomStrength, reused, s->GetRenderer())
    : nullptr;
  this->CompositeOutput(renWin, s, bloomTexture, bloomStrength);
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::CanFuseBloom(const vtkRenderState* s)
{
  if (this->OutputMode != Composite || this->HalfResolution || this->CaptureUnsupported ||
    !this->DelegatePass)
  {
    return false;
  }
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility() && HasSurfaceForAO(prop))
    {
      return true; // NeedsCapture will say so: RenderEffect runs
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::ComputeOcclusion(vtkOpenGLRenderWindow* renWin)
{
  // One entry shader for all methods, with the method's occlusionAt().
  const AOMethod& row = Methods[this->Method];
  std::string source = vtkPostFXAOFS;
  vtkShaderProgram::Substitute(source, "//PostFX::AOMethod::Dec", *row.Shader);
  vtkShaderProgram::Substitute(source, "POSTFX_AO_READS_NORMALS", row.ReadsNormals ? "1" : "0");
  // The sample counts are compile-time: a program per count (a setting, not
  // a per-frame value), whose loops the compiler can unroll.
  int directions = 0, steps = 0;
  this->GetSampleCounts(directions, steps);
  vtkShaderProgram::Substitute(source, "POSTFX_DIRECTION_COUNT", std::to_string(directions));
  vtkShaderProgram::Substitute(source, "POSTFX_STEP_COUNT", std::to_string(steps));
  vtkTextureObject* second =
    this->ReadsSecondLayer() ? this->GetSceneGBuffer()->GetSecondViewDepthTexture() : nullptr;
  vtkShaderProgram::Substitute(source, "POSTFX_SECOND_LAYER", second ? "1" : "0");
  vtkPostFXStageTimer::Scope stage("ao.occlusion");
  vtkShaderProgram* program = this->OcclusionQuad->Use(renWin, source.c_str(), this);
  if (!program)
  {
    return;
  }
  vtkTextureObject* depth = this->GetSceneGBuffer()->GetViewDepthTexture();
  vtkTextureObject* normals =
    row.ReadsNormals ? this->GetSceneGBuffer()->GetNormalTexture() : nullptr;
  // Only the method's samplers take a texture unit.
  const bool randomMap = program->IsUniformUsed("randomMap");
  depth->Activate();
  this->SetGBufferReadUniforms(program, depth);
  if (normals)
  {
    normals->Activate();
    program->SetUniformi("gbufferNormal", normals->GetTextureUnit());
  }
  if (randomMap)
  {
    this->RandomMap->Activate();
    program->SetUniformi("randomMap", this->RandomMap->GetTextureUnit());
  }
  if (second)
  {
    second->Activate();
    program->SetUniformi("gbufferSecondDepth", second->GetTextureUnit());
  }
  this->SetMethodUniforms(program);

  this->OcclusionQuad->DrawInto(this->EffectFrameBuffer, this->OcclusionTexture);

  if (second)
  {
    second->Deactivate();
  }
  if (randomMap)
  {
    this->RandomMap->Deactivate();
  }
  if (normals)
  {
    normals->Deactivate();
  }
  depth->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::SetMethodUniforms(vtkShaderProgram* program)
{
  // The entry shader's uniforms, then those of the method's file: each
  // program is given only the uniforms it declares.
  program->SetUniformf("radius", static_cast<float>(this->Radius));
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  // Progressive mode: new noise for each frame averaged (0 otherwise).
  program->SetUniformi("frameIndex", this->NumberOfAccumulatedFrames);

  int size[2];
  this->GetOcclusionSize(size);
  // Set only where the program has it (IsUniformUsed), silently otherwise.
  // (The sample counts are compiled in: ComputeOcclusion.)
  auto setFloat = [program](const char* name, double value) {
    return !program->IsUniformUsed(name) || program->SetUniformf(name, static_cast<float>(value));
  };
  auto setPair = [program](const char* name, double x, double y) {
    const float pair[2] = { static_cast<float>(x), static_cast<float>(y) };
    return !program->IsUniformUsed(name) || program->SetUniform2f(name, pair);
  };
  setFloat("bias", this->Bias);
  setFloat("scale", this->Scale);
  setFloat("falloff", 0.2); // docs/algorithms.md: fade over the last 20% of the radius
  setPair("viewportPixels", size[0], size[1]);
  setPair("randomTiling", static_cast<double>(size[0]) / RandomMapSize,
    static_cast<double>(size[1]) / RandomMapSize);
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::BlurOcclusion(vtkOpenGLRenderWindow* renWin)
{
  vtkShaderProgram* program = this->BlurQuad->Use(renWin, vtkPostFXAOBlurFS, this);
  if (!program)
  {
    return;
  }
  // The depths come with the occlusion; the G-buffer uniforms give their meaning.
  vtkTextureObject* depth = this->GetSceneGBuffer()->GetViewDepthTexture();
  depth->Activate();
  this->SetGBufferReadUniforms(program, depth);
  program->SetUniformf("radius", static_cast<float>(this->Radius));

  // Along x into the half-blurred target, then along y into the final one.
  const int axes[2][2] = { { 1, 0 }, { 0, 1 } };
  vtkTextureObject* sources[2] = { this->OcclusionTexture, this->HalfBlurredTexture };
  vtkTextureObject* targets[2] = { this->HalfBlurredTexture, this->BlurredTexture };
  static const char* const stages[2] = { "ao.blur-x", "ao.blur-y" };
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkPostFXStageTimer::Scope stage(stages[pass]);
    sources[pass]->Activate();
    program->SetUniformi("occlusionMap", sources[pass]->GetTextureUnit());
    program->SetUniform2i("blurAxis", axes[pass]);
    this->BlurQuad->DrawInto(this->EffectFrameBuffer, targets[pass]);
    sources[pass]->Deactivate();
  }
  depth->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::AccumulateOcclusion(vtkOpenGLRenderWindow* renWin)
{
  vtkPostFXStageTimer::Scope stage("ao.accumulate");
  vtkShaderProgram* program = this->AccumulateQuad->Use(renWin, vtkPostFXAOAccumulateFS, this);
  if (!program)
  {
    return;
  }
  // Ping-pong: the last average is read while the new one is written.
  std::swap(this->AverageTexture, this->PreviousAverageTexture);
  vtkTextureObject* frame = this->FrameOcclusion();
  frame->Activate();
  this->PreviousAverageTexture->Activate();
  program->SetUniformi("frameOcclusion", frame->GetTextureUnit());
  program->SetUniformi("previousAverage", this->PreviousAverageTexture->GetTextureUnit());
  program->SetUniformf("frameWeight", 1.f / (this->NumberOfAccumulatedFrames + 1));
  this->AccumulateQuad->DrawInto(this->EffectFrameBuffer, this->AverageTexture);
  this->PreviousAverageTexture->Deactivate();
  frame->Deactivate();
  ++this->NumberOfAccumulatedFrames;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::SetHalfResolutionReadUniforms(vtkShaderProgram* program)
{
  vtkTextureObject* low = this->AveragedOcclusion();
  program->SetUniformi("lowOcclusion", low->GetTextureUnit());
  program->SetUniformf("upsampleRadius", static_cast<float>(this->Radius));
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXSSAOPass::UpsampleOcclusion()
{
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(this->OcclusionTexture->GetContext());
  vtkShaderProgram* program = this->UpsampleQuad->Use(renWin, vtkPostFXAOUpsampleFS, this);
  if (!program)
  {
    return nullptr;
  }
  int size[2];
  this->GBuffer->GetSize(size);
  if (!this->UpsampledTexture)
  {
    this->UpsampledTexture = vtkPostFXQuad::NewScalarTarget(renWin, size[0], size[1]);
  }
  this->UpsampledTexture->Resize(size[0], size[1]);
  vtkTextureObject* depth = this->GetSceneGBuffer()->GetViewDepthTexture();
  vtkTextureObject* low = this->AveragedOcclusion();
  depth->Activate();
  low->Activate();
  this->SetGBufferReadUniforms(program, depth);
  this->SetHalfResolutionReadUniforms(program);
  this->UpsampleQuad->DrawInto(this->EffectFrameBuffer, this->UpsampledTexture);
  low->Deactivate();
  depth->Deactivate();
  return this->UpsampledTexture;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::CompositeOutput(vtkOpenGLRenderWindow* renWin, const vtkRenderState* s,
  vtkTextureObject* bloom, double bloomStrength)
{
  vtkPostFXStageTimer::Scope stage("ao.composite");
  // Each option is compiled in or out (see the shader); a frame with a bloom
  // and one without use two programs, so neither is rebuilt when bloom comes
  // and goes.
  const bool halfResolution = this->OcclusionStride() > 1;
  std::string source = vtkPostFXAOCompositeFS;
  vtkShaderProgram::Substitute(source, "POSTFX_HALF_RESOLUTION", halfResolution ? "1" : "0");
  vtkShaderProgram::Substitute(
    source, "POSTFX_OCCLUSION_ONLY", this->OutputMode == OcclusionOnly ? "1" : "0");
  vtkShaderProgram::Substitute(source, "POSTFX_ADD_BLOOM", bloom ? "1" : "0");
  vtkPostFXQuad* quad = bloom ? this->FusedBloomCompositeQuad.get() : this->CompositeQuad.get();
  vtkShaderProgram* program = quad->Use(renWin, source.c_str(), this);
  if (!program)
  {
    return;
  }
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  vtkTextureObject* depth = this->GBuffer->GetDepthTexture();
  vtkTextureObject* viewDepth = this->GetSceneGBuffer()->GetViewDepthTexture();
  vtkTextureObject* occlusion = this->AveragedOcclusion(); // half resolution: upsampled here
  color->Activate();
  depth->Activate();
  viewDepth->Activate();
  occlusion->Activate();
  program->SetUniformi("sceneColor", color->GetTextureUnit());
  program->SetUniformi("sceneDepth", depth->GetTextureUnit());
  if (bloom)
  {
    bloom->Activate();
    program->SetUniformi("bloomMap", bloom->GetTextureUnit());
    program->SetUniformf("bloomStrength", static_cast<float>(bloomStrength));
  }
  this->SetGBufferReadUniforms(program, viewDepth);
  if (halfResolution)
  {
    this->SetHalfResolutionReadUniforms(program);
  }
  else
  {
    program->SetUniformi("occlusionMap", occlusion->GetTextureUnit());
  }

  quad->DrawOutput(s);

  if (bloom)
  {
    bloom->Deactivate();
  }
  occlusion->Deactivate();
  viewDepth->Deactivate();
  depth->Deactivate();
  color->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::ReadOcclusion(vtkImageData* image)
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
  vtkTextureObject* occlusion = this->AveragedOcclusion();
  if (!image || !occlusion || !occlusion->GetContext() || !this->GBuffer->IsValid())
  {
    return false;
  }
  occlusion->GetContext()->MakeCurrent();
  if (this->HalfResolution && !(occlusion = this->UpsampleOcclusion()))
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
void vtkPostFXSSAOPass::ReleaseEffectResources(vtkWindow* w)
{
  this->OcclusionValid = false;
  this->OcclusionQuad->ReleaseGraphicsResources(w);
  this->BlurQuad->ReleaseGraphicsResources(w);
  this->CompositeQuad->ReleaseGraphicsResources(w);
  this->FusedBloomCompositeQuad->ReleaseGraphicsResources(w);
  this->AccumulateQuad->ReleaseGraphicsResources(w);
  this->UpsampleQuad->ReleaseGraphicsResources(w);
  vtkPostFXQuad::ReleaseAndDelete(this->EffectFrameBuffer, w);
  for (vtkTextureObject** tex :
    { &this->RandomMap, &this->OcclusionTexture, &this->BlurredTexture, &this->HalfBlurredTexture,
      &this->AverageTexture, &this->PreviousAverageTexture, &this->UpsampledTexture })
  {
    vtkPostFXQuad::ReleaseAndDelete(*tex, w);
  }
}
