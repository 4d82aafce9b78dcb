/**
 * @class   vtkPostFXPass
 * @brief   The usual PostFX chain from one object: scene -> [SSAO] -> [bloom] -> [FXAA].
 *
 * For the common case: set it on a renderer and switch effects on and off.
 * It owns a vtkRenderStepsPass (VTK's standard scene pass; replace it with
 * SetScenePass), a vtkPostFXSSAOPass and a vtkPostFXBloomPass, and renders
 * the chain made of the effects that are on, so an effect that is off costs
 * nothing at all. Settings live on the effect passes:
 *
 * @code
 * vtkNew<vtkPostFXPass> postfx;
 * postfx->GetSSAOPass()->SetRadius(0.1);
 * postfx->GetBloomPass()->SetThreshold(1.5);
 * postfx->BloomOff();
 * renderer->SetPass(postfx);
 * @endcode
 */
#ifndef vtkPostFXPass_h
#define vtkPostFXPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkRenderPass.h"

class vtkOpenGLFXAAPass;
class vtkPostFXBloomPass;
class vtkPostFXSSAOPass;

class POSTFXRENDERPASSES_EXPORT vtkPostFXPass : public vtkRenderPass
{
public:
  static vtkPostFXPass* New();
  vtkTypeMacro(vtkPostFXPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Ambient occlusion on or off. Default on. */
  vtkSetMacro(AmbientOcclusion, bool);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkBooleanMacro(AmbientOcclusion, bool);
  ///@}

  ///@{
  /** Bloom on or off. Default on. */
  vtkSetMacro(Bloom, bool);
  vtkGetMacro(Bloom, bool);
  vtkBooleanMacro(Bloom, bool);
  ///@}

  ///@{
  /**
   * FXAA (VTK's vtkOpenGLFXAAPass) over the result, last in the chain as VTK
   * and F3D order it. The PostFX targets are single-sampled, so without it
   * silhouettes are as jagged as without MSAA. Default off (the result is then
   * exactly the effects' output, as the regression images expect).
   */
  vtkSetMacro(AntiAliasing, bool);
  vtkGetMacro(AntiAliasing, bool);
  vtkBooleanMacro(AntiAliasing, bool);
  ///@}

  /** The AO pass (method, radius, ...). Never null. */
  vtkPostFXSSAOPass* GetSSAOPass() { return this->SSAO; }
  /** The bloom pass (method, threshold, ...). Never null. */
  vtkPostFXBloomPass* GetBloomPass() { return this->BloomPass; }

  ///@{
  /**
   * The pass that draws the scene. Default: a vtkRenderStepsPass. Setting
   * nullptr restores the default.
   */
  vtkRenderPass* GetScenePass() { return this->ScenePass; }
  void SetScenePass(vtkRenderPass* scenePass);
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPostFXPass();
  ~vtkPostFXPass() override;

  bool AmbientOcclusion = true;
  bool Bloom = true;
  bool AntiAliasing = false;
  vtkRenderPass* ScenePass = nullptr;
  vtkPostFXSSAOPass* SSAO = nullptr;
  vtkPostFXBloomPass* BloomPass = nullptr;
  vtkOpenGLFXAAPass* FXAAPass = nullptr;

private:
  vtkPostFXPass(const vtkPostFXPass&) = delete;
  void operator=(const vtkPostFXPass&) = delete;
};

#endif
