//VTK::System::Dec
// Final SSAO output: the scene color darkened by the occlusion (or the
// occlusion alone as gray, white = unoccluded), with the G-buffer depth written
// so later passes (translucency, overlays) depth-test against the scene. Half-
// resolution occlusion is upsampled here, in the same pass.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
//PostFX::AOHalfResolutionRead::Dec
uniform sampler2D sceneColor;
uniform sampler2D occlusionMap; // full resolution (when occlusionStride is 1)
uniform sampler2D sceneDepth;   // window depth
uniform int occlusionOnly;
uniform sampler2D bloomMap; // an outer MipChain bloom fused into this pass (addBloom 1)
uniform float bloomStrength;
uniform int addBloom;

void main()
{
  vec4 color = texture(sceneColor, texCoord);
  float occlusion =
    occlusionStride == 1 ? texture(occlusionMap, texCoord).r : upsampledOcclusion(texCoord);
  float accessibility = 1.0 - occlusion;
  vec3 rgb = color.rgb * accessibility;
  if (addBloom == 1)
  {
    rgb += bloomStrength * texture(bloomMap, texCoord).rgb; // as vtkPostFXBloomCompositeFS
  }
  gl_FragData[0] = occlusionOnly == 1 ? vec4(vec3(accessibility), 1.0) : vec4(rgb, color.a);
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
