/**
 * @class   vtkPostFXSSAOPass
 * @brief   Screen-space ambient occlusion over a delegate pass.
 *
 * Pass 1 captures the delegate once into the PostFX G-buffer (HDR color,
 * 32-bit view depth, and view-space normals for the methods that read them).
 * Pass 2 computes an occlusion buffer from it, optionally blurs it without
 * crossing depth discontinuities, and draws the scene color times
 * (1 - occlusion) into the caller's framebuffer together with the scene
 * depth, so later passes depth-test correctly.
 *
 * Methods:
 * - Crytek (default): the seed algorithm (docs/algorithms.md):
 *   4 offsets reflected by a tiled 4x4 random-vector map at 4 rings, two of
 *   them rotated 45 degrees (16 samples); each sample S occludes the point P
 *   with normal N by max(0, N.V - Bias) / (1 + Scale d), with V = (S-P)/|S-P|
 *   and d = |S-P| / Radius; the mean is multiplied by Intensity.
 * - DepthOnly: the seed's "other track": depth differences on a square of 16
 *   neighbours, measured against the tangent plane estimated from the depth
 *   buffer; reads no normals (only the G-buffer's view depth).
 * - Hemisphere: cosine-weighted rays about the normal, ray-marched in screen
 *   space against the depth buffer; estimates the reference quantity (the
 *   cosine-weighted fraction of the hemisphere blocked within the radius).
 * - Horizon: GTAO-style horizon search over screen-space slices with the
 *   closed-form cosine-weighted visibility integral; same quantity, fewer
 *   samples, no halos (samples past the radius fade out).
 * Hemisphere and Horizon take their sample counts from SetQuality().
 *
 * Progressive mode (SetProgressive) refines a still view: each frame in which
 * nothing changed computes the occlusion again with new noise and averages it
 * in, until MaximumAccumulatedFrames frames are averaged. SetHalfResolution
 * computes the occlusion on a quarter of the pixels and brings it back with a
 * depth-aware upsample.
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkPostFXSSAOPass> ao;
 * ao->SetDelegatePass(steps);
 * ao->SetRadius(0.05 * sceneDiagonal); // world units
 * renderer->SetPass(ao);
 * @endcode
 *
 * Numeric settings are clamped to the ranges given below; NaN is ignored
 * with a warning (the rule is in vtkPostFXEffectPass).
 *
 * Translucent geometry is rendered by the delegate into the same color
 * target; it writes no depth, so it neither occludes nor changes where
 * occlusion is computed, but its color is darkened with the opaque surface
 * behind it: every method computes the AO of the opaque surfaces (and
 * volumes) alone. Depth peeling needs a vtkDualDepthPeelingPass as the
 * scene's translucent pass (under a pass chain the renderer's
 * UseDepthPeeling is ignored). MSAA does not antialias the output (the
 * G-buffer is single-sampled); chain vtkOpenGLFXAAPass after the effects.
 */
#ifndef vtkPostFXSSAOPass_h
#define vtkPostFXSSAOPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkPostFXEffectPass.h"
#include "vtkPostFXStatistics.h" // For GetStatistics

#include <memory> // For std::unique_ptr

class vtkImageData;
class vtkPostFXAOStage;
class vtkPostFXCompositeStage;
struct vtkPostFXAOSettings;
struct vtkPostFXOcclusion;

class POSTFXRENDERPASSES_EXPORT vtkPostFXSSAOPass : public vtkPostFXEffectPass
{
public:
  static vtkPostFXSSAOPass* New();
  vtkTypeMacro(vtkPostFXSSAOPass, vtkPostFXEffectPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    Crytek = 0,
    DepthOnly = 1,
    Hemisphere = 2,
    Horizon = 3
  };

  enum QualityType
  {
    Low = 0,
    Medium = 1,
    High = 2,
    Ultra = 3
  };

  enum OutputModeType
  {
    Composite = 0,
    OcclusionOnly = 1
  };

  ///@{
  /**
   * The occlusion estimator. Default: Crytek. Horizon is the last method (the
   * .cxx asserts that its method table has a row per MethodType).
   */
  vtkSetClampMacro(Method, int, Crytek, Horizon);
  vtkGetMacro(Method, int);
  void SetMethodToCrytek() { this->SetMethod(Crytek); }
  void SetMethodToDepthOnly() { this->SetMethod(DepthOnly); }
  void SetMethodToHemisphere() { this->SetMethod(Hemisphere); }
  void SetMethodToHorizon() { this->SetMethod(Horizon); }
  ///@}

  ///@{
  /**
   * The methods, from one table in the .cxx: their number, names ("Horizon";
   * nullptr out of range), command-line names (postfx-view --ao: "depth" for
   * DepthOnly) and whether Quality and SetCustomSampleCounts apply to them.
   * GetMethodFromName takes either name, in any case; -1 if unknown or null.
   */
  static int GetNumberOfMethods();
  static const char* GetMethodName(int method);
  static const char* GetMethodCommandLineName(int method);
  static int GetMethodFromName(const char* name);
  static bool GetMethodUsesQuality(int method);
  ///@}

  ///@{
  /**
   * Sample counts of Hemisphere and Horizon (Crytek and DepthOnly keep the
   * seed's 16 samples). Default: High. The presets are in the .cxx's method
   * table, how they were chosen in docs/algorithms.md; GetSampleCounts()
   * returns the current pair.
   */
  vtkSetClampMacro(Quality, int, Low, Ultra);
  vtkGetMacro(Quality, int);
  ///@}

  /**
   * Sample counts of Hemisphere and Horizon that replace the Quality preset:
   * (directions or slices, steps), each clamped to [1, 64]; (0, 0), the
   * default, uses the preset. For tuning (postfx-bench --preset-search).
   */
  void SetCustomSampleCounts(int directions, int steps);

  /**
   * The (directions or slices, steps) that Method and Quality (or the custom
   * counts) use.
   */
  void GetSampleCounts(int& directions, int& steps) const;

  /**
   * What the AO reads of the scene (vtkPostFXGBufferPass::InputBits): color
   * and view depth, the normals for the methods that read them (all but
   * DepthOnly), and the volume occlusion with VolumeOcclusionRays.
   */
  int GetInputs() const override;

  ///@{
  /**
   * Sampling radius in world units. Default 0.5; clamped to [0, 1e30].
   * 0 disables occlusion (a warning is printed once). A few percent of the
   * scene's diagonal is a good start.
   */
  vtkPostFXSetClampMacro(Radius, double, 0.0, 1e30);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Bias against self-occlusion of flat surfaces. Crytek: subtracted from N.V;
   * DepthOnly: minimum height above the tangent plane, in radii.
   * Default 0.05; clamped to [0, 1].
   */
  vtkPostFXSetClampMacro(Bias, double, 0.0, 1.0);
  vtkGetMacro(Bias, double);
  ///@}

  ///@{
  /**
   * Distance falloff: a sample at distance d contributes 1 / (1 + Scale d/Radius).
   * Dimensionless (distance is measured in radii). Default 1; clamped to [0, 1000].
   */
  vtkPostFXSetClampMacro(Scale, double, 0.0, 1000.0);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Multiplier of the averaged occlusion. Default 1; clamped to [0, 100].
   */
  vtkPostFXSetClampMacro(Intensity, double, 0.0, 100.0);
  vtkGetMacro(Intensity, double);
  ///@}

  ///@{
  /**
   * Accumulated opacity at which a volume (composite or isosurface blending)
   * has its surface for AO: the depth and normal of the first point along each
   * ray where the composited opacity reaches this value. Default 0.5; clamped
   * to [0.01, 0.99]. See vtkPostFXGBufferPass and docs/design.md.
   */
  vtkPostFXSetClampMacro(VolumeOpacityThreshold, double, 0.01, 0.99);
  vtkGetMacro(VolumeOpacityThreshold, double);
  ///@}

  ///@{
  /**
   * Volumetric occlusion for volumes (composite or isosurface blending,
   * one scalar component): the ray caster traces, at the surface it captures,
   * VolumeOcclusionRays cosine-distributed rays about the gradient normal,
   * each marched in VolumeOcclusionSteps steps over Radius through the
   * transfer function's opacity, and the volume's pixels take that occlusion
   * in place of the method's (unblurred: its noise is small). It sees what a
   * depth buffer does not hold: the semi-transparent material around a soft
   * surface, and a thin shell occluding less than a solid (docs/algorithms.md,
   * "Volume occlusion"). Meshes near a volume then do not darken it (the
   * volume still darkens them): keep it off for mixed scenes. Gradient
   * opacity, cropping and clipping planes are not traced; multi-component
   * volumes keep the method's occlusion. Costs about rays x steps texture
   * reads per volume pixel, in the capture. 0 rays (the default) turns it
   * off; clamped to [0, 64] rays and [1, 64] steps (default 8).
   */
  vtkSetClampMacro(VolumeOcclusionRays, int, 0, 64);
  vtkGetMacro(VolumeOcclusionRays, int);
  vtkSetClampMacro(VolumeOcclusionSteps, int, 1, 64);
  vtkGetMacro(VolumeOcclusionSteps, int);
  ///@}

  ///@{
  /**
   * Edge-aware 4x4 blur of the occlusion buffer (removes the random map's
   * pattern; never crosses depth jumps larger than half a radius). Default on.
   */
  vtkSetMacro(Blur, bool);
  vtkGetMacro(Blur, bool);
  vtkBooleanMacro(Blur, bool);
  ///@}

  ///@{
  /**
   * Composite (default): scene color x (1 - occlusion). OcclusionOnly: the
   * accessibility 1 - occlusion as gray, white = unoccluded.
   */
  vtkSetClampMacro(OutputMode, int, Composite, OcclusionOnly);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToComposite() { this->SetOutputMode(Composite); }
  void SetOutputModeToOcclusionOnly() { this->SetOutputMode(OcclusionOnly); }
  ///@}

  ///@{
  /**
   * Reuse the last occlusion when nothing it depends on changed since the
   * last frame: the camera, the window/viewport size, the visible props (their
   * list and GetRedrawMTime(), which covers transforms, properties, mappers and
   * their input data) and this pass's settings. The scene is still captured
   * every frame; only the occlusion and blur are skipped. Turn off for scenes
   * whose geometry changes without any of those changing (e.g. a custom vertex
   * shader animated by a uniform). Default on.
   */
  vtkSetMacro(ReuseUnchangedOcclusion, bool);
  vtkGetMacro(ReuseUnchangedOcclusion, bool);
  vtkBooleanMacro(ReuseUnchangedOcclusion, bool);
  ///@}

  ///@{
  /**
   * Progressive refinement of a still view. While nothing that the occlusion
   * depends on changes (the same test as ReuseUnchangedOcclusion, which must
   * be on), each new frame computes the occlusion again with the per-pixel
   * noise moved along a low-discrepancy sequence (the shaders' frameIndex) and
   * folds it into a running average, average = mix(average, new, 1/(n+1))
   * for the n frames already averaged; the composite and ReadOcclusion() show
   * the average. Any change starts again from n = 0, whose frame is exactly
   * the non-progressive one. After MaximumAccumulatedFrames frames the
   * average is reused as is. The average removes noise, not the method's
   * bias; docs/algorithms.md has the measured convergence. Default off.
   */
  vtkSetMacro(Progressive, bool);
  vtkGetMacro(Progressive, bool);
  vtkBooleanMacro(Progressive, bool);
  ///@}

  ///@{
  /**
   * Compute the occlusion (and blur it, and average it in progressive mode)
   * at half the resolution in each direction: for the lower-left pixel of
   * each 2x2 block, read from the full-resolution G-buffer; a depth-aware
   * upsample in the composite (and for ReadOcclusion()) brings it back.
   * About a quarter of the AO work; thin features and contact shadows
   * narrower than two pixels soften. Default off.
   */
  vtkSetMacro(HalfResolution, bool);
  vtkGetMacro(HalfResolution, bool);
  vtkBooleanMacro(HalfResolution, bool);
  ///@}

  ///@{
  /**
   * An experiment (docs/algorithms.md, "A second depth layer"): the G-buffer
   * also captures a second depth layer (vtkPostFXGBufferPass::SecondViewDepth,
   * one depth peel of the opaque meshes: a second geometry draw per frame),
   * and Horizon takes each sample to be solid from the first layer back to
   * the second instead of assuming a height field. On unchanged frames (the
   * ReuseUnchangedOcclusion test, with it on) the last layer is kept, not
   * peeled again. Read by the Horizon method only; the others ignore it (and
   * capture no second layer). Default off.
   */
  vtkSetMacro(SecondDepthLayer, bool);
  vtkGetMacro(SecondDepthLayer, bool);
  vtkBooleanMacro(SecondDepthLayer, bool);
  ///@}

  ///@{
  /**
   * Temporal AO, for a moving camera: each frame's occlusion (with new noise)
   * is blended with the last result, reprojected into the new frame with the
   * two cameras' view and projection matrices. The history is rejected where
   * the depth it was computed at disagrees with the new frame's (a
   * disocclusion) and clamped to the range of the new frame's 3x3
   * neighbourhood (a shadow that moved). A moved or edited prop, a resize, a
   * new viewport or projection type, or any other setting change starts the
   * history again; with Progressive on, a still view turns it into a running
   * average up to MaximumAccumulatedFrames. Works at half resolution.
   * docs/algorithms.md ("Temporal AO") has the measured effect. Default off.
   */
  vtkSetMacro(Temporal, bool);
  vtkGetMacro(Temporal, bool);
  vtkBooleanMacro(Temporal, bool);
  ///@}

  ///@{
  /**
   * Temporal AO's history weight: new = mix(frame, history, feedback) where
   * the history is trusted. Higher is smoother and slower to follow a
   * change. Default 0.9 (about 10 frames' worth); clamped to [0, 0.98].
   */
  vtkPostFXSetClampMacro(TemporalFeedback, double, 0.0, 0.98);
  vtkGetMacro(TemporalFeedback, double);
  ///@}

  ///@{
  /**
   * Frames averaged at most in progressive mode, after which a still view
   * costs what a reused frame costs. Default 64; clamped to [1, 65536].
   */
  vtkSetClampMacro(MaximumAccumulatedFrames, int, 1, 65536);
  vtkGetMacro(MaximumAccumulatedFrames, int);
  ///@}

  /**
   * The work done so far (vtkPostFXStatistics: occlusions computed, reused
   * and skipped, frames averaged, shader programs built), for tests and
   * benchmarks. A translucent-only frame skips the occlusion and draws the
   * scene straight to the window, unless the OcclusionOnly view is shown.
   */
  vtkPostFXStatistics GetStatistics() const;

  /**
   * Copy the last frame's occlusion (after the blur when Blur is on, the
   * running average in progressive mode; 0 = unoccluded, 1 = fully occluded)
   * into `image`: one float component, the size
   * of the renderer's viewport, pixel (0, 0) at the bottom left. Background
   * pixels hold 0, and so does every pixel of a frame without opaque
   * geometry. Returns false (and leaves `image` empty) before the first frame.
   * Makes the window's context current.
   */
  bool ReadOcclusion(vtkImageData* image);

  /** Seed of the random-vector map (fixed: frames and runs are reproducible). */
  static constexpr unsigned int RandomMapSeed = 20170120u;
  /** Side of the tiled random-vector map, in texels (the classic 4x4). */
  static constexpr int RandomMapSize = 4;

protected:
  vtkPostFXSSAOPass();
  ~vtkPostFXSSAOPass() override;

  // vtkPostFXPass runs this pass's stage on its own capture.
  friend class vtkPostFXPass;

  void ConfigureVolumeCapture(vtkPostFXGBufferPass* capture) const override;
  bool NeedsCapture(const vtkPostFXFrame& frame) override;
  void RenderedWithoutCapture(const vtkPostFXFrame& frame) override;
  bool KeepsSecondLayer(const vtkPostFXFrame& frame) override;
  void RenderEffect(const vtkPostFXFrame& frame) override;
  const char* GetCaptureStageName() const override { return "ao.capture"; }
  void ReleaseEffectResources(vtkWindow* w) override;

  void WarnAboutVolumesWithoutSurface(const vtkPostFXFrame& frame);
  bool ReadsSecondLayer() const { return this->SecondDepthLayer && this->Method == Horizon; }
  // The stage's settings for a frame captured by `capture`.
  void GetStageSettings(vtkPostFXGBufferPass* capture, vtkPostFXAOSettings& settings);
  // The occlusion of a captured frame (what RenderEffect composites).
  vtkPostFXOcclusion ComputeOcclusion(const vtkPostFXFrame& frame);

  int Method = Crytek;
  int Quality = High;
  double Radius = 0.5;
  double Bias = 0.05;
  double Scale = 1.0;
  double Intensity = 1.0;
  double VolumeOpacityThreshold = 0.5;
  int VolumeOcclusionRays = 0;
  int VolumeOcclusionSteps = 8;
  int CustomSampleCounts[2] = { 0, 0 };
  bool Blur = true;
  int OutputMode = Composite;
  bool ReuseUnchangedOcclusion = true;
  bool Progressive = false;
  bool HalfResolution = false;
  bool SecondDepthLayer = false;
  int MaximumAccumulatedFrames = 64;
  bool Temporal = false;
  double TemporalFeedback = 0.9; // vtkPostFXConstants::TemporalFeedback
  // The warnings given once: WarnedZeroRadius | WarnedVolumeBlendMode.
  enum OnceWarning
  {
    WarnedZeroRadius = 1,
    WarnedVolumeBlendMode = 2
  };
  int Warned = 0;
  std::unique_ptr<vtkPostFXAOStage> Stage;
  std::unique_ptr<vtkPostFXCompositeStage> CompositeStage;

private:
  vtkPostFXSSAOPass(const vtkPostFXSSAOPass&) = delete;
  void operator=(const vtkPostFXSSAOPass&) = delete;
};

#endif
