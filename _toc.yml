# Table of contents of the gbcore book (Jupyter Book 1).
format: jb-book
root: book/intro
parts:
  - caption: How to read this book
    chapters:
      - file: book/nomenclature
      - file: book/checks
      - file: book/how-to-reproduce
  - caption: The reproducibility ledger
    chapters:
      - file: notebooks/ledger
  - caption: Back matter
    chapters:
      - file: book/references
