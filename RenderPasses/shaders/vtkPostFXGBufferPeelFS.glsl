  // PostFX G-buffer, second depth layer (vtkPostFXGBufferPass::SecondViewDepth),
  // before the mapper's clipping and lighting: while the peel is drawn, keep
  // only fragments behind the first layer's surface at this pixel, so the
  // nearest one left is the next surface along the ray. The relative margin
  // is far above float rounding of the same fragment's depth and far below
  // any mesh's thickness; the first layer's background (code 0 or 1e30)
  // peels everything.
  if (postfxPeeling == 1)
  {
    float postfxFirst = texelFetch(postfxFirstLayer, ivec2(gl_FragCoord.xy), 0).r;
    float postfxFirstDepth = postfxParallel == 1 ? postfxFirst : 1.0 / max(postfxFirst, 1e-38);
    if (!(POSTFX_DEPTH_EXPRESSION > postfxFirstDepth * (1.0 + 1e-5)))
    {
      discard;
    }
  }
