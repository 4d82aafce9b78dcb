//VTK::System::Dec
// Half-resolution AO: each half-resolution texel takes the same one of the
// 2x2 full-resolution texels it covers (the lower left), whole: depth and
// normal of one surface, never a blend across a silhouette. The same texel
// everywhere keeps depth affine in screen space on any plane (a uniform
// half-pixel shift), which the AO methods rely on: picking the nearest and
// farthest texel on alternate texels (a checkerboard, as often done) made
// open planes read occluded, their rebuilt depth jagged by half a pixel.
// Run twice, writing the depth, then the normal.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D fullDepth;   // the G-buffer's view depth code (copied as is)
uniform sampler2D fullNormal;  // the G-buffer's normals
uniform int writeNormal;       // 0: write the depth; 1: the normal

void main()
{
  ivec2 fullSize = textureSize(fullDepth, 0);
  ivec2 low = ivec2(texCoord * vec2((fullSize + 1) / 2));
  ivec2 texel = min(2 * low, fullSize - 1);
  gl_FragData[0] = writeNormal == 1 ? texelFetch(fullNormal, texel, 0) : texelFetch(fullDepth, texel, 0);
}
