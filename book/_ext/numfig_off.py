"""Sphinx numbers no figure: each caption carries its own number (the thesis' "Fig. 3.4.8", the book's "Figure B.3").

Jupyter Book's LaTeX support (sphinx_jupyterbook_latex) sets ``numfig = True`` on every build, for the HTML as
well as the LaTeX one, whatever ``_config.yml`` says; the pages then show a book-wide "Fig. 15" in front of the
thesis' own number.  This handler runs after it and turns the numbering off again.
"""


def _numfig_off(app, config) -> None:
    config.numfig = False


def setup(app):
    # (priority 900: after sphinx_jupyterbook_latex's handler, at the default 500)
    app.connect("config-inited", _numfig_off, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
