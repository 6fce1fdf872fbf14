"""The precomputed form of an explorer, for the static book: every state computed when the page executes.

Examples
--------
>>> from gbcore.views.widgets.static import Axis
>>> a = Axis("supply_pressure", "P̄s", (2.0, 5.0, 10.0))
>>> a.keyword, a.values
('supply_pressure', (2.0, 5.0, 10.0))
"""
from __future__ import annotations

import functools
import html
import io
from dataclasses import dataclass
from itertools import product

import ipywidgets as w
from ipywidgets.widgets.widget_string import HTMLStyle as _HTMLStyle

from ...theory.cache import disk_cached
from ..plotting.style import reader_label
from .live import _STYLE

#: resolution of a precomputed figure: the explorers' figures are 7 in wide, the text column 672 px
STATIC_DPI = 96
#: colours of a precomputed figure's PNG palette (quantised: a quarter of the bytes, no visible change)
STATIC_COLOURS = 64


@dataclass(frozen=True)
class Axis:
    """One control of a :class:`StaticExplorer`: a keyword of the view function and the values the page holds.

    Parameters
    ----------
    keyword : str
        The keyword of the view function the control sets.
    description : str
        The control's label (as the live explorer's).
    values : tuple
        The values the page holds, in the order the control offers them.
    fmt : str
        Format of a number in the control's readout (``format(value, fmt)``; a text value is shown as it
        is), unless ``labels`` are given.
    labels : tuple, optional
        The readout of each value (default: formatted by ``fmt``).
    kind : str
        ``"slider"`` (an ``ipywidgets.SelectionSlider``) or ``"dropdown"``.

    Examples
    --------
    >>> a = Axis("eccentricity", "eccentricity ε₀", (0.05, 0.1, 0.2), ".2f")
    >>> a.readouts(), a.index(0.1)
    (('0.05', '0.10', '0.20'), 1)
    >>> Axis("material", "O-ring", ("viton 60", "nitrile 60"), kind="dropdown").readouts()
    ('Viton 60', 'nitrile 60')

    A value the page does not hold is refused:

    >>> a.index(0.3)
    Traceback (most recent call last):
    ...
    ValueError: eccentricity = 0.3 is not among the precomputed values (0.05, 0.1, 0.2)
    """

    keyword: str
    description: str
    values: tuple
    fmt: str = "g"
    labels: tuple | None = None
    kind: str = "slider"

    def __post_init__(self):
        if not self.values:
            raise ValueError(f"axis {self.keyword}: no values")
        if len(set(self.values)) != len(self.values):
            raise ValueError(f"axis {self.keyword}: repeated values {self.values}")
        if self.labels is not None and len(self.labels) != len(self.values):
            raise ValueError(f"axis {self.keyword}: {len(self.labels)} labels for {len(self.values)} values")
        if self.kind not in ("slider", "dropdown"):
            raise ValueError(f"axis {self.keyword}: kind must be 'slider' or 'dropdown', not {self.kind!r}")

    def readouts(self) -> tuple:
        """The text shown for each value (a name as a reader spells it: ``"viton 60"`` shows as Viton 60)."""
        if self.labels is not None:
            return tuple(self.labels)
        return tuple(reader_label(v) if isinstance(v, str) else format(v, self.fmt) for v in self.values)

    def index(self, value) -> int:
        """The position of ``value`` among the values (a ValueError if the page does not hold it)."""
        for i, v in enumerate(self.values):
            if v == value or (isinstance(v, float) and isinstance(value, (int, float))
                              and abs(v - value) <= 1e-12 * max(1.0, abs(v))):
                return i
        raise ValueError(f"{self.keyword} = {value!r} is not among the precomputed values {self.values}")


@dataclass(frozen=True)
class State:
    """One precomputed setting of an explorer: its figure, its key numbers and its message.

    Attributes
    ----------
    values : dict
        Keyword of the view function -> value (the whole setting, fixed keywords included).
    png : bytes
        The figure (PNG, palette of ``STATIC_COLOURS``); empty when the setting has no solution.
    summary : str
        The view's ``summary()`` (what the explorer prints); empty when the setting has no solution.
    message : str
        The view's ``message``, or why the setting has no solution, or "".

    Examples
    --------
    :func:`compute_state` makes one; a setting with no solution has a message and no figure:

    >>> from gbcore.views import explore
    >>> from gbcore.views.plotting.stability import plot_stability_explorer
    >>> state = compute_state(explore.stability_view, plot_stability_explorer,
    ...                       {"supply_pressure": 1.0, "compressibility": 0.2})
    >>> state.png, state.summary, state.values
    (b'', '', {'compressibility': 0.2, 'supply_pressure': 1.0})
    >>> state.message
    'No solution for this setting: compressibility Λ must be a number in [0.3, 10]; got 0.2'
    """

    values: dict
    png: bytes
    summary: str
    message: str


@functools.cache
def _shared_renderer_canvas():
    """An Agg canvas class that draws on one renderer per pixel size and resolution, kept for the process.

    matplotlib keeps what it has measured of a text (its extent; the layout of a
    mathtext string such as a tick label ``$\\mathdefault{0.5}$``) per renderer,
    and a new canvas makes a new renderer: drawn each on its own canvas, the
    states of an explorer measured and parsed the same tick labels again, state
    after state.  A renderer holds no state of a figure between draws (the
    canvas clears its pixels before drawing), so the pixels are the same.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg

    renderers = {}

    class SharedRendererCanvas(FigureCanvasAgg):
        def get_renderer(self):
            key = (*self.get_width_height(physical=True), self.figure.dpi)   # as FigureCanvasAgg keys its own
            if key not in renderers:
                renderers[key] = RendererAgg(*key)
            self.renderer = renderers[key]
            return self.renderer

    return SharedRendererCanvas


def quantised_png(fig, dpi: int = STATIC_DPI, colours: int = STATIC_COLOURS) -> bytes:
    """The figure as a palette PNG of ``colours`` colours (maximum-coverage palette, no dithering; deterministic), and closed.

    The figure is drawn once, on an Agg canvas, and its pixels quantised as
    they are.  (``savefig`` of a figure with a layout engine draws it twice,
    the first time only to lay it out, and encodes a PNG that would be decoded
    again here: the pixels are the same, byte for byte, at 80 % of the time.)
    The canvas draws on a renderer shared by every figure of the same size
    drawn in the process, which keeps the measured extents of their texts
    (the same pixels again, in about 90 % of the time of a new renderer per figure).

    Examples
    --------
    >>> import io
    >>> import matplotlib.pyplot as plt
    >>> from PIL import Image
    >>> fig, ax = plt.subplots(figsize=(2, 1))
    >>> png = quantised_png(fig, dpi=50)
    >>> image = Image.open(io.BytesIO(png))
    >>> image.mode, image.size, plt.fignum_exists(fig.number)
    ('P', (100, 50), False)
    """
    import matplotlib.pyplot as plt
    import numpy as np
    from PIL import Image

    plt.close(fig)
    fig.set_dpi(dpi)
    canvas = _shared_renderer_canvas()(fig)
    canvas.draw()
    return palette_png(Image.fromarray(np.asarray(canvas.buffer_rgba())).convert("RGB"), colours)


def palette_png(image, colours: int = STATIC_COLOURS) -> bytes:
    """An RGB ``PIL.Image`` as a palette PNG of ``colours`` colours (maximum-coverage palette, no dithering).

    Examples
    --------
    A white image with a red half: two colours, one palette entry each:

    >>> import io
    >>> from PIL import Image
    >>> image = Image.new("RGB", (4, 2), "white")
    >>> image.paste((255, 0, 0), (0, 0, 2, 2))
    >>> png = palette_png(image, colours=4)
    >>> out = Image.open(io.BytesIO(png))
    >>> out.mode, sorted(count for count, _ in out.getcolors())
    ('P', [4, 4])
    """
    from PIL import Image

    palette = image.quantize(colors=colours, method=Image.Quantize.MAXCOVERAGE, dither=Image.Dither.NONE)
    out = io.BytesIO()
    palette.save(out, format="PNG", optimize=True)
    return out.getvalue()


def _versions() -> tuple:
    import matplotlib
    import PIL

    return matplotlib.__version__, PIL.__version__


@disk_cached("explorer-state")
def _cached_state(view, draw, values: tuple, dpi: int, colours: int, versions: tuple) -> State:
    kw = dict(values)
    try:
        v = view(**kw)
    except ValueError as exc:        # gbcore's "no solution" / out-of-range errors: said in the page
        return State(kw, b"", "", f"No solution for this setting: {exc}")
    return State(kw, quantised_png(draw(v), dpi, colours), v.summary(), v.message)


def compute_state(view, draw, values: dict, dpi: int = STATIC_DPI, colours: int = STATIC_COLOURS) -> State:
    """The figure, numbers and message of ``view(**values)`` drawn by ``draw``, once per code version.

    Cached on disk by :func:`gbcore.theory.cache.disk_cached` (the key holds
    gbcore's source hash, the setting, the resolution and the versions of
    matplotlib and Pillow, so a cached state is never stale).  A ``ValueError``
    of the view (a setting with no solution) gives a state with that message and
    no figure; any other error propagates (the page must not be built on it).

    Parameters
    ----------
    view, draw : callable
        As for :class:`Explorer` (module-level functions, so that they pickle by name).
    values : dict
        The keywords of ``view``.
    dpi, colours : int
        Resolution and palette size of the PNG.

    Returns
    -------
    State

    Examples
    --------
    One setting of the O-ring explorer:

    >>> from gbcore.views import explore
    >>> from gbcore.views.plotting.orings import plot_oring_test
    >>> state = compute_state(explore.oring_test_view, plot_oring_test,
    ...                       {"material": "nitrile 60", "loading_weight_lbf": 10.0})
    >>> state.png[:4], state.summary.splitlines()[0], state.message
    (b'\\x89PNG', 'natural frequency fₙ (c/s): 80.11', '')
    """
    return _cached_state(view, draw, tuple(sorted(values.items())), int(dpi), int(colours), _versions())


class StaticExplorer(w.VBox):
    """An explorer that answers without a kernel: every combination of a few values of two or three controls, precomputed.

    Each :class:`Axis` becomes a control (an ``ipywidgets.SelectionSlider`` or
    ``Dropdown``).  The states sit in nested ``ipywidgets.Stack`` widgets, one
    level per axis, each level's ``selected_index`` linked in the browser to
    its control's ``index`` by ``ipywidgets.jsdlink``; a leaf holds one
    state's message, figure (``Image``) and numbers (``HTML``, the same
    ``<pre class="gbcore-numbers">`` as :class:`Explorer`).  So in a page
    rendered from the saved widget state (the static book) moving a control
    shows gbcore's figure and numbers for the new setting.

    Parameters
    ----------
    axes : sequence of Axis
        The controls, outermost first (one, two or three).
    view, draw : callable
        As for :class:`Explorer`; every state is :func:`compute_state` of them.
    title : str
        One line above the controls.
    fixed : dict, optional
        The other keywords of ``view``, held at one value on this page.
    fixed_labels : dict, optional
        Keyword -> readable ``"name = value"`` for the line listing the fixed controls.
    start : dict, optional
        Keyword -> the value each control opens at (default: its first value).
    live_hint : str
        What the live explorer adds, for the line under the title.

    Attributes
    ----------
    controls : dict
        Keyword -> control widget.
    states : dict
        Tuple of value indices (one per axis) -> :class:`State`.
    leaves : dict
        Tuple of value indices -> the leaf widget (``VBox`` of status, image, numbers) of that state.
    links : list
        The ``jsdlink`` objects (control ``index`` -> stack ``selected_index``).
    note : ipywidgets.HTML
        The line saying how many states the page holds and that ``make live`` or Jupyter gives any value.

    Examples
    --------
    The O-ring explorer at two loading weights, the O-ring held:

    >>> from gbcore.views import explore
    >>> from gbcore.views.plotting.orings import plot_oring_test
    >>> axis = Axis("loading_weight_lbf", "loading weight, lbf", (5.0, 10.0), ".1f")
    >>> ex = StaticExplorer([axis], explore.oring_test_view, plot_oring_test, "O-ring test",
    ...                     fixed={"material": "nitrile 60"}, start={"loading_weight_lbf": 10.0})
    >>> ex.n_states, ex.controls["loading_weight_lbf"].options
    (2, (('5.0', 0), ('10.0', 1)))

    Moving the control selects the other precomputed state (in the page, the links do it):

    >>> ex.controls["loading_weight_lbf"].index = 0
    >>> ex.shown().values, explore.parse_summary(ex.summary)["natural frequency fₙ (c/s)"]
    ({'loading_weight_lbf': 5.0, 'material': 'nitrile 60'}, '115.30')
    """

    def __init__(self, axes, view, draw, title: str = "", fixed: dict | None = None,
                 fixed_labels: dict | None = None, start: dict | None = None,
                 live_hint: str = "any value"):
        self.axes = tuple(axes)
        if not 1 <= len(self.axes) <= 3:
            raise ValueError(f"a static explorer takes one to three axes, not {len(self.axes)}")
        self.fixed = dict(fixed or {})
        start = dict(start or {})
        clash = set(self.fixed) & {a.keyword for a in self.axes}
        if clash:
            raise ValueError(f"keywords both fixed and on an axis: {sorted(clash)}")
        first = tuple(a.index(start[a.keyword]) if a.keyword in start else 0 for a in self.axes)
        self.states = {}
        for idx in product(*(range(len(a.values)) for a in self.axes)):
            values = dict(self.fixed, **{a.keyword: a.values[i] for a, i in zip(self.axes, idx)})
            self.states[idx] = compute_state(view, draw, values)
        self.controls = {a.keyword: self._control(a, i) for a, i in zip(self.axes, first)}
        self._shared = {"box": w.Layout(), "html": _HTMLStyle(),
                        "image": w.Layout(max_width="100%", height="auto", align_self="flex-start")}
        self.leaves = {idx: self._leaf(s) for idx, s in self.states.items()}
        self.links = []
        self.stack = self._stack((), first)

        sizes = (" × ".join(str(len(a.values)) for a in self.axes) + " values of "
                 + " and ".join(a.description for a in self.axes))
        self.note = w.HTML(
            f"<i>This page holds {len(self.states)} precomputed states ({html.escape(sizes)}), computed by "
            "gbcore when the book was built; the controls switch between them in the page. "
            f"<code>make live</code> or the notebook in Jupyter gives {html.escape(live_hint)}.</i>")
        self.note.add_class("gbcore-mode")
        head = [w.HTML(f"<b>{html.escape(title)}</b>")] if title else []
        head.append(self.note)
        rows = [w.HBox(list(self.controls.values()))]
        if fixed_labels:
            fixed_line = w.HTML("Held fixed on this page: " + html.escape(", ".join(fixed_labels.values())) + ".")
            fixed_line.add_class("gbcore-fixed")
            rows.append(fixed_line)
        super().__init__(head + rows + [self.stack], layout=w.Layout(border="1px solid #ccc", padding="6px"))
        self.add_class("gbcore-explorer")
        self.add_class("gbcore-static")

    @property
    def n_states(self) -> int:
        """How many states the page holds."""
        return len(self.states)

    @staticmethod
    def _control(axis: Axis, index: int):
        options = list(zip(axis.readouts(), range(len(axis.values))))
        if axis.kind == "dropdown":
            c = w.Dropdown(options=options, index=index, description=axis.description, style=_STYLE,
                           layout=w.Layout(width="320px"))
        else:
            c = w.SelectionSlider(options=options, index=index, description=axis.description,
                                  continuous_update=True, style=_STYLE, layout=w.Layout(width="320px"))
        return c

    def _leaf(self, state: State) -> w.VBox:
        # one Layout and one style shared by all the leaves: the page saves each model once, not once per state
        shared = self._shared
        status = w.HTML("" if not state.message else
                        f"<div class='gbcore-message' style='color:#a00000'>{html.escape(state.message)}</div>",
                        layout=shared["box"], style=shared["html"])
        status.add_class("gbcore-status")
        image = w.Image(value=state.png, format="png", layout=shared["image"])
        numbers = w.HTML(f"<pre class='gbcore-numbers'>{html.escape(state.summary)}</pre>" if state.summary else "",
                         layout=shared["box"], style=shared["html"])
        numbers.add_class("gbcore-numbers")
        return w.VBox([status, image, numbers], layout=shared["box"])

    def _stack(self, prefix: tuple, first: tuple):
        """The Stack of the axis after ``prefix`` (a leaf when every axis is chosen), linked to its control."""
        level = len(prefix)
        if level == len(self.axes):
            return self.leaves[prefix]
        axis = self.axes[level]
        children = [self._stack(prefix + (i,), first) for i in range(len(axis.values))]
        stack = w.Stack(children=children, selected_index=first[level], layout=self._shared["box"])
        self.links.append(w.jsdlink((self.controls[axis.keyword], "index"), (stack, "selected_index")))
        return stack

    def shown(self) -> State:
        """The state the page shows for the controls' current indices (what the links select)."""
        return self.states[tuple(c.index for c in self.controls.values())]

    def leaf_of(self, **values) -> w.VBox:
        """The leaf widget of a setting of the axes (by keyword and value), found by walking the stacks."""
        node = self.stack
        for a in self.axes:
            node = node.children[a.index(values[a.keyword])]
        return node

    @property
    def summary(self) -> str:
        """The key numbers of the state shown (plain text)."""
        return self.shown().summary
