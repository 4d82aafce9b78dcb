//VTK::System::Dec
// Half-resolution AO back to full resolution: the four nearest half-resolution
// texels, bilinearly weighted, each also by how close its depth is to this
// pixel's (within half a radius, as the blur) and, when normals exist, by how
// much it faces the same way, so occlusion never crosses a silhouette. Where
// no neighbour matches (a thin feature lost at half resolution), the one of
// nearest depth is taken.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D lowOcclusion;
uniform sampler2D lowDepth;
uniform sampler2D lowNormal;
uniform sampler2D gbufferNormal;
uniform int useNormals;
uniform float radius;

void main()
{
  ivec2 fullSize = textureSize(gbufferDepth, 0);
  ivec2 pixel = ivec2(texCoord * vec2(fullSize));
  float depthCode = texelFetch(gbufferDepth, pixel, 0).r;
  if (isBackground(depthCode))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float depth = linearDepth(depthCode);
  vec3 normal = texelFetch(gbufferNormal, pixel, 0).xyz;
  float tolerance = 0.5 * radius;

  ivec2 lowSize = textureSize(lowOcclusion, 0);
  vec2 q = texCoord * vec2(lowSize) - 0.5;
  ivec2 base = ivec2(floor(q));
  vec2 f = q - vec2(base);
  float sum = 0.0;
  float weightSum = 0.0;
  float closest = 1e30;
  float closestOcclusion = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    ivec2 corner = ivec2(i % 2, i / 2);
    ivec2 texel = clamp(base + corner, ivec2(0), lowSize - 1);
    float sampleDepthCode = texelFetch(lowDepth, texel, 0).r;
    if (isBackground(sampleDepthCode))
    {
      continue;
    }
    float difference = abs(linearDepth(sampleDepthCode) - depth);
    float occlusion = texelFetch(lowOcclusion, texel, 0).r;
    if (difference < closest)
    {
      closest = difference;
      closestOcclusion = occlusion;
    }
    vec2 bilinear = mix(vec2(1.0) - f, f, vec2(corner));
    float weight = bilinear.x * bilinear.y * clamp(1.0 - difference / tolerance, 0.0, 1.0);
    if (useNormals == 1)
    {
      // max(0, n.n')^8 by squaring, as the blur.
      float facing = max(dot(normal, texelFetch(lowNormal, texel, 0).xyz), 0.0);
      facing *= facing;
      facing *= facing;
      weight *= facing * facing;
    }
    sum += weight * occlusion;
    weightSum += weight;
  }
  gl_FragData[0] = vec4(weightSum > 1e-3 ? sum / weightSum : closestOcclusion);
}
