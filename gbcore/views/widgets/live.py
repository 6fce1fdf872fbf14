"""The live form of an explorer: controls that recompute the figure and the numbers with gbcore.

Examples
--------
>>> from gbcore.views.widgets.live import dropdown, log_slider
>>> choice = dropdown("support", ["viton 60", "nitrile 60"], "viton 60")
>>> log_slider("K̄p", 10.0, -1.0, 2.0).value, choice.value
(10.0, 'viton 60')
"""
from __future__ import annotations

import html
import io
import time

import ipywidgets as w

#: a recomputation lasting longer than this shows the busy indicator (seconds)
BUSY_AFTER_S = 1.0

#: the line under a live explorer's title
LIVE_NOTE = ("<i>Live: every control recomputes the figure and the numbers with gbcore, at any value "
             "(the costly ones when released).</i>")

_BUSY_HTML = (
    "<style>@keyframes gbcore-busy-show {{ to {{ visibility: visible; }} }}"
    ".gbcore-busy {{ visibility: hidden; animation: gbcore-busy-show 0s linear {delay:g}s forwards;"
    " color: #8a5a00; font-weight: bold; }}</style>"
    "<span class='gbcore-busy' data-state='busy'>&#8987; computing … (this setting takes a while)</span>"
)


def figure_png(fig, dpi: int = 100) -> bytes:
    """The figure as PNG bytes (and closed, so a notebook does not display it a second time).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(2, 1))
    >>> png = figure_png(fig, dpi=50)
    >>> png[:8], plt.fignum_exists(fig.number)
    (b'\\x89PNG\\r\\n\\x1a\\n', False)
    """
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return buf.getvalue()


class Explorer(w.VBox):
    """Controls, figure, key numbers and status of one explorer (an ``ipywidgets.VBox``).

    Parameters
    ----------
    controls : dict
        Keyword of the view function -> control widget (its ``value`` is passed on).
    view : callable
        ``view(**values)`` -> a view of :mod:`gbcore.views.explore` (with ``summary()`` and ``message``).
    draw : callable
        ``draw(view)`` -> a matplotlib figure (a :mod:`gbcore.views.plotting` function).
    title : str
        One line above the controls.
    note : str
        A line under the title saying how the explorer works here (HTML; default ``LIVE_NOTE``).

    Attributes
    ----------
    image : ipywidgets.Image
        The figure (PNG).
    numbers : ipywidgets.HTML
        The key numbers, ``label: value`` lines inside ``<pre class="gbcore-numbers">``.
    status : ipywidgets.HTML
        Busy indicator while recomputing; afterwards a message when the setting has no solution, else empty.
    current : view or None
        The last view computed (None when the last setting raised).
    message : str
        The last message shown ("" if none).
    elapsed_s : float
        Wall time of the last recomputation (not displayed).

    Examples
    --------
    A one-control explorer of the O-ring test: moving the control recomputes the view and redraws:

    >>> from gbcore.views import explore
    >>> from gbcore.views.plotting.orings import plot_oring_test
    >>> ex = Explorer({"noise": slider("reading noise", 0.03, 0.0, 0.2, 0.01)}, explore.oring_test_view,
    ...               plot_oring_test, "O-ring test")
    >>> ex.values(), explore.parse_summary(ex.summary)["c by energy, eq. 5.1.2 (lbf s/in)"]
    ({'noise': 0.03}, '6.693')
    >>> ex.controls["noise"].value = 0.2
    >>> ex.n_updates, explore.parse_summary(ex.summary)["c by energy, eq. 5.1.2 (lbf s/in)"], ex.message
    (2, '5.597', '')
    """

    def __init__(self, controls: dict, view, draw, title: str = "", note: str | None = None):
        self.controls = dict(controls)
        self._view, self._draw = view, draw
        self.image = w.Image(format="png", layout=w.Layout(max_width="100%", height="auto", align_self="flex-start"))
        self.numbers = w.HTML()
        self.status = w.HTML()
        self.current = None
        self.message = ""
        self.elapsed_s = 0.0
        self.n_updates = 0
        head = [w.HTML(f"<b>{html.escape(title)}</b>")] if title else []
        self.note = w.HTML(LIVE_NOTE if note is None else note)
        self.note.add_class("gbcore-mode")
        head.append(self.note)
        boxes = [w.HBox(list(self.controls.values())[i:i + 3]) for i in range(0, len(self.controls), 3)]
        super().__init__(head + boxes + [self.status, self.image, self.numbers],
                         layout=w.Layout(border="1px solid #ccc", padding="6px"))
        self.add_class("gbcore-explorer")
        self.numbers.add_class("gbcore-numbers")
        self.status.add_class("gbcore-status")
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.update()

    def values(self) -> dict:
        """The current control values, by keyword of the view function."""
        return {k: c.value for k, c in self.controls.items()}

    def _on_change(self, _change):
        self.update()

    def set_busy(self) -> None:
        """Put the busy indicator in the status line (visible once ``BUSY_AFTER_S`` has passed)."""
        self.status.value = _BUSY_HTML.format(delay=BUSY_AFTER_S)

    def _show_message(self, text: str) -> None:
        self.message = text
        self.status.value = ("" if not text else
                             "<div class='gbcore-message' style='color:#a00000'>"
                             f"{html.escape(text)}</div>")

    def update(self) -> None:
        """Recompute the view from the controls and redraw; a setting with no solution gives a message."""
        t0 = time.perf_counter()
        self.set_busy()
        try:
            view = self._view(**self.values())
            png = figure_png(self._draw(view))
        except ValueError as exc:      # gbcore's "no solution" / out-of-range errors, never a traceback
            self.current = None
            self.numbers.value = ""
            self._show_message(f"No solution for this setting (the figure is that of the last one): {exc}")
        except Exception as exc:       # anything else is a bug, but the reader gets a message, not a traceback
            self.current = None
            self.numbers.value = ""
            self._show_message(f"Unexpected error for this setting ({type(exc).__name__}: {exc}); "
                               "please report it with the values of the controls")
        else:
            self.current = view
            self.image.value = png
            self.numbers.value = f"<pre class='gbcore-numbers'>{html.escape(view.summary())}</pre>"
            self._show_message(view.message)
        self.elapsed_s = time.perf_counter() - t0
        self.n_updates += 1

    @property
    def summary(self) -> str:
        """The key numbers as plain text (what ``numbers`` shows)."""
        return html.unescape(self.numbers.value.removeprefix("<pre class='gbcore-numbers'>")
                             .removesuffix("</pre>"))


_STYLE = {"description_width": "initial"}


def slider(description: str, value: float, low: float, high: float, step: float, fmt: str = ".2f",
           costly: bool = True) -> w.FloatSlider:
    """A float slider in the explorers' style; ``costly`` sliders update only on release.

    Examples
    --------
    >>> s = slider("L/D", 1.0, 0.5, 2.0, 0.25, ".2f")
    >>> s.value, (s.min, s.max), s.readout_format, s.continuous_update
    (1.0, (0.5, 2.0), '.2f', False)
    >>> slider("ε₀", 0.1, 0.05, 0.8, 0.05, costly=False).continuous_update
    True
    """
    return w.FloatSlider(value=value, min=low, max=high, step=step, description=description,
                         readout_format=fmt, continuous_update=not costly, style=_STYLE,
                         layout=w.Layout(width="320px"))


def log_slider(description: str, value: float, low_exp: float, high_exp: float, step: float = 0.05,
               fmt: str = ".4g", costly: bool = True) -> w.FloatLogSlider:
    """A base-10 log slider (exponents ``low_exp`` to ``high_exp``); ``costly`` ones update only on release.

    Examples
    --------
    K̄p from 0.1 to 100, opening at 10:

    >>> s = log_slider("K̄p", 10.0, -1.0, 2.0)
    >>> s.value, (s.min, s.max), s.base, s.readout_format
    (10.0, (-1.0, 2.0), 10.0, '.4g')
    """
    return w.FloatLogSlider(value=value, base=10.0, min=low_exp, max=high_exp, step=step,
                            description=description, readout_format=fmt, continuous_update=not costly,
                            style=_STYLE, layout=w.Layout(width="320px"))


def selection(description: str, options, value, costly: bool = True) -> w.SelectionSlider:
    """A slider over a few listed values; ``costly`` ones update only on release.

    Examples
    --------
    >>> s = selection("supply pressure P̄s", (1.0, 2.0, 5.0), 2.0)
    >>> s.options, s.value, s.index
    ((1.0, 2.0, 5.0), 2.0, 1)
    """
    return w.SelectionSlider(options=list(options), value=value, description=description,
                             continuous_update=not costly, style=_STYLE, layout=w.Layout(width="320px"))


def dropdown(description: str, options, value) -> w.Dropdown:
    """A drop-down list (changes once per choice, so never continuous); a name shows as a reader spells it.

    Examples
    --------
    >>> d = dropdown("support", ["viton 60", "nitrile 60"], "viton 60")
    >>> d.options, d.value, d.label
    ((('Viton 60', 'viton 60'), ('nitrile 60', 'nitrile 60')), 'viton 60', 'Viton 60')
    """
    from ..plotting.style import reader_label

    labelled = [(reader_label(o), o) if isinstance(o, str) else o for o in options]
    return w.Dropdown(options=labelled, value=value, description=description, style=_STYLE,
                      layout=w.Layout(width="320px"))
