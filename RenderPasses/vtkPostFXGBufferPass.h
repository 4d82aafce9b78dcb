/**
 * @class   vtkPostFXGBufferPass
 * @brief   Renders its delegate once into the PostFX G-buffer.
 *
 * The one scene render shared by every PostFX effect. The delegate (usually a
 * vtkRenderStepsPass) is rendered into an FBO the size of the renderer's
 * viewport with
 *
 * | attachment | format             | content                                   |
 * |------------|--------------------|-------------------------------------------|
 * | color 0    | RGBA16F            | the lit scene, HDR (values above 1 kept)  |
 * | color 1    | RGBA16F (optional) | view-space unit normal; (0,0,0) if unknown |
 * | depth      | DEPTH_COMPONENT32F | window-space depth                        |
 *
 * Normals come from shader replacement on VTK's OpenGL polydata mappers
 * through the vtkOpenGLRenderPass hooks; they are written only when
 * CaptureNormals is on, so an effect that does not read them costs nothing.
 * Positions are never stored: readers rebuild them from the depth and the
 * camera projection (see vtkPostFXMath and shaders/gbuffer_read.glsl).
 *
 * This pass draws nothing to the current framebuffer; the effect passes own
 * one and read its textures after Render().
 */
#ifndef vtkPostFXGBufferPass_h
#define vtkPostFXGBufferPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkOpenGLRenderPass.h"

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class POSTFXRENDERPASSES_EXPORT vtkPostFXGBufferPass : public vtkOpenGLRenderPass
{
public:
  static vtkPostFXGBufferPass* New();
  vtkTypeMacro(vtkPostFXGBufferPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pass that draws the scene. Default: none (Render() warns and does nothing).
   */
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  ///@}

  ///@{
  /**
   * Write view-space normals into color attachment 1. Default: on.
   */
  vtkSetMacro(CaptureNormals, bool);
  vtkGetMacro(CaptureNormals, bool);
  vtkBooleanMacro(CaptureNormals, bool);
  ///@}

  /**
   * Render the delegate into the G-buffer. On return the previous framebuffer
   * is bound again and the textures below hold this frame.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * True when the last Render() produced a G-buffer (delegate set, non-empty
   * viewport, framebuffer complete).
   */
  bool IsValid() const { return this->Valid; }

  ///@{
  /**
   * The G-buffer textures (nullptr before the first Render()). The normal
   * texture is nullptr while CaptureNormals is off.
   */
  vtkTextureObject* GetColorTexture() { return this->ColorTexture; }
  vtkTextureObject* GetNormalTexture() { return this->CaptureNormals ? this->NormalTexture : nullptr; }
  vtkTextureObject* GetDepthTexture() { return this->DepthTexture; }
  ///@}

  /**
   * Size of the last G-buffer in pixels.
   */
  void GetSize(int size[2]) const
  {
    size[0] = this->Size[0];
    size[1] = this->Size[1];
  }

  ///@{
  /**
   * Work done so far, to check that nothing is rebuilt per frame: textures
   * created (once each, or again after ReleaseGraphicsResources) and size
   * changes of the targets (once per viewport resize).
   */
  vtkGetMacro(NumberOfTargetCreations, int);
  vtkGetMacro(NumberOfTargetResizes, int);
  ///@}

  /** Successful captures so far (one per Render() that produced a G-buffer). */
  vtkGetMacro(NumberOfCaptures, int);

  /**
   * Region {x, y, width, height} that a pass rendering for state `s` covers in
   * the framebuffer bound by its caller: the renderer's tiled viewport for the
   * window, or the whole FBO when the state carries one (nested passes).
   */
  static void GetTargetRegion(const vtkRenderState* s, int region[4]);

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;

  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPostFXGBufferPass();
  ~vtkPostFXGBufferPass() override;

  bool AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height);
  bool IsBoundForDrawing() const;

  vtkRenderPass* DelegatePass = nullptr;
  bool CaptureNormals = true;
  bool Valid = false;
  bool CurrentParallel = false; // camera projection of the frame being captured
  int NumberOfTargetCreations = 0;
  int NumberOfCaptures = 0;
  int NumberOfTargetResizes = 0;
  int Size[2] = { 0, 0 };

  vtkOpenGLFramebufferObject* FrameBuffer = nullptr;
  vtkTextureObject* ColorTexture = nullptr;
  vtkTextureObject* NormalTexture = nullptr;
  vtkTextureObject* DepthTexture = nullptr;

private:
  vtkPostFXGBufferPass(const vtkPostFXGBufferPass&) = delete;
  void operator=(const vtkPostFXGBufferPass&) = delete;
};

#endif
