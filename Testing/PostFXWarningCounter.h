// Counts the warnings one object emits (and keeps them off the test log): the
// rendering tests and the unit tests check that bad settings warn once.
#ifndef PostFXWarningCounter_h
#define PostFXWarningCounter_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

namespace PostFXTest
{
struct WarningCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit WarningCounter(vtkObject* watched)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<WarningCounter*>(self)->Count;
    });
    watched->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
};
}

#endif
