#include "vtkPostFXAOTemporalStage.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPostFXAOStage.h"
#include "vtkPostFXBoundTexture.h"
#include "vtkPostFXConstants.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXQuad.h"
#include "vtkPostFXStageTimer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>

#include "vtkPostFXAOTemporalFS.h"

namespace K = vtkPostFXConstants;

//------------------------------------------------------------------------------
vtkPostFXAOTemporalStage::vtkPostFXAOTemporalStage()
  : Quad(new vtkPostFXQuad)
{
}

//------------------------------------------------------------------------------
vtkPostFXAOTemporalStage::~vtkPostFXAOTemporalStage() = default;

//------------------------------------------------------------------------------
int vtkPostFXAOTemporalStage::GetNumberOfShaderBuilds() const
{
  return this->Quad->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
bool vtkPostFXAOTemporalStage::HistoryFits(
  const vtkPostFXFrame& frame, int width, int height) const
{
  return this->HasHistory && static_cast<int>(this->History[0]->GetWidth()) == width &&
    static_cast<int>(this->History[0]->GetHeight()) == height &&
    std::equal(this->Region, this->Region + 4, frame.Region) &&
    this->Projection.Parallel == frame.Projection.Parallel;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXAOTemporalStage::Run(
  const vtkPostFXFrame& frame, const Input& input, vtkObject* owner)
{
  vtkPostFXStageTimer::Scope stage("ao.temporal");
  const int width = static_cast<int>(input.Occlusion->GetWidth());
  const int height = static_cast<int>(input.Occlusion->GetHeight());
  for (vtkTextureObject*& history : this->History)
  {
    if (!history)
    {
      history = vtkPostFXQuad::NewFloat32Target(frame.Window, width, height, 2);
    }
  }
  const bool blend = !input.Reset && this->HistoryFits(frame, width, height);
  this->History[1]->Resize(width, height);

  vtkShaderProgram* program = this->Quad->Use(frame.Window, vtkPostFXAOTemporalFS, owner);
  if (!program)
  {
    this->HasHistory = false;
    return nullptr;
  }
  vtkTextureObject* depth = frame.Scene->GetViewDepthTexture();
  depth->Activate();
  vtkPostFXAOStage::SetGBufferReadUniforms(program, frame, depth, input.Stride);
  vtkPostFXBoundTexture current(program, "currentOcclusion", input.Occlusion);
  vtkPostFXBoundTexture neighbourhood(program, "neighbourhood", input.Neighbourhood);
  vtkPostFXBoundTexture history(program, "historyOcclusion", this->History[0]);

  // This frame's view space to the history's: its view after this one's inverse.
  vtkNew<vtkMatrix4x4> viewToWorld;
  viewToWorld->DeepCopy(frame.WorldToView);
  viewToWorld->Invert();
  vtkNew<vtkMatrix4x4> previousWorldToView;
  previousWorldToView->DeepCopy(this->WorldToView);
  vtkNew<vtkMatrix4x4> currentToPrevious;
  vtkMatrix4x4::Multiply4x4(previousWorldToView, viewToWorld, currentToPrevious);
  float rows[12]; // the affine rows as three vec4: no row- or column-major order to get wrong
  for (int i = 0; i < 12; ++i)
  {
    rows[i] = static_cast<float>(currentToPrevious->GetElement(i / 4, i % 4));
  }
  program->SetUniform4fv("currentToPreviousView", 3, rows);
  vtkPostFXQuad::SetProjectionUniforms(
    program, this->Projection, "previousScaleDepth", "previousCenter", "previousParallel");
  const float tolerance[2] = { static_cast<float>(K::TemporalDepthToleranceRadii * input.Radius),
    static_cast<float>(K::TemporalDepthToleranceRelative) };
  program->SetUniform2f("depthTolerance", tolerance);

  // While the view is still, the n-th still frame weighs 1 / (n + frames the
  // history is worth): the exponential history turns into a running average.
  const double historyFrames = 1.0 / (1.0 - input.Feedback);
  const double weight = !blend   ? 0.0
    : input.StillFrames > 0 ? 1.0 - 1.0 / (historyFrames + input.StillFrames)
                            : input.Feedback;
  program->SetUniformf("historyWeight", static_cast<float>(weight));
  program->SetUniformi("clampHistory", input.StillFrames > 0 ? 0 : 1);
  this->Quad->DrawInto(input.FrameBuffer, this->History[1]);
  depth->Deactivate();

  std::swap(this->History[0], this->History[1]);
  this->HasHistory = true;
  this->HistoryLength = blend ? this->HistoryLength + 1 : 1;
  std::copy(frame.Region, frame.Region + 4, this->Region);
  std::copy(frame.WorldToView, frame.WorldToView + 16, this->WorldToView);
  this->Projection = frame.Projection;
  return this->History[0];
}

//------------------------------------------------------------------------------
void vtkPostFXAOTemporalStage::ReleaseGraphicsResources(vtkWindow* w)
{
  this->HasHistory = false;
  this->Quad->ReleaseGraphicsResources(w);
  for (vtkTextureObject*& history : this->History)
  {
    vtkPostFXQuad::ReleaseAndDelete(history, w);
  }
}
