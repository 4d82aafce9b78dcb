#include "vtkPostFXEightBitColorPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXQuad.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkPostFXEightBitColorFS.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPostFXEightBitColorPass);
vtkCxxSetObjectMacro(vtkPostFXEightBitColorPass, DelegatePass, vtkRenderPass);

//------------------------------------------------------------------------------
vtkPostFXEightBitColorPass::vtkPostFXEightBitColorPass()
  : Quad(new vtkPostFXQuad)
{}

//------------------------------------------------------------------------------
vtkPostFXEightBitColorPass::~vtkPostFXEightBitColorPass()
{
  this->SetDelegatePass(nullptr);
  if (this->FrameBuffer || this->Color || this->Depth)
  {
    vtkErrorMacro("destroyed before ReleaseGraphicsResources() was called.");
  }
}

//------------------------------------------------------------------------------
void vtkPostFXEightBitColorPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "DelegatePass: " << (this->DelegatePass ? this->DelegatePass->GetClassName() : "(none)")
     << "\n";
  os << indent << "BackgroundMode: " << this->BackgroundMode << "\n";
  os << indent << "Background: " << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << "\n";
}

//------------------------------------------------------------------------------
void vtkPostFXEightBitColorPass::QuantizeBackground(const double color[3], float quantized[3])
{
  for (int i = 0; i < 3; ++i)
  {
    // NaN (never a valid color) reads as 0. The clear color reaches GL as a
    // float (glClearColor), rounded to the nearest level there.
    const double c = std::isnan(color[i]) ? 0.0 : std::min(std::max(color[i], 0.0), 1.0);
    const double level = std::round(static_cast<double>(static_cast<float>(c)) * 255.0);
    quantized[i] = static_cast<float>(level / 255.0);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXEightBitColorPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("No delegate pass set: nothing to render.");
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  int region[4];
  vtkPostFXGBufferPass::GetTargetRegion(s, region);
  if (!renWin || region[2] < 1 || region[3] < 1)
  {
    return;
  }

  if (!this->FrameBuffer)
  {
    this->FrameBuffer = vtkOpenGLFramebufferObject::New();
    this->FrameBuffer->SetContext(renWin);
    this->Color = vtkTextureObject::New();
    this->Color->SetContext(renWin);
    this->Color->Allocate2D(region[2], region[3], 4, VTK_UNSIGNED_CHAR);
    this->Depth = vtkTextureObject::New();
    this->Depth->SetContext(renWin);
    // The format VTK's volume mapper blits the bound depth into.
    this->Depth->AllocateDepth(
      region[2], region[3], vtkPostFXGBufferPass::GetDelegateDepthFormat(renWin, false));
  }
  this->Color->Resize(region[2], region[3]);
  this->Depth->Resize(region[2], region[3]);

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->FrameBuffer->Bind();
  this->FrameBuffer->AddColorAttachment(0, this->Color);
  this->FrameBuffer->AddDepthAttachment(this->Depth);
  this->FrameBuffer->ActivateDrawBuffers(1);
  this->FrameBuffer->Resize(region[2], region[3]);
  vtkRenderState fboState(ren);
  fboState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  fboState.SetFrameBuffer(this->FrameBuffer);
  this->DelegatePass->Render(&fboState);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  ostate->PopFramebufferBindings();

  vtkShaderProgram* program = this->Quad->Use(renWin, vtkPostFXEightBitColorFS, this);
  if (!program)
  {
    return;
  }
  this->Color->Activate();
  this->Depth->Activate();
  program->SetUniformi("sceneColor", this->Color->GetTextureUnit());
  program->SetUniformi("sceneDepth", this->Depth->GetTextureUnit());
  program->SetUniformi("backgroundMode", this->BackgroundMode);
  float background[3];
  vtkPostFXEightBitColorPass::QuantizeBackground(this->Background, background);
  program->SetUniform3f("background", background);
  this->Quad->DrawOutput(s);
  this->Depth->Deactivate();
  this->Color->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPostFXEightBitColorPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  this->Quad->ReleaseGraphicsResources(w);
  vtkPostFXQuad::ReleaseAndDelete(this->FrameBuffer, w);
  vtkPostFXQuad::ReleaseAndDelete(this->Color, w);
  vtkPostFXQuad::ReleaseAndDelete(this->Depth, w);
}
