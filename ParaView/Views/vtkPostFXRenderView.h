/**
 * @class   vtkPostFXRenderView
 * @brief   ParaView's render view with PostFX ambient occlusion and bloom.
 *
 * A vtkPVRenderView (every RenderView property stays) whose image-processing
 * pass is a vtkPostFXParaViewPass: the effects run once per frame on the
 * image IceT composited from all ranks, with the composited depth
 * (SetUseDepthBuffer), so the result does not depend on how the data is
 * distributed. The AO geometry is rebuilt from that depth (normals from
 * depth differences, docs/paraview.md has the measured error).
 *
 * Where IceT composites without depth (ordered compositing in parallel:
 * translucent geometry, volumes) AO is skipped, with one warning; bloom,
 * which reads color only, still runs. ParaView's own tone mapping takes the
 * image-processing slot only when it is empty, so it is not available in
 * this view.
 *
 * UseFXAA is honoured by PostFX's own FXAA, drawn last over the capture made
 * opaque over the flat background color (ParaView's FXAA, which runs before
 * the image-processing pass, stays off: its edges changed with the number of
 * ranks). With a gradient, image or sky-box background no FXAA is applied.
 * A flat background (the view's Background, or the palette's) is drawn as
 * that color rounded to 8 bits per channel, identical to the bit on any
 * number of ranks (vtkPostFXEightBitColorPass::QuantizeBackground).
 *
 * Settings out of range are clamped with a warning; NaN is ignored with a
 * warning (the setting keeps its value).
 */
#ifndef vtkPostFXRenderView_h
#define vtkPostFXRenderView_h

#include "PostFXParaViewViewsModule.h" // For export macro
#include "vtkPVRenderView.h"

class vtkPostFXParaViewPass;

class POSTFXPARAVIEWVIEWS_EXPORT vtkPostFXRenderView : public vtkPVRenderView
{
public:
  static vtkPostFXRenderView* New();
  vtkTypeMacro(vtkPostFXRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Automatic AO radius (PostFXAORadius = 0): this fraction of the diagonal
   * of the visible data's bounds (all ranks'), as ParaView's own SSAO presets
   * scale theirs (0.1 there, for a kernel that darkens less per length).
   */
  static constexpr double AutomaticRadiusFraction = 0.05;

  ///@{
  /** Ambient occlusion on (1, default) or off (0). */
  void SetPostFXAmbientOcclusion(int enabled);
  vtkGetMacro(PostFXAmbientOcclusion, int);
  ///@}

  ///@{
  /**
   * vtkPostFXSSAOPass::MethodType: 0 Crytek, 1 DepthOnly, 2 Hemisphere,
   * 3 Horizon (default). Clamped to [0, 3].
   */
  void SetPostFXAOMethod(int method);
  int GetPostFXAOMethod();
  ///@}

  ///@{
  /**
   * vtkPostFXSSAOPass::QualityType: 0 Low, 1 Medium, 2 High (default),
   * 3 Ultra (Hemisphere and Horizon). Clamped to [0, 3].
   */
  void SetPostFXAOQuality(int quality);
  int GetPostFXAOQuality();
  ///@}

  ///@{
  /**
   * AO radius in world units; 0 (default) for automatic (see
   * AutomaticRadiusFraction). Clamped to [0, 1e30].
   */
  void SetPostFXAORadius(double radius);
  vtkGetMacro(PostFXAORadius, double);
  ///@}

  /** The radius the last frame used (PostFXAORadius, or the automatic one). */
  vtkGetMacro(EffectiveAORadius, double);

  ///@{
  /** AO strength, vtkPostFXSSAOPass::SetIntensity: default 1, clamped to [0, 100]. */
  void SetPostFXAOIntensity(double intensity);
  double GetPostFXAOIntensity();
  ///@}

  ///@{
  /**
   * Temporal AO, vtkPostFXSSAOPass::SetTemporal: on (1) or off (0, default).
   * It runs after compositing, on the composited image, so that the images
   * are the same on any number of ranks.
   */
  void SetPostFXAOTemporal(int enabled);
  int GetPostFXAOTemporal();
  ///@}

  ///@{
  /** Bloom on (1) or off (0, default). */
  void SetPostFXBloom(int enabled);
  int GetPostFXBloom();
  ///@}

  ///@{
  /**
   * Brightness above which colors bloom, vtkPostFXBloomPass::SetThreshold:
   * default 1, clamped to [0, 1e6].
   */
  void SetPostFXBloomThreshold(double threshold);
  double GetPostFXBloomThreshold();
  ///@}

  ///@{
  /** Bloom strength, vtkPostFXBloomPass::SetStrength: clamped to [0, 100]. */
  void SetPostFXBloomStrength(double strength);
  double GetPostFXBloomStrength();
  ///@}

  /** Recorded too (vtkPVRenderView has no getter): FXAA needs a flat background. */
  void SetBackgroundColorMode(int mode) override
  {
    this->Superclass::SetBackgroundColorMode(mode);
    this->ViewBackgroundColorMode =
      mode < DEFAULT ? DEFAULT : (mode > STEREO_SKYBOX ? STEREO_SKYBOX : mode);
  }

  /** The pass in the view's image-processing slot (for tests and settings not exposed). */
  vtkPostFXParaViewPass* GetPostFXPass() { return this->PostFXPass; }

protected:
  vtkPostFXRenderView();
  ~vtkPostFXRenderView() override;

  void Render(bool interactive, bool skip_rendering) override;

  /** Apply what depends on the frame: AO under ordered compositing, the automatic radius. */
  void UpdatePostFX();

  /** The scene capture's background handling and whether FXAA can apply. */
  void UpdateBackground(bool ordered);

  /** Release the pass's GL objects (ParaView does not). */
  void ReleasePostFX();

  // The other settings are forwarded to the passes, which hold them.
  int PostFXAmbientOcclusion = 1; // off while ParaView composites in order (UpdatePostFX)
  double PostFXAORadius = 0.0;    // 0: automatic (UpdatePostFX)
  double EffectiveAORadius = 0.0;
  bool WarnedNoDepth = false;
  bool FXAAApplicable = false;
  int ViewBackgroundColorMode = DEFAULT;

  vtkPostFXParaViewPass* PostFXPass = nullptr;

private:
  vtkPostFXRenderView(const vtkPostFXRenderView&) = delete;
  void operator=(const vtkPostFXRenderView&) = delete;
};

#endif
