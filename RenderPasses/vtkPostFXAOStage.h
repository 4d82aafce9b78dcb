/**
 * @class   vtkPostFXAOStage
 * @brief   Internal: the occlusion of a captured frame (compute, blur, average, upsample).
 *
 * Takes the scene's view depth and normals from the frame's G-buffer and gives
 * an occlusion texture (0 = open, 1 = occluded). It knows the AO methods and
 * their sample counts, reuses the last occlusion when nothing it depends on
 * changed, and averages still frames in progressive mode; in temporal mode
 * its vtkPostFXAOTemporalStage blends each frame with the last. It knows no other
 * stage: the composite reads what Run() returns. Not installed, not wrapped.
 */
#ifndef vtkPostFXAOStage_h
#define vtkPostFXAOStage_h

#include "vtkPostFXFrame.h" // For LastFrame
#include "vtkType.h"          // For vtkMTimeType

#include <memory>  // For std::unique_ptr
#include <utility> // For std::pair
#include <vector>  // For std::vector

class vtkImageData;
class vtkObject;
class vtkPostFXAOTemporalStage;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkPostFXQuad;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

/** The settings of one frame (vtkPostFXSSAOPass's, resolved). */
struct vtkPostFXAOSettings
{
  int Method = 0;
  int Directions = 16, Steps = 1;
  double Radius = 0.5, Bias = 0.05, Scale = 1.0, Intensity = 1.0;
  bool Blur = true;
  bool ReuseUnchanged = true;
  bool Progressive = false;
  bool HalfResolution = false;
  bool SecondLayer = false; // read the G-buffer's second depth layer (Horizon)
  int MaximumAccumulatedFrames = 64;
  bool Temporal = false;         // blend with the last frames' occlusion, reprojected
  double TemporalFeedback = 0.9; // the history's weight
  vtkMTimeType MTime = 0; // of everything above, and of the capture's settings
};

/** What the composite reads: the occlusion at 1/Stride of the frame's size. */
struct vtkPostFXOcclusion
{
  vtkTextureObject* Texture = nullptr;
  int Stride = 1;
  double Radius = 0.0;
  bool Reused = false; // the occlusion of the last frame, nothing it depends on changed
};

class vtkPostFXAOStage
{
public:
  /** One AO method: what the stage needs to know about it. */
  struct MethodRow
  {
    int Method;                  // the vtkPostFXSSAOPass::MethodType of the row
    const char* Name;            // GetMethodName, PrintSelf, benchmark rows
    const char* CommandLineName; // postfx-view --ao
    const char* const* Shader;   // its occlusionAt() and uniforms, for vtkPostFXAOFS.glsl
    bool ReadsNormals;           // false: only the G-buffer's view depth is captured
    bool UsesQuality;            // whether Quality and the custom sample counts apply
    int Presets[4][2];           // (directions or slices, steps) at Low, Medium, High, Ultra
  };
  static int GetNumberOfMethods();
  /** The row of `method`, nullptr out of range. */
  static const MethodRow* GetMethod(int method);

  vtkPostFXAOStage();
  ~vtkPostFXAOStage();

  /**
   * Whether this frame is the last computed one again (same camera, size,
   * props and settings): its second depth layer can be kept.
   */
  bool IsUnchangedFrame(const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings);

  /** The occlusion of `frame` (captured), computed or reused. */
  vtkPostFXOcclusion Run(const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings, vtkObject* owner);

  /** A frame with no surface for AO: the occlusion is empty, with the frame's size. */
  void Skip(const vtkPostFXFrame& frame);

  /** See vtkPostFXSSAOPass::ReadOcclusion. */
  bool ReadOcclusion(vtkImageData* image, vtkObject* owner);

  /** Upload the G-buffer reading uniforms (vtkPostFXGBufferReadFS.glsl) for the frame. */
  static void SetGBufferReadUniforms(
    vtkShaderProgram* program, const vtkPostFXFrame& frame, vtkTextureObject* depth, int stride);

  int GetNumberOfAccumulatedFrames() const { return this->NumberOfAccumulatedFrames; }
  int GetNumberOfTemporalFrames() const;
  int GetNumberOfComputations() const { return this->NumberOfComputations; }
  int GetNumberOfReused() const { return this->NumberOfReused; }
  int GetNumberOfSkipped() const { return this->NumberOfSkipped; }
  int GetNumberOfShaderBuilds() const;

  void ReleaseGraphicsResources(vtkWindow* w);
  bool HoldsGraphicsResources() const;

private:
  // What the occlusion of a frame depends on (see ReuseUnchangedOcclusion).
  struct Signature
  {
    // The camera as the frame sees it, not its MTime: a camera modified to
    // the same view (a parallel screenshot's clipping reset) is unchanged.
    std::vector<double> Camera;
    vtkMTimeType Settings = 0;
    int Size[2] = { 0, 0 };
    std::vector<std::pair<const void*, vtkMTimeType>> Props;
    bool AnyOpaque = false;
    bool operator==(const Signature& o) const
    {
      return Camera == o.Camera && Settings == o.Settings && Size[0] == o.Size[0] &&
        Size[1] == o.Size[1] && Props == o.Props && AnyOpaque == o.AnyOpaque;
    }
  };
  static Signature CurrentSignature(const vtkPostFXFrame& frame, const vtkPostFXAOSettings& settings);
  void AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height);
  void Compute(const vtkPostFXFrame& frame, vtkObject* owner);
  void BlurOcclusion(const vtkPostFXFrame& frame, vtkObject* owner);
  void Accumulate(const vtkPostFXFrame& frame, vtkObject* owner);
  void BlendWithHistory(const vtkPostFXFrame& frame, bool still, vtkObject* owner);
  void Clear();
  vtkTextureObject* Upsample(vtkObject* owner);
  vtkTextureObject* FrameOcclusion() const;
  vtkTextureObject* AveragedOcclusion() const;
  bool Accumulates() const { return this->Current.Progressive && this->Current.ReuseUnchanged; }
  int Stride() const { return this->Current.HalfResolution ? 2 : 1; }
  void SetMethodUniforms(vtkShaderProgram* program, const vtkPostFXFrame& frame, const int size[2]);

  vtkPostFXAOSettings Current; // of the frame being drawn, or the last one
  Signature LastSignature;
  bool Valid = false;                 // the textures hold the occlusion of LastSignature
  bool TemporalReset = false;         // this frame starts a new temporal history
  int SkippedFrameSize[2] = { 0, 0 }; // > 0: the last frame had no surface for AO
  int NumberOfAccumulatedFrames = 0;
  int NumberOfComputations = 0;
  int NumberOfReused = 0;
  int NumberOfSkipped = 0;
  vtkPostFXFrame LastFrame; // its G-buffer and projection, for ReadOcclusion's upsample

  vtkOpenGLFramebufferObject* FrameBuffer = nullptr;
  vtkTextureObject* RandomMap = nullptr;
  vtkTextureObject* OcclusionTexture = nullptr;
  vtkTextureObject* BlurredTexture = nullptr;
  vtkTextureObject* HalfBlurredTexture = nullptr; // after the x pass of the blur
  // Progressive mode: the running average (32-bit float, so that late frames'
  // small contributions are not rounded away), and the previous one to read.
  vtkTextureObject* AverageTexture = nullptr;
  vtkTextureObject* PreviousAverageTexture = nullptr;
  vtkTextureObject* UpsampledTexture = nullptr; // half resolution, for ReadOcclusion
  std::unique_ptr<vtkPostFXQuad> OcclusionQuad;
  std::unique_ptr<vtkPostFXQuad> BlurQuad;
  std::unique_ptr<vtkPostFXQuad> AccumulateQuad;
  std::unique_ptr<vtkPostFXQuad> UpsampleQuad;
  std::unique_ptr<vtkPostFXAOTemporalStage> Temporal;

  vtkPostFXAOStage(const vtkPostFXAOStage&) = delete;
  void operator=(const vtkPostFXAOStage&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXAOStage.h
