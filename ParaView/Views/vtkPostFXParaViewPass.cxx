#include "vtkPostFXParaViewPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXEightBitColorPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"

vtkStandardNewMacro(vtkPostFXParaViewPass);

//------------------------------------------------------------------------------
vtkPostFXParaViewPass::vtkPostFXParaViewPass()
{
  this->PostFX = vtkPostFXPass::New();
  this->Scene = vtkPostFXEightBitColorPass::New();
  this->PostFX->SetScenePass(this->Scene);
  this->PostFX->GetGBuffer()->ReconstructGeometryFromDepthOn();
}

//------------------------------------------------------------------------------
vtkPostFXParaViewPass::~vtkPostFXParaViewPass()
{
  this->PostFX->Delete();
  this->Scene->Delete();
}

//------------------------------------------------------------------------------
void vtkPostFXParaViewPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MatchCompositedPrecision: " << (this->MatchCompositedPrecision ? "on" : "off")
     << "\n";
  os << indent << "PostFX:\n";
  this->PostFX->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkPostFXParaViewPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("No delegate pass set: nothing to render.");
    return;
  }
  // The scene pass is ParaView's (camera pass -> IceT -> default pass), at
  // the precision IceT composites on any number of ranks.
  this->Scene->SetDelegatePass(this->DelegatePass);
  vtkRenderPass* scene =
    this->MatchCompositedPrecision ? static_cast<vtkRenderPass*>(this->Scene) : this->DelegatePass;
  if (this->PostFX->GetScenePass() != scene)
  {
    this->PostFX->SetScenePass(scene);
  }
  this->PostFX->Render(s);
  this->NumberOfRenderedProps = this->PostFX->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkPostFXParaViewPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->PostFX->ReleaseGraphicsResources(w);
}
