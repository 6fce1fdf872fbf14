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
            sections:
              - file: book/api/gbcore.theory.checks
              - file: book/api/gbcore.theory.cache
              - file: book/api/gbcore.theory.feeding
              - file: book/api/gbcore.theory.gfunctions
              - file: book/api/gbcore.theory.film
              - file: book/api/gbcore.theory.film_kernel
              - file: book/api/gbcore.theory.stability
                sections:
                  - file: book/api/gbcore.theory.stability.system
                  - file: book/api/gbcore.theory.stability.loaded_film
                  - file: book/api/gbcore.theory.stability.records
                  - file: book/api/gbcore.theory.stability.thresholds
                  - file: book/api/gbcore.theory.stability.synchronous
                  - file: book/api/gbcore.theory.stability.boundaries
                  - file: book/api/gbcore.theory.stability.mode_kernel
                  - file: book/api/gbcore.theory.stability.validity
              - file: book/api/gbcore.theory.reynolds
              - file: book/api/gbcore.theory.reynolds_dynamic
              - file: book/api/gbcore.theory.transient
              - file: book/api/gbcore.theory.full_film_search
              - file: book/api/gbcore.theory.ausman
                sections:
                  - file: book/api/gbcore.theory.ausman.film
                  - file: book/api/gbcore.theory.ausman.system
                  - file: book/api/gbcore.theory.ausman.roots
                  - file: book/api/gbcore.theory.ausman.zones
          - file: book/api/model
            sections:
              - file: book/api/gbcore.model.units
              - file: book/api/gbcore.model.bearing
              - file: book/api/gbcore.model.supports
              - file: book/api/gbcore.model.bearing_file
              - file: book/api/gbcore.model.film_models
              - file: book/api/gbcore.model.groups_si
              - file: book/api/gbcore.model.analysis
              - file: book/api/gbcore.model.sweep
              - file: book/api/gbcore.model.tolerance
                sections:
                  - file: book/api/gbcore.model.tolerance.spec
                  - file: book/api/gbcore.model.tolerance.sampling
                  - file: book/api/gbcore.model.tolerance.design
                  - file: book/api/gbcore.model.tolerance.store
                  - file: book/api/gbcore.model.tolerance.result
                  - file: book/api/gbcore.model.tolerance.study
                  - file: book/api/gbcore.model.tolerance.worker
          - file: book/api/thesis
            sections:
              - file: book/api/gbcore.thesis.cases
              - file: book/api/gbcore.thesis.program
              - file: book/api/gbcore.thesis.printout
              - file: book/api/gbcore.thesis.maps
              - file: book/api/gbcore.thesis.oring_tests
              - file: book/api/gbcore.thesis.rig
              - file: book/api/gbcore.thesis.turbine
              - file: book/api/gbcore.thesis.appendix2
              - file: book/api/gbcore.thesis.full_film
          - file: book/api/verify
            sections:
              - file: book/api/gbcore.verify.derivation
              - file: book/api/gbcore.verify.linearization
              - file: book/api/gbcore.verify.eigenvalues
              - file: book/api/gbcore.verify.full_film
              - file: book/api/gbcore.verify.ross_bridge
              - file: book/api/gbcore.verify.ross_cases
              - file: book/api/gbcore.verify.validity_map
              - file: book/api/gbcore.verify.orbit_threshold
          - file: book/api/ledger
            sections:
              - file: book/api/gbcore.ledger.registry
              - file: book/api/gbcore.ledger.claims
                sections:
                  - file: book/api/gbcore.ledger.claims.ausman
                  - file: book/api/gbcore.ledger.claims.design
                  - file: book/api/gbcore.ledger.claims.film
                  - file: book/api/gbcore.ledger.claims.orings
                  - file: book/api/gbcore.ledger.claims.reynolds
                  - file: book/api/gbcore.ledger.claims.rig
                  - file: book/api/gbcore.ledger.claims.ross
                  - file: book/api/gbcore.ledger.claims.stability
                  - file: book/api/gbcore.ledger.claims.verify
              - file: book/api/gbcore.ledger.compute
              - file: book/api/gbcore.ledger.counts
              - file: book/api/gbcore.ledger.values
              - file: book/api/gbcore.ledger.text
              - file: book/api/gbcore.ledger.html
              - file: book/api/gbcore.ledger.figures
          - file: book/api/views
            sections:
              - file: book/api/gbcore.views.plotting
                sections:
                  - file: book/api/gbcore.views.plotting.style
                  - file: book/api/gbcore.views.plotting.tables
                  - file: book/api/gbcore.views.plotting.verdict
                  - file: book/api/gbcore.views.plotting.ledger
                  - file: book/api/gbcore.views.plotting.ledger_tables
                  - file: book/api/gbcore.views.plotting.film
                  - file: book/api/gbcore.views.plotting.reynolds
                  - file: book/api/gbcore.views.plotting.stability
                  - file: book/api/gbcore.views.plotting.ross
                  - file: book/api/gbcore.views.plotting.orings
                  - file: book/api/gbcore.views.plotting.rig
                  - file: book/api/gbcore.views.plotting.ausman
                  - file: book/api/gbcore.views.plotting.beyond
                  - file: book/api/gbcore.views.plotting.full_film
                  - file: book/api/gbcore.views.plotting.tolerance
              - file: book/api/gbcore.views.explore
              - file: book/api/gbcore.views.widgets
                sections:
                  - file: book/api/gbcore.views.widgets.ausman
                  - file: book/api/gbcore.views.widgets.film
                  - file: book/api/gbcore.views.widgets.live
                  - file: book/api/gbcore.views.widgets.mode
                  - file: book/api/gbcore.views.widgets.orings
                  - file: book/api/gbcore.views.widgets.rig
                  - file: book/api/gbcore.views.widgets.stability
                  - file: book/api/gbcore.views.widgets.static
          - file: book/api/cli
            sections:
              - file: book/api/gbcore.cli.app
              - file: book/api/gbcore.cli.helpers
              - file: book/api/gbcore.cli.ledger
              - file: book/api/gbcore.cli.groups
              - file: book/api/gbcore.cli.film
              - file: book/api/gbcore.cli.threshold
              - file: book/api/gbcore.cli.map
              - file: book/api/gbcore.cli.reynolds
              - file: book/api/gbcore.cli.oring
              - file: book/api/gbcore.cli.ausman
              - file: book/api/gbcore.cli.rig
              - file: book/api/gbcore.cli.design
              - file: book/api/gbcore.cli.orbit
              - file: book/api/gbcore.cli.sweep
              - file: book/api/gbcore.cli.validity
              - file: book/api/gbcore.cli.tolerance
