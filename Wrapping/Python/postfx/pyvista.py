"""PostFX for PyVista: ambient occlusion, bloom and FXAA on a plotter's renderers.

    import pyvista as pv
    from postfx.pyvista import enable_postfx

    pl = pv.Plotter(shape=(2, 2))
    ...
    enable_postfx(pl)          # every renderer of the plotter
    pl.show()

The passes join PyVista's own render-pass manager (``renderer._render_passes``)
in its ordered list of post passes: first, so that depth of field, blur, FXAA
and SSAA (PyVista's) process the image with AO in it. Every length is in world
units; see docs/python.md.
"""
import math
import warnings
import weakref

try:
    import pyvista
    from pyvista.plotting import render_passes as _pv_render_passes
except ImportError as error:  # pragma: no cover - depends on the environment
    raise ImportError(
        "postfx.pyvista needs PyVista: pip install pyvista "
        "(or pip install 'vtk-postfx[pyvista]')") from error

from . import vtkPostFXBloomPass, vtkPostFXSSAOPass

__all__ = ["enable_postfx", "disable_postfx", "visible_diagonal", "RADIUS_FRACTION"]

# radius=None: this fraction of the diagonal of the renderer's visible bounds.
RADIUS_FRACTION = 0.05

_AO_METHODS = {
    "horizon": vtkPostFXSSAOPass.Horizon,
    "hemisphere": vtkPostFXSSAOPass.Hemisphere,
    "crytek": vtkPostFXSSAOPass.Crytek,
    "depth": vtkPostFXSSAOPass.DepthOnly,
}
_QUALITIES = {
    "low": vtkPostFXSSAOPass.Low,
    "medium": vtkPostFXSSAOPass.Medium,
    "high": vtkPostFXSSAOPass.High,
    "ultra": vtkPostFXSSAOPass.Ultra,
}
_PASS_NAMES = ("vtkPostFXSSAOPass", "vtkPostFXBloomPass")
# renderer -> _State; weak, so that a closed plotter's renderers can go.
_STATES = weakref.WeakKeyDictionary()


def _register_pass_order():
    """Put the PostFX passes first among PyVista's post passes (AO, then bloom)."""
    order = getattr(_pv_render_passes, "POST_PASS", None)
    manager = getattr(_pv_render_passes, "RenderPasses", None)
    if not isinstance(order, list) or not all(
            hasattr(manager, name) for name in ("_add_pass", "_remove_pass")):
        raise ImportError(
            "postfx.pyvista needs PyVista's ordered render passes "
            "(pyvista >= 0.44); this is pyvista %s" % pyvista.__version__)
    for index, name in enumerate(_PASS_NAMES):
        if name not in order:
            order.insert(index, name)


_register_pass_order()


class _State:
    """What enable_postfx added to one renderer, to undo it exactly."""

    def __init__(self):
        self.ao = None
        self.bloom = None
        self.fxaa_set = False
        self.observer = None
        self.auto_radius = False
        self.warned = False


def _renderers(plotter_or_renderer):
    if isinstance(plotter_or_renderer, pyvista.Renderer):
        return [plotter_or_renderer]
    renderers = getattr(plotter_or_renderer, "renderers", None)
    if renderers is None:
        raise TypeError("expected a pyvista.Plotter or pyvista.Renderer, not %s"
                        % type(plotter_or_renderer).__name__)
    return list(renderers)


def _choice(name, value, table):
    if value is None or value is False:
        return None
    key = str(value).lower()
    if key not in table:
        raise ValueError("%s=%r: expected one of %s or None"
                         % (name, value, ", ".join(repr(k) for k in table)))
    return table[key]


def visible_diagonal(renderer):
    """Diagonal of the renderer's visible bounds in world units; 0 if empty."""
    bounds = renderer.ComputeVisiblePropBounds()
    if bounds[0] > bounds[1]:
        return 0.0
    return math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))


def _observe(state, renderer):
    """Before each render: follow the bounds (radius=None), catch a later enable_ssao."""
    def update(caller, event):
        if state.auto_radius:
            diagonal = visible_diagonal(caller)
            if diagonal > 0.0:
                state.ao.SetRadius(RADIUS_FRACTION * diagonal)
        if caller._render_passes._ssao_pass is not None and not state.warned:
            state.warned = True
            warnings.warn("PyVista's enable_ssao() is on with PostFX AO on the same "
                          "renderer: the scene gets both; call disable_ssao() or "
                          "disable_postfx()", RuntimeWarning, stacklevel=2)
    update(renderer, None)
    return renderer.AddObserver("StartEvent", update)


def enable_postfx(plotter_or_renderer, ao="horizon", quality="high", radius=None,
                  bloom=False, fxaa=True, temporal=False, volume_occlusion=0):
    """Turn PostFX on for a renderer, or for every renderer of a plotter.

    ao: 'horizon', 'hemisphere', 'crytek', 'depth', or None for no AO.
    quality: sample counts of 'horizon' and 'hemisphere': 'low' to 'ultra'.
    radius: AO sampling radius in world units; None follows the visible
        bounds (RADIUS_FRACTION of their diagonal, updated each render).
    bloom: add PostFX's bloom (light above display white spreads).
    fxaa: VTK's FXAA after the effects (PostFX's targets are single-sampled).
    temporal: temporal AO (vtkPostFXSSAOPass.SetTemporal): each frame's AO
        blended with the last ones, reprojected; smoother while the camera moves.
    volume_occlusion: rays (0 to 64) of the volumes' own occlusion, traced
        through their opacity (vtkPostFXSSAOPass.SetVolumeOcclusionRays);
        0, the default, is off. Closer to a volume reference on soft volumes;
        meshes near a volume then do not darken it.

    Calling it again replaces the previous settings. Raises RuntimeError if
    PyVista's enable_ssao() or EDL is on for one of the renderers. Returns the
    vtkPostFXSSAOPass of each renderer (None where ao is None).
    """
    method = _choice("ao", ao, _AO_METHODS)
    level = _choice("quality", quality, _QUALITIES)
    if method is not None and level is None:
        raise ValueError("quality=None: expected one of %s" % ", ".join(_QUALITIES))
    if (isinstance(volume_occlusion, bool) or not isinstance(volume_occlusion, int)
            or not 0 <= volume_occlusion <= 64):
        raise ValueError("volume_occlusion=%r: expected a whole number of rays in [0, 64]"
                         % (volume_occlusion,))
    if radius is not None:
        radius = float(radius)
        if not math.isfinite(radius) or radius <= 0.0:
            raise ValueError("radius=%r: expected a positive length in world units "
                             "or None" % radius)
    renderers = _renderers(plotter_or_renderer)
    for renderer in renderers:
        passes = renderer._render_passes
        if method is not None and passes._ssao_pass is not None:
            raise RuntimeError("PyVista's SSAO (enable_ssao) is on for this renderer; "
                               "call disable_ssao() first: PostFX's AO replaces it")
        if method is not None and passes._edl_pass is not None:
            raise RuntimeError("EDL is on for this renderer: PostFX's AO over it would "
                               "see no geometry; call disable_eye_dome_lighting() first")
    for renderer in renderers:
        disable_postfx(renderer)
        state = _State()
        passes = renderer._render_passes
        if method is not None:
            state.ao = vtkPostFXSSAOPass()
            state.ao.SetMethod(method)
            state.ao.SetQuality(level)
            state.ao.SetTemporal(bool(temporal))
            state.ao.SetVolumeOcclusionRays(volume_occlusion)
            state.auto_radius = radius is None
            if radius is not None:
                state.ao.SetRadius(radius)
            state.observer = _observe(state, renderer)
            passes._add_pass(state.ao)
        if bloom:
            state.bloom = vtkPostFXBloomPass()
            passes._add_pass(state.bloom)
        if fxaa and not renderer.GetUseFXAA():
            state.fxaa_set = True
            renderer.SetUseFXAA(True)
        _STATES[renderer] = state
        renderer.Modified()
    return [_STATES[r].ao for r in renderers]


def disable_postfx(plotter_or_renderer):
    """Remove what enable_postfx added; the renderers' GPU resources are freed."""
    for renderer in _renderers(plotter_or_renderer):
        state = _STATES.pop(renderer, None)
        if state is None:
            continue
        passes = renderer._render_passes
        for render_pass in (state.bloom, state.ao):
            if render_pass is not None:
                # PyVista's _remove_pass releases the pass's graphics resources.
                passes._remove_pass(render_pass)
                render_pass.SetDelegatePass(None)
        if state.observer is not None:
            renderer.RemoveObserver(state.observer)
        if state.fxaa_set:
            renderer.SetUseFXAA(False)
        renderer.Modified()
