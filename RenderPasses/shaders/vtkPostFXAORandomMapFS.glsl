// The seed's random vectors, shared by Crytek and DepthOnly: a 4x4 map of unit
// vectors tiled over the AO target. From frame to frame (progressive mode) the
// vector turns by the golden angle sequence (R1), so an average of frames is
// the seed estimator averaged over rotations, its own randomisation; frame 0
// is the seed's.
uniform sampler2D randomMap;
uniform vec2 randomTiling; // AO target size / random map size

vec2 randomVectorAt(vec2 outputUV)
{
  float turn = 2.0 * PI * fract(float(frameIndex) * R1);
  return mat2(cos(turn), sin(turn), -sin(turn), cos(turn)) *
    texture(randomMap, outputUV * randomTiling).xy;
}
