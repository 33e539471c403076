"""Errors raised by the geometry builder."""


class GeometryError(ValueError):
    """A ring geometry or net that cannot be built (bad input, no catenation, overlap).

    Subclasses ValueError so callers validating a config can catch either.
    """
