/**
 * @class   vtkPostFXGBufferPeel
 * @brief   Internal, experimental: the G-buffer's second depth layer (one depth peel).
 *
 * After the delegate, draws the opaque props once more into its own
 * view-depth and depth targets, while the mapper shaders (see
 * vtkPostFXGBufferMeshCapture) discard every fragment not behind the first
 * layer's view depth: the nearest surface left is the second along each
 * pixel's ray. An experiment (docs/algorithms.md, "A second depth layer"):
 * polydata mappers only. Not installed, not wrapped.
 */
#ifndef vtkPostFXGBufferPeel_h
#define vtkPostFXGBufferPeel_h

class vtkOpaquePass;
class vtkOpenGLRenderWindow;
class vtkPostFXGBufferTargets;
class vtkRenderState;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkPostFXGBufferPeel
{
public:
  vtkPostFXGBufferPeel();
  ~vtkPostFXGBufferPeel();

  /**
   * Create, release and resize the peel's targets for a capture of this size
   * (with `capture`: the second layer is captured), their depth in
   * `depthFormat`; `resized`: the G-buffer's size changed, the layer is gone.
   */
  void Allocate(vtkOpenGLRenderWindow* renWin, int width, int height, int depthFormat,
    bool capture, bool resized);

  /**
   * Peel the second layer of the frame the delegate just drew into `targets`
   * (bound), through `fboState`; with `keep`, keep the last layer instead
   * where there is one of this size.
   */
  void Render(const vtkRenderState* fboState, vtkPostFXGBufferTargets& targets, bool keep);

  /** The peel's uniforms, for a mapper shader that writes the geometry. */
  void SetShaderParameters(vtkShaderProgram* program, vtkPostFXGBufferTargets& targets);

  /** The peel is being drawn. */
  bool IsPeeling() const { return this->Peeling; }

  /** The second layer's view-depth code (as the view depth's), or nullptr. */
  vtkTextureObject* GetSecondViewDepthTexture() const { return this->SecondViewDepthTexture; }

  int GetNumberOfCreations() const { return this->NumberOfCreations; }
  int GetNumberOfPeels() const { return this->NumberOfPeels; }

  void ReleaseGraphicsResources(vtkWindow* w);
  bool HoldsGraphicsResources() const;

private:
  void Peel(const vtkRenderState* fboState, vtkPostFXGBufferTargets& targets);

  vtkTextureObject* SecondViewDepthTexture = nullptr; // the peel's color target
  vtkTextureObject* PeelDepthTexture = nullptr;       // the peel's depth target
  int PeelDepthFormat = 0;                            // a vtkTextureObject depth format
  vtkOpaquePass* PeelPass = nullptr;                  // draws the opaque props for the peel
  bool Peeling = false;                               // the peel is being drawn
  bool Valid = false;                                 // the peel target holds a layer
  int NumberOfCreations = 0;
  int NumberOfPeels = 0;

  vtkPostFXGBufferPeel(const vtkPostFXGBufferPeel&) = delete;
  void operator=(const vtkPostFXGBufferPeel&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXGBufferPeel.h
