  // PostFX G-buffer: the volume's surface into the normal and view-depth
  // targets. Alpha 1 replaces what is there (the mapper blends with
  // ONE, ONE_MINUS_SRC_ALPHA); alpha 0 leaves the geometry behind untouched.
  if (postfxVolumeHit)
  {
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
    mat3 postfxTextureToEye = mat3(in_textureToEye[0]);
    vec3 postfxNormal = transpose(inverse(postfxTextureToEye)) * postfxGradient;
    vec3 postfxPosition = (in_textureToEye[0] * vec4(postfxHitPosition, 1.0)).xyz;
    // Whichever way the scalar grows, the visible side faces the viewer.
    vec3 postfxToEye = postfxParallel == 1 ? vec3(0.0, 0.0, 1.0) : -postfxPosition;
    if (dot(postfxNormal, postfxToEye) < 0.0)
    {
      postfxNormal = -postfxNormal;
    }
    float postfxLength = length(postfxNormal);
    gl_FragData[1] = postfxLength > 1e-20 ? vec4(postfxNormal / postfxLength, 1.0)
                                        : vec4(0.0, 0.0, 0.0, 1.0);
    gl_FragData[2] = vec4(postfxDepthCode(-postfxPosition.z), 0.0, 0.0, 1.0);
  }
  else
  {
    gl_FragData[1] = vec4(0.0);
    gl_FragData[2] = vec4(0.0);
  }
