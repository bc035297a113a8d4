# Jupyter Book 1.x (Sphinx-based): jupyter-book build . -W --keep-going
title: "The wall-following robot, reproduced"
author: The wallfollow contributors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "data/*", "tests/*", "benchmarks/*", ".cache/*", ".pytest_cache/*", "**/.ipynb_checkpoints", "wallfollow/*", "README.md"]

execute:
  # Notebooks are committed without outputs and executed at build time.
  # jupyter-cache re-executes a notebook only when its code changes; results
  # that depend on data or package code are cached by wallfollow itself.
  execute_notebooks: cache
  timeout: -1
  allow_errors: false
  raise_on_error: true

parse:
  myst_enable_extensions: [dollarmath, colon_fence, deflist]

html:
  # every chapter downloads as a notebook (.ipynb) to rerun in Jupyter
  use_download_button: true
  home_page_in_navbar: true

sphinx:
  # MathJax served from the site itself (sphinx-mathjax-offline copies it into _static/mathjax),
  # so that pages with maths work offline and ask no CDN.
  extra_extensions: [sphinx-mathjax-offline]
  config:
    html_show_copyright: false
    nb_render_text_lexer: none
