#include "vtkPostFXSSAOPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXAOStage.h"
#include "vtkPostFXCompositeStage.h"
#include "vtkPostFXConstants.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cctype>

namespace
{
static_assert(vtkPostFXConstants::TemporalFeedback == 0.9, "the header's TemporalFeedback default");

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
}

vtkStandardNewMacro(vtkPostFXSSAOPass);

//------------------------------------------------------------------------------
vtkPostFXSSAOPass::vtkPostFXSSAOPass()
  : Stage(new vtkPostFXAOStage)
  , CompositeStage(new vtkPostFXCompositeStage)
{
}

//------------------------------------------------------------------------------
vtkPostFXSSAOPass::~vtkPostFXSSAOPass()
{
  if (this->Stage->HoldsGraphicsResources())
  {
    vtkErrorMacro("vtkPostFXSSAOPass destroyed before ReleaseGraphicsResources() was called.");
  }
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetNumberOfMethods()
{
  return vtkPostFXAOStage::GetNumberOfMethods();
}

//------------------------------------------------------------------------------
const char* vtkPostFXSSAOPass::GetMethodName(int method)
{
  const auto* row = vtkPostFXAOStage::GetMethod(method);
  return row ? row->Name : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkPostFXSSAOPass::GetMethodCommandLineName(int method)
{
  const auto* row = vtkPostFXAOStage::GetMethod(method);
  return row ? row->CommandLineName : nullptr;
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetMethodFromName(const char* name)
{
  for (int method = 0; name && method < GetNumberOfMethods(); ++method)
  {
    const auto* row = vtkPostFXAOStage::GetMethod(method);
    if (EqualIgnoringCase(name, row->Name) || EqualIgnoringCase(name, row->CommandLineName))
    {
      return method;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::GetMethodUsesQuality(int method)
{
  const auto* row = vtkPostFXAOStage::GetMethod(method);
  return row && row->UsesQuality;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const qualities[] = { "Low", "Medium", "High", "Ultra" };
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "Quality: " << qualities[this->Quality] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
  os << indent << "VolumeOpacityThreshold: " << this->VolumeOpacityThreshold << "\n";
  os << indent << "VolumeOcclusionRays: " << this->VolumeOcclusionRays
     << (this->VolumeOcclusionRays ? "" : " (off)") << "\n";
  os << indent << "VolumeOcclusionSteps: " << this->VolumeOcclusionSteps << "\n";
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
  os << indent << "Temporal: " << (this->Temporal ? "On" : "Off") << "\n";
  os << indent << "TemporalFeedback: " << this->TemporalFeedback << "\n";
  const vtkPostFXStatistics statistics = this->GetStatistics();
  os << indent << "Statistics: computed " << statistics.OcclusionComputations << ", reused "
     << statistics.ReusedOcclusions << ", skipped " << statistics.SkippedOcclusions
     << ", accumulated " << statistics.AccumulatedFrames << "\n";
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
  const auto& row = *vtkPostFXAOStage::GetMethod(this->Method);
  const bool custom = row.UsesQuality && this->CustomSampleCounts[0] > 0;
  directions = custom ? this->CustomSampleCounts[0] : row.Presets[this->Quality][0];
  steps = custom ? this->CustomSampleCounts[1] : row.Presets[this->Quality][1];
}

//------------------------------------------------------------------------------
int vtkPostFXSSAOPass::GetInputs() const
{
  return vtkPostFXGBufferPass::Color | vtkPostFXGBufferPass::ViewDepth |
    (vtkPostFXAOStage::GetMethod(this->Method)->ReadsNormals ? vtkPostFXGBufferPass::Normals : 0) |
    (this->ReadsSecondLayer() ? vtkPostFXGBufferPass::SecondViewDepth : 0) |
    (this->VolumeOcclusionRays > 0 ? vtkPostFXGBufferPass::VolumeOcclusion : 0);
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::ConfigureVolumeCapture(vtkPostFXGBufferPass* capture) const
{
  capture->SetVolumeOpacityThreshold(this->VolumeOpacityThreshold);
  if (this->VolumeOcclusionRays > 0)
  {
    capture->SetVolumeOcclusionSampling(
      this->VolumeOcclusionRays, this->VolumeOcclusionSteps, this->Radius);
  }
}

//------------------------------------------------------------------------------
vtkPostFXStatistics vtkPostFXSSAOPass::GetStatistics() const
{
  vtkPostFXStatistics statistics;
  statistics.OcclusionComputations = this->Stage->GetNumberOfComputations();
  statistics.ReusedOcclusions = this->Stage->GetNumberOfReused();
  statistics.SkippedOcclusions = this->Stage->GetNumberOfSkipped();
  statistics.AccumulatedFrames = this->Stage->GetNumberOfAccumulatedFrames();
  statistics.TemporalFrames = this->Stage->GetNumberOfTemporalFrames();
  statistics.ShaderBuilds =
    this->Stage->GetNumberOfShaderBuilds() + this->CompositeStage->GetNumberOfShaderBuilds();
  return statistics;
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::GetStageSettings(
  vtkPostFXGBufferPass* capture, vtkPostFXAOSettings& settings)
{
  settings.Method = this->Method;
  this->GetSampleCounts(settings.Directions, settings.Steps);
  settings.Radius = this->Radius;
  settings.Bias = this->Bias;
  settings.Scale = this->Scale;
  settings.Intensity = this->Intensity;
  settings.Blur = this->Blur;
  settings.ReuseUnchanged = this->ReuseUnchangedOcclusion;
  settings.Progressive = this->Progressive;
  settings.HalfResolution = this->HalfResolution;
  settings.SecondLayer = this->ReadsSecondLayer();
  settings.MaximumAccumulatedFrames = this->MaximumAccumulatedFrames;
  settings.Temporal = this->Temporal;
  settings.TemporalFeedback = this->TemporalFeedback;
  // The capture's settings (inputs, geometry source) shape the occlusion too.
  settings.MTime = std::max(this->GetMTime(), capture->GetMTime());
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::WarnAboutVolumesWithoutSurface(const vtkPostFXFrame& frame)
{
  const vtkRenderState* s = frame.State;
  for (int i = 0; i < s->GetPropArrayCount() && !(this->Warned & WarnedVolumeBlendMode); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility() && vtkVolume::SafeDownCast(prop) &&
      !vtkPostFXFrame::HasSurfaceForAO(prop))
    {
      vtkWarningMacro("A volume in MIP, MinIP, average, additive or slice blend mode has no "
                      "surface: it gets no ambient occlusion and casts none (composite or "
                      "isosurface blending get AO). Reported once.");
      this->Warned |= WarnedVolumeBlendMode;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::NeedsCapture(const vtkPostFXFrame& frame)
{
  this->WarnAboutVolumesWithoutSurface(frame);
  // The occlusion-only view must show the (empty) occlusion, not the scene.
  return this->OutputMode == OcclusionOnly || frame.AnySurfaceForAO;
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::KeepsSecondLayer(const vtkPostFXFrame& frame)
{
  // Same scene, camera and size as the last frame: so is the second layer.
  // With reuse off every frame is computed as if it changed (what the
  // benchmarks time): peel it too.
  if (!this->ReadsSecondLayer() || !this->ReuseUnchangedOcclusion)
  {
    return false;
  }
  vtkPostFXAOSettings settings;
  this->GetStageSettings(this->GBuffer, settings);
  return this->Stage->IsUnchangedFrame(frame, settings);
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::RenderedWithoutCapture(const vtkPostFXFrame& frame)
{
  // Translucent geometry neither occludes nor is occluded: nothing to compute,
  // and nothing to capture either.
  this->Stage->Skip(frame);
}

//------------------------------------------------------------------------------
vtkPostFXOcclusion vtkPostFXSSAOPass::ComputeOcclusion(const vtkPostFXFrame& frame)
{
  if (!(this->Radius > 0.0) && !(this->Warned & WarnedZeroRadius))
  {
    vtkWarningMacro("Radius is " << this->Radius << ": ambient occlusion has no effect.");
    this->Warned |= WarnedZeroRadius;
  }
  vtkPostFXAOSettings settings;
  this->GetStageSettings(frame.Scene, settings);
  return this->Stage->Run(frame, settings, this);
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::RenderEffect(const vtkPostFXFrame& frame)
{
  const vtkPostFXOcclusion occlusion = this->ComputeOcclusion(frame);
  vtkPostFXCompositeStage::Inputs inputs;
  inputs.Color = frame.Scene->GetColorTexture();
  inputs.Depth = frame.Scene->GetDepthTexture();
  inputs.Occlusion = occlusion.Texture;
  inputs.OcclusionStride = occlusion.Stride;
  inputs.OcclusionRadius = occlusion.Radius;
  inputs.OcclusionOnly = this->OutputMode == OcclusionOnly;
  this->CompositeStage->Draw(frame, inputs, this);
}

//------------------------------------------------------------------------------
bool vtkPostFXSSAOPass::ReadOcclusion(vtkImageData* image)
{
  return this->Stage->ReadOcclusion(image, this);
}

//------------------------------------------------------------------------------
void vtkPostFXSSAOPass::ReleaseEffectResources(vtkWindow* w)
{
  this->Stage->ReleaseGraphicsResources(w);
  this->CompositeStage->ReleaseGraphicsResources(w);
}
