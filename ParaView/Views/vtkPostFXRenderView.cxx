#include "vtkPostFXRenderView.h"

#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderViewSettings.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXEightBitColorPass.h"
#include "vtkPostFXParaViewPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXSettingRule.h"
#include "vtkProcessModule.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>

vtkStandardNewMacro(vtkPostFXRenderView);

namespace
{

// The value a setter stores, by the passes' rule (vtkPostFXSettingRule.h),
// with a warning for NaN and for a clamped value: GUI users see what happened.
template <class T>
T Checked(vtkObject* self, const char* property, T value, T lo, T hi, T current)
{
  const T stored = vtkPostFXSettingRule::Apply(value, lo, hi, current);
  if (vtkPostFXSettingRule::Ignores(value))
  {
    vtkWarningWithObjectMacro(self, << property << ": NaN ignored, keeps " << current << ".");
  }
  else if (stored != value)
  {
    vtkWarningWithObjectMacro(self, << property << " = " << value << " is outside [" << lo << ", "
                                    << hi << "]: clamped to " << stored << ".");
  }
  return stored;
}
}

// Each setter clamps (warning) and marks the view modified when the value changes.
#define vtkPostFXViewSetter(name, type, lo, hi)                                                    \
  void vtkPostFXRenderView::Set##name(type value)                                                  \
  {                                                                                                \
    const type checked = Checked<type>(this, #name, value, lo, hi, this->name);                    \
    if (checked != this->name)                                                                     \
    {                                                                                              \
      this->name = checked;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }

vtkPostFXViewSetter(PostFXAmbientOcclusion, int, 0, 1);
vtkPostFXViewSetter(PostFXAORadius, double, 0.0, 1e30);

// Forwarded to the pass that holds the setting (as vtkPVRenderView forwards
// tone mapping): checked as above, then set there; read back from there.
#define vtkPostFXViewForward(name, type, lo, hi, holder, setting)                                 \
  void vtkPostFXRenderView::Set##name(type value)                                                  \
  {                                                                                                \
    const type current = this->Get##name();                                                        \
    const type checked = Checked<type>(this, #name, value, lo, hi, current);                       \
    if (checked != current)                                                                        \
    {                                                                                              \
      this->PostFXPass->GetPostFX()->holder->Set##setting(checked);                               \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  type vtkPostFXRenderView::Get##name()                                                            \
  {                                                                                                \
    return static_cast<type>(this->PostFXPass->GetPostFX()->holder->Get##setting());             \
  }

vtkPostFXViewForward(PostFXAOMethod, int, vtkPostFXSSAOPass::Crytek, vtkPostFXSSAOPass::Horizon,
  GetSSAOPass(), Method);
vtkPostFXViewForward(PostFXAOQuality, int, vtkPostFXSSAOPass::Low, vtkPostFXSSAOPass::Ultra,
  GetSSAOPass(), Quality);
vtkPostFXViewForward(PostFXAOIntensity, double, 0.0, 100.0, GetSSAOPass(), Intensity);
vtkPostFXViewForward(PostFXAOTemporal, int, 0, 1, GetSSAOPass(), Temporal);
vtkPostFXViewForward(PostFXBloomThreshold, double, 0.0, 1e6, GetBloomPass(), Threshold);
vtkPostFXViewForward(PostFXBloomStrength, double, 0.0, 100.0, GetBloomPass(), Strength);

//------------------------------------------------------------------------------
void vtkPostFXRenderView::SetPostFXBloom(int enabled)
{
  const int current = this->GetPostFXBloom();
  const int checked = Checked<int>(this, "PostFXBloom", enabled, 0, 1, current);
  if (checked != current)
  {
    this->PostFXPass->GetPostFX()->SetBloom(checked != 0);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPostFXRenderView::GetPostFXBloom()
{
  return this->PostFXPass->GetPostFX()->GetBloom() ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkPostFXRenderView::vtkPostFXRenderView()
{
  this->PostFXPass = vtkPostFXParaViewPass::New();
  // The passes' own defaults are the view's, except AO's method and bloom.
  vtkPostFXPass* fx = this->PostFXPass->GetPostFX();
  fx->GetSSAOPass()->SetMethodToHorizon();
  fx->BloomOff();
  if (this->SynchronizedRenderers)
  {
    // The image-processing slot runs once, on the composited image; the
    // composited depth is pasted back for it.
    this->SynchronizedRenderers->SetImageProcessingPass(this->PostFXPass);
    this->SynchronizedRenderers->SetUseDepthBuffer(true);
  }
}

//------------------------------------------------------------------------------
vtkPostFXRenderView::~vtkPostFXRenderView()
{
  if (this->SynchronizedRenderers)
  {
    this->SynchronizedRenderers->SetImageProcessingPass(nullptr);
  }
  if (!vtkProcessModule::GetProcessModule())
  {
    // The process is exiting with this view still open: ParaView may have
    // torn the window system down already, and releasing (or deleting) GL
    // objects then makes a dead window current (measured: a crash in X).
    // They end with the process: the pass is deliberately not destroyed.
    return;
  }
  this->ReleasePostFX();
  this->PostFXPass->Delete();
}

//------------------------------------------------------------------------------
void vtkPostFXRenderView::ReleasePostFX()
{
  if (vtkRenderWindow* window = this->GetRenderWindow())
  {
    this->PostFXPass->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXRenderView::UpdatePostFX()
{
  vtkPostFXPass* fx = this->PostFXPass->GetPostFX();
  bool ao = this->PostFXAmbientOcclusion != 0;
  const bool ordered = this->GetUseOrderedCompositing();
  if (this->SynchronizedRenderers)
  {
    // IceT has no depth to paste in ordered compositing (it reports an error
    // when asked to).
    this->SynchronizedRenderers->SetUseDepthBuffer(!ordered);
  }
  this->PostFXPass->SetMatchCompositedPrecision(!ordered);
  this->UpdateBackground(ordered);
  if (ao && ordered)
  {
    // IceT composites these frames without depth: AO would see one rank's.
    // Once, from the first rank (every rank renders the same frames).
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (!this->WarnedNoDepth && (!controller || controller->GetLocalProcessId() == 0))
    {
      vtkWarningMacro("PostFX ambient occlusion is skipped while ParaView composites in "
                      "order (translucent geometry or volumes in parallel): there is no "
                      "composited depth. Bloom still applies.");
      this->WarnedNoDepth = true;
    }
    ao = false;
  }
  fx->SetAmbientOcclusion(ao);

  this->EffectiveAORadius = this->PostFXAORadius;
  if (this->EffectiveAORadius <= 0.0)
  {
    // GeometryBounds is the union over all ranks (vtkPVRenderView synchronizes it).
    this->EffectiveAORadius = this->GeometryBounds.IsValid()
      ? AutomaticRadiusFraction * this->GeometryBounds.GetDiagonalLength()
      : 1.0;
  }
  fx->GetSSAOPass()->SetRadius(this->EffectiveAORadius);
}

//------------------------------------------------------------------------------
void vtkPostFXRenderView::UpdateBackground(bool ordered)
{
  // The flat background color every rank agrees on: the view's, or the
  // settings' (color palette) when the view follows them.
  double background[3];
  int mode = this->ViewBackgroundColorMode;
  this->GetBackground(background);
  if (this->GetUseRenderViewSettingsForBackground())
  {
    vtkPVRenderViewSettings* settings = vtkPVRenderViewSettings::GetInstance();
    settings->GetBackgroundColor(background);
    mode = settings->GetBackgroundColorMode();
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool composited = controller && controller->GetNumberOfProcesses() > 1;
  // Opaque over the flat background, the same on 1 and N ranks: then FXAA
  // (drawn last by the PostFX chain) sees the same silhouettes. In both modes
  // the scene pass writes every pixel nothing was drawn at as this color
  // rounded to 8 bits, so the background is the same to the bit (the 0.5
  // level that one rank's clear and N ranks' blend over black in float
  // rounded apart is gone). A transparent-background screenshot renders
  // here twice, over white and over black (vtkSMViewProxy), both exact in 8
  // bits. Otherwise
  // (gradient, image or sky box backgrounds; ordered compositing) the image
  // stays as captured and FXAA is not applied.
  this->FXAAApplicable = mode == vtkPVRenderView::DEFAULT && !ordered;
  vtkPostFXEightBitColorPass* scene = this->PostFXPass->GetScene();
  scene->SetBackground(background);
  scene->SetBackgroundMode(!this->FXAAApplicable ? vtkPostFXEightBitColorPass::Keep
      : composited                               ? vtkPostFXEightBitColorPass::OverBackground
                                                 : vtkPostFXEightBitColorPass::Opaque);
}

//------------------------------------------------------------------------------
void vtkPostFXRenderView::Render(bool interactive, bool skip_rendering)
{
  this->UpdatePostFX();
  // ParaView's FXAA runs before the image-processing pass, per rank count:
  // its edges differed between 1 and N ranks (measured 44.9 dB). PostFX draws
  // FXAA itself, last, over the image made opaque (UpdateBackground), where
  // the background allows it; ParaView's stays off.
  const bool useFXAA = this->UseFXAA;
  this->PostFXPass->GetPostFX()->SetAntiAliasing(useFXAA && this->FXAAApplicable);
  this->UseFXAA = false;
  this->Superclass::Render(interactive, skip_rendering);
  this->UseFXAA = useFXAA;
}

//------------------------------------------------------------------------------
void vtkPostFXRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PostFXAmbientOcclusion: " << this->PostFXAmbientOcclusion << "\n";
  os << indent << "PostFXAOMethod: " << vtkPostFXSSAOPass::GetMethodName(this->GetPostFXAOMethod())
     << "\n";
  os << indent << "PostFXAOQuality: " << this->GetPostFXAOQuality() << "\n";
  os << indent << "PostFXAOTemporal: " << this->GetPostFXAOTemporal() << "\n";
  os << indent << "PostFXAORadius: " << this->PostFXAORadius << " (in use "
     << this->EffectiveAORadius << ")\n";
  os << indent << "PostFXAOIntensity: " << this->GetPostFXAOIntensity() << "\n";
  os << indent << "PostFXBloom: " << this->GetPostFXBloom() << "\n";
  os << indent << "PostFXBloomThreshold: " << this->GetPostFXBloomThreshold() << "\n";
  os << indent << "PostFXBloomStrength: " << this->GetPostFXBloomStrength() << "\n";
}
