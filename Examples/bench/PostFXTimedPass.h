/**
 * Benchmark helper: a pass that times its delegate's Render() twice, with a
 * GL_TIME_ELAPSED query (GPU time) and with a glFinish-fenced CPU clock.
 * Both are read back at the end of each frame (the benchmark wants exact
 * per-frame numbers, not pipelining).
 */
#ifndef PostFXTimedPass_h
#define PostFXTimedPass_h

#include "vtkRenderPass.h"

class vtkWindow;

class PostFXTimedPass : public vtkRenderPass
{
public:
  static PostFXTimedPass* New();
  vtkTypeMacro(PostFXTimedPass, vtkRenderPass);

  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /** GPU time of the last frame's delegate render, from GL_TIME_ELAPSED. */
  double GetLastGPUMilliseconds() const { return this->LastGPUMilliseconds; }
  /** CPU time of the same, between two glFinish() calls. */
  double GetLastCPUMilliseconds() const { return this->LastCPUMilliseconds; }

protected:
  PostFXTimedPass() = default;
  ~PostFXTimedPass() override;

  vtkRenderPass* DelegatePass = nullptr;
  unsigned int Query = 0;
  double LastGPUMilliseconds = 0.0;
  double LastCPUMilliseconds = 0.0;

private:
  PostFXTimedPass(const PostFXTimedPass&) = delete;
  void operator=(const PostFXTimedPass&) = delete;
};

#endif
