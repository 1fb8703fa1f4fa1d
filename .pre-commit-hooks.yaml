# pre-commit hook: `cellplan validate` on the staged cell files (YAML files that hold a cell).
# In a repository's .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <a tag>
#     hooks:
#       - id: cellplan-validate
#         files: ^cells/.*\.ya?ml$
- id: cellplan-validate
  name: cellplan validate
  description: Check robot cell files (syntax, schema, units, references, geometry files) with located messages.
  entry: cellplan validate
  language: python
  types: [yaml]
  files: \.ya?ml$
