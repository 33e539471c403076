"""Quantities with units from the config, turned into SI floats for LAMMPS (`units si`).

Config values carry their units (`2.68 mm`, `10 g`, `1 nC`); pint parses them and checks the
dimension, so a mass given in mm fails with the key's path before any job starts.
"""

from __future__ import annotations

from functools import lru_cache

import pint

from pamflow.errors import ConfigError

# Dimensions by the names used across pamflow; each maps to a pint dimensionality string.
DIMENSIONS: dict[str, str] = {
    "length": "[length]",
    "mass": "[mass]",
    "time": "[time]",
    "energy": "[mass] * [length] ** 2 / [time] ** 2",
    "charge": "[current] * [time]",
    "speed": "[length] / [time]",
    "acceleration": "[length] / [time] ** 2",
    "force": "[mass] * [length] / [time] ** 2",
    "pressure": "[mass] / [length] / [time] ** 2",
}


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """One shared registry (pint registries are expensive and must not be mixed)."""
    return pint.UnitRegistry()


def to_si(value: object, dimension: str, key: str) -> float:
    """Parse `value` (e.g. "2.68 mm") as a quantity of `dimension` and return it in SI units.

    `key` is the config path used in the error message (e.g. "scenes.j4.lattice.R").
    A bare number is refused: units are part of the value.
    """
    if isinstance(value, str):  # parsed once per process (a study parses each run's values)
        try:
            return _string_to_si(value, dimension)
        except ConfigError as exc:
            raise ConfigError(key, exc.reason) from None
    return _to_si(value, dimension, key)


@lru_cache(maxsize=4096)
def _string_to_si(value: str, dimension: str) -> float:
    return _to_si(value, dimension, "")


def _to_si(value: object, dimension: str, key: str) -> float:
    ureg = registry()
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise ConfigError(key, f"expected a quantity with units, got {value!r}")
    if isinstance(value, (int, float)):
        if dimension == "dimensionless":
            return float(value)
        raise ConfigError(
            key,
            f"{value!r} has no units; give a {dimension}, e.g. '{value} {example_unit(dimension)}'",
        )
    try:
        quantity = ureg.Quantity(value)
    except Exception as exc:  # pint raises several unrelated types for bad strings
        raise ConfigError(key, f"cannot parse {value!r} as a quantity ({exc})") from None
    if not isinstance(quantity, pint.Quantity):
        quantity = ureg.Quantity(quantity)
    if dimension == "dimensionless":
        if not quantity.dimensionless:
            raise ConfigError(key, f"{value!r} should be a plain number")
        return float(quantity.to("dimensionless").magnitude)
    wanted = ureg.get_dimensionality(DIMENSIONS[dimension])
    if quantity.dimensionality != wanted:
        if quantity.dimensionless:
            raise ConfigError(
                key,
                f"{value!r} has no units; give a {dimension}, e.g. "
                f"'{quantity.magnitude} {example_unit(dimension)}'",
            )
        raise ConfigError(
            key, f"{value!r} is not a {dimension} (it has dimension {quantity.dimensionality})"
        )
    return float(quantity.to_base_units().magnitude)


def example_unit(dimension: str) -> str:
    """A unit to suggest in error messages."""
    return {
        "length": "mm",
        "mass": "g",
        "time": "us",
        "energy": "J",
        "charge": "nC",
        "speed": "cm/s",
        "acceleration": "m/s^2",
        "force": "N",
        "pressure": "Pa",
    }.get(dimension, "")
