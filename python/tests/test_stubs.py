"""The type stubs (vjsynth/__init__.pyi) describe the module as built: every public name, and
for every function and method the same parameters, in the same kinds, with the same defaults."""
import ast
import inspect
import pathlib

import vjsynth

STUB = pathlib.Path(vjsynth.__file__).with_name("__init__.pyi")


def split_top(text):
    """Splits at the commas that are not inside brackets."""
    parts, depth, cur = [], 0, ""
    for ch in text:
        depth += ch in "([{"
        depth -= ch in ")]}"
        if ch == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


def runtime_params(func):
    """(name, keyword_only, default) from pybind11's signature line 'f(a: T, *, b: U = 1) -> R'."""
    line = func.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1: line.rindex(") ->")]
    out, kw_only = [], False
    for p in split_top(inside):
        if p == "*":
            kw_only = True
            continue
        name = p.split(":")[0].strip()
        default = ast.literal_eval(p.split(" = ", 1)[1]) if " = " in p else inspect.Parameter.empty
        if name != "self":
            out.append((name, kw_only, default))
    return out


def stub_params(node):
    a = node.args
    out = []
    positional = a.posonlyargs + a.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(a.defaults)) + [ast.literal_eval(d) for d in a.defaults]
    for arg, d in zip(positional, defaults):
        if arg.arg != "self":
            out.append((arg.arg, False, d))
    for arg, d in zip(a.kwonlyargs, a.kw_defaults):
        out.append((arg.arg, True, inspect.Parameter.empty if d is None else ast.literal_eval(d)))
    return out


def decorators(node):
    return {d.id for d in node.decorator_list if isinstance(d, ast.Name)}


def test_every_public_name_has_a_stub_and_every_stub_a_name():
    tree = ast.parse(STUB.read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert stubbed == set(vjsynth.__all__)


def test_functions_and_methods_match_the_module():
    tree = ast.parse(STUB.read_text())
    checked = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_params(node) == runtime_params(getattr(vjsynth, node.name)), node.name
            checked += 1
        elif isinstance(node, ast.ClassDef) and node.name != "InputError":
            cls = getattr(vjsynth, node.name)
            members = [m for m in node.body if isinstance(m, ast.FunctionDef)]
            for m in members:
                where = f"{node.name}.{m.name}"
                attr = inspect.getattr_static(cls, m.name)
                if "property" in decorators(m):
                    assert isinstance(attr, property), where
                else:
                    target = attr.__func__ if isinstance(attr, staticmethod) else attr
                    assert ("staticmethod" in decorators(m)) == isinstance(attr, staticmethod), where
                    assert stub_params(m) == runtime_params(target), where
                checked += 1
            public = {k for k in vars(cls) if not k.startswith("_")} | ({"__len__"} & set(vars(cls)))
            assert public == {m.name for m in members}, node.name
    assert checked > 100


def test_every_public_call_is_documented():
    for name in vjsynth.__all__:
        obj = getattr(vjsynth, name)
        assert obj.__doc__ and len(obj.__doc__) > 20, name
        if inspect.isclass(obj) and name != "InputError":
            for k, v in vars(obj).items():
                if not k.startswith("_"):
                    doc = v.__doc__ if isinstance(v, property) else getattr(v, "__doc__", "")
                    assert doc and len(doc.strip()) > 3, f"{name}.{k}"
