"""ISO 9283 acceptance tests (plan, characteristics, measurement files, evaluation) and ISO 9946 characteristics.

Pure analysis in SI units; reports are drawn by :mod:`cellplan.render`.
"""
