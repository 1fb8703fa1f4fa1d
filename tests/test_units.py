import math

import pytest

from cellplan import units as U


@pytest.mark.parametrize("text,dim,si", [
    ("0.85 m", "length", 0.85), (850, "length", 0.85), ("850mm", "length", 0.85), ("2 in", "length", 0.0508),
    ("1.2 rad", "angle", 1.2), (90, "angle", math.pi / 2), ("250 mm/s", "speed", 0.25), ("0.5 kg", "mass", 0.5),
    ("70 %", "ratio", 0.7), (30, "rate", 0.5), ("1e3 mm", "length", 1.0), ("-45 deg", "angle", -math.pi / 4),
])
def test_parse(text, dim, si):
    assert U.parse_quantity(text, dim) == pytest.approx(si)


def test_file_defaults():
    d = U.defaults_for("m", "rad")
    assert U.parse_quantity(1.5, "length", d) == 1.5
    assert U.parse_quantity(1.5, "angle", d) == 1.5
    assert U.parse_quantity(2, "speed", d) == 2.0


@pytest.mark.parametrize("bad,match", [
    ("0.85 kg", "is a mass"), ("12 furlong", "unknown unit"), ("fast", "cannot read"), (True, "boolean"),
    ("nan m", "cannot read"), ([1], "expected a length"),
])
def test_errors(bad, match):
    with pytest.raises(U.UnitError, match=match):
        U.parse_quantity(bad, "length")
