# The documentation site: `mkdocs serve` to read it locally, `mkdocs build --strict` to check it
# (tests/integration/test_docs.py does, and runs every Python snippet of the pages).
site_name: sioux_marl
site_description: Joint traffic-signal control and vehicle routing with multi-agent deep RL, a PettingZoo environment over SUMO.
repo_name: sioux_marl
docs_dir: docs
# The Griffe extension under docs/hooks/ is build tooling, not a page.
exclude_docs: |
  hooks/

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Environment reference: environment.md
  - Training MAA2C: training.md
  - Benchmark protocol: benchmark.md
  - Reproducing the paper: paper.md
  - Scenarios and your own network: scenarios.md
  - Integrations: integrations.md
  - Extending: extending.md
  - Performance: performance.md
  - Changelog: changelog.md

theme:
  name: material
  features:
    - content.code.copy
    - navigation.sections
    - toc.follow

markdown_extensions:
  - admonition
  - attr_list
  - def_list        # the env docstring's sections render as a definition list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

plugins:
  - search
  # Hover titles only on external links: internal ones would show the target's whole heading.
  - autorefs:
      link_titles: external
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            # The docstrings are prose (no Google/NumPy sections); the extension turns their
            # reST habits into Markdown.
            docstring_style: null
            extensions:
              - docs/hooks/rst_docstrings.py:RstDocstrings
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            show_labels: false
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            heading_level: 3
