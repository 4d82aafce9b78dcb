// Links against an installed PostFX and builds the usual chain.
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

#include <iostream>

int main()
{
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(steps);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(ao);
  std::cout << "downstream chain: " << bloom->GetClassName() << " <- " << ao->GetClassName()
            << " <- " << steps->GetClassName() << "\n";
  return ao->GetMethod() == vtkPostFXSSAOPass::Crytek ? 0 : 1;
}
