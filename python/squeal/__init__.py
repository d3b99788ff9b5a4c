"""squeal: a railway curve-squeal prediction engine.

The chain, one module per link: :mod:`squeal.profiles` and :mod:`squeal.contact`
(geometry and contact mechanics), :mod:`squeal.curving`, :mod:`squeal.wheel`
(axisymmetric FE) and :mod:`squeal.stability`. Every table is a ``polars.DataFrame``;
every quantity is SI.
"""

from squeal.errors import ConvergenceError, InputError, SquealError
from squeal._squeal import __version__

__all__ = ["ConvergenceError", "InputError", "SquealError", "__version__"]
