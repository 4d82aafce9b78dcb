/**
 * @class   vtkPostFXBloomStage
 * @brief   Internal: the bloom of a color texture (mip chain or the seed's kernel).
 *
 * MipChain: extracts the light above the threshold (optionally darkened by an
 * occlusion texture first), blurs it down and up a mip chain and gives the
 * texture to add, with its strength; the composite adds it. An occlusion
 * query on the extraction lets the GPU skip the chain when nothing is bright,
 * and tells later frames so. Seed: draws color plus the seed's kernel sum
 * straight into the caller's framebuffer. It knows no other stage.
 * Not installed, not wrapped.
 */
#ifndef vtkPostFXBloomStage_h
#define vtkPostFXBloomStage_h

#include "vtkPostFXStatistics.h" // For Count
#include "vtkType.h"             // For vtkMTimeType

#include <memory> // For std::unique_ptr
#include <vector> // For std::vector

class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkPostFXQuad;
class vtkRenderPass;
class vtkTextureObject;
class vtkWindow;
struct vtkPostFXFrame;

/** The settings of one frame (vtkPostFXBloomPass's). */
struct vtkPostFXBloomSettings
{
  bool MipChain = true;
  double Strength = 1.0, Threshold = 1.0, Knee = 0.5, Radius = 0.1;
  double SeedTapSpacing = 0.0004;
  bool UseLuminanceBound = true;
  vtkMTimeType MTime = 0;
};


class vtkPostFXBloomStage
{
public:
  /** What the composite adds: Strength x Texture (none: nothing to add). */
  struct Bloom
  {
    vtkTextureObject* Texture = nullptr;
    double Strength = 0.0;
  };

  enum class Extraction
  {
    Always,        // extract every frame: light that turns bright blooms at once
    AfterAnyBright // after a frame with nothing bright, only test (a frame of lag)
  };

  vtkPostFXBloomStage();
  ~vtkPostFXBloomStage();

  /** Mip levels for a viewport of this size: 2^levels texels cover radius of the smaller side. */
  static int GetNumberOfLevels(int width, int height, double radius);

  /**
   * Whether the CPU's luminance bound (vtkPostFXLuminanceBound) proves that
   * nothing in the frame drawn by `scene` can bloom (MipChain only).
   */
  bool IsDarkByBound(const vtkPostFXFrame& frame, vtkRenderPass* scene, const vtkPostFXBloomSettings& settings);

  /**
   * Whether the last answered test found nothing bright (and none is pending):
   * with Extraction::AfterAnyBright, this frame only tests.
   */
  bool LastTestFoundNothingBright();

  /**
   * The bloom of `color` (darkened by `occlusion`, first component, when
   * given). With AfterAnyBright and `sceneUnchanged` (nothing the color depends
   * on changed but the lights and settings, which are checked here), a frame
   * after one with nothing bright runs not even the test.
   */
  Bloom Run(const vtkPostFXFrame& frame, vtkTextureObject* color, vtkTextureObject* occlusion,
    Extraction extraction, bool sceneUnchanged, const vtkPostFXBloomSettings& settings, vtkObject* owner);

  /** Only test whether anything in `color` is bright, for the next frame. */
  void TestBrightness(const vtkPostFXFrame& frame, vtkTextureObject* color,
    const vtkPostFXBloomSettings& settings, vtkObject* owner);

  /** The seed's bloom: color plus its kernel, with `depth`, into the caller's framebuffer. */
  void DrawSeed(const vtkPostFXFrame& frame, vtkTextureObject* color, vtkTextureObject* depth,
    const vtkPostFXBloomSettings& settings, vtkObject* owner);

  /** Wait for the last frame's test (for tests and benchmarks). */
  void CollectStatistics();

  /** Its fields of vtkPostFXStatistics (chains, brightness tests, the bound, fused frames). */
  const vtkPostFXStatistics& GetStatistics() const { return this->Count; }
  void CountFusedFrame() { ++this->Count.FusedFrames; }

  int GetNumberOfShaderBuilds() const;
  void ReleaseGraphicsResources(vtkWindow* w);
  bool HoldsGraphicsResources() const;

private:
  void AllocateChain(vtkOpenGLRenderWindow* renWin, int width, int height, int levels);
  void CollectQuery(bool wait);
  void Extract(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color,
    vtkTextureObject* occlusion, const vtkPostFXBloomSettings& settings, vtkObject* owner);
  void Test(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, vtkTextureObject* occlusion,
    const vtkPostFXBloomSettings& settings, vtkObject* owner);
  void RenderChain(vtkOpenGLRenderWindow* renWin, int levels, vtkObject* owner);

  vtkPostFXStatistics Count;
  std::unique_ptr<vtkPostFXQuad> SeedQuad;
  std::unique_ptr<vtkPostFXQuad> PrefilterQuad;
  std::unique_ptr<vtkPostFXQuad> BrightnessTestQuad;
  std::unique_ptr<vtkPostFXQuad> DownsampleQuad;
  std::unique_ptr<vtkPostFXQuad> UpsampleQuad;
  vtkOpenGLFramebufferObject* ChainFrameBuffer = nullptr;
  std::vector<vtkTextureObject*> Down; // level i: 1/2^(i+1) of the viewport
  std::vector<vtkTextureObject*> Up;   // level i accumulated with all below it
  unsigned int BrightQuery = 0;        // GL_ANY_SAMPLES_PASSED on the extraction
  bool QueryPending = false;
  bool NothingBrightLastFrame = false; // the last answer of the query
  vtkMTimeType LastTestInputsTime = 0; // settings and lights at the last test

  vtkPostFXBloomStage(const vtkPostFXBloomStage&) = delete;
  void operator=(const vtkPostFXBloomStage&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXBloomStage.h
