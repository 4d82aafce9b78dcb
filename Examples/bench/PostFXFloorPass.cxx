#include "PostFXFloorPass.h"

#include "vtkObjectFactory.h"
#include "vtkPostFXFrame.h"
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

void PostFXFloorPass::RenderEffect(const vtkPostFXFrame& frame)
{
  vtkShaderProgram* program = this->Quad->Use(frame.Window, PostFXBenchFloorFS, this);
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  // With the geometry targets, what the AO methods read (normal, view depth);
  // without, the window depth stands in for both (the shader reads them anyway).
  vtkTextureObject* depth = this->ReadNormals ? this->GBuffer->GetViewDepthTexture()
                                              : this->GBuffer->GetDepthTexture();
  vtkTextureObject* normal =
    this->ReadNormals ? this->GBuffer->GetNormalTexture() : depth;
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
  this->Quad->DrawOutput(frame.State);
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
