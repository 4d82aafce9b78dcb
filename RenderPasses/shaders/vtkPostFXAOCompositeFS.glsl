//VTK::System::Dec
// Final SSAO output: the scene color darkened by the occlusion (or the
// occlusion alone as gray, white = unoccluded), with the G-buffer depth written
// so later passes (translucency, overlays) depth-test against the scene. Half-
// resolution occlusion is upsampled here, in the same pass.
//
// The options are compile-time (vtkPostFXSSAOPass::CompositeOutput puts 0 or 1
// in place of each POSTFX_ name), not uniforms: Mesa's llvmpipe runs both sides
// of a branch, so an untaken upsample would cost a third of this pass (measured
// in docs/benchmarks/profiles.md, "Branches llvmpipe pays for").
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
#if POSTFX_HALF_RESOLUTION
//PostFX::AOHalfResolutionRead::Dec
#else
uniform sampler2D occlusionMap;
#endif
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth; // window depth
#if POSTFX_ADD_BLOOM
uniform sampler2D bloomMap; // an outer MipChain bloom fused into this pass
uniform float bloomStrength;
#endif

void main()
{
  vec4 color = texture(sceneColor, texCoord);
#if POSTFX_HALF_RESOLUTION
  float occlusion = upsampledOcclusion(texCoord);
#else
  float occlusion = texture(occlusionMap, texCoord).r;
#endif
  float accessibility = 1.0 - occlusion;
#if POSTFX_OCCLUSION_ONLY
  gl_FragData[0] = vec4(vec3(accessibility), 1.0);
#else
  vec3 rgb = color.rgb * accessibility;
#if POSTFX_ADD_BLOOM
  rgb += bloomStrength * texture(bloomMap, texCoord).rgb; // as vtkPostFXBloomCompositeFS
#endif
  gl_FragData[0] = vec4(rgb, color.a);
#endif
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
