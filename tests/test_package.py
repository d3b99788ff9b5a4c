import pytest

import squeal


def test_error_hierarchy():
    assert issubclass(squeal.InputError, squeal.SquealError)
    assert issubclass(squeal.InputError, ValueError)
    assert issubclass(squeal.ConvergenceError, RuntimeError)


def test_native_error_mapping():
    from squeal import _squeal

    assert _squeal._check_positive(2.0) == 2.0
    with pytest.raises(squeal.InputError, match="`x`"):
        _squeal._check_positive(-1.0)
    with pytest.raises(squeal.InputError):
        _squeal._check_positive(float("nan"))
