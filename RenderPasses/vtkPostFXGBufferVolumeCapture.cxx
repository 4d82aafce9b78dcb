#include "vtkPostFXGBufferVolumeCapture.h"

#include "vtkObject.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkShaderProgram.h"
#include "vtkVolumeMapper.h"

#include "vtkPostFXGBufferDepthCodeFS.h"
#include "vtkPostFXGBufferVolumeExitFS.h"
#include "vtkPostFXGBufferVolumeOcclusionFS.h"
#include "vtkPostFXGBufferVolumeRayFS.h"

namespace
{
// Marks a volume shader that PreReplaceShaderValues prepared for the capture.
const char* const VolumeTag = "//PostFX::GBuffer::Volume";
}

//------------------------------------------------------------------------------
vtkPostFXGBufferVolumeCapture::vtkPostFXGBufferVolumeCapture() = default;

//------------------------------------------------------------------------------
vtkPostFXGBufferVolumeCapture::~vtkPostFXGBufferVolumeCapture() = default;

//------------------------------------------------------------------------------
bool vtkPostFXGBufferVolumeCapture::IsVolumeMapper(vtkAbstractMapper* mapper)
{
  return vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(mapper) != nullptr;
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferVolumeCapture::PreReplaceShaderValues(
  std::string& fragmentShader, vtkAbstractMapper* mapper)
{
  if (fragmentShader.find(VolumeTag) != std::string::npos)
  {
    return true;
  }
  // Only blend modes that composite along the ray have a "first surface".
  const int blendMode = vtkVolumeMapper::SafeDownCast(mapper)->GetBlendMode();
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    blendMode != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    return false; // reported by vtkPostFXSSAOPass, the pass that reads the surface
  }
  // The ray-casting template's hooks: inside the sample loop after compositing,
  // and after the final color is written. Both exist in VTK 9.1's template; a
  // template without them is left alone.
  if (fragmentShader.find("//VTK::DepthPass::Impl") == std::string::npos ||
    fragmentShader.find("//VTK::DepthPass::Exit") == std::string::npos)
  {
    return false;
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Output::Dec",
    std::string("//VTK::Output::Dec\n") + VolumeTag + "\n" + vtkPostFXGBufferDepthCodeFS +
      "uniform float postfxOpacityThreshold;\n"
      "bool postfxVolumeHit = false;\n"
      "float postfxAlphaBefore = 0.0;\n"
      "vec3 postfxCrossingSample = vec3(0.0);\n",
    false);
  // The volume occlusion calls the template's computeOpacity(), declared
  // before its depth-peeling declarations (VTK 9.1 to 9.5).
  if (fragmentShader.find("//VTK::DepthPeeling::Dec") != std::string::npos)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::Dec",
      std::string("//VTK::DepthPeeling::Dec\n") + vtkPostFXGBufferVolumeOcclusionFS, false);
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPass::Impl",
    std::string("//VTK::DepthPass::Impl\n") + vtkPostFXGBufferVolumeRayFS, false);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPass::Exit",
    std::string("//VTK::DepthPass::Exit\n") + vtkPostFXGBufferVolumeExitFS, false);
  return true;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferVolumeCapture::PostReplaceShaderValues(
  std::string& fragmentShader, bool normals, bool volumeOcclusion, vtkObject* owner)
{
  if (fragmentShader.find(VolumeTag) == std::string::npos)
  {
    return;
  }
  if (fragmentShader.find("uniform sampler3D in_volume[1];") == std::string::npos)
  {
    // vtkMultiVolume: several inputs, no single scalar field to take a
    // gradient of. Undo the capture (the shader still compiles without it).
    if (!this->WarnedMultiVolume)
    {
      vtkWarningWithObjectMacro(owner,
        "vtkMultiVolume inputs get no ambient occlusion: the G-buffer captures "
        "single-input volumes only.");
      this->WarnedMultiVolume = true;
    }
    for (const char* snippet : { vtkPostFXGBufferVolumeRayFS, vtkPostFXGBufferVolumeExitFS,
           vtkPostFXGBufferVolumeOcclusionFS })
    {
      vtkShaderProgram::Substitute(fragmentShader, snippet, "", false);
    }
    vtkShaderProgram::Substitute(
      fragmentShader, "uniform float postfxOpacityThreshold;", "", false);
    return;
  }
  // Bisection needs the template's single-component opacity lookup.
  const bool singleComponent =
    fragmentShader.find("float computeOpacity(vec4 scalar)") != std::string::npos &&
    fragmentShader.find("scalar = vec4(scalar.r);") != std::string::npos;
  vtkShaderProgram::Substitute(
    fragmentShader, "POSTFX_BISECT_SURFACE", singleComponent ? "1" : "0");
  vtkShaderProgram::Substitute(fragmentShader, "POSTFX_CAPTURE_NORMALS", normals ? "1" : "0");
  // Its target is written wherever it is captured; the occlusion is traced
  // where the template has what it reads.
  const bool traced = volumeOcclusion && singleComponent &&
    fragmentShader.find("float postfxVolumeOcclusion(") != std::string::npos;
  vtkShaderProgram::Substitute(
    fragmentShader, "POSTFX_VOLUME_OCCLUSION_TARGET", volumeOcclusion ? "1" : "0");
  vtkShaderProgram::Substitute(fragmentShader, "POSTFX_VOLUME_OCCLUSION", traced ? "1" : "0");
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferVolumeCapture::SetShaderParameters(
  vtkShaderProgram* program, double opacityThreshold, int rays, int steps, double radius)
{
  program->SetUniformf("postfxOpacityThreshold", static_cast<float>(opacityThreshold));
  if (program->IsUniformUsed("postfxOcclusionRays"))
  {
    program->SetUniformi("postfxOcclusionRays", rays);
    program->SetUniformi("postfxOcclusionSteps", steps);
    program->SetUniformf("postfxOcclusionRadius", static_cast<float>(radius));
  }
}
