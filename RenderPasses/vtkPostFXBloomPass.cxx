#include "vtkPostFXBloomPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXBloomStage.h"
#include "vtkPostFXCompositeStage.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXGBufferPass.h"

vtkStandardNewMacro(vtkPostFXBloomPass);

//------------------------------------------------------------------------------
vtkPostFXBloomPass::vtkPostFXBloomPass()
  : Stage(new vtkPostFXBloomStage)
  , CompositeStage(new vtkPostFXCompositeStage)
{
}

//------------------------------------------------------------------------------
vtkPostFXBloomPass::~vtkPostFXBloomPass()
{
  if (this->Stage->HoldsGraphicsResources())
  {
    vtkErrorMacro("vtkPostFXBloomPass destroyed before ReleaseGraphicsResources() was called.");
  }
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
  os << indent << "FuseWithAO: " << (this->FuseWithAO ? "On" : "Off") << "\n";
  const vtkPostFXStatistics statistics = this->GetStatistics();
  os << indent << "Statistics: chains skipped " << statistics.SkippedChains << " of "
     << statistics.CountedChains << ", dark by bound " << statistics.FramesDarkByBound
     << ", fused " << statistics.FusedFrames << ", last bound " << statistics.LastLuminanceBound
     << "\n";
}

//------------------------------------------------------------------------------
int vtkPostFXBloomPass::GetNumberOfLevels(int width, int height) const
{
  return vtkPostFXBloomStage::GetNumberOfLevels(width, height, this->Radius);
}

//------------------------------------------------------------------------------
vtkPostFXStatistics vtkPostFXBloomPass::GetStatistics() const
{
  vtkPostFXStatistics statistics = this->Stage->GetStatistics();
  statistics.ShaderBuilds =
    this->Stage->GetNumberOfShaderBuilds() + this->CompositeStage->GetNumberOfShaderBuilds();
  return statistics;
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::CollectStatistics()
{
  this->Stage->CollectStatistics();
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::GetStageSettings(vtkPostFXBloomSettings& settings)
{
  settings.MipChain = this->Method == MipChain;
  settings.Strength = this->Strength;
  settings.Threshold = this->Threshold;
  settings.Knee = this->Knee;
  settings.Radius = this->Radius;
  settings.SeedTapSpacing = this->SeedTapSpacing;
  settings.UseLuminanceBound = this->UseLuminanceBound;
  settings.MTime = this->GetMTime();
}

//------------------------------------------------------------------------------
bool vtkPostFXBloomPass::NeedsCapture(const vtkPostFXFrame& frame)
{
  vtkPostFXBloomSettings settings;
  this->GetStageSettings(settings);
  return !this->Stage->IsDarkByBound(frame, this->DelegatePass, settings);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderEffect(const vtkPostFXFrame& frame)
{
  vtkPostFXBloomSettings settings;
  this->GetStageSettings(settings);
  vtkTextureObject* color = frame.Scene->GetColorTexture();
  vtkTextureObject* depth = frame.Scene->GetDepthTexture();
  if (this->Method == Seed)
  {
    this->Stage->DrawSeed(frame, color, depth, settings, this);
    return;
  }
  const vtkPostFXBloomStage::Bloom bloom = this->Stage->Run(
    frame, color, nullptr, vtkPostFXBloomStage::Extraction::Always, false, settings, this);
  this->CompositeStage->Draw(frame,
    vtkPostFXCompositeStage::Inputs::WithBloom(color, depth, bloom.Texture, bloom.Strength), this);
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::ReleaseEffectResources(vtkWindow* w)
{
  this->Stage->ReleaseGraphicsResources(w);
  this->CompositeStage->ReleaseGraphicsResources(w);
}
