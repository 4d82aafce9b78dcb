/**
 * @class   vtkPostFXPass
 * @brief   PostFX in one pass: one capture, then AO, bloom, one composite and FXAA.
 *
 * The owner of the frame. It captures the scene pass (a vtkRenderStepsPass;
 * replace it with SetScenePass) once, into one G-buffer holding the union of
 * what the enabled effects read, then runs the AO stage, the bloom stage and
 * a single composite, and VTK's FXAA last. Its plan (which effects run, fused
 * or not, what the capture holds) is rebuilt only when a setting changes;
 * each frame only checks what the scene needs. An effect that is off costs
 * nothing, and a frame that needs no effect (nothing bright, no surface for
 * AO) is drawn without a capture. The stages know nothing of each other:
 * this pass hands each its textures (docs/design.md, "The frame"). Settings
 * live on the effect passes, which also work on their own:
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
#include "vtkPostFXStatistics.h" // For GetStatistics
#include "vtkRenderPass.h"

#include <memory> // For std::unique_ptr

class vtkOpenGLFXAAPass;
class vtkPostFXBloomPass;
class vtkPostFXCompositeStage;
class vtkPostFXGBufferPass;
class vtkPostFXSSAOPass;
struct vtkPostFXBloomSettings;
struct vtkPostFXCompositeInputs;
struct vtkPostFXFrame;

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

  /** The work done so far (vtkPostFXStatistics): both effects' and the capture's. */
  vtkPostFXStatistics GetStatistics();

  /**
   * The G-buffer the frame is captured into (for read-back, tests, and
   * ParaView's geometry from the composited depth). Never null.
   */
  vtkPostFXGBufferPass* GetGBuffer() { return this->GBuffer; }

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
  vtkRenderPass* FramePass = nullptr;       // RenderFrame, as the pass FXAA wraps
  vtkPostFXGBufferPass* GBuffer = nullptr;  // the frame's one capture
  vtkPostFXGBufferPass* AOImage = nullptr;  // the AO's composite, when bloom reads it
  vtkRenderPass* AOImagePass = nullptr;     // draws it there
  std::unique_ptr<vtkPostFXCompositeStage> CompositeStage;
  bool CaptureUnsupported = false; // the G-buffer failed in this context

  // What the settings make of every frame, rebuilt only when one changes.
  struct Plan
  {
    bool AO = false, Bloom = false, MipChain = true, OcclusionOnly = false;
    bool Fuse = false; // bloom folded into the AO composite, where the frame has AO
    int AOInputs = 0;  // vtkPostFXGBufferPass::InputBits the AO reads
    vtkMTimeType Time = 0;
  };
  Plan FramePlan;
  const Plan& UpdatePlan();

  // One frame: capture, AO, bloom, composite (FXAA wraps it).
  void RenderFrame(const vtkRenderState* s);
  // Bloom over the AO's composite (`aoComposite`), for frames that cannot fuse the two.
  void RenderBloomOverAOImage(const vtkPostFXFrame& frame,
    const vtkPostFXCompositeInputs& aoComposite, const vtkPostFXBloomSettings& bloomSettings);

private:
  vtkPostFXPass(const vtkPostFXPass&) = delete;
  void operator=(const vtkPostFXPass&) = delete;
};

#endif
