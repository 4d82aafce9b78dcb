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
{
}

PostFXFloorPass::~PostFXFloorPass() = default;

void PostFXFloorPass::RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin)
{
  vtkShaderProgram* program = this->Quad->Use(renWin, PostFXBenchFloorFS, this);
  vtkTextureObject* color = this->GBuffer->GetColorTexture();
  vtkTextureObject* depth = this->GBuffer->GetDepthTexture();
  // Without normals, the depth texture stands in (the shader reads it anyway).
  vtkTextureObject* normal = this->ReadNormals ? this->GetSceneGBuffer()->GetNormalTexture() : depth;
  if (!program || !normal)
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
