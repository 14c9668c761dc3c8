site_name: prebook-sumo
site_description: SUMO co-simulation of a ride-pooling service with on-demand and pre-booking customers
repo_name: prebook-sumo
copyright: MIT licence
strict: true
hooks:
  - tools/mkdocs_hooks.py  # the config-key table, generated from the package

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
  palette:
    - scheme: default
      primary: indigo

nav:
  - Home: index.md
  - Tutorials:
      - 1. The demo: tutorials/demo.md
      - 2. Manhattan from OSM and TLC data: tutorials/manhattan.md
      - 3. A study: tutorials/study.md
      - 4. Traffic impact with background traffic: tutorials/background.md
  - Reference:
      - Commands: reference/cli.md
      - Config keys: reference/config.md
      - Outputs: reference/outputs.md
      - Checkpoints and resume: reference/checkpoints.md
      - Python API: reference/api.md
  - Changelog: changelog.md

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
            heading_level: 2

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      check_paths: true
