#include "vtkPostFXBloomPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXQuad.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkPostFXSeedBloomFS.h"

vtkStandardNewMacro(vtkPostFXBloomPass);

//------------------------------------------------------------------------------
vtkPostFXBloomPass::vtkPostFXBloomPass()
  : SeedQuad(new vtkPostFXQuad)
{
}

//------------------------------------------------------------------------------
vtkPostFXBloomPass::~vtkPostFXBloomPass() = default;

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: Seed\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "SeedTapSpacing: " << this->SeedTapSpacing << "\n";
}

//------------------------------------------------------------------------------
void vtkPostFXBloomPass::RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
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
void vtkPostFXBloomPass::ReleaseEffectResources(vtkWindow* w)
{
  this->SeedQuad->ReleaseGraphicsResources(w);
}
