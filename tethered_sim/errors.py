"""Exceptions raised for singular, degenerate or non-finite evaluations (all ValueError subclasses)."""


class SingularityError(ValueError):
    """A configuration where the model, the law or the observer is undefined (names condition and values)."""


class NonFiniteError(ValueError):
    """A non-finite (NaN or inf) input or result."""
