"""Exceptions raised by squeal. The native module raises these same classes."""


class SquealError(Exception):
    """Base class of every error squeal raises on purpose."""


class InputError(SquealError, ValueError):
    """Bad input: the message names the argument, file or line."""


class ConvergenceError(SquealError, RuntimeError):
    """An iterative solve failed; ``iterations`` and ``residual`` carry diagnostics."""

    iterations: int | None = None
    residual: float | None = None
