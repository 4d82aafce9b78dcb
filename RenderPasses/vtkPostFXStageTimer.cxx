// VTK-HeaderTest-Exclude: vtkPostFXStageTimer.h
#include "vtkPostFXStageTimer.h"

#include "vtkPostFXOpenGL.h"

#include <chrono>

namespace
{
using Clock = std::chrono::steady_clock;

struct Profile
{
  bool Timing = false;
  std::vector<vtkPostFXStageTimer::Stage> Stages;
  std::vector<const char*> Open;          // names of the open scopes, innermost last
  Clock::time_point Since = Clock::now(); // when the innermost open scope was last charged
  long long Unstaged = 0;                 // full-screen passes outside every scope
};

Profile& TheProfile()
{
  static Profile profile;
  return profile;
}

vtkPostFXStageTimer::Stage& StageNamed(const char* name)
{
  for (vtkPostFXStageTimer::Stage& stage : TheProfile().Stages)
  {
    if (stage.Name == name)
    {
      return stage;
    }
  }
  TheProfile().Stages.push_back({ name, 0.0, 0 });
  return TheProfile().Stages.back();
}

// Fence, then charge the time since the last charge to the innermost open scope.
void ChargeInnermost()
{
  Profile& p = TheProfile();
  glFinish();
  const Clock::time_point now = Clock::now();
  if (!p.Open.empty())
  {
    StageNamed(p.Open.back()).Milliseconds +=
      std::chrono::duration<double, std::milli>(now - p.Since).count();
  }
  p.Since = now;
}
}

//------------------------------------------------------------------------------
void vtkPostFXStageTimer::SetTimingEnabled(bool enabled)
{
  TheProfile().Timing = enabled;
  TheProfile().Since = Clock::now();
}

//------------------------------------------------------------------------------
bool vtkPostFXStageTimer::GetTimingEnabled()
{
  return TheProfile().Timing;
}

//------------------------------------------------------------------------------
void vtkPostFXStageTimer::Reset()
{
  TheProfile().Stages.clear();
  TheProfile().Unstaged = 0;
  TheProfile().Since = Clock::now();
}

//------------------------------------------------------------------------------
std::vector<vtkPostFXStageTimer::Stage> vtkPostFXStageTimer::GetStages()
{
  return TheProfile().Stages;
}

//------------------------------------------------------------------------------
long long vtkPostFXStageTimer::GetNumberOfFullScreenPasses()
{
  long long passes = TheProfile().Unstaged;
  for (const Stage& stage : TheProfile().Stages)
  {
    passes += stage.FullScreenPasses;
  }
  return passes;
}

//------------------------------------------------------------------------------
void vtkPostFXStageTimer::CountFullScreenPass()
{
  Profile& p = TheProfile();
  if (p.Open.empty())
  {
    ++p.Unstaged;
  }
  else
  {
    ++StageNamed(p.Open.back()).FullScreenPasses;
  }
}

//------------------------------------------------------------------------------
vtkPostFXStageTimer::Scope::Scope(const char* name)
{
  Profile& p = TheProfile();
  if (p.Timing)
  {
    ChargeInnermost(); // the enclosing stage's work so far
  }
  StageNamed(name); // listed in opening order, even if it draws nothing
  p.Open.push_back(name);
}

//------------------------------------------------------------------------------
vtkPostFXStageTimer::Scope::~Scope()
{
  Profile& p = TheProfile();
  if (p.Timing)
  {
    ChargeInnermost(); // this stage's own work
  }
  p.Open.pop_back();
}
