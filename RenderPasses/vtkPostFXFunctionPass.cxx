#include "vtkPostFXFunctionPass.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPostFXFunctionPass);
