"""The tree stays easy to find one's way in: small modules and functions, no
private names reached across folders, no import cycles (tests/structure.py)."""
import pytest

from tests import structure


@pytest.mark.parametrize("package", structure.PACKAGES)
def test_package_structure(package):
    found = [str(f) for f in structure.check(structure.PACKAGES) if f.path.startswith(package + "/")]
    assert not found, "\n".join(found)


def test_checker_sees_each_rule(tmp_path, monkeypatch):
    """Each rule catches a planted example (so the test above can fail)."""
    pkg = tmp_path / "kb"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def f():\n    from kb import b\n" + "x = 1\n" * 501)
    (pkg / "b.py").write_text("from kb.a import f\nfrom clips import _clips\n\ndef g():\n" + "    y = 1\n" * 81)
    sub = pkg / "sub"
    sub.mkdir()
    (sub / "__init__.py").write_text("")
    (sub / "_inner.py").write_text("")
    (pkg / "c.py").write_text("from kb.sub import _inner\n")
    monkeypatch.setattr(structure, "ROOT", tmp_path)
    codes = sorted({f.code for f in structure.check(("kb",))})
    assert codes == ["ST1", "ST2", "ST3", "ST4"]


def test_every_package_is_declared_for_the_wheel():
    """pyproject.toml names each package explicitly; one left out would be missing from an installed wheel."""
    import tomllib

    declared = set(tomllib.loads((structure.ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(structure.ROOT).parts)
             for pkg in structure.PACKAGES for p in (structure.ROOT / pkg).rglob("__init__.py")}
    assert found - declared == set(), "declare these in pyproject.toml"
