"""Writes the type stubs of glissade._glissade (editors complete the module from them).

    python3 stubgen.py OUT.pyi      (with the built package importable: the build runs it)

The stubs are read off the imported package: every class, function, property and enum value of
the C++ module with the signatures pybind11 records (numpy arrays become NDArray[float64]) and its
docstrings, and the members the package's Python code adds to those classes (Plan.report, ...).
"""
import inspect
import re
import sys

import glissade  # noqa: F401  (its Python code adds members to the module's classes)
from glissade import _glissade

PREFIX = "glissade._glissade."
# pybind11's special members of enums, which the stub spells out once per enum instead.
ENUM_INTERNALS = {"__entries", "__members__", "__getstate__", "__setstate__", "__init__", "__repr__", "__str__",
                  "__eq__", "__ne__", "__hash__", "__int__", "__index__", "name", "value"}
KEPT_SPECIALS = {"__init__", "__len__", "__contains__", "__repr__", "__iter__", "__getitem__"}


def closing_bracket(text, start):
    """Index of the bracket closing the one at text[start]."""
    depth = 0
    for i in range(start, len(text)):
        depth += {"[": 1, "]": -1}.get(text[i], 0)
        if depth == 0:
            return i
    raise ValueError("unbalanced brackets in " + text)


def python_type(text):
    """A pybind11 type description as a stub annotation."""
    out = []
    i = 0
    while True:
        j = text.find("numpy.ndarray[", i)
        if j < 0:
            out.append(text[i:])
            break
        out.append(text[i:j] + "NDArray[numpy.float64]")
        i = closing_bracket(text, j + len("numpy.ndarray")) + 1
    text = "".join(out).replace(PREFIX, "")
    text = re.sub(r"\bfunction\b", "Callable[..., Any]", text)
    return re.sub(r"\bobject\b", "Any", text)


def split_arguments(text):
    """The comma-separated arguments of a signature, brackets and quotes respected."""
    parts, depth, quote, current = [], 0, None, ""
    for c in text:
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "[(<{":
            depth += 1
        elif c in "])>}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(current.strip())
            current = ""
            continue
        current += c
    if current.strip():
        parts.append(current.strip())
    return parts


def stub_signature(line, name, method):
    """'name(a: T = v, ...) -> R' (pybind11's first docstring line) as 'def name(a: T = ..., ...) -> R'."""
    match = re.fullmatch(re.escape(name) + r"\((.*)\)(?: -> (.+))?", line.strip())
    if not match:
        return None
    arguments = []
    for k, argument in enumerate(split_arguments(match.group(1))):
        head, _, default = argument.partition(" = ")
        argument_name, _, annotation = head.partition(": ")
        if method and k == 0 and argument_name in ("self", "arg0"):
            arguments.append("self")
            continue
        annotation = python_type(annotation) if annotation else ""
        if default == "None" and annotation and not annotation.startswith("Optional["):
            annotation = f"Optional[{annotation}]"
        entry = argument_name + (": " + annotation if annotation else "")
        arguments.append(entry + (" = ..." if default else ""))
    result = python_type(match.group(2)) if match.group(2) else "None"
    return f"def {name}({', '.join(arguments)}) -> {result}: ..."


def docstring_lines(doc, indent):
    """A docstring (without pybind11's signature lines) as stub lines."""
    if not doc or not doc.strip():
        return []
    text = doc.strip().replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    return [indent + line if line else "" for line in ('"""' + text + '"""').splitlines()]


def function_stub(function, name, indent, method):
    """Stub lines of a pybind11 function (overloads included) or a Python function."""
    doc = function.__doc__ or ""
    lines = doc.splitlines()
    if len(lines) > 1 and lines[1] == "Overloaded function.":
        signatures = [re.sub(r"^\d+\. ", "", line) for line in lines if re.match(r"^\d+\. " + re.escape(name) + r"\(", line)]
        out = []
        for signature in signatures:
            out += [indent + "@overload", indent + stub_signature(signature, name, method)]
        return out
    signature = stub_signature(lines[0], name, method) if lines else None
    if signature:
        body = "\n".join(lines[1:])
    elif not inspect.isfunction(function):
        return []  # a slot without a signature (no constructor bound: made by the library only)
    else:
        parameters = inspect.signature(function)
        text = str(parameters).replace(PREFIX, "")
        signature = f"def {name}{text}: ..."
        body = doc
    doc_lines = docstring_lines(body, indent + "    ")
    if not doc_lines:
        return [indent + signature]
    return [indent + signature[:-len(" ...")]] + doc_lines


def property_stub(prop, name, indent):
    getter = prop.fget
    doc = (getter.__doc__ or "") if getter else ""
    match = re.match(r"\((?:self|arg0): [^)]*\) -> (.+)", doc.splitlines()[0] if doc else "")
    if match:
        annotation = python_type(match.group(1))
    else:
        returned = inspect.signature(getter).return_annotation if getter else inspect.Signature.empty
        annotation = "Any" if returned is inspect.Signature.empty else getattr(returned, "__name__", str(returned))
    out = [indent + "@property", indent + f"def {name}(self) -> {annotation}:" + ("" if (prop.__doc__ or "").strip() else " ...")]
    out += docstring_lines(prop.__doc__, indent + "    ")
    if (prop.__doc__ or "").strip():
        out.append(indent + "    ...")
    if prop.fset is not None:
        out += [indent + f"@{name}.setter", indent + f"def {name}(self, value: {annotation}) -> None: ..."]
    return out


def class_stub(cls):
    bases = [b.__name__ for b in cls.__bases__ if b.__name__ not in ("pybind11_object", "object")]
    out = [f"class {cls.__name__}({', '.join(bases)}):" if bases else f"class {cls.__name__}:"]
    body = docstring_lines(cls.__doc__, "    ")
    if issubclass(cls, BaseException):
        body += ["    file: str", "    key: str", "    expected: str"]
        return out + body
    members = getattr(cls, "__members__", None)
    is_enum = isinstance(members, dict)
    if is_enum:
        body += [f"    {value}: ClassVar[{cls.__name__}]" for value in members]
        body += ["    def __init__(self, value: int) -> None: ...", "    def __int__(self) -> int: ...",
                 "    @property", "    def name(self) -> str: ...", "    @property", "    def value(self) -> int: ..."]
    for name, member in cls.__dict__.items():
        if (name.startswith("_") and name not in KEPT_SPECIALS) or (is_enum and (name in ENUM_INTERNALS or name in members)):
            continue
        if isinstance(member, property):
            body += property_stub(member, name, "    ")
        elif isinstance(member, staticmethod):
            body += ["    @staticmethod"] + function_stub(member.__func__, name, "    ", False)
        elif callable(member):
            body += function_stub(member, name, "    ", True)
    return out + (body or ["    ..."])


def main(path):
    lines = ['"""Type stubs of glissade._glissade, written by python/tools/stubgen.py from the built module."""',
             "from typing import Any, Callable, ClassVar, Dict, Iterator, List, Optional, Sequence, Tuple, Union, overload",
             "", "import os", "", "import numpy", "from numpy.typing import NDArray", ""]
    names = [n for n in dir(_glissade) if not n.startswith("_")]
    classes = [getattr(_glissade, n) for n in names if inspect.isclass(getattr(_glissade, n))]
    # Bases before the classes derived from them.
    ordered = []
    while classes:
        ready = [c for c in classes if not any(b in classes for b in c.__bases__)]
        ordered += ready
        classes = [c for c in classes if c not in ready]
    for cls in ordered:
        lines += [""] + class_stub(cls) + [""]
    for name in names:
        member = getattr(_glissade, name)
        if inspect.isclass(member):
            continue
        if callable(member):
            lines += [""] + function_stub(member, name, "", False)
        else:
            lines += [f"{name}: {type(member).__name__}"]
    text = "\n".join(lines).rstrip() + "\n"
    with open(path, "w", encoding="utf-8") as f:
        f.write(re.sub(r"\n{3,}", "\n\n\n", text))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
