<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <!-- A RenderView with every RenderView property, plus PostFX's. -->
    <RenderViewProxy name="PostFXRenderView"
                     class="vtkPostFXRenderView"
                     label="Render View (PostFX)"
                     processes="client|renderserver|dataserver"
                     base_proxygroup="views"
                     base_proxyname="RenderView">
      <Documentation short_help="Render view with PostFX ambient occlusion and bloom.">
        A render view whose ambient occlusion and bloom run on the image composited
        from all ranks, so the result does not depend on how many ranks drew it.
      </Documentation>

      <IntVectorProperty name="PostFXAmbientOcclusion"
                         command="SetPostFXAmbientOcclusion"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Ambient occlusion on or off.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PostFXAOMethod"
                         command="SetPostFXAOMethod"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Crytek" />
          <Entry value="1" text="DepthOnly" />
          <Entry value="2" text="Hemisphere" />
          <Entry value="3" text="Horizon" />
        </EnumerationDomain>
        <Documentation>The AO method (docs/algorithms.md).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PostFXAOQuality"
                         command="SetPostFXAOQuality"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Low" />
          <Entry value="1" text="Medium" />
          <Entry value="2" text="High" />
          <Entry value="3" text="Ultra" />
        </EnumerationDomain>
        <Documentation>Sample counts of Hemisphere and Horizon.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PostFXAORadius"
                            command="SetPostFXAORadius"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          AO radius in world units; 0 = automatic: 0.05 x the diagonal of the visible
          data's bounds.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PostFXAOIntensity"
                            command="SetPostFXAOIntensity"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>AO strength (1: as computed).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PostFXAOTemporal"
                         command="SetPostFXAOTemporal"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Temporal AO: each frame's occlusion blended with the last ones, reprojected
          with the camera (smoother while the camera moves).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PostFXBloom"
                         command="SetPostFXBloom"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Bloom on or off.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PostFXBloomThreshold"
                            command="SetPostFXBloomThreshold"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Brightness above which colors bloom.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PostFXBloomStrength"
                            command="SetPostFXBloomStrength"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Bloom strength.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="PostFX">
        <Property name="PostFXAmbientOcclusion" />
        <Property name="PostFXAOMethod" />
        <Property name="PostFXAOQuality" />
        <Property name="PostFXAORadius" />
        <Property name="PostFXAOIntensity" />
        <Property name="PostFXAOTemporal" />
        <Property name="PostFXBloom" />
        <Property name="PostFXBloomThreshold" />
        <Property name="PostFXBloomStrength" />
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
