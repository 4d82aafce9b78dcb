#include "vtkPostFXPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

vtkStandardNewMacro(vtkPostFXPass);

//------------------------------------------------------------------------------
vtkPostFXPass::vtkPostFXPass()
  : ScenePass(vtkRenderStepsPass::New())
  , SSAO(vtkPostFXSSAOPass::New())
  , BloomPass(vtkPostFXBloomPass::New())
  , FXAAPass(vtkOpenGLFXAAPass::New())
{}

//------------------------------------------------------------------------------
vtkPostFXPass::~vtkPostFXPass()
{
  // Break the delegate links before the passes go.
  this->SSAO->SetDelegatePass(nullptr);
  this->BloomPass->SetDelegatePass(nullptr);
  this->FXAAPass->SetDelegatePass(nullptr);
  this->FXAAPass->Delete();
  this->SSAO->Delete();
  this->BloomPass->Delete();
  this->ScenePass->Delete();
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
void vtkPostFXPass::Render(const vtkRenderState* s)
{
  // The chain, built in one place from the switches: scene -> [AO] -> [bloom] -> [FXAA].
  vtkRenderPass* top = this->ScenePass;
  if (this->AmbientOcclusion)
  {
    this->SSAO->SetDelegatePass(top);
    top = this->SSAO;
  }
  if (this->Bloom)
  {
    this->BloomPass->SetDelegatePass(top);
    top = this->BloomPass;
  }
  if (this->AntiAliasing)
  {
    this->FXAAPass->SetDelegatePass(top);
    top = this->FXAAPass;
  }
  top->Render(s);
  this->NumberOfRenderedProps = top->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkPostFXPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->ScenePass->ReleaseGraphicsResources(w);
  this->SSAO->ReleaseGraphicsResources(w);
  this->BloomPass->ReleaseGraphicsResources(w);
  this->FXAAPass->ReleaseGraphicsResources(w);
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
}
