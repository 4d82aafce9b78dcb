/**
 * @class   vtkPostFXAOTemporalStage
 * @brief   Internal: temporal AO, this frame's occlusion blended with the last result reprojected.
 *
 * Keeps the last result (occlusion and the depth it was computed at) and the
 * camera it was seen with. Each frame it reprojects that history into the new
 * frame with the two view and projection matrices, rejects it where the depths
 * disagree, clamps it to the new frame's neighbourhood and blends it with
 * weight Feedback (docs/algorithms.md, "Temporal AO"). While the view is still
 * it turns into a running average. A new size, viewport or projection type,
 * or a Reset, drops the history. Not installed, not wrapped.
 */
#ifndef vtkPostFXAOTemporalStage_h
#define vtkPostFXAOTemporalStage_h

#include "vtkPostFXMath.h" // For vtkPostFXMath::Projection

#include <memory> // For std::unique_ptr

class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkPostFXQuad;
class vtkTextureObject;
class vtkWindow;
struct vtkPostFXFrame;

class vtkPostFXAOTemporalStage
{
public:
  /** This frame's occlusion and how to blend it. */
  struct Input
  {
    vtkOpenGLFramebufferObject* FrameBuffer = nullptr; // the AO stage's, to draw through
    vtkTextureObject* Occlusion = nullptr;     // denoised, (occlusion, depth code)
    vtkTextureObject* Neighbourhood = nullptr; // before the denoise: the clamp's range
    int Stride = 1;
    double Radius = 0.5;
    double Feedback = 0.9;
    bool Reset = false;  // something the history depends on changed: drop it
    int StillFrames = 0; // > 0: a running average of that many still frames so far
  };

  vtkPostFXAOTemporalStage();
  ~vtkPostFXAOTemporalStage();

  /** The blended occlusion of `frame` (the new history), or nullptr on a shader error. */
  vtkTextureObject* Run(const vtkPostFXFrame& frame, const Input& input, vtkObject* owner);

  /** The last result (nullptr before the first). */
  vtkTextureObject* GetResult() const { return this->HasHistory ? this->History[0] : nullptr; }

  /**
   * The noise index of the next frame of `frame`'s size (width x height): 0
   * when it will start a new history (`reset`, or a new size, viewport or
   * projection type), else the history's length, new each frame.
   */
  int GetNoiseIndex(const vtkPostFXFrame& frame, int width, int height, bool reset) const
  {
    return reset || !this->HistoryFits(frame, width, height) ? 0 : this->HistoryLength;
  }

  /** Drop the history: the next frame starts again. */
  void Reset() { this->HasHistory = false; }

  /** Frames in the last result's history, its own included (0 before the first). */
  int GetHistoryLength() const { return this->HasHistory ? this->HistoryLength : 0; }

  int GetNumberOfShaderBuilds() const;
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  bool HistoryFits(const vtkPostFXFrame& frame, int width, int height) const;

  vtkTextureObject* History[2] = { nullptr, nullptr }; // [0] the last result, [1] written next
  std::unique_ptr<vtkPostFXQuad> Quad;
  bool HasHistory = false;
  int HistoryLength = 0;
  int Region[4] = { 0, 0, 0, 0 };
  double WorldToView[16] = {}; // the history's camera, row-major
  vtkPostFXMath::Projection Projection;

  vtkPostFXAOTemporalStage(const vtkPostFXAOTemporalStage&) = delete;
  void operator=(const vtkPostFXAOTemporalStage&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXAOTemporalStage.h
