//VTK::System::Dec
// The one composite of a frame: the scene color darkened by the occlusion (or
// the occlusion alone as gray, white = unoccluded), plus the bloom, with the
// G-buffer depth written so later passes (translucency, overlays) depth-test
// against the scene. Half-resolution occlusion is upsampled here, in the same pass.
//
// The options are compile-time (vtkPostFXCompositeStage puts 0 or 1 in place
// of each POSTFX_ name), not uniforms: Mesa's llvmpipe runs both sides of a
// branch, so an untaken upsample would cost a third of this pass
// (docs/benchmarks/profiles.md, "Branches llvmpipe pays for").
in vec2 texCoord;
//VTK::Output::Dec
#if POSTFX_APPLY_OCCLUSION
//PostFX::GBufferRead::Dec
#if POSTFX_HALF_RESOLUTION
//PostFX::AOHalfResolutionRead::Dec
#else
uniform sampler2D occlusionMap;
#endif
#endif
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth; // window depth
#if POSTFX_ADD_BLOOM
uniform sampler2D bloomMap; // the mip chain's level 0, at half resolution
uniform float bloomStrength; // already divided by the number of levels
#endif

void main()
{
  vec4 color = texture(sceneColor, texCoord);
#if POSTFX_APPLY_OCCLUSION
#if POSTFX_HALF_RESOLUTION
  float occlusion = upsampledOcclusion(texCoord);
#else
  float occlusion = texture(occlusionMap, texCoord).r;
#endif
  float accessibility = 1.0 - occlusion;
#endif
#if POSTFX_OCCLUSION_ONLY
  gl_FragData[0] = vec4(vec3(accessibility), 1.0);
#else
#if POSTFX_APPLY_OCCLUSION
  vec3 rgb = color.rgb * accessibility;
#else
  vec3 rgb = color.rgb;
#endif
#if POSTFX_ADD_BLOOM
  rgb += bloomStrength * texture(bloomMap, texCoord).rgb;
#endif
  gl_FragData[0] = vec4(rgb, color.a);
#endif
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
