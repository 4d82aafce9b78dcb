#include "vtkPostFXPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPostFXAOStage.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXBloomStage.h"
#include "vtkPostFXCompositeStage.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXFunctionPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderStepsPass.h"

#include <algorithm>
#include <initializer_list>

vtkStandardNewMacro(vtkPostFXPass);

//------------------------------------------------------------------------------
vtkPostFXPass::vtkPostFXPass()
  : ScenePass(vtkRenderStepsPass::New())
  , SSAO(vtkPostFXSSAOPass::New())
  , BloomPass(vtkPostFXBloomPass::New())
  , FXAAPass(vtkOpenGLFXAAPass::New())
  , GBuffer(vtkPostFXGBufferPass::New())
  , AOImage(vtkPostFXGBufferPass::New())
  , CompositeStage(new vtkPostFXCompositeStage)
{
  auto* frame = vtkPostFXFunctionPass::New();
  frame->Draw = [this](const vtkRenderState* s) { this->RenderFrame(s); };
  this->FramePass = frame;
  this->AOImagePass = vtkPostFXFunctionPass::New();
  this->AOImage->SetInputs(vtkPostFXGBufferPass::Color);
  this->AOImage->SetDelegatePass(this->AOImagePass);
}

//------------------------------------------------------------------------------
vtkPostFXPass::~vtkPostFXPass()
{
  this->FXAAPass->SetDelegatePass(nullptr);
  this->GBuffer->SetDelegatePass(nullptr);
  this->AOImage->SetDelegatePass(nullptr);
  for (vtkObjectBase* owned : std::initializer_list<vtkObjectBase*>{ this->FXAAPass,
         this->FramePass, this->AOImagePass, this->GBuffer, this->AOImage, this->SSAO,
         this->BloomPass, this->ScenePass })
  {
    owned->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXPass::SetScenePass(vtkRenderPass* scenePass)
{
  if (scenePass == this->ScenePass)
  {
    return;
  }
  this->ScenePass->Delete();
  this->ScenePass = scenePass ? scenePass : vtkRenderStepsPass::New();
  if (scenePass)
  {
    scenePass->Register(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkPostFXStatistics vtkPostFXPass::GetStatistics()
{
  vtkPostFXStatistics statistics = this->BloomPass->GetStatistics();
  const vtkPostFXStatistics ao = this->SSAO->GetStatistics();
  statistics.OcclusionComputations = ao.OcclusionComputations;
  statistics.ReusedOcclusions = ao.ReusedOcclusions;
  statistics.SkippedOcclusions = ao.SkippedOcclusions;
  statistics.AccumulatedFrames = ao.AccumulatedFrames;
  statistics.TemporalFrames = ao.TemporalFrames;
  statistics.ShaderBuilds += ao.ShaderBuilds + this->CompositeStage->GetNumberOfShaderBuilds();
  const vtkPostFXStatistics capture = this->GBuffer->GetStatistics();
  statistics.Captures = capture.Captures;
  statistics.TargetCreations = capture.TargetCreations;
  statistics.TargetResizes = capture.TargetResizes;
  statistics.Peels = capture.Peels;
  return statistics;
}

//------------------------------------------------------------------------------
void vtkPostFXPass::Render(const vtkRenderState* s)
{
  if (this->AntiAliasing)
  {
    // VTK's FXAA last, over the whole frame.
    this->FXAAPass->SetDelegatePass(this->FramePass);
    this->FXAAPass->Render(s);
    this->NumberOfRenderedProps = this->FXAAPass->GetNumberOfRenderedProps();
    return;
  }
  this->RenderFrame(s);
}

//------------------------------------------------------------------------------
const vtkPostFXPass::Plan& vtkPostFXPass::UpdatePlan()
{
  const vtkMTimeType time =
    std::max({ this->GetMTime(), this->SSAO->GetMTime(), this->BloomPass->GetMTime() });
  if (time == this->FramePlan.Time)
  {
    return this->FramePlan;
  }
  Plan& plan = this->FramePlan;
  plan.AO = this->AmbientOcclusion;
  plan.Bloom = this->Bloom;
  plan.MipChain = this->BloomPass->Method == vtkPostFXBloomPass::MipChain;
  plan.OcclusionOnly = plan.AO && this->SSAO->OutputMode == vtkPostFXSSAOPass::OcclusionOnly;
  plan.Fuse = plan.AO && plan.Bloom && plan.MipChain && this->BloomPass->FuseWithAO &&
    !plan.OcclusionOnly && !this->SSAO->HalfResolution;
  plan.AOInputs = this->SSAO->GetInputs();
  plan.Time = time;
  return plan;
}

//------------------------------------------------------------------------------
void vtkPostFXPass::RenderFrame(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  auto drawPlainScene = [this, s]() {
    this->ScenePass->Render(s);
    this->NumberOfRenderedProps = this->ScenePass->GetNumberOfRenderedProps();
  };
  this->NumberOfRenderedProps = 0;
  const Plan& plan = this->UpdatePlan();
  if (!plan.AO && !plan.Bloom)
  {
    drawPlainScene();
    return;
  }
  vtkPostFXFrame frame = vtkPostFXFrame::Begin(s);
  if (!frame.Window)
  {
    vtkErrorMacro("PostFX passes need an OpenGL render window.");
    return;
  }
  if (frame.IsEmpty())
  {
    return; // zero-size viewport: nothing visible to process
  }

  // What this frame needs. Bloom first: the luminance bound can rule it out
  // (the AO only darkens, unless it shows the occlusion alone).
  vtkPostFXSSAOPass* ao = this->SSAO;
  vtkPostFXBloomPass* bloom = this->BloomPass;
  vtkPostFXBloomSettings bloomSettings;
  bloom->GetStageSettings(bloomSettings);
  const bool bloomOn = plan.Bloom &&
    !bloom->Stage->IsDarkByBound(
      frame, plan.OcclusionOnly ? nullptr : this->ScenePass, bloomSettings);
  const bool aoOn = plan.AO && ao->NeedsCapture(frame);
  if (plan.AO && !aoOn)
  {
    ao->RenderedWithoutCapture(frame);
  }
  if ((!aoOn && !bloomOn) || this->CaptureUnsupported)
  {
    drawPlainScene();
    return;
  }

  // One capture, with what the effects that run read.
  this->GBuffer->SetInputs(vtkPostFXGBufferPass::Color | (aoOn ? plan.AOInputs : 0));
  if (aoOn)
  {
    ao->ConfigureVolumeCapture(this->GBuffer);
  }
  else
  {
    this->GBuffer->SetVolumeOpacityThreshold(0.5);
  }
  this->GBuffer->SetDelegatePass(this->ScenePass);
  vtkPostFXAOSettings aoSettings;
  ao->GetStageSettings(this->GBuffer, aoSettings);
  const bool keepSecondLayer = aoOn && aoSettings.SecondLayer && aoSettings.ReuseUnchanged &&
    ao->Stage->IsUnchangedFrame(frame, aoSettings);
  {
    vtkPostFXStageTimer::Scope stage(aoOn ? "ao.capture" : "bloom.capture");
    this->GBuffer->Capture(s, keepSecondLayer);
  }
  if (!this->GBuffer->IsValid())
  {
    vtkPostFXEffectPass::ReportMissingFloatTargets(this);
    this->CaptureUnsupported = true;
    drawPlainScene();
    return;
  }
  this->NumberOfRenderedProps = this->GBuffer->GetNumberOfRenderedProps();
  frame.Scene = this->GBuffer;

  vtkPostFXOcclusion occlusion;
  vtkPostFXCompositeStage::Inputs composite;
  composite.Color = this->GBuffer->GetColorTexture();
  composite.Depth = this->GBuffer->GetDepthTexture();
  if (aoOn)
  {
    occlusion = ao->ComputeOcclusion(frame);
    composite.Occlusion = occlusion.Texture;
    composite.OcclusionStride = occlusion.Stride;
    composite.OcclusionRadius = occlusion.Radius;
    composite.OcclusionOnly = plan.OcclusionOnly;
  }
  if (bloomOn && !aoOn && !plan.MipChain)
  {
    bloom->Stage->DrawSeed(frame, composite.Color, composite.Depth, bloomSettings, bloom);
    return;
  }
  const bool fused = aoOn && plan.Fuse;
  if (bloomOn && aoOn && !fused)
  {
    this->RenderBloomOverAOImage(frame, composite, bloomSettings);
    return;
  }
  if (bloomOn)
  {
    // Fused, the chain reads the AO-darkened color and may skip its extraction
    // after a frame with nothing bright; alone, it extracts every frame.
    const vtkPostFXBloomStage::Bloom added = bloom->Stage->Run(frame, composite.Color,
      composite.Occlusion,
      fused ? vtkPostFXBloomStage::Extraction::AfterAnyBright
            : vtkPostFXBloomStage::Extraction::Always,
      occlusion.Reused, bloomSettings, bloom);
    if (fused)
    {
      bloom->Stage->CountFusedFrame();
    }
    composite.Bloom = added.Texture;
    composite.BloomStrength = added.Strength;
  }
  this->CompositeStage->Draw(frame, composite, this);
  vtkOpenGLCheckErrorMacro("failed after rendering PostFX");
}

//------------------------------------------------------------------------------
void vtkPostFXPass::RenderBloomOverAOImage(const vtkPostFXFrame& frame,
  const vtkPostFXCompositeInputs& aoComposite, const vtkPostFXBloomSettings& bloomSettings)
{
  vtkPostFXBloomPass* bloom = this->BloomPass;
  const bool mipChain = this->FramePlan.MipChain;
  if (mipChain && bloom->Stage->LastTestFoundNothingBright())
  {
    // Nothing was bright: the AO straight to the output, and a test of this
    // frame's scene color for the next.
    this->CompositeStage->Draw(frame, aoComposite, this);
    bloom->Stage->TestBrightness(frame, aoComposite.Color, bloomSettings, bloom);
    return;
  }
  // The AO's composite into an image, which the bloom then reads.
  static_cast<vtkPostFXFunctionPass*>(this->AOImagePass)->Draw =
    [this, &frame, &aoComposite](const vtkRenderState* imageState) {
      vtkPostFXFrame inner = frame;
      inner.State = imageState;
      this->CompositeStage->Draw(inner, aoComposite, this);
    };
  {
    vtkPostFXStageTimer::Scope stage("bloom.capture");
    this->AOImage->Render(frame.State);
  }
  static_cast<vtkPostFXFunctionPass*>(this->AOImagePass)->Draw = nullptr;
  if (!this->AOImage->IsValid())
  {
    this->CompositeStage->Draw(frame, aoComposite, this);
    return;
  }
  vtkPostFXFrame image = frame;
  image.Scene = this->AOImage;
  vtkTextureObject* color = this->AOImage->GetColorTexture();
  vtkTextureObject* depth = this->AOImage->GetDepthTexture();
  if (!mipChain)
  {
    bloom->Stage->DrawSeed(image, color, depth, bloomSettings, bloom);
    return;
  }
  const vtkPostFXBloomStage::Bloom added = bloom->Stage->Run(image, color, nullptr,
    vtkPostFXBloomStage::Extraction::Always, false, bloomSettings, bloom);
  this->CompositeStage->Draw(image,
    vtkPostFXCompositeStage::Inputs::WithBloom(color, depth, added.Texture, added.Strength), this);
}

//------------------------------------------------------------------------------
void vtkPostFXPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->CaptureUnsupported = false; // the next context may provide float targets
  this->ScenePass->ReleaseGraphicsResources(w);
  this->SSAO->ReleaseGraphicsResources(w);
  this->BloomPass->ReleaseGraphicsResources(w);
  this->FXAAPass->ReleaseGraphicsResources(w);
  this->GBuffer->ReleaseGraphicsResources(w);
  this->AOImage->ReleaseGraphicsResources(w);
  this->CompositeStage->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPostFXPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AmbientOcclusion: " << (this->AmbientOcclusion ? "On" : "Off") << "\n";
  os << indent << "Bloom: " << (this->Bloom ? "On" : "Off") << "\n";
  os << indent << "AntiAliasing: " << (this->AntiAliasing ? "On" : "Off") << "\n";
  os << indent << "ScenePass: " << this->ScenePass->GetClassName() << "\n";
  os << indent << "SSAOPass:\n";
  this->SSAO->PrintSelf(os, indent.GetNextIndent());
  os << indent << "BloomPass:\n";
  this->BloomPass->PrintSelf(os, indent.GetNextIndent());
  os << indent << "GBuffer:\n";
  this->GBuffer->PrintSelf(os, indent.GetNextIndent());
}
