/**
 * @class   vtkPostFXEightBitColorPass
 * @brief   Renders its delegate with the color precision IceT composites.
 *
 * On several ranks, ParaView's IceT delivers the composited color in 8 bits
 * per channel (and the depth as float). On one rank there is no IceT and the
 * scene reaches the PostFX passes at float precision, so the same scene
 * differed by one level in 10% of the pixels between 1 and N ranks, and
 * FXAA, whose edge test has thresholds, amplified that to whole edge
 * pixels (measured: 44.9 dB). This pass renders its delegate into an RGBA8
 * color + depth target and draws that into the caller's
 * framebuffer with its depth: the PostFX passes then get the same input
 * whatever the number of ranks (on N ranks the rounding changes nothing).
 */
#ifndef vtkPostFXEightBitColorPass_h
#define vtkPostFXEightBitColorPass_h

#include "PostFXParaViewViewsModule.h" // For export macro
#include "vtkRenderPass.h"

#include <memory> // For std::unique_ptr

class vtkOpenGLFramebufferObject;
class vtkPostFXQuad;
class vtkTextureObject;

class POSTFXPARAVIEWVIEWS_EXPORT vtkPostFXEightBitColorPass : public vtkRenderPass
{
public:
  static vtkPostFXEightBitColorPass* New();
  vtkTypeMacro(vtkPostFXEightBitColorPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The pass that draws the scene. */
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  ///@}

  /**
   * How the captured image is made opaque before the effects see it, so that
   * an FXAA over it finds the same silhouettes on any number of ranks: IceT
   * delivers its composite over black with alpha 0 in the background (ParaView
   * fills the background in later), one rank's renderer clears to the
   * background color with alpha 0. Keep: as captured (default). Opaque: the
   * image already holds the background (one rank). OverBackground: the image
   * is over black; put it over SetBackground's color (N ranks). Only for a
   * flat background color.
   *
   * In Opaque and OverBackground, a pixel nothing was drawn at (its depth at
   * the far plane: the renderer's clear, or IceT's background, which it
   * pastes with the composited depth) is written as SetBackground's color
   * rounded to 8 bits (QuantizeBackground) in both modes: the background is
   * then the same to the bit on any number of ranks, and is the level the
   * renderer's own clear shows. (Over black in float, 0.1 became 25 levels on
   * N ranks where one rank's clear gave 26.)
   */
  enum BackgroundMode
  {
    Keep = 0,
    Opaque = 1,
    OverBackground = 2
  };
  vtkSetClampMacro(BackgroundMode, int, Keep, OverBackground);
  vtkGetMacro(BackgroundMode, int);
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);

  /**
   * `color` as an 8-bit target holds it, back in [0, 1]: round(c * 255) / 255
   * per channel, c clamped to [0, 1] and taken as the float the renderer's
   * clear gets (so 0.1 is 26 levels, 0.33 is 84, 0.77 is 196). The
   * background the shader writes.
   */
  static void QuantizeBackground(const double color[3], float quantized[3]);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPostFXEightBitColorPass();
  ~vtkPostFXEightBitColorPass() override;

  vtkRenderPass* DelegatePass = nullptr;
  int BackgroundMode = Keep;
  double Background[3] = { 0.0, 0.0, 0.0 };
  vtkOpenGLFramebufferObject* FrameBuffer = nullptr;
  vtkTextureObject* Color = nullptr;
  vtkTextureObject* Depth = nullptr;
  std::unique_ptr<vtkPostFXQuad> Quad;

private:
  vtkPostFXEightBitColorPass(const vtkPostFXEightBitColorPass&) = delete;
  void operator=(const vtkPostFXEightBitColorPass&) = delete;
};

#endif
