# The grouser documentation site: `make docs` serves it on http://127.0.0.1:8000, and
# tests/docs/test_site.py builds it with --strict inside `make test`.
site_name: grouser
site_description: Tracked-vehicle dynamics in Python, from a massless track far faster than real time to a full segmented chain on soft soil.
repo_name: grouser
docs_dir: docs
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.suggest
  palette:
    - scheme: default
      primary: brown
      accent: amber

# docs/hooks.py generates the field reference, the JSON Schemas, the CLI reference, the library
# list and the channel tables from the code at every build.
hooks:
  - docs/hooks.py
exclude_docs: |
  hooks.py

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
            heading_level: 3

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.details

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorials:
      - Your first run: tutorials/first-run.md
      - Build your own vehicle: tutorials/own-vehicle.md
      - Soft soil: tutorials/soft-soil.md
      - A study on a cluster: tutorials/study.md
      - The report: tutorials/report.md
  - How-to:
      - Switch the track model: how-to/fidelity.md
      - Describe the ground: how-to/terrains.md
      - Drive the vehicle: how-to/drivers.md
      - Plot and animate: how-to/plots.md
      - Check files in your editor: how-to/editor.md
      - Fatigue and sensitivity: how-to/fatigue-sensitivity.md
      - Script a run in Python: how-to/python.md
      - Real time and hardware in the loop: how-to/real-time.md
      - Mobility tests and slip: how-to/mobility.md
      - The operator's console: how-to/console.md
  - Reference:
      - Scenario file: reference/scenario.md
      - Vehicle file: reference/vehicle.md
      - Soil file: reference/soil.md
      - Study file: reference/study.md
      - Command line: reference/cli.md
      - Channels: reference/channels.md
      - Library: reference/library.md
      - Python API: reference/api.md
  - Models and equations: models.md
  - The fidelity ladder: ladder.md
  - One tension for both track models: tension.md
  - Validation: validation.md
  - Input checks: input-checks.md
  - Performance: performance.md
  - Architecture: architecture.md

# A link to a missing page or heading fails the --strict build.
validation:
  links:
    anchors: warn
