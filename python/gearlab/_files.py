"""Instrument files from Python through gearlab's own readers (``gearlab.read``)."""

from __future__ import annotations

import json
import os
from typing import Any, Iterator, Optional

import numpy as np


class Channel:
    """One array of a file: a UFF dataset 58 function, a TDMS channel (``group/channel``), a MAT
    variable, a CSV column, a WAV or CWA channel.

    ``values`` is float64 (complex128 for a complex UFF function; a MAT variable keeps its rows × columns),
    ``x`` the abscissa where the file gives one (a UFF function's, a CWA file's time stamps in s),
    ``sample_rate_hz`` where the file states it, ``units`` the values' unit as the file names it, and
    ``meta`` everything else the file says of it (UFF: ``function_type``, ``response`` and ``reference``
    name/node/direction, axes; TDMS: its properties)."""

    def __init__(self, name: str, meta: str, x: Optional[np.ndarray], y: np.ndarray, complex_: bool, shape: tuple) -> None:
        self.name = name
        self.meta: dict = json.loads(meta)
        values = np.asarray(y)
        if self.meta.get("order") == "F":
            values = values.reshape(shape, order="F")
        self.values: np.ndarray = values
        if x is not None:
            self.x: Optional[np.ndarray] = np.asarray(x)
        elif self.meta.get("dx") is not None:
            # An evenly spaced abscissa, formed as the reader forms it: x0 + k·dx.
            self.x = self.meta["x0"] + np.arange(len(values)) * self.meta["dx"]
            self.x.flags.writeable = False
        else:
            self.x = None
        self.sample_rate_hz: Optional[float] = self.meta.get("sample_rate_hz")
        self.units: Optional[str] = self.meta.get("units")

    @property
    def response(self) -> Optional[dict]:
        """A UFF function's response: name, node, direction (±1…±6 for X…RZ)."""
        return self.meta.get("response")

    @property
    def reference(self) -> Optional[dict]:
        """A UFF function's reference: name, node, direction."""
        return self.meta.get("reference")

    @property
    def function_type(self) -> Optional[int]:
        """A UFF function's type (1 time response, 4 FRF, …)."""
        return self.meta.get("function_type")

    def __repr__(self) -> str:
        rate = f", {self.sample_rate_hz:g} Hz" if self.sample_rate_hz else ""
        return f"<gearlab.Channel {self.name!r}: {self.values.dtype} {self.values.shape}{rate}>"


class DataFile:
    """What :func:`gearlab.read` gives: the file's ``format`` (its name, as ``gearlab inspect`` says it),
    its ``channels`` in file order (by position, or by name with ``f["name"]``), and ``warnings`` (what was
    skipped and why)."""

    def __init__(self, path: str, native: tuple) -> None:
        fmt, entries, warnings = native
        self.path = path
        self.format: str = fmt
        self.channels: list = [Channel(*e) for e in entries]
        self.warnings: list = list(warnings)

    @property
    def names(self) -> list:
        return [c.name for c in self.channels]

    def __len__(self) -> int:
        return len(self.channels)

    def __iter__(self) -> Iterator[Channel]:
        return iter(self.channels)

    def __getitem__(self, key: Any) -> Channel:
        if isinstance(key, int):
            return self.channels[key]
        for c in self.channels:
            if c.name == key:
                return c
        raise KeyError(f"no channel {key!r}; channels: {', '.join(self.names)}")

    def __repr__(self) -> str:
        return f"<gearlab.DataFile {os.path.basename(self.path)}: {self.format}, {len(self)} channels>"


def read(path: Any, max_mib: float = 4096.0) -> DataFile:
    """Reads an instrument file (UFF 58/58b, MAT level 5 and v7.3, TDMS, CWA, WAV, CSV; the format from
    the extension, as for recordings) with gearlab's readers into NumPy arrays with their metadata. At
    most ``max_mib`` MiB of file are read; a bad file raises :class:`gearlab.SpecError` naming the file
    and where."""
    from . import _native, _path_name, _raise

    p = os.path.abspath(_path_name(path))
    try:
        return DataFile(p, _native.read(p, float(max_mib)))
    except _native.NativeError as e:
        _raise(e)
