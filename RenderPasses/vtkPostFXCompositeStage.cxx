#include "vtkPostFXCompositeStage.h"

#include "vtkPostFXBoundTexture.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXStageTimer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <string>

#include "vtkPostFXCompositeFS.h"

//------------------------------------------------------------------------------
vtkPostFXCompositeStage::vtkPostFXCompositeStage()
  : Quad(new vtkPostFXQuad)
  , WithBloomQuad(new vtkPostFXQuad)
{
}

//------------------------------------------------------------------------------
vtkPostFXCompositeStage::~vtkPostFXCompositeStage() = default;

//------------------------------------------------------------------------------
int vtkPostFXCompositeStage::GetNumberOfShaderBuilds() const
{
  return this->Quad->GetNumberOfBuilds() + this->WithBloomQuad->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
void vtkPostFXCompositeStage::Draw(
  const vtkPostFXFrame& frame, const Inputs& in, vtkObject* owner)
{
  vtkPostFXStageTimer::Scope stage(in.Occlusion ? "ao.composite" : "bloom.composite");
  const bool halfResolution = in.Occlusion && in.OcclusionStride > 1;
  std::string source = vtkPostFXCompositeFS;
  vtkShaderProgram::Substitute(source, "POSTFX_APPLY_OCCLUSION", in.Occlusion ? "1" : "0");
  vtkShaderProgram::Substitute(source, "POSTFX_HALF_RESOLUTION", halfResolution ? "1" : "0");
  vtkShaderProgram::Substitute(
    source, "POSTFX_OCCLUSION_ONLY", in.Occlusion && in.OcclusionOnly ? "1" : "0");
  vtkShaderProgram::Substitute(source, "POSTFX_ADD_BLOOM", in.Bloom ? "1" : "0");
  vtkPostFXQuad* quad = in.Bloom ? this->WithBloomQuad.get() : this->Quad.get();
  vtkShaderProgram* program = quad->Use(frame.Window, source.c_str(), owner);
  if (!program)
  {
    return;
  }
  vtkPostFXBoundTexture color(program, "sceneColor", in.Color);
  vtkPostFXBoundTexture depth(program, "sceneDepth", in.Depth);
  vtkTextureObject* viewDepth = in.Occlusion ? frame.Scene->GetViewDepthTexture() : nullptr;
  if (viewDepth)
  {
    viewDepth->Activate();
  }
  vtkPostFXBoundTexture occlusion(
    program, halfResolution ? "lowOcclusion" : "occlusionMap", in.Occlusion);
  vtkPostFXBoundTexture bloom(program, "bloomMap", in.Bloom);
  if (in.Bloom)
  {
    program->SetUniformf("bloomStrength", static_cast<float>(in.BloomStrength));
  }
  if (viewDepth)
  {
    int size[2];
    frame.Scene->GetSize(size);
    vtkPostFXQuad::SetGBufferUniforms(program, frame.Projection, viewDepth, size);
    program->SetUniformi("occlusionStride", in.OcclusionStride);
  }
  if (halfResolution)
  {
    program->SetUniformf("upsampleRadius", static_cast<float>(in.OcclusionRadius));
  }
  quad->DrawOutput(frame.State);
  if (viewDepth)
  {
    viewDepth->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXCompositeStage::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Quad->ReleaseGraphicsResources(w);
  this->WithBloomQuad->ReleaseGraphicsResources(w);
}
