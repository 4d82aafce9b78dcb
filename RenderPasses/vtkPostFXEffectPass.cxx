#include "vtkPostFXEffectPass.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPostFXFrame.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::ReportMissingFloatTargets(vtkObject* pass)
{
  // The G-buffer reported why (the driver cannot render to float targets):
  // the caller shows the plain scene and does not try again in this context,
  // so that the failure is reported once and later frames cost nothing extra.
  vtkWarningWithObjectMacro(pass,
    "The effect is off: its G-buffer needs float render targets (RGBA16F), which this OpenGL "
    "driver does not provide. The plain scene is drawn instead. Use a driver with OpenGL 3.0 "
    "float render targets, or remove the pass.");
}

//------------------------------------------------------------------------------
vtkPostFXEffectPass::vtkPostFXEffectPass()
  : GBuffer(vtkPostFXGBufferPass::New())
{}

//------------------------------------------------------------------------------
vtkPostFXEffectPass::~vtkPostFXEffectPass()
{
  this->GBuffer->Delete();
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Inputs: " << vtkPostFXGBufferPass::GetInputsAsString(this->GetInputs()) << "\n";
  os << indent << "CaptureUnsupported: " << (this->CaptureUnsupported ? "yes" : "no") << "\n";
  os << indent << "GBuffer:\n";
  this->GBuffer->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    if (!this->WarnedNoDelegate)
    {
      vtkWarningMacro("No delegate pass set: nothing is rendered. Call SetDelegatePass() "
                      "(e.g. with a vtkRenderStepsPass).");
      this->WarnedNoDelegate = true;
    }
    return;
  }
  if (!vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow()))
  {
    vtkErrorMacro("PostFX passes need an OpenGL render window.");
    return;
  }

  vtkPostFXFrame frame = vtkPostFXFrame::Begin(s);
  if (frame.IsEmpty())
  {
    return; // zero-size viewport: nothing visible to process
  }

  this->GBuffer->SetInputs(this->GetInputs());
  this->ConfigureVolumeCapture(this->GBuffer);
  // An image pass draws no mesh: the geometry comes from the depth it writes.
  const bool overImage = (this->GetInputs() & vtkPostFXGBufferPass::Geometry) &&
    vtkImageProcessingPass::SafeDownCast(this->DelegatePass);
  if (overImage != this->RebuildsOverImage)
  {
    this->GBuffer->SetReconstructGeometryFromDepth(overImage);
    this->RebuildsOverImage = overImage;
  }

  if (this->CaptureUnsupported || !this->NeedsCapture(frame))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    if (!this->CaptureUnsupported)
    {
      this->RenderedWithoutCapture(frame);
    }
    return;
  }

  this->GBuffer->SetDelegatePass(this->DelegatePass);
  {
    // The capture's own work: clearing and binding the targets (the delegate's
    // stages, an inner effect's or a timed scene's, are charged to themselves).
    vtkPostFXStageTimer::Scope stage(this->GetCaptureStageName());
    this->GBuffer->Capture(s, this->KeepsSecondLayer(frame));
  }
  if (!this->GBuffer->IsValid())
  {
    ReportMissingFloatTargets(this);
    this->CaptureUnsupported = true;
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->NumberOfRenderedProps = this->GBuffer->GetNumberOfRenderedProps();
  frame.Scene = this->GBuffer;
  this->RenderEffect(frame);
  vtkOpenGLCheckErrorMacro("failed after rendering a PostFX effect");
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::IgnoreNotANumber(const char* setter, double kept)
{
  if (!this->WarnedNotANumber)
  {
    vtkWarningMacro(<< setter << "(NaN) ignored: the value stays " << kept
                    << ". (Warned once per pass; later NaN arguments are ignored silently.)");
    this->WarnedNotANumber = true;
  }
}

//------------------------------------------------------------------------------
int vtkPostFXEffectPass::GetInputs() const
{
  return vtkPostFXGBufferPass::Color;
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->CaptureUnsupported = false; // the next context may provide float targets
  this->Superclass::ReleaseGraphicsResources(w);
  this->GBuffer->ReleaseGraphicsResources(w);
  this->ReleaseEffectResources(w);
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::ConfigureVolumeCapture(vtkPostFXGBufferPass* capture) const
{
  capture->SetVolumeOpacityThreshold(0.5);
}
