"""Renders the background cases of the rank-equality test with pvbatch (serial
or under mpiexec).

Usage: scripts/pvbatch.sh [-np N] --dr render_background.py OUTPUT_DIR

--dr (pvbatch's --disable-registry): the palette's background is set here,
and pvbatch would otherwise save it in the user's settings
(~/.config/ParaView/ParaView-UserSettings.json) at exit, and every later
ParaView run would start with it. Without --dr the script puts the palette's
color back before it ends.

The scene of render_scene.py in a PostFXRenderView (AO on, FXAA as the view
defaults), over backgrounds 8 bits cannot hold exactly. Writes, for N ranks,
OUTPUT_DIR/np<N>-bg-<case>.png:
  flat         Background (0.1, 0.33, 0.77), the palette not used
  issue        Background (0.1, 0.1, 0.12), the color of the report
  palette      the color palette's background (0.77, 0.1, 0.33); the view's
               Background is set to another color, which must not show
  transparent  SaveScreenshot(..., TransparentBackground=1) (RGBA)
  mask         the same, AO and FXAA off: alpha 255 exactly where geometry
               covers the pixel, 0 elsewhere (the geometry mask)
BACKGROUNDS below is what compare_ranks.py --background checks them against.
"""
import os
import sys

# case: (the view's Background, the palette's BackgroundColor, the palette used)
BACKGROUNDS = {
    'flat': ((0.1, 0.33, 0.77), None, False),
    'issue': ((0.1, 0.1, 0.12), None, False),
    'palette': ((0.9, 0.9, 0.9), (0.77, 0.1, 0.33), True),
}

if __name__ == '__main__':
    # Here, so that compare_ranks.py (no ParaView) can import BACKGROUNDS.
    from paraview.simple import *
    from paraview import servermanager

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import render_scene

    output = sys.argv[1]
    os.makedirs(output, exist_ok=True)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    size = render_scene.SIZE
    view = render_scene.setup(CreateView('PostFXRenderView'), render_scene.build())
    palette = GetSettingsProxy('ColorPalette')
    user_palette_color = list(palette.Background)

    def save(name, **options):
        Render(view)
        SaveScreenshot(os.path.join(output, 'np%d-bg-%s.png' % (ranks, name)), view,
                       ImageResolution=size, **options)

    for name, (background, palette_color, use_palette) in BACKGROUNDS.items():
        if palette_color is not None:
            palette.Background = palette_color  # the property BackgroundColor
        view.UseColorPaletteForBackground = int(use_palette)
        view.Background = background
        save(name)
    view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUNDS['flat'][0]
    save('transparent', TransparentBackground=1)
    view.PostFXAmbientOcclusion = 0
    view.UseFXAA = 0
    save('mask', TransparentBackground=1)
    Delete(view)
    palette.Background = user_palette_color
    print('render_background: %d rank(s), images in %s' % (ranks, output))
