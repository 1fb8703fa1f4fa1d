"""cellplan: plan and test industrial robot cells described in YAML.

The package is layered: :mod:`cellplan.model` turns cell files into validated,
immutable objects in SI units; analysis modules (:mod:`cellplan.transforms`,
:mod:`cellplan.kinematics`, ...) are pure functions over arrays; renderers turn
result objects into text or JSON; :mod:`cellplan.cli` is a thin click layer.
"""

__version__ = "0.1.0"
