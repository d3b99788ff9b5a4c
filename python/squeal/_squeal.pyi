# Type stubs of the private native module squeal._squeal. Each link adds its functions here.

__version__: str

def _check_positive(x: float) -> float: ...
