#include "vtkPostFXEffectPass.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"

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
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("PostFX passes need an OpenGL render window.");
    return;
  }

  int region[4];
  vtkPostFXGBufferPass::GetTargetRegion(s, region);
  if (region[2] < 1 || region[3] < 1)
  {
    return; // zero-size viewport: nothing visible to process
  }

  // Before any path renders the delegate: an inner effect captures for us.
  this->SceneGBuffer = this->PrepareSceneInputs();
  this->OuterRequest = SceneRequest(); // answered by this frame

  if (this->CaptureUnsupported || !this->NeedsCapture(s))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    if (!this->CaptureUnsupported)
    {
      this->RenderedWithoutCapture(s);
    }
    return;
  }

  this->GBuffer->SetDelegatePass(this->DelegatePass);
  {
    // The capture's own work: clearing and binding the targets (the delegate's
    // stages, an inner effect's or a timed scene's, are charged to themselves).
    vtkPostFXStageTimer::Scope stage(this->GetCaptureStageName());
    this->GBuffer->Render(s);
  }
  if (!this->GBuffer->IsValid())
  {
    // The G-buffer reported why (the driver cannot render to float targets):
    // show the plain scene, and do not try again in this context, so that
    // the failure is reported once and later frames cost nothing extra.
    vtkWarningMacro("The effect is off: its G-buffer needs float render targets (RGBA16F), "
                    "which this OpenGL driver does not provide. The plain scene is drawn instead. "
                    "Use a driver with OpenGL 3.0 float render targets, or remove the pass.");
    this->CaptureUnsupported = true;
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->NumberOfRenderedProps = this->GBuffer->GetNumberOfRenderedProps();

  this->RenderEffect(s, renWin);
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
vtkPostFXGBufferPass* vtkPostFXEffectPass::GetSceneGBuffer()
{
  return this->SceneGBuffer ? this->SceneGBuffer.Get() : this->GBuffer;
}

//------------------------------------------------------------------------------
vtkPostFXGBufferPass* vtkPostFXEffectPass::RequestSceneInputs(
  int inputs, double volumeOpacityThreshold)
{
  this->OuterRequest.Inputs = inputs & vtkPostFXGBufferPass::Geometry;
  this->OuterRequest.VolumeOpacityThreshold = volumeOpacityThreshold;
  return this->PrepareSceneInputs();
}

//------------------------------------------------------------------------------
vtkPostFXGBufferPass* vtkPostFXEffectPass::PrepareSceneInputs()
{
  const int own = this->GetInputs() & vtkPostFXGBufferPass::Geometry;
  const int geometry = own | this->OuterRequest.Inputs;
  const double threshold =
    own ? this->GetCaptureVolumeOpacityThreshold() : this->OuterRequest.VolumeOpacityThreshold;
  // Over another effect, the geometry is captured where the meshes are drawn:
  // by the innermost G-buffer. Ours keeps the color of what the inner draws.
  vtkPostFXEffectPass* inner = vtkPostFXEffectPass::SafeDownCast(this->DelegatePass);
  this->GBuffer->SetInputs(inner ? vtkPostFXGBufferPass::Color : geometry);
  this->GBuffer->SetVolumeOpacityThreshold(threshold);
  return inner ? inner->RequestSceneInputs(geometry, threshold) : this->GBuffer;
}

//------------------------------------------------------------------------------
void vtkPostFXEffectPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->CaptureUnsupported = false; // the next context may provide float targets
  this->Superclass::ReleaseGraphicsResources(w);
  this->GBuffer->ReleaseGraphicsResources(w);
  this->ReleaseEffectResources(w);
}
