/**
 * @class   vtkPostFXBloomPass
 * @brief   Bloom over a delegate pass: bright parts of the image bleed into their surroundings.
 *
 * Captures the delegate's HDR color (RGBA16F, values above 1 kept) and depth,
 * then draws color plus bloom into the caller's framebuffer, writing the
 * delegate's depth so later passes depth-test correctly. It reads no normals,
 * so placed over a vtkRenderStepsPass it costs one color + depth capture.
 *
 * Methods:
 * - Seed (default for now): the report's kernel, exactly as restated in
 *   shared/docs/seed-algorithms.md: sum = 0.25 * the 8 x 6 taps at
 *   texcoord + (j, i) * SeedTapSpacing (rows i = -4..3, columns j = -3..2);
 *   output = color + Strength * k * sum * sum with k = 0.012 when the pixel's
 *   red is below 0.3, 0.009 below 0.5, else 0.0075. Its spread is given in
 *   texture units, so it depends on the window size.
 *
 * A wide, energy-conserving mip-chain method will be added as another Method.
 */
#ifndef vtkPostFXBloomPass_h
#define vtkPostFXBloomPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkPostFXEffectPass.h"

#include <memory> // For std::unique_ptr

class vtkPostFXQuad;

class POSTFXRENDERPASSES_EXPORT vtkPostFXBloomPass : public vtkPostFXEffectPass
{
public:
  static vtkPostFXBloomPass* New();
  vtkTypeMacro(vtkPostFXBloomPass, vtkPostFXEffectPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    Seed = 0
  };

  ///@{
  /**
   * The bloom algorithm. Default: Seed (the only one so far).
   */
  vtkSetClampMacro(Method, int, Seed, Seed);
  vtkGetMacro(Method, int);
  void SetMethodToSeed() { this->SetMethod(Seed); }
  ///@}

  ///@{
  /**
   * Multiplier of the light the bloom adds; 1 reproduces the report. Default 1;
   * clamped to [0, 100]. 0 passes the delegate's image through unchanged.
   */
  vtkSetClampMacro(Strength, double, 0.0, 100.0);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /**
   * Seed method: distance between neighbouring taps, in texture units (a
   * fraction of the viewport's width and height). Default 0.0004, the report's
   * value; clamped to [0, 0.05]. One texel (1 / width) makes the kernel an
   * exact 6 x 8 pixel footprint.
   */
  vtkSetClampMacro(SeedTapSpacing, double, 0.0, 0.05);
  vtkGetMacro(SeedTapSpacing, double);
  ///@}

protected:
  vtkPostFXBloomPass();
  ~vtkPostFXBloomPass() override;

  bool NeedsNormals() const override { return false; }
  void RenderEffect(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin) override;
  void ReleaseEffectResources(vtkWindow* w) override;

  int Method = Seed;
  double Strength = 1.0;
  double SeedTapSpacing = 0.0004;

  std::unique_ptr<vtkPostFXQuad> SeedQuad;

private:
  vtkPostFXBloomPass(const vtkPostFXBloomPass&) = delete;
  void operator=(const vtkPostFXBloomPass&) = delete;
};

#endif
