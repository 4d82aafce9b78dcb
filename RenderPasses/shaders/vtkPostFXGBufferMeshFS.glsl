  // PostFX G-buffer, after the mapper's lighting: the fragment's view-space
  // unit normal into color attachment 1 (a zero vector means "no normal here")
  // and its view depth code into attachment 2. Alpha is always 1 because VTK
  // keeps blending enabled for opaque geometry.
  {
    vec3 postfxNormal = POSTFX_NORMAL_EXPRESSION;
    // Derivative normals have no fixed orientation: make them face the viewer.
    vec3 postfxToEye = postfxParallel == 1 ? vec3(0.0, 0.0, 1.0) : -POSTFX_POSITION_EXPRESSION;
    if (dot(postfxNormal, postfxToEye) < 0.0 && POSTFX_FLIP_TO_VIEWER)
    {
      postfxNormal = -postfxNormal;
    }
    float postfxLength = length(postfxNormal);
    gl_FragData[1] = postfxLength > 1e-20 ? vec4(postfxNormal / postfxLength, 1.0)
                                        : vec4(0.0, 0.0, 0.0, 1.0);
    gl_FragData[2] = vec4(postfxDepthCode(POSTFX_DEPTH_EXPRESSION), 0.0, 0.0, 1.0);
  }
