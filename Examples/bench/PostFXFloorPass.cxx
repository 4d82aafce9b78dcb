#include "PostFXFloorPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXQuad.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "PostFXBenchFloorFS.h"

vtkStandardNewMacro(PostFXFloorPass);

PostFXFloorPass::PostFXFloorPass()
  : Quad(new vtkPostFXQuad)
{}

PostFXFloorPass::~PostFXFloorPass() = default;

void PostFXFloorPass::RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  vtkShaderProgram* program = this->Quad->Use(renWin, PostFXBenchFloorFS, this);
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  // With the geometry targets, what the AO methods read (normal, view depth);
  // without, the window depth stands in for both (the shader reads them anyway).
  vtkTextureObject* depth = this->ReadNormals ? this->GetSceneGBuffer()->GetViewDepthTexture()
                                              : this->GBuffer->GetDepthTexture();
  vtkTextureObject* normal =
    this->ReadNormals ? this->GetSceneGBuffer()->GetNormalTexture() : depth;
  if (!program || !normal || !depth)
  {
    return;
  }
  color->Activate();
  depth->Activate();
  if (normal != depth)
  {
    normal->Activate();
  }
  program->SetUniformi("sceneColor", color->GetTextureUnit());
  program->SetUniformi("gbufferDepth", depth->GetTextureUnit());
  program->SetUniformi("gbufferNormal", normal->GetTextureUnit());
  this->Quad->DrawOutput(s);
  if (normal != depth)
  {
    normal->Deactivate();
  }
  depth->Deactivate();
  color->Deactivate();
}

void PostFXFloorPass::ReleaseEffectResources(vtkWindow* w)
{
  this->Quad->ReleaseGraphicsResources(w);
}
