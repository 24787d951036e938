"""The model of a spec from Python: its matrices as NumPy arrays with coordinate labels, its modes and
receptances, computed by the gearlab core (the CLI's assembly and solvers)."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Union

import numpy as np


def _matrix(values: Sequence[float], n: int) -> np.ndarray:
    a = np.asarray(values, dtype=np.float64).reshape(n, n)
    a.flags.writeable = False
    return a


class Modes:
    """Modes of a model at one speed, sorted by frequency: ``frequency_hz``, ``damping_ratio``, ``pole``
    (complex, rad/s), ``type`` (rotational, translational, planet, mixed; a train's also ``torsional``…),
    ``stage`` (a train's mode confined to one stage), ``multiplicity`` and ``shapes`` (coordinates × modes,
    complex, the largest component of each +1)."""

    def __init__(self, native: tuple, labels: list) -> None:
        f, zeta, re, im, types, stages, mult, shapes = native
        n, k = len(labels), len(f)
        self.labels = list(labels)
        self.frequency_hz = np.asarray(f, dtype=np.float64)
        self.damping_ratio = np.asarray(zeta, dtype=np.float64)
        self.pole = np.asarray(re, dtype=np.float64) + 1j * np.asarray(im, dtype=np.float64)
        self.type = list(types)
        self.stage = list(stages)
        self.multiplicity = np.asarray(mult, dtype=np.int64)
        s = np.asarray(shapes, dtype=np.float64).reshape(n, k, 2)
        self.shapes = s[..., 0] + 1j * s[..., 1]
        for a in (self.frequency_hz, self.damping_ratio, self.pole, self.multiplicity, self.shapes):
            a.flags.writeable = False

    def __len__(self) -> int:
        return len(self.frequency_hz)

    def to_pandas(self) -> Any:
        """One row per mode: mode (1-based), frequency_hz, damping_ratio, pole_re_per_s, pole_im_rad_s,
        type (categorical), multiplicity (and stage for a train)."""
        from ._tables import _need

        pd = _need("pandas")
        cols = {
            "mode": np.arange(1, len(self) + 1),
            "frequency_hz": self.frequency_hz,
            "damping_ratio": self.damping_ratio,
            "pole_re_per_s": self.pole.real,
            "pole_im_rad_s": self.pole.imag,
            "type": pd.Categorical(self.type, categories=list(dict.fromkeys(self.type))),
            "multiplicity": self.multiplicity,
        }
        if any(s is not None for s in self.stage):
            cols["stage"] = pd.Categorical(self.stage)
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        head = ", ".join(f"{x:.4g}" for x in self.frequency_hz[:6])
        return f"<gearlab.Modes {len(self)} modes: {head}{', …' if len(self) > 6 else ''} Hz>"


class Model:
    """A spec's model (gear, train or ``system:``) at one speed and frame.

    The equations of motion are ``M q'' + C q' + K q = f`` (plus ``i·K_h q`` for hysteretic damping):
    ``M``, ``C``, ``K`` and ``K_h`` are those at this model's ``speed_rpm`` and ``frame``. In the rotating
    frame (eq. 3.50) ``C = C_0 + Ω·G`` (Ω·G only with ``coriolis``) and ``K = K_0 + Ω·K_d − Ω²·K_omega +
    Ω²·K_preload``, Ω the carrier speed in rad/s (a train's input speed, each stage at its carrier's); in
    the fixed frame (eq. 3.23) they are ``C_0`` and ``K_0``. The speed-free parts are in ``parts`` (``M``,
    ``C`` = C_0, ``G``, ``K`` = K_0, ``K_d``, ``K_omega``, ``K_preload``, ``K_h``, and for a gear or
    a train ``K_bearing`` (bearings, supports, shafts: all but the meshes) and ``K_mesh`` with
    K_0 = K_bearing + K_mesh), each a read-only float64 array, rows and
    columns in the order of ``labels`` (``carrier.x``, …, ``planet1.radial``, ``planet1.tangential``,
    ``planet1.u``; SI units: kg, N·s/m, N/m on translations and u = r·θ)."""

    def __init__(self, native: Any, speed_rpm: float, frame: str, coriolis: bool) -> None:
        self._native = native
        self.kind: str = native.kind()
        self.labels: list = list(native.labels())
        self.speed_rpm = float(speed_rpm)
        self.frame = frame
        self.coriolis = bool(coriolis)
        n = len(self.labels)
        self.parts: dict = {name: _matrix(v, n) for name, v in native.parts()}
        eq = {name: _matrix(v, n) for name, v in native.system(self.speed_rpm, frame, self.coriolis)}
        self.M: np.ndarray = eq["M"]
        self.C: np.ndarray = eq["C"]
        self.K: np.ndarray = eq["K"]
        self.K_h: np.ndarray = eq["K_h"]

    def __getattr__(self, name: str) -> np.ndarray:
        parts = self.__dict__.get("parts", {})
        if name in parts and name not in ("C", "K"):
            return parts[name]
        raise AttributeError(f"no `{name}`; the model has M, C, K, K_h and the parts {', '.join(parts)}")

    @property
    def n(self) -> int:
        """The number of coordinates."""
        return len(self.labels)

    def index(self, label: str) -> int:
        """The row of a coordinate by its label (``sun.x``, ``planet1.tangential``, ``hss.pinion.u``)."""
        from . import SpecError

        if isinstance(label, str) and label in self.labels:
            return self.labels.index(label)
        raise SpecError(f"no coordinate {label!r}; coordinates: {', '.join(self.labels)}", path="inputs")

    def modes(self) -> Modes:
        """The modes at this speed and frame, by the solver of the ``modal`` kind (``train_modal`` for a
        train): the CLI's frequencies, damping ratios, types and shapes."""
        from . import _native, _raise

        try:
            return Modes(self._native.modes(self.speed_rpm, self.frame, self.coriolis), self.labels)
        except _native.NativeError as e:
            _raise(e)

    def frf(
        self,
        frequencies_hz: Union[float, Sequence[float], np.ndarray],
        inputs: Union[str, Sequence[str]],
        outputs: Optional[Union[str, Sequence[str]]] = None,
    ) -> np.ndarray:
        """Receptances (m/N): the response of each output coordinate to a unit harmonic force on each
        input coordinate, solved from ``(K − ω²M + iωC + iK_h) x = f`` at each frequency. Returns a complex
        array frequency × output × input (every coordinate when ``outputs`` is None)."""
        from . import _native, _raise

        ins = [inputs] if isinstance(inputs, str) else list(inputs)
        outs = self.labels if outputs is None else ([outputs] if isinstance(outputs, str) else list(outputs))
        rows = [self.index(o) for o in outs]
        cols = [self.index(i) for i in ins]
        from . import SpecError

        try:
            f = np.atleast_1d(np.asarray(frequencies_hz, dtype=np.float64))
        except (TypeError, ValueError):
            raise SpecError("frequencies_hz is a number or a 1-D sequence of numbers", path="frequencies_hz") from None
        if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f < 0):
            raise SpecError("frequencies_hz is a 1-D sequence of finite numbers ≥ 0 (Hz)", path="frequencies_hz")
        try:
            flat = self._native.receptance(self.speed_rpm, self.frame, self.coriolis, f.tolist(), cols)
        except _native.NativeError as e:
            _raise(e)
        a = np.asarray(flat, dtype=np.float64).reshape(len(f), self.n, len(cols), 2)
        h = a[..., 0] + 1j * a[..., 1]
        return h[:, rows, :]

    def to_pandas(self, name: str = "K") -> Any:
        """One matrix (of the equations at this speed, or a part) as a DataFrame labelled by coordinate."""
        from ._tables import _need

        pd = _need("pandas")
        m = {"M": self.M, "C": self.C, "K": self.K, "K_h": self.K_h}.get(name)
        if m is None:
            m = getattr(self, name)
        return pd.DataFrame(m, index=self.labels, columns=self.labels)

    def __repr__(self) -> str:
        return f"<gearlab.Model {self.kind}, {self.n} coordinates, {self.frame} frame at {self.speed_rpm:g} rpm>"
