/**
 * @class   vtkPostFXGBufferPass
 * @brief   Renders its delegate once into the PostFX G-buffer.
 *
 * The one scene render shared by every PostFX effect. The delegate (usually a
 * vtkRenderStepsPass) is rendered into an FBO the size of the renderer's
 * viewport with
 *
 * | attachment | format      | content                                     | input           |
 * |------------|-------------|---------------------------------------------|-----------------|
 * | color 0    | RGBA16F     | the lit scene, HDR (values above 1 kept)    | Color           |
 * | color 1    | RGBA16F     | view-space unit normal; (0,0,0) if unknown  | Normals         |
 * | color 2    | R32F        | view depth code: 1/d (persp.), d (parallel) | ViewDepth       |
 * | color 3    | R16F        | a volume's own occlusion; -1 elsewhere      | VolumeOcclusion |
 * | depth      | DEPTH32 (1) | window depth, for depth tests               | Color           |
 * | (peel)     | R32F, depth | view depth code of the second layer         | SecondViewDepth |
 *
 * (1) DEPTH_COMPONENT32, or 32F under dual depth peeling.
 *
 * Only the targets of the requested inputs (SetInputs) are allocated and
 * written: bloom asks for Color alone and gets no geometry target and no
 * modified mapper shader; DepthOnly AO asks for the view depth, not normals.
 * The geometry (normal and view depth, d = distance in front of the camera)
 * comes from shader replacement through the vtkOpenGLRenderPass hooks, on
 * VTK's OpenGL polydata mappers and on vtkOpenGLGPUVolumeRayCastMapper
 * (composite and isosurface blending: the first point along each ray where
 * the accumulated opacity reaches VolumeOpacityThreshold, with the normal of
 * the scalar gradient there).
 *
 * The view depth is stored as a float, not rebuilt from window depth: window
 * depth loses all precision for extreme near/far ratios (docs/stability.md).
 * 1/d (perspective) and d (parallel) are affine in screen space on a plane, so
 * linear filtering between texels is exact on planes. The background holds
 * 0 (perspective) or 1e30 (parallel). Positions are never stored: readers
 * rebuild them from the view depth and the projection (see vtkPostFXMath and
 * shaders/vtkPostFXGBufferReadFS.glsl).
 *
 * The volume occlusion (input VolumeOcclusion, off unless an effect asks for
 * it) is traced by the ray caster at the surface it captures: rays about the
 * normal through the transfer function's opacity over a radius
 * (SetVolumeOcclusionSampling; vtkPostFXGBufferVolumeOcclusionFS.glsl). It
 * sees the semi-transparent material and the thickness that a depth buffer
 * does not hold. Meshes and multi-component volumes write -1 ("none here").
 *
 * The second depth layer (input SecondViewDepth, off unless an effect asks
 * for it) is an experiment (docs/algorithms.md, "A second depth layer"):
 * after the delegate, the opaque props are drawn once more, view depth only,
 * by a vtkOpaquePass whose mapper shaders discard every fragment not behind
 * the first layer at its pixel (one depth peel). The nearest surface left is
 * the second along each pixel's ray: for a closed mesh the back of the solid
 * the first layer shows, so [first, second] is solid, whatever the winding.
 * (Keeping back faces instead, with no texture read, was tried: the bunny's
 * faces are wound inward and it got no second layer.) Polydata mappers only;
 * volumes and pixels with nothing behind hold the background code; nothing
 * is peeled with ReconstructGeometryFromDepth (the delegate is drawn
 * unmodified there) or while picking.
 *
 * This pass draws nothing to the current framebuffer; the effect passes own
 * one and read its textures after Render().
 */
#ifndef vtkPostFXGBufferPass_h
#define vtkPostFXGBufferPass_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkOpenGLRenderPass.h"
#include "vtkPostFXSettingRule.h" // For SetVolumeOpacityThreshold
#include "vtkPostFXStatistics.h"  // For GetStatistics
#include "vtkTimeStamp.h" // For ShaderStageTime

#include <memory> // For std::unique_ptr

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPostFXGBufferFromDepthStage;
class vtkPostFXGBufferMeshCapture;
class vtkPostFXGBufferPeel;
class vtkPostFXGBufferTargets;
class vtkPostFXGBufferVolumeCapture;
class vtkRenderWindow;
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

  /**
   * What an effect reads from the G-buffer, as bits of a mask. Color (with
   * the window depth) is always captured: every effect draws the scene from
   * it. Normals, SecondViewDepth and VolumeOcclusion imply ViewDepth: readers
   * rebuild positions from the view depth.
   */
  enum InputBits
  {
    Color = 0x1,
    Normals = 0x2,
    ViewDepth = 0x4,
    SecondViewDepth = 0x8,
    VolumeOcclusion = 0x10,
    Geometry = Normals | ViewDepth | SecondViewDepth | VolumeOcclusion
  };

  ///@{
  /**
   * The inputs (InputBits) the next Render() captures; the targets of the
   * others are released then. Color is always added, and ViewDepth with
   * Normals, SecondViewDepth or VolumeOcclusion. Default: Color | Normals | ViewDepth.
   */
  virtual void SetInputs(int inputs);
  vtkGetMacro(Inputs, int);
  ///@}

  /** The inputs as SetInputs() would store them, in InputBits order:
   * "Color", "Color | ViewDepth", "Color | Normals | ViewDepth | VolumeOcclusion"... */
  static const char* GetInputsAsString(int inputs);

  /**
   * How the VolumeOcclusion input is traced: `rays` per pixel (clamped to
   * [1, 64]), `steps` along each (clamped to [1, 64]), over `radius` world
   * units (clamped to [0, 1e30]; NaN is taken as 0, no occlusion). Default 8
   * rays, 8 steps, radius 0.5. Uniforms of the ray caster's shader: changing
   * them rebuilds nothing.
   */
  void SetVolumeOcclusionSampling(int rays, int steps, double radius);
  int GetVolumeOcclusionRays() const { return this->VolumeOcclusionRays; }
  int GetVolumeOcclusionSteps() const { return this->VolumeOcclusionSteps; }
  double GetVolumeOcclusionRadius() const { return this->VolumeOcclusionRadius; }

  ///@{
  /**
   * Accumulated opacity at which a volume ray writes its depth and normal
   * (composite and isosurface blend modes). Lower values put the AO surface on
   * the faint front of a soft transfer function, higher values deeper in.
   * Default 0.5: the depth at which half of the light along the ray has been
   * absorbed. Clamped to [0.01, 0.99] (VTK stops rays at 0.996); NaN is ignored.
   */
  virtual void SetVolumeOpacityThreshold(double threshold)
  {
    threshold =
      vtkPostFXSettingRule::Apply(threshold, 0.01, 0.99, this->VolumeOpacityThreshold);
    if (threshold != this->VolumeOpacityThreshold)
    {
      this->VolumeOpacityThreshold = threshold;
      this->Modified();
    }
  }
  vtkGetMacro(VolumeOpacityThreshold, double);
  ///@}

  ///@{
  /**
   * Where the geometry (normals, view depth) comes from. Off (default): the
   * mapper shaders write it, exact normals and view depth at any near/far
   * ratio. On: the delegate is drawn unmodified and the geometry is rebuilt
   * from the window depth it leaves, in one full-screen pass: view depth by
   * inverting the projection, normals from the screen-space position
   * differences (on each axis the neighbour closer in depth). For delegates
   * whose depth arrives composited from elsewhere, such as ParaView's IceT
   * compositing across MPI ranks, where mapper outputs beyond color and depth
   * are lost. Costs normal accuracy on curved surfaces and at creases (one
   * pixel's facet), and the window depth's precision at extreme near/far
   * ratios (docs/paraview.md has the measured AO error); volumes, which write
   * no depth, get no geometry this way.
   */
  virtual void SetReconstructGeometryFromDepth(bool reconstruct);
  vtkGetMacro(ReconstructGeometryFromDepth, bool);
  vtkBooleanMacro(ReconstructGeometryFromDepth, bool);
  ///@}

  /**
   * Render the delegate into the G-buffer. On return the previous framebuffer
   * is bound again and the textures below hold this frame.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Render() for a caller that knows the scene and camera are those of the
   * last capture (vtkPostFXSSAOPass's reuse test): with `keepSecondLayer`
   * the last second depth layer is kept instead of peeled again, where it
   * holds one of the current size.
   */
  void Capture(const vtkRenderState* s, bool keepSecondLayer);

  /**
   * True when the last Render() produced a G-buffer (delegate set, non-empty
   * viewport, framebuffer complete).
   */
  bool IsValid() const { return this->Valid; }

  ///@{
  /**
   * The G-buffer textures of the last Render(): nullptr before it, and for
   * the normal and view-depth textures, where their input was not captured
   * (such a target is not allocated).
   */
  vtkTextureObject* GetColorTexture();
  vtkTextureObject* GetNormalTexture();
  vtkTextureObject* GetViewDepthTexture();
  vtkTextureObject* GetDepthTexture();
  /** The second layer's view depth code (as the view depth's), or nullptr. */
  vtkTextureObject* GetSecondViewDepthTexture();
  /** The volumes' own occlusion (-1 where none was traced), or nullptr. */
  vtkTextureObject* GetVolumeOcclusionTexture();
  ///@}

  /**
   * Copy the last capture's view depth into `image` (a float array
   * "ViewDepth", one value per pixel, bottom row first): the distance in front
   * of the camera of the surface seen there, 0 where nothing was drawn.
   * Returns false without a capture or without ViewDepth in it.
   */
  bool ReadViewDepth(vtkImageData* image);

  /**
   * As ReadViewDepth, for the second depth layer: a float array
   * "SecondViewDepth" added to `image`'s point data (the scalars are left
   * alone), 0 where nothing lies behind the first layer. Returns false
   * without a capture or without SecondViewDepth in it.
   */
  bool ReadSecondViewDepth(vtkImageData* image);

  /**
   * Size of the last G-buffer in pixels.
   */
  void GetSize(int size[2]) const;

  /**
   * The work done so far (vtkPostFXStatistics: captures, one per Render()
   * that produced a G-buffer; textures created; target resizes; second
   * depth layers peeled), to check that nothing is rebuilt per frame.
   */
  vtkPostFXStatistics GetStatistics();

  /**
   * Region {x, y, width, height} that a pass rendering for state `s` covers in
   * the framebuffer bound by its caller: the renderer's tiled viewport for the
   * window, or the whole FBO when the state carries one (nested passes).
   */
  static void GetTargetRegion(const vtkRenderState* s, int region[4]);

  /**
   * The depth format (vtkTextureObject::DepthTextureFormats) of a target that
   * VTK's passes render into for `window`: the one their own depth copies
   * use, so that their blits from it work (volumes; dual depth peeling if
   * `dualDepthPeeling`).
   */
  static int GetDelegateDepthFormat(vtkRenderWindow* window, bool dualDepthPeeling);

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  /** When the mapper shaders' replacements last changed (the captured inputs). */
  vtkMTimeType GetShaderStageMTime() override { return this->ShaderStageTime.GetMTime(); }

  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkPostFXGBufferPass();
  ~vtkPostFXGBufferPass() override;

  void AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height);
  bool CapturesGeometry() const { return (this->Inputs & Geometry) != 0; }
  bool CapturesNormals() const { return (this->Inputs & Normals) != 0; }
  bool CapturesVolumeOcclusion() const
  {
    return (this->Inputs & VolumeOcclusion) != 0 && !this->ReconstructGeometryFromDepth;
  }
  bool CapturesSecondLayer() const
  {
    return (this->Inputs & SecondViewDepth) != 0 && !this->ReconstructGeometryFromDepth;
  }
  bool DelegateUsesDualDepthPeeling() const;
  void RenderDelegate(const vtkRenderState* s);
  bool WritesGeometryFromMappers() const
  {
    return this->CapturesGeometry() && !this->ReconstructGeometryFromDepth;
  }

  vtkRenderPass* DelegatePass = nullptr;
  int Inputs = Color | Normals | ViewDepth;
  vtkTimeStamp ShaderStageTime; // modified when the geometry inputs change
  bool Valid = false;
  double VolumeOpacityThreshold = 0.5;
  int VolumeOcclusionRays = 8;
  int VolumeOcclusionSteps = 8;
  double VolumeOcclusionRadius = 0.5;
  bool ReconstructGeometryFromDepth = false;
  int NumberOfCaptures = 0;

  // One part per job; their headers are private, hence the pointers.
  std::unique_ptr<vtkPostFXGBufferTargets> Targets;
  std::unique_ptr<vtkPostFXGBufferMeshCapture> MeshCapture;
  std::unique_ptr<vtkPostFXGBufferVolumeCapture> VolumeCapture;
  std::unique_ptr<vtkPostFXGBufferFromDepthStage> FromDepthStage; // ReconstructGeometryFromDepth
  std::unique_ptr<vtkPostFXGBufferPeel> Peel;                     // the second depth layer

private:
  vtkPostFXGBufferPass(const vtkPostFXGBufferPass&) = delete;
  void operator=(const vtkPostFXGBufferPass&) = delete;
};

#endif
