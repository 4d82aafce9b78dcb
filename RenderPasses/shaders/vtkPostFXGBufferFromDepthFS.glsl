//VTK::System::Dec
// PostFX G-buffer geometry rebuilt from the window depth alone, for delegates
// whose image arrives composited (ParaView's IceT composites color and depth,
// not the normal and view-depth targets the mapper shaders write).
//
// The view depth follows from inverting the projection. The normal is the
// cross product of the screen-space position differences; on each axis the
// neighbour closer in depth is taken, so a pixel next to a silhouette or a
// crease uses the side it belongs to (a central difference would average the
// two surfaces and tilt the normal of every edge pixel).
in vec2 texCoord;
uniform sampler2D windowDepth; // the captured depth attachment
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
//PostFX::GBufferDepthCode::Dec

const float FarWindowDepth = 1.0; // the cleared depth: nothing was drawn

bool depthAt(ivec2 texel, out float depth)
{
  ivec2 size = textureSize(windowDepth, 0);
  if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size)))
  {
    return false;
  }
  float window = texelFetch(windowDepth, texel, 0).r;
  depth = postfxViewDepthFromWindow(window);
  return window < FarWindowDepth && depth > 0.0;
}

vec3 positionAt(ivec2 texel, float depth)
{
  vec2 uv = (vec2(texel) + 0.5) * gbufferTexelSize;
  return viewPosition(uv, postfxDepthCode(depth));
}

// The position difference along one axis, from the neighbour on the side whose
// depth continues the centre's best (false when neither side has a surface).
bool tangentAlong(ivec2 texel, ivec2 step, float depth, vec3 center, out vec3 tangent)
{
  float before, after;
  bool hasBefore = depthAt(texel - step, before);
  bool hasAfter = depthAt(texel + step, after);
  if (!hasBefore && !hasAfter)
  {
    return false;
  }
  bool useAfter = hasAfter && (!hasBefore || abs(after - depth) <= abs(depth - before));
  tangent = useAfter ? positionAt(texel + step, after) - center
                     : center - positionAt(texel - step, before);
  return true;
}

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(windowDepth, 0)));
  float depth;
  vec3 normal = vec3(0.0); // "unknown": AO skips the pixel
  float depthCode = projectionParallel == 1 ? 1e30 : 0.0;
  if (depthAt(texel, depth))
  {
    depthCode = postfxDepthCode(depth);
    vec3 center = positionAt(texel, depth);
    vec3 du, dv;
    if (tangentAlong(texel, ivec2(1, 0), depth, center, du) &&
      tangentAlong(texel, ivec2(0, 1), depth, center, dv))
    {
      vec3 n = cross(du, dv);
      if (dot(n, n) > 0.0)
      {
        n = normalize(n);
        // Toward the viewer: the eye is at the origin (perspective) or +z (parallel).
        vec3 toEye = projectionParallel == 1 ? vec3(0.0, 0.0, 1.0) : -center;
        normal = dot(n, toEye) < 0.0 ? -n : n;
      }
    }
  }
  // The outputs match the G-buffer's attachments; the color (0) is not drawn.
  gl_FragData[0] = vec4(0.0);
  gl_FragData[1] = vec4(normal, 0.0);
  gl_FragData[2] = vec4(depthCode);
}
