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
 * Subclasses say whether they read normals and implement RenderEffect().
 * When effects are chained directly (an effect's delegate is another PostFX
 * effect), normals are captured once, by the innermost G-buffer, and shared.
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

#include <cmath> // For std::isnan

/**
 * vtkSetClampMacro plus the PostFX rule for NaN (see above): vtkSetClampMacro
 * alone would store NaN, since every comparison with NaN is false.
 */
#define vtkPostFXSetClampMacro(name, type, min, max)                                               \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (std::isnan(_arg))                                                                          \
    {                                                                                              \
      this->IgnoreNotANumber("Set" #name, this->name);                                             \
      return;                                                                                      \
    }                                                                                              \
    const type clamped = _arg < min ? min : (_arg > max ? max : _arg);                             \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue() { return min; }                                               \
  virtual type Get##name##MaxValue() { return max; }

class vtkOpenGLRenderWindow;
class vtkPostFXGBufferPass;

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
   * The G-buffer that saw the geometry: this pass's own, or, when the delegate
   * is another PostFX effect, that effect's scene G-buffer. Geometry (normals, view depth) is only
   * ever written there (the outer captures see a full-screen quad, not
   * meshes), so effects read normals from it.
   */
  vtkPostFXGBufferPass* GetSceneGBuffer();

protected:
  vtkPostFXEffectPass();
  ~vtkPostFXEffectPass() override;

  /** Whether the effect reads the geometry targets (normal, view depth). */
  virtual bool NeedsGeometry() const = 0;

  /** The volume opacity threshold the effect wants the geometry captured at. */
  virtual double GetCaptureVolumeOpacityThreshold() const { return 0.5; }

  /**
   * Whether this frame needs the capture at all. When not, the delegate draws
   * straight into the caller's framebuffer (no G-buffer, no effect) and
   * RenderedWithoutCapture() is called. Default: always capture.
   */
  virtual bool NeedsCapture(const vtkRenderState*) { return true; }
  virtual void RenderedWithoutCapture(const vtkRenderState*) {}

  /** Draw the effect; the G-buffer holds this frame. */
  virtual void RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin) = 0;

  /** Release the effect's own GL objects (the G-buffer is handled here). */
  virtual void ReleaseEffectResources(vtkWindow* w) = 0;

  /** A setter was given NaN: warn (once per pass) that `kept` stays. */
  void IgnoreNotANumber(const char* setter, double kept);

  vtkPostFXGBufferPass* GBuffer = nullptr;
  bool WarnedNoDelegate = false;
  bool WarnedNotANumber = false;
  bool CaptureUnsupported = false; // the G-buffer failed in this context
  // Set by an outer PostFX effect that reads this chain's normals.
  bool GeometryRequestedByOuterEffect = false;
  double VolumeOpacityThresholdOfOuterEffect = 0.5;

private:
  vtkPostFXEffectPass(const vtkPostFXEffectPass&) = delete;
  void operator=(const vtkPostFXEffectPass&) = delete;
};

#endif
