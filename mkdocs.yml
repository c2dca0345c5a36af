# The documentation site: mkdocs build --strict (tests/test_docs.py builds it in CI).
site_name: wetsim
site_description: Contact angles of a liquid on a soft elastic solid, from Young's law to Neumann's law
docs_dir: docs
site_dir: results/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            members_order: source
            heading_level: 2
nav:
  - Home: index.md
  - User guide: guide.md
  - Configuration reference: configuration.md
  - Theory: theory.md
  - Findings: findings.md
  - Architecture: architecture.md
  - On a cluster: cluster.md
  - API:
      - Kernels: api/kernels.md
      - Numerics: api/numerics.md
      - Physics: api/physics.md
      - Cases: api/cases.md
      - Studies: api/studies.md
      - Input and output: api/io.md
      - Outputs: api/outputs.md
      - Command line: api/cli.md
  - Changelog: changelog.md
exclude_docs: |
  config_reference.py
