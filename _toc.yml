# Table of contents of the gbcore book (Jupyter Book 1).
format: jb-book
root: book/intro
parts:
  - caption: How to read this book
    chapters:
      - file: book/nomenclature
  - caption: The thesis, chapter by chapter
    chapters:
      - file: notebooks/ch2_reynolds
      - file: notebooks/ch3a_gas_film
      - file: notebooks/ch3b_stability
        sections:
          - file: notebooks/ch3b_frequency
      - file: notebooks/ch3c_ross
      - file: notebooks/ch5_orings
      - file: notebooks/ch6_rig
      - file: notebooks/design
        sections:
          - file: notebooks/design_tolerance
      - file: notebooks/appendix2_ausman
      - file: notebooks/ch7_beyond
        sections:
          - file: notebooks/ch7b_full_film
  - caption: The reproducibility ledger
    chapters:
      - file: notebooks/ledger
      - file: book/thesis-program
  - caption: Back matter
    chapters:
      - file: book/references
  - caption: For maintainers
    chapters:
      - file: book/checks
      - file: book/how-to-reproduce
      - file: book/code
      - file: book/performance
      - file: book/api
        sections:
          - file: book/api/theory
          - file: book/api/model
          - file: book/api/thesis
          - file: book/api/verify
          - file: book/api/ledger
          - file: book/api/views
          - file: book/api/cli
