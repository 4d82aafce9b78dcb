/**
 * @class   vtkPostFXBoundTexture
 * @brief   Internal: a texture bound to a sampler of a program for one scope.
 *
 * Activates the texture on a free unit and sets the sampler uniform to it;
 * the destructor deactivates it. A null texture binds nothing, so optional
 * inputs need no branch at the call site. Not installed, not wrapped.
 */
#ifndef vtkPostFXBoundTexture_h
#define vtkPostFXBoundTexture_h

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

class vtkPostFXBoundTexture
{
public:
  vtkPostFXBoundTexture(vtkShaderProgram* program, const char* sampler, vtkTextureObject* texture)
    : Texture(texture)
  {
    if (this->Texture)
    {
      this->Texture->Activate();
      program->SetUniformi(sampler, this->Texture->GetTextureUnit());
    }
  }
  ~vtkPostFXBoundTexture()
  {
    if (this->Texture)
    {
      this->Texture->Deactivate();
    }
  }

private:
  vtkTextureObject* Texture;
  vtkPostFXBoundTexture(const vtkPostFXBoundTexture&) = delete;
  void operator=(const vtkPostFXBoundTexture&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXBoundTexture.h
