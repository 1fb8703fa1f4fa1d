"""The YAML reader: locations, duplicate keys, tabs, bombs, garbage, size limits."""


import pytest

from cellplan import yamlio
from cellplan.errors import InputError


def codes(doc):
    return [f.code for f in doc.findings]


def test_locations_of_keys_and_values():
    doc = yamlio.parse("robots:\n  - name: r1\n    base: {xyz: [1, 2, 3]}\n", "c.yaml")
    assert doc.keys[("robots", 0, "base")] == (3, 5)
    assert doc.values[("robots", 0, "base", "xyz", 2)] == (3, 24)
    assert doc.locate(("robots", 0, "base", "nope")) == doc.values[("robots", 0, "base")]


def test_duplicate_keys_are_reported_with_both_lines():
    doc = yamlio.parse("a: 1\nb: 2\na: 3\n", "d.yaml")
    assert codes(doc) == ["CP004"]
    f = doc.findings[0]
    assert (f.line, f.column) == (3, 1) and "line 1" in f.message


def test_tabs_are_located():
    doc = yamlio.parse("a:\n  b: 1\n\tc: 2\n", "t.yaml")
    assert codes(doc) == ["CP006"] and doc.findings[0].line == 3


def test_syntax_error_is_located():
    doc = yamlio.parse("a: [1, 2\nb: 3\n", "s.yaml")
    assert codes(doc) == ["CP001"] and doc.findings[0].line is not None


def test_multiple_documents_refused():
    doc = yamlio.parse("a: 1\n---\nb: 2\n", "m.yaml")
    assert codes(doc) == ["CP001"] and "more than one" in doc.findings[0].message


def test_alias_bomb_fails_fast():
    lines = ['a0: &a0 ["x", "x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    for i in range(1, 12):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i-1}"] * 10) + "]")
    doc = yamlio.parse("\n".join(lines), "bomb.yaml")  # 10^12 nodes if expanded: stopped by the node limit
    assert codes(doc) == ["CP005"]


def test_plain_aliases_still_work():
    doc = yamlio.parse("base: &b {xyz: [1, 2, 3]}\nother: *b\nmerged: {<<: *b, rpy: [0, 0, 1]}\n")
    assert doc.findings == []
    assert doc.data["other"] == {"xyz": [1, 2, 3]}
    assert doc.data["merged"] == {"xyz": [1, 2, 3], "rpy": [0, 0, 1]}


def test_yaml12_floats():
    assert yamlio.parse("a: 1e-4\nb: -2.5E3\n").data == {"a": 1e-4, "b": -2500.0}


def test_binary_garbage_is_refused(tmp_path):
    p = tmp_path / "garbage.yaml"
    p.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(InputError, match="NUL byte"):
        yamlio.load(p)


def test_invalid_utf8_is_located(tmp_path):
    p = tmp_path / "latin1.yaml"
    p.write_bytes("name: caf\xe9\n".encode("latin-1"))
    with pytest.raises(InputError, match=r"latin1.yaml:1:10: invalid UTF-8"):
        yamlio.load(p)


def test_oversized_file_is_refused_without_reading(tmp_path):
    p = tmp_path / "huge.yaml"
    with open(p, "wb") as fh:  # 50 MB, sparse
        fh.seek(50 * 1024 * 1024 - 1)
        fh.write(b"\n")
    import builtins

    real = builtins.open
    read: list = []

    def watched(*a, **k):
        fh = real(*a, **k)
        if str(a[0]) == str(p):
            read.append(fh)
        return fh

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(builtins, "open", watched)
        with pytest.raises(InputError, match="larger than"):
            yamlio.load(p)
    assert all(fh.tell() == 0 for fh in read)  # refused by its size, before a byte was read


def test_truncated_file(tmp_path):
    p = tmp_path / "cut.yaml"
    p.write_text('robots:\n  - name: "r1\n')
    doc = yamlio.load(p)
    assert codes(doc) == ["CP001"]


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        yamlio.load(tmp_path / "nope.yaml")
    with pytest.raises(InputError, match="is a folder"):
        yamlio.load(tmp_path)
