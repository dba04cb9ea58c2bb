# Optional, for those who use pre-commit (pip install pre-commit && pre-commit install).
# 'make lint' runs the same ruff checks without it.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
        args: [--fix]
      - id: ruff-format
  - repo: https://github.com/mwouts/jupytext
    rev: v1.19.7
    hooks:
      - id: jupytext
        args: [--sync]
        files: ^notebooks/
