/**
 * @class   vtkPostFXBloomPass
 * @brief   Bloom over a delegate pass: bright parts of the image bleed into their surroundings.
 *
 * Captures the delegate's HDR color (RGBA16F, values above 1 kept) and depth,
 * then draws color plus bloom into the caller's framebuffer, writing the
 * delegate's depth so later passes depth-test correctly. It reads only the
 * color (GetInputs()), so placed over a vtkRenderStepsPass it costs one
 * color + depth capture and changes no mapper shader.
 *
 * Methods:
 * - MipChain (default): HDR in, HDR out. The light above `Threshold` (with a
 *   soft knee) is extracted at half resolution with an anti-firefly average,
 *   blurred down a mip chain (13-tap filter) and back up (3x3 tent), and added
 *   to the scene as Strength times the mean of the levels. Both filters have
 *   unit weight, so the light added is Strength times the light that passed
 *   the threshold (energy-conserving). The spread is `Radius`, a fraction of
 *   the viewport, so the look does not depend on the window size. Where the
 *   lights, materials and background cannot reach the threshold (a bound
 *   computed on the CPU, UseLuminanceBound), the pass does nothing at all. When
 *   no pixel passes the threshold, the chain is skipped on the GPU (an occlusion query
 *   on the extraction drives conditional rendering; no CPU stall).
 *   Under vtkPostFXPass with AO at full resolution (FuseWithAO, the default),
 *   bloom shares the AO's capture and composite: the chain runs on the
 *   AO-darkened scene color (the extraction multiplies by the occlusion) and
 *   the one composite adds it, two full-screen passes fewer than a bloom pass
 *   over an AO pass; the image is the same to half-float rounding
 *   (docs/design.md). There, a frame after one with nothing bright only tests
 *   the threshold (so light that turns bright blooms one frame later).
 * - Seed: the report's kernel, exactly as restated in
 *   docs/algorithms.md (the seed algorithms): sum = 0.25 * the 8 x 6 taps at
 *   texcoord + (j, i) * SeedTapSpacing (rows i = -4..3, columns j = -3..2);
 *   output = color + Strength * k * sum * sum with k = 0.012 when the pixel's
 *   red is below 0.3, 0.009 below 0.5, else 0.0075. Its spread is given in
 *   texture units, so it depends on the window size.
 *
 * Numeric settings are clamped to the ranges given below; NaN is ignored
 * with a warning (the rule is in vtkPostFXEffectPass).
 */
#ifndef vtkPostFXBloomPass_h
#define vtkPostFXBloomPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkPostFXEffectPass.h"
#include "vtkPostFXStatistics.h" // For GetStatistics

#include <memory> // For std::unique_ptr

class vtkPostFXBloomStage;
class vtkPostFXCompositeStage;
struct vtkPostFXBloomSettings;

class POSTFXRENDERPASSES_EXPORT vtkPostFXBloomPass : public vtkPostFXEffectPass
{
public:
  static vtkPostFXBloomPass* New();
  vtkTypeMacro(vtkPostFXBloomPass, vtkPostFXEffectPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    Seed = 0,
    MipChain = 1
  };

  ///@{
  /**
   * The bloom algorithm. Default: MipChain.
   */
  vtkSetClampMacro(Method, int, Seed, MipChain);
  vtkGetMacro(Method, int);
  void SetMethodToSeed() { this->SetMethod(Seed); }
  void SetMethodToMipChain() { this->SetMethod(MipChain); }
  ///@}

  ///@{
  /**
   * Multiplier of the light the bloom adds; 1 reproduces the report. Default 1;
   * clamped to [0, 100]. 0 passes the delegate's image through unchanged.
   */
  vtkPostFXSetClampMacro(Strength, double, 0.0, 100.0);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /**
   * MipChain: luminance above which light blooms. Default 1 (only HDR light,
   * brighter than display white, blooms); clamped to [0, 1e6].
   */
  vtkPostFXSetClampMacro(Threshold, double, 0.0, 1e6);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /**
   * MipChain: width of the soft knee around the threshold, as a fraction of
   * the threshold (0 = hard cut). Default 0.5; clamped to [0, 1].
   */
  vtkPostFXSetClampMacro(Knee, double, 0.0, 1.0);
  vtkGetMacro(Knee, double);
  ///@}

  ///@{
  /**
   * MipChain: how far the light spreads, as a fraction of the viewport's
   * smaller side (it sets the number of mip levels). Default 0.1; clamped to
   * [0.001, 1].
   */
  vtkPostFXSetClampMacro(Radius, double, 0.001, 1.0);
  vtkGetMacro(Radius, double);
  ///@}

  /**
   * MipChain: number of levels the chain uses for a viewport of this size.
   */
  int GetNumberOfLevels(int width, int height) const;

  ///@{
  /**
   * The work done and skipped so far (vtkPostFXStatistics): chains the GPU
   * skipped because no pixel passed the threshold, of those counted; fused
   * still frames that ran not even the brightness test (the AO reused its
   * occlusion, the lights and settings did not change, the last test found
   * nothing bright); frames the luminance bound proved dark; fused frames;
   * the last bound; shader programs built. The query answers arrive without
   * stalling when a later frame starts; CollectStatistics() waits for the
   * last frame's answer.
   */
  vtkPostFXStatistics GetStatistics() const;
  void CollectStatistics();
  ///@}

  ///@{
  /**
   * MipChain: before any GPU test, bound on the CPU the brightest pixel the
   * frame can have from its lights, materials and background
   * (vtkPostFXLuminanceBound: VTK's Phong model; volumes, PBR, custom shader
   * code and other props it does not model give no bound). Where the bound is
   * below the start of the threshold's knee, Threshold x (1 - Knee), nothing
   * can bloom and the pass does nothing at all: no capture, no test, no chain;
   * the delegate draws straight to the window. Default on. Turn it off where
   * a mapper's own shader replacements or shader callbacks can brighten
   * colors beyond the property's (the bound does not see those).
   */
  vtkSetMacro(UseLuminanceBound, bool);
  vtkGetMacro(UseLuminanceBound, bool);
  vtkBooleanMacro(UseLuminanceBound, bool);
  ///@}

  ///@{
  /**
   * MipChain under vtkPostFXPass with AO at full resolution: fold the bloom
   * into the AO's composite instead of compositing the AO into an image and
   * blooming that (see the class comment). Default on.
   */
  vtkSetMacro(FuseWithAO, bool);
  vtkGetMacro(FuseWithAO, bool);
  vtkBooleanMacro(FuseWithAO, bool);
  ///@}


  ///@{
  /**
   * Seed method: distance between neighbouring taps, in texture units (a
   * fraction of the viewport's width and height). Default 0.0004, the report's
   * value; clamped to [0, 0.05]. One texel (1 / width) makes the kernel an
   * exact 6 x 8 pixel footprint.
   */
  vtkPostFXSetClampMacro(SeedTapSpacing, double, 0.0, 0.05);
  vtkGetMacro(SeedTapSpacing, double);
  ///@}

protected:
  vtkPostFXBloomPass();
  ~vtkPostFXBloomPass() override;

  // vtkPostFXPass runs this pass's stage on its own capture.
  friend class vtkPostFXPass;

  bool NeedsCapture(const vtkPostFXFrame& frame) override;
  void RenderEffect(const vtkPostFXFrame& frame) override;
  const char* GetCaptureStageName() const override { return "bloom.capture"; }
  void ReleaseEffectResources(vtkWindow* w) override;
  void GetStageSettings(vtkPostFXBloomSettings& settings);

  int Method = MipChain;
  double Strength = 1.0;
  double SeedTapSpacing = 0.0004;
  double Threshold = 1.0;
  double Knee = 0.5;
  double Radius = 0.1;
  bool UseLuminanceBound = true;
  bool FuseWithAO = true;
  std::unique_ptr<vtkPostFXBloomStage> Stage;
  std::unique_ptr<vtkPostFXCompositeStage> CompositeStage;

private:
  vtkPostFXBloomPass(const vtkPostFXBloomPass&) = delete;
  void operator=(const vtkPostFXBloomPass&) = delete;
};

#endif
