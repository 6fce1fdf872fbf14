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
                title: checks
              - file: book/api/gbcore.theory.cache
                title: cache
              - file: book/api/gbcore.theory.feeding
                title: feeding
              - file: book/api/gbcore.theory.gfunctions
                title: gfunctions
              - file: book/api/gbcore.theory.film
                title: film
              - file: book/api/gbcore.theory.film_kernel
                title: film_kernel
              - file: book/api/gbcore.theory.stability
                title: stability
                sections:
                  - file: book/api/gbcore.theory.stability.system
                    title: system
                  - file: book/api/gbcore.theory.stability.loaded_film
                    title: loaded_film
                  - file: book/api/gbcore.theory.stability.records
                    title: records
                  - file: book/api/gbcore.theory.stability.thresholds
                    title: thresholds
                  - file: book/api/gbcore.theory.stability.synchronous
                    title: synchronous
                  - file: book/api/gbcore.theory.stability.boundaries
                    title: boundaries
                  - file: book/api/gbcore.theory.stability.mode_kernel
                    title: mode_kernel
                  - file: book/api/gbcore.theory.stability.validity
                    title: validity
              - file: book/api/gbcore.theory.reynolds
                title: reynolds
              - file: book/api/gbcore.theory.reynolds_dynamic
                title: reynolds_dynamic
              - file: book/api/gbcore.theory.transient
                title: transient
              - file: book/api/gbcore.theory.full_film_search
                title: full_film_search
              - file: book/api/gbcore.theory.ausman
                title: ausman
                sections:
                  - file: book/api/gbcore.theory.ausman.film
                    title: film
                  - file: book/api/gbcore.theory.ausman.system
                    title: system
                  - file: book/api/gbcore.theory.ausman.roots
                    title: roots
                  - file: book/api/gbcore.theory.ausman.zones
                    title: zones
              - file: book/api/gbcore.theory.full_film_trace
                title: full_film_trace
          - file: book/api/model
            sections:
              - file: book/api/gbcore.model.units
                title: units
              - file: book/api/gbcore.model.bearing
                title: bearing
              - file: book/api/gbcore.model.supports
                title: supports
              - file: book/api/gbcore.model.bearing_file
                title: bearing_file
              - file: book/api/gbcore.model.film_models
                title: film_models
              - file: book/api/gbcore.model.groups_si
                title: groups_si
              - file: book/api/gbcore.model.analysis
                title: analysis
              - file: book/api/gbcore.model.sweep
                title: sweep
              - file: book/api/gbcore.model.tolerance
                title: tolerance
                sections:
                  - file: book/api/gbcore.model.tolerance.spec
                    title: spec
                  - file: book/api/gbcore.model.tolerance.sampling
                    title: sampling
                  - file: book/api/gbcore.model.tolerance.design
                    title: design
                  - file: book/api/gbcore.model.tolerance.store
                    title: store
                  - file: book/api/gbcore.model.tolerance.result
                    title: result
                  - file: book/api/gbcore.model.tolerance.study
                    title: study
                  - file: book/api/gbcore.model.tolerance.worker
                    title: worker
          - file: book/api/thesis
            sections:
              - file: book/api/gbcore.thesis.cases
                title: cases
              - file: book/api/gbcore.thesis.program
                title: program
              - file: book/api/gbcore.thesis.printout
                title: printout
              - file: book/api/gbcore.thesis.maps
                title: maps
              - file: book/api/gbcore.thesis.oring_tests
                title: oring_tests
              - file: book/api/gbcore.thesis.rig
                title: rig
              - file: book/api/gbcore.thesis.turbine
                title: turbine
              - file: book/api/gbcore.thesis.appendix2
                title: appendix2
              - file: book/api/gbcore.thesis.full_film
                title: full_film
          - file: book/api/verify
            sections:
              - file: book/api/gbcore.verify.derivation
                title: derivation
              - file: book/api/gbcore.verify.linearization
                title: linearization
              - file: book/api/gbcore.verify.eigenvalues
                title: eigenvalues
              - file: book/api/gbcore.verify.full_film
                title: full_film
              - file: book/api/gbcore.verify.ross_bridge
                title: ross_bridge
              - file: book/api/gbcore.verify.ross_cases
                title: ross_cases
              - file: book/api/gbcore.verify.validity_map
                title: validity_map
              - file: book/api/gbcore.verify.orbit_threshold
                title: orbit_threshold
          - file: book/api/ledger
            sections:
              - file: book/api/gbcore.ledger.registry
                title: registry
              - file: book/api/gbcore.ledger.claims
                title: claims
                sections:
                  - file: book/api/gbcore.ledger.claims.ausman
                    title: ausman
                  - file: book/api/gbcore.ledger.claims.design
                    title: design
                  - file: book/api/gbcore.ledger.claims.film
                    title: film
                  - file: book/api/gbcore.ledger.claims.orings
                    title: orings
                  - file: book/api/gbcore.ledger.claims.reynolds
                    title: reynolds
                  - file: book/api/gbcore.ledger.claims.rig
                    title: rig
                  - file: book/api/gbcore.ledger.claims.ross
                    title: ross
                  - file: book/api/gbcore.ledger.claims.stability
                    title: stability
                  - file: book/api/gbcore.ledger.claims.verify
                    title: verify
              - file: book/api/gbcore.ledger.compute
                title: compute
              - file: book/api/gbcore.ledger.counts
                title: counts
              - file: book/api/gbcore.ledger.values
                title: values
              - file: book/api/gbcore.ledger.text
                title: text
              - file: book/api/gbcore.ledger.html
                title: html
              - file: book/api/gbcore.ledger.figures
                title: figures
              - file: book/api/gbcore.ledger.judging
                title: judging
          - file: book/api/views
            sections:
              - file: book/api/gbcore.views.plotting
                title: plotting
                sections:
                  - file: book/api/gbcore.views.plotting.style
                    title: style
                  - file: book/api/gbcore.views.plotting.tables
                    title: tables
                  - file: book/api/gbcore.views.plotting.verdict
                    title: verdict
                  - file: book/api/gbcore.views.plotting.ledger
                    title: ledger
                  - file: book/api/gbcore.views.plotting.ledger_tables
                    title: ledger_tables
                  - file: book/api/gbcore.views.plotting.film
                    title: film
                  - file: book/api/gbcore.views.plotting.reynolds
                    title: reynolds
                  - file: book/api/gbcore.views.plotting.stability
                    title: stability
                  - file: book/api/gbcore.views.plotting.ross
                    title: ross
                  - file: book/api/gbcore.views.plotting.orings
                    title: orings
                  - file: book/api/gbcore.views.plotting.rig
                    title: rig
                  - file: book/api/gbcore.views.plotting.ausman
                    title: ausman
                  - file: book/api/gbcore.views.plotting.beyond
                    title: beyond
                  - file: book/api/gbcore.views.plotting.full_film
                    title: full_film
                  - file: book/api/gbcore.views.plotting.tolerance
                    title: tolerance
              - file: book/api/gbcore.views.explore
                title: explore
              - file: book/api/gbcore.views.widgets
                title: widgets
                sections:
                  - file: book/api/gbcore.views.widgets.ausman
                    title: ausman
                  - file: book/api/gbcore.views.widgets.film
                    title: film
                  - file: book/api/gbcore.views.widgets.live
                    title: live
                  - file: book/api/gbcore.views.widgets.mode
                    title: mode
                  - file: book/api/gbcore.views.widgets.orings
                    title: orings
                  - file: book/api/gbcore.views.widgets.rig
                    title: rig
                  - file: book/api/gbcore.views.widgets.stability
                    title: stability
                  - file: book/api/gbcore.views.widgets.static
                    title: static
          - file: book/api/cli
            sections:
              - file: book/api/gbcore.cli.app
                title: app
              - file: book/api/gbcore.cli.helpers
                title: helpers
              - file: book/api/gbcore.cli.ledger
                title: ledger
              - file: book/api/gbcore.cli.groups
                title: groups
              - file: book/api/gbcore.cli.film
                title: film
              - file: book/api/gbcore.cli.threshold
                title: threshold
              - file: book/api/gbcore.cli.map
                title: map
              - file: book/api/gbcore.cli.reynolds
                title: reynolds
              - file: book/api/gbcore.cli.oring
                title: oring
              - file: book/api/gbcore.cli.ausman
                title: ausman
              - file: book/api/gbcore.cli.rig
                title: rig
              - file: book/api/gbcore.cli.design
                title: design
              - file: book/api/gbcore.cli.orbit
                title: orbit
              - file: book/api/gbcore.cli.sweep
                title: sweep
              - file: book/api/gbcore.cli.validity
                title: validity
              - file: book/api/gbcore.cli.tolerance
                title: tolerance
