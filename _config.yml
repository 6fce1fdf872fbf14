# Jupyter Book 1 (Sphinx) configuration of the gbcore book.
title: "Whirl of flexibly supported gas bearings — Boffey's thesis, rebuilt"
author: "the gbcore authors, after D. A. Boffey (University of Edinburgh, c. 1971)"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, tests, _vendor, js, benchmarks, examples, .pytest_cache, "**.ipynb_checkpoints", README.md]

execute:
  execute_notebooks: force
  timeout: 600
  allow_errors: false
  exclude_patterns: []

html:
  use_issues_button: false
  use_repository_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true
  extra_footer: "Every number on these pages is recomputed from gbcore when the book is built."

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

latex:
  latex_documents:
    targetname: book.tex

sphinx:
  # The API reference (book/api.md): autodoc and autosummary read the docstrings, numpydoc their format.
  extra_extensions: [sphinx.ext.autodoc, sphinx.ext.autosummary, numpydoc]
  # (numfig off for good: Jupyter Book's LaTeX extension turns it on again on every build; glue_figure: a figure
  # pasted from another page's glued image, the introduction's heat map; module_sections: a module docstring's
  # Examples (and other numpydoc sections) drawn as numpydoc draws a function's, a rubric; skip_deprecated: an old
  # name kept for old code is no entry of the API reference; signatures: no private parameter, no long value dump;
  # see each file)
  local_extensions:
    numfig_off: book/_ext
    glue_figure: book/_ext
    module_sections: book/api
    skip_deprecated: book/api
    signatures: book/api
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Everything the pages load comes from _vendor/ (npm registry), never a CDN.
    html_static_path: [_vendor, book/_static]
    # (the API reference's spacing and code size, printed output wrapped: book/_static/book.css)
    html_css_files: [book.css]
    mathjax_path: mathjax/tex-mml-chtml.js
    # The widget renderer's standalone bundle (embed.js: 1.8 MB, against 3.5 MB for require.js and embed-amd.js),
    # after a small shim (js/widgets-compat.js) that lets it typeset labels with MathJax 3.  Both deferred (run in
    # this order once the page is parsed, as the renderer's own start-up waits for anyway), so that the text is
    # shown before the 1.8 MB are read and run.
    nb_ipywidgets_js:
      widgets/compat.js: {defer: defer}
      widgets/embed.js: {defer: defer}
    html_theme_options:
      search_bar_text: "Search this book..."
      use_download_button: true
      navigation_with_keys: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
    myst_heading_anchors: 3
    # Markdown that a notebook cell prints (the comparisons with the thesis) is read as MyST.
    nb_render_markdown_format: myst
    # One numbering of the figures, written in each caption: a figure that rebuilds one of the thesis' carries the
    # thesis' number ("Fig. 3.4.8", "Appendix II Fig. 4"), the book's own figures "Figure B.1", "Figure B.2", ... in
    # book order; Sphinx numbers nothing (no book-wide "Figure 15"), and a reference names its figure
    # ({ref}`Fig. 3.4.8 <fig-3-4-8>`).
    numfig: false
    # API reference: one page per module, written by book/api/generate.py and listed in _toc.yml (autosummary
    # only draws the layer pages' tables of modules and generates nothing), signatures without type hints (the
    # numpydoc sections carry the types), members in source order, no member tables of their own.
    autosummary_generate: false
    autodoc_typehints: none
    # (a default as written in the source: bearing=DESIGN_BEARING, not the repr of the design bearing)
    autodoc_preserve_defaults: true
    autodoc_member_order: bysource
    numpydoc_show_class_members: false
    numpydoc_class_members_toctree: false
    # -n (nitpicky): every cross-reference must resolve.  The book is built offline, so the
    # documentation of numpy, scipy, sympy, matplotlib, numba, ipywidgets and ROSS cannot be
    # linked (no intersphinx); references to them stay as code, unlinked, and are not errors.
    nitpick_ignore_regex:
      - ["py:.*", "(numpy|scipy|sympy|matplotlib|numba|ipywidgets|IPython|ross|pandas|tomllib|pathlib)(\\..*)?"]
      - ["py:func", "format"]
      # References in docstrings of modules edited elsewhere (the ledger, the rig and the thesis program) that
      # name an object documented under another path on the API page; to be written as full paths there.
      - ["py:meth", "RigTable\\.conical_weight_per_bearing_lbf"]
      - ["py:data", "HYPOTHESES|CHAPTERS|PARALLEL_PREFIXES|gbcore\\.ledger\\.registry\\.CHAPTERS"]
      - ["py:func", "claim|gbcore\\.ledger\\.registry\\.claim"]
