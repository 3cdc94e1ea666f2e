"""How keyword arguments become the command line's `--set key=value` overrides."""

import numbers
from collections.abc import Mapping


def value_text(key, value):
    """A parameter's value as `--set` spells it."""
    if hasattr(value, "item") and hasattr(value, "dtype"):  # a numpy scalar
        value = value.item()
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        value = float(value)
        # An integer parameter refuses "20.0"; a real one takes "20".
        return str(int(value)) if value.is_integer() else repr(value)
    if isinstance(value, str):
        return value
    raise TypeError(f"params[{key!r}]: expected a number, bool or str, got {type(value).__name__}")


def sets(params):
    """`params` (a dict of parameter names and values, or None) as `--set` texts."""
    if params is None:
        return []
    if not isinstance(params, Mapping):
        raise TypeError(f"params: expected a dict of parameter names and values, got "
                        f"{type(params).__name__}")
    out = []
    for key, value in params.items():
        if not isinstance(key, str):
            raise TypeError(f"params: parameter names are strings, got {key!r}")
        out.append(f"{key}={value_text(key, value)}")
    return out
