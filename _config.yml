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
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Everything the pages load comes from _vendor/ (npm registry), never a CDN.
    html_static_path: [_vendor]
    mathjax_path: mathjax/tex-mml-chtml.js
    nb_ipywidgets_js:
      widgets/require.js: {}
      widgets/embed-amd.js: {}
    html_theme_options:
      search_bar_text: "Search this book..."
      use_download_button: true
      navigation_with_keys: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
    myst_heading_anchors: 3
