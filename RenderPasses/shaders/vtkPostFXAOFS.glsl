//VTK::System::Dec
// The AO step, the same for every method: the centre texel (at half resolution
// that of its 2x2 block), the surface there, the early outs (background, no
// normal where the method reads normals, radius 0), Intensity and the output
// (occlusion with its depth code), and the volumes' own occlusion where the
// G-buffer traced it. vtkPostFXSSAOPass puts the method's file
// (the Shader column of its method table) in place of the AOMethod tag below:
// one function, occlusionAt(), the occlusion before Intensity, and the
// method's own uniforms. The normals are read where the table's ReadsNormals
// column says so.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform float radius;   // world units
uniform float intensity;
uniform int frameIndex; // progressive mode: frames averaged so far (0 otherwise)
#if POSTFX_AO_READS_NORMALS
uniform sampler2D gbufferNormal;
#endif
#if POSTFX_AO_READS_VOLUME_OCCLUSION
uniform sampler2D gbufferVolumeOcclusion; // a volume's own occlusion, -1 where none
#endif

const float PI = 3.14159265;
// Low-discrepancy sequences (Roberts 2018, "The unreasonable effectiveness of
// quasirandom sequences"): R1 (the golden ratio), R2 and R3.
const float R1 = 0.6180339887;
const vec2 R2 = vec2(0.7548776662, 0.5698402910);
const vec3 R3 = vec3(0.8191725134, 0.6710436067, 0.5497004779);

//PostFX::AOMethod::Dec

// The visible surface at the centre texel uv: false where nothing is to be
// occluded. Methods without normals get normal = (0, 0, 0).
bool centerSurface(vec2 uv, out vec3 position, out vec3 normal)
{
#if POSTFX_AO_READS_NORMALS
  return surfaceAt(uv, gbufferNormal, position, normal);
#else
  float depthCode = texture(gbufferDepth, uv).r;
  if (isBackground(depthCode))
  {
    return false;
  }
  position = viewPosition(uv, depthCode);
  normal = vec3(0.0);
  return true;
#endif
}

void main()
{
  vec2 centerUV = occlusionCenterUV(texCoord);
  vec3 position, normal;
  float occlusion = 0.0;
  if (centerSurface(centerUV, position, normal) && radius > 0.0)
  {
#if POSTFX_AO_READS_VOLUME_OCCLUSION
    // A volume's surface takes its own traced occlusion, and the method does
    // no work there: its depth buffer holds the volume as a solid height
    // field, which over-darkens it. (The blur puts it in place again after.)
    float traced = texture(gbufferVolumeOcclusion, centerUV).r;
    occlusion = traced >= 0.0 ? traced : occlusionAt(texCoord, centerUV, position, normal);
#else
    occlusion = occlusionAt(texCoord, centerUV, position, normal);
#endif
    occlusion *= intensity;
  }
  gl_FragData[0] = occlusionOutput(occlusion, centerUV);
}
