// PostFX G-buffer: the stored view depth. d is the distance in front of the
// camera; perspective cameras store 1/d and parallel ones d, both affine in
// screen space on a plane (so filtered lookups are exact there) and both
// keeping float32's relative precision at any near/far ratio.
uniform int postfxParallel;
uniform vec2 postfxDepthTerms; // vtkPostFXMath::Projection DepthA, DepthB

float postfxDepthCode(float viewDepth)
{
  return postfxParallel == 1 ? viewDepth : 1.0 / viewDepth;
}

// Fallback for shaders without a view-space position: invert the projection
// (exact enough for ordinary near/far ratios).
float postfxViewDepthFromWindow(float windowDepth)
{
  float ndcZ = 2.0 * windowDepth - 1.0;
  return postfxParallel == 1 ? (postfxDepthTerms.y - ndcZ) / postfxDepthTerms.x
                             : postfxDepthTerms.y / (postfxDepthTerms.x + ndcZ);
}
