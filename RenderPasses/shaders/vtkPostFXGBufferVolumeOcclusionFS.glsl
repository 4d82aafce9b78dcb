// PostFX G-buffer: the occlusion of a volume's surface by the volume itself
// (vtkPostFXSSAOPass::VolumeOcclusionRays), traced through the transfer
// function as vtkPostFXVolumeReferenceAO's Surface estimator does, with few
// rays: cosine-distributed about the normal, each contributing 1 - its
// transmittance over the radius (Hernell, Ljung and Ynnerman, TVCG 2010).
// Declared after the mapper's computeOpacity(); compiled where the volume has
// one scalar component (POSTFX_VOLUME_OCCLUSION, set with the capture).
uniform int postfxOcclusionRays;
uniform int postfxOcclusionSteps;
uniform float postfxOcclusionRadius; // world units, as the AO radius

#if POSTFX_VOLUME_OCCLUSION
// The transfer function's opacity at a texture position, for one of the ray
// caster's steps (its table is corrected for that step); 0 outside the volume.
float postfxOpacityAt(vec3 texturePosition)
{
  if (any(lessThan(texturePosition, vec3(0.0))) || any(greaterThan(texturePosition, vec3(1.0))))
  {
    return 0.0;
  }
  float scalar = texture(in_volume[0], texturePosition).r * in_volume_scale[0].r +
    in_volume_bias[0].r;
  return computeOpacity(vec4(scalar));
}

// The occlusion at `position` (texture coordinates) with the unit view-space
// `normal`; `eyeToTexture` maps view to texture coordinates, `sampleLength`
// is the ray caster's step in view units.
float postfxVolumeOcclusion(
  vec3 position, vec3 normal, mat4 eyeToTexture, float sampleLength, float threshold)
{
  mat3 toTexture = mat3(eyeToTexture);
  mat3 toEye = inverse(toTexture);
  // The rays start above the boundary layer that stopped the camera ray, as
  // the reference's do: one step at least, two voxels at most, until the
  // opacity is below 5% of the threshold.
  vec3 voxel = in_cellStep[0];
  float most = 2.0 * max(length(toEye[0] * voxel.x), max(length(toEye[1] * voxel.y),
    length(toEye[2] * voxel.z)));
  float lift = sampleLength;
  while (lift < most && postfxOpacityAt(position + toTexture * (lift * normal)) >= 0.05 * threshold)
  {
    lift += sampleLength;
  }
  vec3 start = position + toTexture * (lift * normal);

  vec3 helper = abs(normal.z) < 0.9 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 tangent = normalize(cross(helper, normal));
  vec3 bitangent = cross(normal, tangent);
  // Per pixel: a rotation of the ray pattern and a phase of the steps
  // (interleaved gradient noise, Jimenez 2014); the AO blur removes the pattern.
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  float stepLength = postfxOcclusionRadius / float(postfxOcclusionSteps);
  // The table's opacity is for the caster's step: correct it to this one.
  float exponent = stepLength / sampleLength;
  float occlusion = 0.0;
  for (int k = 0; k < postfxOcclusionRays; ++k)
  {
    // Equal-area rings of the unit disc lifted to the hemisphere: cosine-distributed.
    float u = (float(k) + 0.5) / float(postfxOcclusionRays);
    float phi = 6.28318531 * fract(float(k) * 0.6180339887 + noise);
    float r = sqrt(u);
    vec3 w = tangent * (r * cos(phi)) + bitangent * (r * sin(phi)) + normal * sqrt(1.0 - u);
    vec3 step = toTexture * (stepLength * w);
    float phase = fract(noise + float(k) * 0.7548776662);
    float transmittance = 1.0;
    for (int s = 0; s < postfxOcclusionSteps && transmittance > 1e-3; ++s)
    {
      float opacity = min(postfxOpacityAt(start + (float(s) + phase) * step), 0.9999);
      transmittance *= pow(1.0 - opacity, exponent);
    }
    occlusion += 1.0 - transmittance;
  }
  return occlusion / float(postfxOcclusionRays);
}
#endif
