"""Sections of the state file: dataclasses whose fields say how they are checked.

Each section (camera, display, euler, and each mode's settings) is a
dataclass; each field is made with :func:`setting`, which gives its default
and its check.  One pair of functions then saves and loads every section:

    section_to_dict(obj)                -> {"field": plain JSON value, ...}
    section_from_dict(cls, data, name)  -> cls(...), or SettingsError naming "name.field"

so the file format, the validation and the defaults live in one place: the
dataclass.  A dataclass may add ``check_together(self, name)`` for rules that
tie fields together (a camera's far plane beyond its near plane).
"""

import dataclasses
import math

from .messages import shown


class SettingsError(ValueError):
    """A section or field that cannot be used; the message names the field."""


def setting(default, check):
    """A dataclass field with its default value and its check (one of the classes below)."""
    if isinstance(default, (list, dict, set)):
        raise TypeError("use a tuple for a sequence default")
    return dataclasses.field(default=default, metadata={"check": check})


class Number:
    """A finite number in [low, high] (or (low, high] with ``low_open``); loaded as float."""

    def __init__(self, low=-math.inf, high=math.inf, *, low_open=False):
        self.low, self.high, self.low_open = low, high, low_open

    def __call__(self, value, name):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise SettingsError(f"field '{name}' must be a finite number, got {shown(value)}")
        if value < self.low or value > self.high or (self.low_open and value == self.low):
            bound = f"> {self.low}" if self.low_open else f">= {self.low}"
            raise SettingsError(f"field '{name}' must be {bound} and <= {self.high}, got {shown(value)}")
        return float(value)

    def describe(self):
        return "numbers"


class Boolean:
    def __call__(self, value, name):
        if not isinstance(value, bool):
            raise SettingsError(f"field '{name}' must be true or false, got {shown(value)}")
        return value


class Choice:
    """One of the given values, of the same type (4.0 and True are not the choice 4 or 1)."""

    def __init__(self, *choices):
        self.choices = choices

    def __call__(self, value, name):
        if not any(type(value) is type(c) and value == c for c in self.choices):
            raise SettingsError(
                f"field '{name}' must be one of {', '.join(map(repr, self.choices))}, got {shown(value)}"
            )
        return value


class Vector:
    """A list of ``length`` finite numbers (or of what ``element`` checks); loaded as a tuple."""

    def __init__(self, length, element=None):
        self.length, self.element = length, element or Number()

    def __call__(self, value, name):
        if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)) or len(value) != self.length:
            raise SettingsError(
                f"field '{name}' must be a list of {self.length} {self.element.describe()}, got {shown(value)}"
            )
        return tuple(self.element(v, f"{name}[{i}]") for i, v in enumerate(value))

    def describe(self):
        return f"lists of {self.length} {self.element.describe()}"


class Optional:
    """None (the field is left out of the file), or a value that passes ``check``."""

    def __init__(self, check):
        self.check = check

    def __call__(self, value, name):
        return None if value is None else self.check(value, name)


def section_to_dict(obj):
    """The JSON-ready dict of a settings dataclass; fields that are None are left out."""
    data = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if value is None:
            continue
        data[f.name] = list(value) if isinstance(value, tuple) else value
    return data


def section_from_dict(cls, data, name):
    """``cls`` from the dict ``data`` (the section ``name`` of a file); missing fields get defaults."""
    if not isinstance(data, dict):
        raise SettingsError(f"field '{name}' must be an object, got {type(data).__name__}")
    known = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise SettingsError(f"unknown field '{name}.{shown(unknown[0])[1:-1]}' (known: {', '.join(known)})")
    values = {}
    for f in dataclasses.fields(cls):
        value = data.get(f.name, f.default)
        values[f.name] = f.metadata["check"](value, f"{name}.{f.name}")
    obj = cls(**values)
    if hasattr(obj, "check_together"):
        obj.check_together(name)
    return obj
