/**
 * Benchmark helper: a PostFX effect that captures the G-buffer (with normals
 * unless ReadNormals is off) and reads it once in a full-screen pass. Its cost
 * over the plain render is the floor that any AO method built on the G-buffer
 * pays; without normals it is the bare price of capturing the scene and
 * copying it to the window.
 */
#ifndef PostFXFloorPass_h
#define PostFXFloorPass_h

#include "vtkPostFXEffectPass.h"
#include "vtkPostFXGBufferPass.h"

#include <memory>

class vtkPostFXQuad;

class PostFXFloorPass : public vtkPostFXEffectPass
{
public:
  static PostFXFloorPass* New();
  vtkTypeMacro(PostFXFloorPass, vtkPostFXEffectPass);
  bool ReadNormals = true;

  /** Color, with Normals | ViewDepth unless ReadNormals is off. */
  int GetInputs() const override
  {
    return vtkPostFXGBufferPass::Color | (this->ReadNormals ? vtkPostFXGBufferPass::Geometry : 0);
  }

protected:
  PostFXFloorPass();
  ~PostFXFloorPass() override;
  void RenderEffect(const vtkPostFXFrame& frame) override;
  void ReleaseEffectResources(vtkWindow* w) override;

  std::unique_ptr<vtkPostFXQuad> Quad;

private:
  PostFXFloorPass(const PostFXFloorPass&) = delete;
  void operator=(const PostFXFloorPass&) = delete;
};

#endif
