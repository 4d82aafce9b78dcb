/**
 * @class   vtkPostFXParaViewPass
 * @brief   vtkPostFXPass in the image-processing slot of a ParaView render view.
 *
 * ParaView's synchronized renderers take one vtkImageProcessingPass and run
 * it once, on the image IceT composited across the MPI ranks (color, and
 * depth when the view asks for it with SetUseDepthBuffer). This pass renders
 * its delegate (ParaView's camera pass, IceT under it) through a
 * vtkPostFXPass whose AO rebuilds its geometry from that composited depth
 * (vtkPostFXGBufferPass::ReconstructGeometryFromDepth): the mapper shaders
 * of each rank write normals nobody composites, the depth is the one input
 * every rank's pixels share. So AO and bloom see the whole picture, whatever
 * the number of ranks that drew it.
 */
#ifndef vtkPostFXParaViewPass_h
#define vtkPostFXParaViewPass_h

#include "PostFXParaViewViewsModule.h" // For export macro
#include "vtkImageProcessingPass.h"

class vtkPostFXEightBitColorPass;
class vtkPostFXPass;

class POSTFXPARAVIEWVIEWS_EXPORT vtkPostFXParaViewPass : public vtkImageProcessingPass
{
public:
  static vtkPostFXParaViewPass* New();
  vtkTypeMacro(vtkPostFXParaViewPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The PostFX chain (its AO and bloom passes hold the settings). Never null. */
  vtkPostFXPass* GetPostFX() { return this->PostFX; }

  /** The pass that captures the scene at IceT's precision (its background settings). */
  vtkPostFXEightBitColorPass* GetScene() { return this->Scene; }

  ///@{
  /**
   * Render the scene at the precision IceT composites (8-bit color, through a
   * vtkPostFXEightBitColorPass), so that 1 and N ranks give the PostFX passes
   * the same input. Default on; the view turns it off while ParaView
   * composites in order (no AO then, and no need for it).
   */
  vtkSetMacro(MatchCompositedPrecision, bool);
  vtkGetMacro(MatchCompositedPrecision, bool);
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPostFXParaViewPass();
  ~vtkPostFXParaViewPass() override;

  vtkPostFXPass* PostFX = nullptr;
  bool MatchCompositedPrecision = true;
  vtkPostFXEightBitColorPass* Scene = nullptr; // the delegate, as IceT would deliver it

private:
  vtkPostFXParaViewPass(const vtkPostFXParaViewPass&) = delete;
  void operator=(const vtkPostFXParaViewPass&) = delete;
};

#endif
