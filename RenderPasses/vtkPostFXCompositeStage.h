/**
 * @class   vtkPostFXCompositeStage
 * @brief   Internal: the one composite of a frame, drawn into the caller's framebuffer.
 *
 * Scene color x (1 - occlusion) + bloom strength x bloom, with the scene's
 * depth written (vtkPostFXCompositeFS.glsl). Each input is optional; the
 * options are compiled in, with one program for frames with a bloom and one
 * for frames without, so neither is rebuilt when bloom comes and goes. It
 * knows textures, not the stages that made them. Not installed, not wrapped.
 */
#ifndef vtkPostFXCompositeStage_h
#define vtkPostFXCompositeStage_h

#include <memory> // For std::unique_ptr

class vtkObject;
class vtkPostFXQuad;
class vtkTextureObject;
class vtkWindow;
struct vtkPostFXFrame;

/** What one composite reads; each input is optional. */
struct vtkPostFXCompositeInputs
{
  vtkTextureObject* Color = nullptr; // HDR scene color
  vtkTextureObject* Depth = nullptr; // window depth, written out
  // The occlusion at 1/OcclusionStride of the frame's size (none: not darkened).
  vtkTextureObject* Occlusion = nullptr;
  int OcclusionStride = 1;
  double OcclusionRadius = 0.0; // the half-resolution upsample's depth tolerance
  bool OcclusionOnly = false;   // show the accessibility as gray
  vtkTextureObject* Bloom = nullptr;
  double BloomStrength = 0.0;

  /** The scene's color and depth, plus `strength` x `bloom` (a bloom without AO). */
  static vtkPostFXCompositeInputs WithBloom(
    vtkTextureObject* color, vtkTextureObject* depth, vtkTextureObject* bloom, double strength)
  {
    vtkPostFXCompositeInputs inputs;
    inputs.Color = color;
    inputs.Depth = depth;
    inputs.Bloom = bloom;
    inputs.BloomStrength = strength;
    return inputs;
  }
};

class vtkPostFXCompositeStage
{
public:
  using Inputs = vtkPostFXCompositeInputs;

  vtkPostFXCompositeStage();
  ~vtkPostFXCompositeStage();

  void Draw(const vtkPostFXFrame& frame, const Inputs& inputs, vtkObject* owner);

  int GetNumberOfShaderBuilds() const;
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  std::unique_ptr<vtkPostFXQuad> Quad;          // frames without a bloom
  std::unique_ptr<vtkPostFXQuad> WithBloomQuad; // frames with one

  vtkPostFXCompositeStage(const vtkPostFXCompositeStage&) = delete;
  void operator=(const vtkPostFXCompositeStage&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXCompositeStage.h
