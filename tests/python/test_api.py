"""The installed package: the type stubs describe the whole module, every public name has a
docstring and a test, and the package is the installed copy, not the source tree."""
import ast
import inspect
import os
import pathlib
import re

import glissade
from glissade import _glissade
from conftest import ROOT

HERE = pathlib.Path(__file__).resolve().parent
PUBLIC = [n for n in dir(_glissade) if not n.startswith("_")]


def stub_tree():
    path = pathlib.Path(_glissade.__file__).with_name("_glissade.pyi")
    assert path.exists(), "the type stubs are not installed beside the module"
    return ast.parse(path.read_text(encoding="utf-8"))


def defined(body):
    names = set()
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def public_members(cls):
    members = set(getattr(cls, "__members__", {}))
    for name, member in cls.__dict__.items():
        if not name.startswith("_") and (isinstance(member, (property, staticmethod)) or callable(member)):
            members.add(name)
    return members


def test_the_package_is_the_installed_copy():
    module = pathlib.Path(glissade.__file__).resolve()
    assert not module.is_relative_to(ROOT.resolve() / "python"), module
    assert (module.parent / "py.typed").exists()
    assert "site-packages" in module.parts or "dist-packages" in module.parts
    assert glissade.assertions is False  # the suite tests the optimized build users get


def test_stubs_describe_every_public_name_and_member():
    tree = stub_tree()
    top = defined(tree.body)
    missing = [n for n in PUBLIC if n not in top]
    assert not missing, missing
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    for name in PUBLIC:
        member = getattr(_glissade, name)
        if inspect.isclass(member) and not issubclass(member, BaseException):
            absent = public_members(getattr(glissade, name)) - defined(classes[name].body)
            assert not absent, (name, absent)


def test_every_public_name_has_a_docstring():
    undocumented = []
    for name in PUBLIC:
        member = getattr(_glissade, name)
        if not callable(member):
            continue
        doc = (member.__doc__ or "").strip()
        text = "\n".join(doc.splitlines()[1:]).strip() if not inspect.isclass(member) else doc
        if not text:
            undocumented.append(name)
    assert not undocumented, undocumented


def test_every_public_function_and_member_is_exercised_by_a_test():
    sources = "\n".join(p.read_text(encoding="utf-8") for p in HERE.glob("test_*.py"))
    sources += "\n".join(p.read_text(encoding="utf-8") for p in (ROOT / "examples" / "python").glob("*.py"))
    untested = [n for n in PUBLIC + ["Report"] if not re.search(r"\bglissade\." + n + r"\b", sources)]
    assert not untested, untested
    for name in PUBLIC:
        member = getattr(glissade, name)
        if inspect.isclass(member):
            absent = sorted(m for m in public_members(member) if not re.search(r"\." + m + r"\b", sources))
            assert not absent, (name, absent)


def test_the_batch_module_is_documented_and_tested():
    import glissade.batch as batch
    sources = "\n".join(p.read_text(encoding="utf-8") for p in HERE.glob("test_*.py"))
    for name in batch.__all__:
        member = getattr(batch, name)
        if callable(member):
            assert (member.__doc__ or "").strip(), name
        assert re.search(r"\bbatch\." + name + r"\b", sources), name
        if inspect.isclass(member):
            absent = sorted(m for m in public_members(member) if not re.search(r"\." + m + r"\b", sources))
            assert not absent, (name, absent)
