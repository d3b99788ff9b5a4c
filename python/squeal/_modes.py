"""Wheel modes at the contact point(s) (public through :mod:`squeal.stability`)."""

from __future__ import annotations

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._validate import MODES_MAX, _bad, _finite_array, _scalar

MODE_TYPES = ("axial", "radial", "circumferential")


class WheelModes:
    """Wheel modes at the contact point(s).

    ``frequency`` (Hz) and ``damping`` (viscous ratio ζ, 0 ≤ ζ < 1) of shape ``(n_modes,)``;
    ``shapes`` mass-normalised ``[u_x, u_y, u_z, θ_z]`` (1/√kg, rad/(m·√kg)) in the contact
    frame, ``(n_modes, 4)`` for one contact or ``(n_modes, n_contacts, 4)``. Optional
    ``nodal_diameters`` and ``mode_type`` (axial/radial/circumferential) label the results.
    ``pairs``: the degenerate cos/sin pairs as ``(cos, sin, n)`` mode indices (the sin member
    is the cos member turned by π/(2n) in the direction of rotation), needed for a rotating
    wheel (``rotation=`` of :func:`analyse`); ``rolling_radius`` (m) for the Monte Carlo's
    ``rotation=True``. Both are filled in by :meth:`from_table`, and so are
    ``rotation_blocks``, the modal table's rotating terms ``(n, modes, g, k_c)`` per harmonic
    (docs/wheelfe.md). ``rotation_model``: how a rolling wheel is modelled, ``"gyroscopic"``
    (projected Coriolis and centrifugal terms; the default when ``rotation_blocks`` exist) or
    ``"first_order"`` (pairs split by ±nΩ only; the default otherwise).
    """

    def __init__(self, frequency, damping, shapes, *, nodal_diameters=None, mode_type=None, pairs=(),
                 rolling_radius=None, rotation_blocks=None, rotation_model=None):
        f = _finite_array("frequency", frequency, 1)
        z = _finite_array("damping", damping, 1)
        s = _finite_array("shapes", shapes, (2, 3))
        if f.size > MODES_MAX:  # each sweep point costs a pass over every mode
            raise _bad("frequency", f"{f.size} modes: at most {MODES_MAX} (a wheel has ~350 below 12 kHz)")
        if s.ndim == 2:
            s = s[:, None, :]
        if s.shape[0] != f.size or s.shape[2] != 4:
            raise _bad("shapes", f"must be (n_modes, 4) or (n_modes, n_contacts, 4) with n_modes = {f.size}, got {np.shape(shapes)}")
        self.frequency, self.damping, self.shapes = f, z, np.ascontiguousarray(s)
        n = f.size
        self.nodal_diameters = None if nodal_diameters is None else np.asarray(nodal_diameters, dtype=np.int64)
        if self.nodal_diameters is not None and self.nodal_diameters.shape != (n,):
            raise _bad("nodal_diameters", f"must have shape ({n},)")
        try:
            self.pairs = [(int(c), int(s_), int(k)) for c, s_, k in pairs]
        except (TypeError, ValueError):
            raise _bad("pairs", f"must be (cos, sin, n) index triples, got {pairs!r}") from None
        self.rolling_radius = None if rolling_radius is None else _scalar("rolling_radius", rolling_radius,
                                                                          positive=True)
        self.mode_type = None if mode_type is None else [str(t) for t in mode_type]
        if self.mode_type is not None:
            if len(self.mode_type) != n or any(t not in MODE_TYPES for t in self.mode_type):
                raise _bad("mode_type", f"one of {MODE_TYPES} per mode")
        if rotation_model is not None and not isinstance(rotation_model, str):
            raise _bad("rotation_model", f"must be \"first_order\" or \"gyroscopic\", got {rotation_model!r}")
        try:
            blocks = None if rotation_blocks is None else [
                (int(n), [int(k) for k in modes], [float(v) for v in np.ravel(g)], [float(v) for v in np.ravel(kc)])
                for n, modes, g, kc in rotation_blocks]
        except (TypeError, ValueError):
            raise _bad("rotation_blocks", "must be (n, modes, g, k_c) per harmonic") from None
        self.rotation_blocks = blocks
        # frequencies, damping ratios, pairs, radius and rotating terms are checked once, natively
        self._native = _squeal._WheelModes(self.frequency, self.damping, self.shapes, self.pairs,
                                           self.rolling_radius, blocks, rotation_model)

    @property
    def rotation_model(self) -> str:
        """The rotation model in effect: ``"gyroscopic"`` or ``"first_order"``."""
        return self._native.rotation_model

    @classmethod
    def from_table(cls, path, y, contact_angle=0.0, *, side: str = "left", damping="paper",
                   low_damping: float = 1e-3, rotation_model: str | None = None) -> "WheelModes":
        """Modes at contact point(s) from a modal-table CSV file (format: docs/stability.md),
        given by its path or already read (``squeal._squeal._ModalTable``).

        ``y``: lateral position(s) on the wheel profile (m); ``contact_angle`` (rad) per
        contact. Shapes are interpolated across the tread, carried rigidly to the contact
        point and rotated into the contact frame. ``damping``: ``"table"``, ``"paper"``
        (ζ = 1e-4 for n ≥ 2, ``low_damping`` below) or one ratio per mode. ``rotation_model``:
        see the class (tables written by :mod:`squeal.wheel` carry the rotating terms).
        """
        ys = np.atleast_1d(_finite_array("y", y, (0, 1))).tolist()
        angles = np.broadcast_to(_finite_array("contact_angle", contact_angle, (0, 1)), (len(ys),)).tolist()
        per_mode: list[float] = []
        if not isinstance(damping, str):
            per_mode, damping = _finite_array("damping", damping, 1).tolist(), "per_mode"
        table = path if isinstance(path, _squeal._ModalTable) else _squeal._ModalTable.read(str(path))
        f, z, s, nd, kind, pairs, radius, blocks = table.modes_at(ys, angles, side, damping,
                                                                  _scalar("low_damping", low_damping), per_mode)
        return cls(f, z, np.asarray(s).reshape(len(f), len(ys), 4), nodal_diameters=nd, mode_type=kind,
                   pairs=pairs, rolling_radius=radius, rotation_blocks=blocks or None, rotation_model=rotation_model)

    @property
    def n_modes(self) -> int:
        return self.frequency.size

    @property
    def n_contacts(self) -> int:
        return self.shapes.shape[1]

    def mobility(self, frequency, rotation: float = 0.0) -> np.ndarray:
        """Y(ω) = Σ iω ψψᵀ/(ω_r² − ω² + 2iζω_rω), complex ``(n, 4·n_contacts, 4·n_contacts)``;
        with ``rotation`` (rad/s) the pairs as travelling waves (see :func:`analyse`)."""
        f = _finite_array("frequency", frequency, (0, 1)).reshape(-1)
        m = 4 * self.n_contacts
        y = self._native.mobility(np.ascontiguousarray(f), _scalar("rotation", rotation))
        return np.asarray(y).reshape(f.size, m, m)


def _label_modes(df: pl.DataFrame, wheel: WheelModes) -> pl.DataFrame:
    idx = df["mode"].to_numpy()
    nd = [None] * idx.size if wheel.nodal_diameters is None else wheel.nodal_diameters[idx]
    mt = [None] * idx.size if wheel.mode_type is None else [wheel.mode_type[i] for i in idx]
    return df.with_columns(
        pl.Series("nodal_diameters", nd, dtype=pl.Int64),
        pl.Series("mode_type", mt, dtype=pl.Utf8),
    )
