  // PostFX G-buffer: the volume's surface into the normal (with the Normals
  // input), view-depth and volume-occlusion (with VolumeOcclusion) targets.
  // Alpha 1 replaces what is there (the mapper blends with ONE,
  // ONE_MINUS_SRC_ALPHA); alpha 0 leaves the geometry behind untouched.
  if (postfxVolumeHit)
  {
    // Where between the previous sample and the crossing one the threshold is
    // reached. Single-component data: bisect on the opacity of the transfer
    // function (a sharp boundary is found to 1/64 of a step instead of the
    // staircase of whole steps). Otherwise: interpolate the accumulated opacity.
    vec3 postfxPrevious = postfxCrossingSample - g_dirStep;
    float postfxReached = 1.0;
#if POSTFX_BISECT_SURFACE
    float postfxMissed = 0.0;
    for (int i = 0; i < 6; ++i)
    {
      float postfxMid = 0.5 * (postfxMissed + postfxReached);
      float postfxScalar = texture(in_volume[0], mix(postfxPrevious, postfxCrossingSample, postfxMid)).r *
          in_volume_scale[0].r + in_volume_bias[0].r;
      float postfxAlpha = postfxAlphaBefore + (1.0 - postfxAlphaBefore) * computeOpacity(vec4(postfxScalar));
      if (postfxAlpha >= postfxOpacityThreshold)
      {
        postfxReached = postfxMid;
      }
      else
      {
        postfxMissed = postfxMid;
      }
    }
#else
    postfxReached = clamp((postfxOpacityThreshold - postfxAlphaBefore) /
        max(g_fragColor.a - postfxAlphaBefore, 1e-6), 0.0, 1.0);
#endif
    vec3 postfxHitPosition = mix(postfxPrevious, postfxCrossingSample, postfxReached);
    // Texture to view space, inverting the mapper's own chain (it maps view
    // positions to texture coordinates when it terminates rays at opaque
    // depth).
    mat4 postfxEyeToTexture =
      ip_inverseTextureDataAdjusted * in_inverseVolumeMatrix[0] * in_inverseModelViewMatrix;
    vec4 postfxEye = inverse(postfxEyeToTexture) * vec4(postfxHitPosition, 1.0);
    vec3 postfxPosition = postfxEye.xyz / postfxEye.w;
#if POSTFX_CAPTURE_NORMALS || POSTFX_VOLUME_OCCLUSION
    // Central differences of the first component, in texture coordinates.
    vec3 postfxStep = in_cellStep[0];
    vec3 postfxGradient = vec3(
      texture(in_volume[0], postfxHitPosition + vec3(postfxStep.x, 0.0, 0.0)).r -
        texture(in_volume[0], postfxHitPosition - vec3(postfxStep.x, 0.0, 0.0)).r,
      texture(in_volume[0], postfxHitPosition + vec3(0.0, postfxStep.y, 0.0)).r -
        texture(in_volume[0], postfxHitPosition - vec3(0.0, postfxStep.y, 0.0)).r,
      texture(in_volume[0], postfxHitPosition + vec3(0.0, 0.0, postfxStep.z)).r -
        texture(in_volume[0], postfxHitPosition - vec3(0.0, 0.0, postfxStep.z)).r) / (2.0 * postfxStep);
    // A gradient is a covector: it maps to view space by the inverse transpose.
    vec3 postfxNormal = transpose(mat3(postfxEyeToTexture)) * postfxGradient;
    // Whichever way the scalar grows, the visible side faces the viewer.
    vec3 postfxToEye = postfxParallel == 1 ? vec3(0.0, 0.0, 1.0) : -postfxPosition;
    if (dot(postfxNormal, postfxToEye) < 0.0)
    {
      postfxNormal = -postfxNormal;
    }
    float postfxLength = length(postfxNormal);
#endif
#if POSTFX_CAPTURE_NORMALS
    gl_FragData[1] = postfxLength > 1e-20 ? vec4(postfxNormal / postfxLength, 1.0)
                                        : vec4(0.0, 0.0, 0.0, 1.0);
#else
    gl_FragData[1] = vec4(0.0); // no normal target (see vtkPostFXGBufferMeshFS.glsl)
#endif
    gl_FragData[2] = vec4(postfxDepthCode(-postfxPosition.z), 0.0, 0.0, 1.0);
#if POSTFX_VOLUME_OCCLUSION_TARGET
#if POSTFX_VOLUME_OCCLUSION
    // Flat scalars give no normal: take the direction to the viewer.
    vec3 postfxOcclusionNormal =
      postfxLength > 1e-20 ? postfxNormal / postfxLength : normalize(postfxToEye);
    // The caster's step in view units (its table's opacity is for that step).
    float postfxSampleLength = length(inverse(mat3(postfxEyeToTexture)) * g_dirStep);
    gl_FragData[3] = vec4(postfxVolumeOcclusion(postfxHitPosition, postfxOcclusionNormal,
                            postfxEyeToTexture, postfxSampleLength, postfxOpacityThreshold),
      0.0, 0.0, 1.0);
#else
    gl_FragData[3] = vec4(-1.0, 0.0, 0.0, 1.0); // no volume occlusion: screen space alone
#endif
#endif
  }
  else
  {
    gl_FragData[1] = vec4(0.0);
    gl_FragData[2] = vec4(0.0);
#if POSTFX_VOLUME_OCCLUSION_TARGET
    gl_FragData[3] = vec4(0.0);
#endif
  }
