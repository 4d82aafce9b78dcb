/**
 * @class   vtkPostFXEffectPass
 * @brief   Base of the PostFX effects: capture the delegate once, then post-process.
 *
 * Every PostFX effect follows VTK's image-processing idiom (vtkSSAOPass,
 * vtkToneMappingPass): it wraps a delegate pass, renders it into an FBO (here
 * the shared vtkPostFXGBufferPass) and draws a full-screen result into the
 * framebuffer that was bound when it was called, keeping the scene's depth.
 * Effects therefore chain in any order, with each other and with VTK's own
 * passes:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> scene;
 * vtkNew<vtkPostFXSSAOPass> ao;      ao->SetDelegatePass(scene);
 * vtkNew<vtkPostFXBloomPass> bloom;  bloom->SetDelegatePass(ao);
 * renderer->SetPass(bloom);
 * @endcode
 *
 * Subclasses say what they read of the scene (GetInputs(): color, normals,
 * view depth, as vtkPostFXGBufferPass::InputBits) and implement
 * RenderEffect(); the G-buffer allocates and writes only those targets.
 * Each effect captures its own inputs; vtkPostFXPass runs several effects on
 * one capture. Over an image-processing delegate (a vtkImageProcessingPass:
 * another effect, FXAA, tone mapping) no mesh is drawn, so an effect that reads
 * the geometry rebuilds it from the depth that pass writes
 * (vtkPostFXGBufferPass::ReconstructGeometryFromDepth).
 *
 * When the G-buffer cannot be captured (unsupported float targets), the
 * delegate is rendered directly: the user sees the plain scene, never a black
 * frame. The failure is reported once (an error from the G-buffer, a warning
 * saying what to do) and the effect stays off in that context, until
 * ReleaseGraphicsResources().
 *
 * Numeric settings of the effects are clamped to their documented ranges
 * (+/-Inf go to the ends). A NaN argument is ignored: the setting keeps its
 * current value, the pass is not modified, and it warns (the first time only).
 */
#ifndef vtkPostFXEffectPass_h
#define vtkPostFXEffectPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkImageProcessingPass.h"

#include "vtkPostFXSettingRule.h" // For vtkPostFXSetClampMacro

/**
 * vtkSetClampMacro with the PostFX rule (vtkPostFXSettingRule.h): vtkSetClampMacro
 * alone would store NaN, since every comparison with NaN is false.
 */
#define vtkPostFXSetClampMacro(name, type, min, max)                                               \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (vtkPostFXSettingRule::Ignores(_arg))                                                       \
    {                                                                                              \
      this->IgnoreNotANumber("Set" #name, this->name);                                             \
      return;                                                                                      \
    }                                                                                              \
    const type clamped = vtkPostFXSettingRule::Apply<type>(_arg, min, max, this->name);            \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue()                                                               \
  {                                                                                                \
    return min;                                                                                    \
  }                                                                                                \
  virtual type Get##name##MaxValue()                                                               \
  {                                                                                                \
    return max;                                                                                    \
  }

class vtkOpenGLRenderWindow;
class vtkPostFXGBufferPass;
struct vtkPostFXFrame;

class POSTFXRENDERPASSES_EXPORT vtkPostFXEffectPass : public vtkImageProcessingPass
{
public:
  vtkTypeMacro(vtkPostFXEffectPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * The G-buffer this effect captured its delegate into (for read-back and
   * tests; valid after a Render()).
   */
  vtkPostFXGBufferPass* GetGBuffer() { return this->GBuffer; }

  /**
   * What the effect reads of the scene: a mask of
   * vtkPostFXGBufferPass::InputBits (Color is always among them).
   * Default: Color only; effects that read the geometry override it.
   */
  virtual int GetInputs() const;


protected:
  vtkPostFXEffectPass();
  ~vtkPostFXEffectPass() override;

  /**
   * The capture's volume settings the effect wants (opacity threshold,
   * volume occlusion sampling). Default: the threshold 0.5.
   */
  virtual void ConfigureVolumeCapture(vtkPostFXGBufferPass* capture) const;

  /**
   * Whether this frame needs the capture at all. When not, the delegate draws
   * straight into the caller's framebuffer (no G-buffer, no effect) and
   * RenderedWithoutCapture() is called. Default: always capture.
   */
  virtual bool NeedsCapture(const vtkPostFXFrame&) { return true; }
  virtual void RenderedWithoutCapture(const vtkPostFXFrame&) {}

  /** Whether this frame's capture may keep the last frame's second depth layer. */
  virtual bool KeepsSecondLayer(const vtkPostFXFrame&) { return false; }

  /** The name of this effect's capture in vtkPostFXStageTimer's profile. */
  virtual const char* GetCaptureStageName() const { return "effect.capture"; }

  /** Draw the effect; frame.Scene (the G-buffer) holds this frame. */
  virtual void RenderEffect(const vtkPostFXFrame& frame) = 0;

  /** Release the effect's own GL objects (the G-buffer is handled here). */
  virtual void ReleaseEffectResources(vtkWindow* w) = 0;

  /** The warning of a capture without float render targets (the plain scene is shown). */
  static void ReportMissingFloatTargets(vtkObject* pass);

  /** A setter was given NaN: warn (once per pass) that `kept` stays. */
  void IgnoreNotANumber(const char* setter, double kept);

  vtkPostFXGBufferPass* GBuffer = nullptr;
  bool WarnedNoDelegate = false;
  bool WarnedNotANumber = false;
  bool CaptureUnsupported = false; // the G-buffer failed in this context


private:
  bool RebuildsOverImage = false; // this pass turned on the G-buffer's geometry from depth

  vtkPostFXEffectPass(const vtkPostFXEffectPass&) = delete;
  void operator=(const vtkPostFXEffectPass&) = delete;
};

#endif
