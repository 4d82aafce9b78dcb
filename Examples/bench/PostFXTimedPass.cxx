#include "PostFXTimedPass.h"

#include "vtkObjectFactory.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include <chrono>

vtkStandardNewMacro(PostFXTimedPass);
vtkCxxSetObjectMacro(PostFXTimedPass, DelegatePass, vtkRenderPass);

PostFXTimedPass::~PostFXTimedPass()
{
  this->SetDelegatePass(nullptr);
}

void PostFXTimedPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    return;
  }
  if (!this->Query)
  {
    glGenQueries(1, &this->Query);
  }
  glFinish(); // nothing queued before the clock starts
  const auto start = std::chrono::steady_clock::now();
  glBeginQuery(GL_TIME_ELAPSED, this->Query);
  this->DelegatePass->Render(s);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  const auto stop = std::chrono::steady_clock::now();
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(this->Query, GL_QUERY_RESULT, &nanoseconds);
  this->LastGPUMilliseconds = 1e-6 * static_cast<double>(nanoseconds);
  this->LastCPUMilliseconds = std::chrono::duration<double, std::milli>(stop - start).count();
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
}

void PostFXTimedPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  if (this->Query)
  {
    static_cast<vtkRenderWindow*>(w)->MakeCurrent();
    glDeleteQueries(1, &this->Query);
    this->Query = 0;
  }
}
