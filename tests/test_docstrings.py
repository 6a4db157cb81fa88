"""Every public name of stmid has a docstring (STYLE rule 5)."""

import inspect

import stmid


def test_public_api_documented():
    missing = []
    for name in stmid.__all__:
        if name.startswith("__"):
            continue
        obj = getattr(stmid, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            if not (obj.__doc__ or "").strip():
                missing.append(name)
            if inspect.isclass(obj):
                for meth_name, meth in vars(obj).items():
                    if meth_name.startswith("_") or not callable(meth):
                        continue
                    if not (getattr(meth, "__doc__", None) or "").strip():
                        missing.append(f"{name}.{meth_name}")
    assert missing == []


def test_all_names_importable():
    for name in stmid.__all__:
        assert hasattr(stmid, name), name
