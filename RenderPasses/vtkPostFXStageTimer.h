/**
 * @class   vtkPostFXStageTimer
 * @brief   Internal: per-stage profile of the PostFX passes, glFinish-fenced.
 *
 * Each step of a pass (capture, occlusion, each blur pass, composite, each
 * bloom stage) is wrapped in a Scope named after it ("ao.occlusion",
 * "bloom.extract", ...). While timing is off (the default) a scope costs one
 * branch and the passes render exactly as without it. While on, a scope
 * calls glFinish() when it opens and when it closes, so the wall-clock time
 * between the two fences is the work the GPU (llvmpipe: the CPU) did for that
 * stage; scopes nest and each is charged its *self* time (nested stages are
 * charged to themselves), so the stages of a frame add up to the frame.
 *
 * Also counts the full-screen passes (quad draws of vtkPostFXQuad) per stage,
 * always (an increment per draw): the "passes per frame" of docs/design.md.
 *
 * One global profile for the process (rendering is single-threaded per
 * context). Not wrapped; a tool for postfx-bench --profile and the tests,
 * with no promise of a stable API.
 */
#ifndef vtkPostFXStageTimer_h
#define vtkPostFXStageTimer_h

#include "PostFXRenderPassesModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

class POSTFXRENDERPASSES_EXPORT vtkPostFXStageTimer
{
public:
  /** One stage of the profile since the last Reset(). */
  struct Stage
  {
    std::string Name;
    double Milliseconds = 0.0;      // self time (0 while timing is off)
    long long FullScreenPasses = 0; // quad draws made while it was the innermost stage
  };

  /** Fence and time the scopes (off by default: no fences, no clock). */
  static void SetTimingEnabled(bool enabled);
  static bool GetTimingEnabled();

  /** Forget the stages recorded so far (open scopes keep running). */
  static void Reset();

  /** The stages recorded since Reset(), in the order they first opened. */
  static std::vector<Stage> GetStages();

  /** Full-screen passes drawn since Reset(), all stages together. */
  static long long GetNumberOfFullScreenPasses();

  /** Called by vtkPostFXQuad for each full-screen draw. */
  static void CountFullScreenPass();

  /** A stage, from construction to destruction. `name` must outlive it. */
  class POSTFXRENDERPASSES_EXPORT Scope
  {
  public:
    explicit Scope(const char* name);
    ~Scope();

  private:
    Scope(const Scope&) = delete;
    void operator=(const Scope&) = delete;
  };
};

#endif
