/**
 * @class   vtkPostFXFunctionPass
 * @brief   Internal: a render pass that calls a function, for drawing a stage inside a VTK pass.
 *
 * vtkPostFXPass hands its frame to VTK's FXAA pass, and its AO composite to a
 * capture, as the delegate they render. Not installed, not wrapped.
 */
#ifndef vtkPostFXFunctionPass_h
#define vtkPostFXFunctionPass_h

#include "vtkRenderPass.h"

#include <functional> // For std::function

class vtkPostFXFunctionPass : public vtkRenderPass
{
public:
  static vtkPostFXFunctionPass* New();
  vtkTypeMacro(vtkPostFXFunctionPass, vtkRenderPass);

  std::function<void(const vtkRenderState*)> Draw;

  void Render(const vtkRenderState* s) override
  {
    if (this->Draw)
    {
      this->Draw(s);
    }
  }

protected:
  vtkPostFXFunctionPass() = default;
  ~vtkPostFXFunctionPass() override = default;

private:
  vtkPostFXFunctionPass(const vtkPostFXFunctionPass&) = delete;
  void operator=(const vtkPostFXFunctionPass&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXFunctionPass.h
