/**
 * @class   vtkPostFXGBufferTargets
 * @brief   Internal: the G-buffer's framebuffer and its color, normal, view-depth, depth textures.
 *
 * Allocates the targets of the captured inputs (and releases the others),
 * resizes them with the viewport, attaches them, clears them and chooses
 * which of them a draw writes. It also holds the projection of the frame
 * being captured, which the view-depth codes it stores are encoded with
 * (see vtkPostFXGBufferPass.h for the formats). It knows no mapper and no
 * shader. Not installed, not wrapped.
 */
#ifndef vtkPostFXGBufferTargets_h
#define vtkPostFXGBufferTargets_h

class vtkImageData;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPostFXGBufferTargets
{
public:
  vtkPostFXGBufferTargets();
  ~vtkPostFXGBufferTargets();

  /**
   * Create, release and resize the targets for a capture of this size: the
   * normal target with `normals`, the view-depth target with `viewDepth`,
   * the volume-occlusion target with `volumeOcclusion`, the depth texture in
   * `depthFormat` (a vtkTextureObject depth format). Returns true when the
   * size changed.
   */
  bool Allocate(vtkOpenGLRenderWindow* renWin, int width, int height, int depthFormat, bool normals,
    bool viewDepth, bool volumeOcclusion);

  /** Attach each target to its attachment (see the header's table); the framebuffer is bound. */
  void Attach();

  /**
   * Clear to black, far depth, "no normal", the background view-depth code
   * and "no volume occlusion" (-1), over (0, 0, width, height).
   */
  void Clear(int width, int height);

  /**
   * Open the draw buffers of a draw: the color, and the geometry targets with
   * `geometry`; the view depth alone while `peeling` (the second layer).
   */
  void Activate(bool geometry, bool peeling = false);

  /** Blend into the geometry targets (as the color does) or write them. */
  void BlendGeometryTargets(bool blend);

  /** Whether the framebuffer is the one bound for drawing. */
  bool IsBoundForDrawing() const;

  /** The projection of the frame being captured: parallel or not, its DepthA and DepthB. */
  void SetProjection(bool parallel, double depthA, double depthB);
  bool IsParallel() const { return this->Parallel; }
  const float* GetDepthTerms() const { return this->DepthTerms; }

  /** The view-depth code of "infinitely far": 0 (perspective) or 1e30 (parallel). */
  float GetBackgroundDepthCode() const { return this->Parallel ? 1e30f : 0.f; }

  /**
   * Decode the view-depth codes of `codes` (a target of this size) into a
   * float array `name` of `image`: its scalars for the view-depth target,
   * an added array for any other.
   */
  bool ReadDepthCodes(vtkTextureObject* codes, const char* name, vtkImageData* image) const;

  /** A texture for a depth target: clamped at the edges, nearest filtering, no storage yet. */
  static vtkTextureObject* NewDepthTexture(vtkOpenGLRenderWindow* renWin);

  vtkOpenGLFramebufferObject* GetFrameBuffer() const { return this->FrameBuffer; }
  vtkTextureObject* GetColorTexture() const { return this->ColorTexture; }
  vtkTextureObject* GetNormalTexture() const { return this->NormalTexture; }
  vtkTextureObject* GetViewDepthTexture() const { return this->ViewDepthTexture; }
  vtkTextureObject* GetVolumeOcclusionTexture() const { return this->VolumeOcclusionTexture; }
  vtkTextureObject* GetDepthTexture() const { return this->DepthTexture; }
  const int* GetSize() const { return this->Size; }
  int GetNumberOfCreations() const { return this->NumberOfCreations; }
  int GetNumberOfResizes() const { return this->NumberOfResizes; }

  void ReleaseGraphicsResources(vtkWindow* w);
  bool HoldsGraphicsResources() const;

private:
  int DepthFormat = 0;      // a vtkTextureObject depth format, chosen in Allocate
  bool Parallel = false;    // camera projection of the frame being captured
  float DepthTerms[2] = {}; // its vtkPostFXMath::Projection DepthA, DepthB
  int Size[2] = { 0, 0 };
  int NumberOfCreations = 0;
  int NumberOfResizes = 0;

  vtkOpenGLFramebufferObject* FrameBuffer = nullptr;
  vtkTextureObject* ColorTexture = nullptr;
  vtkTextureObject* NormalTexture = nullptr;
  vtkTextureObject* ViewDepthTexture = nullptr;
  vtkTextureObject* VolumeOcclusionTexture = nullptr;
  vtkTextureObject* DepthTexture = nullptr;

  vtkPostFXGBufferTargets(const vtkPostFXGBufferTargets&) = delete;
  void operator=(const vtkPostFXGBufferTargets&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXGBufferTargets.h
