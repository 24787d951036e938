"""A report's data CSVs as pandas DataFrames, and gridded results as xarray objects.

pandas and xarray are optional (``pip install "gearlab[pandas]"``): they are imported only when a
DataFrame or an xarray object is asked for, and their absence raises an ImportError that says what to
install.
"""

from __future__ import annotations

import csv
import io
import re
from typing import Any, Optional, Sequence

import numpy as np

_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_INTEGER = re.compile(r"^[+-]?\d+$")


def _need(module: str) -> Any:
    try:
        return __import__(module)
    except ImportError:
        raise ImportError(
            f"this needs {module}, an optional dependency of gearlab: pip install \"gearlab[pandas]\" "
            f"(pandas and xarray) or pip install {module}"
        ) from None


def parse(data: bytes) -> tuple:
    """A data CSV's header and rows of text cells (RFC 4180, as gearlab writes them)."""
    rows = list(csv.reader(io.StringIO(data.decode("utf-8"), newline="")))
    if not rows:
        return [], []
    header, body = rows[0], rows[1:]
    width = len(header)
    return header, [r + [""] * (width - len(r)) for r in body]


def column(cells: Sequence[str]) -> Any:
    """One CSV column as the values of a DataFrame column: whole numbers (no empty cell) int64; numbers
    float64 with an empty cell NaN; ``true``/``false`` bool; anything else text, as a pandas Categorical
    (categories in order of first appearance, an empty cell missing). Every value equals its cell."""
    pd = _need("pandas")
    filled = [c for c in cells if c != ""]
    if filled and all(_NUMBER.match(c) for c in filled):
        if len(filled) == len(cells) and all(_INTEGER.match(c) and abs(int(c)) < 2**63 for c in filled):
            return np.array([int(c) for c in cells], dtype=np.int64)
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    if not filled:
        return np.full(len(cells), np.nan)
    if len(filled) == len(cells) and set(filled) <= {"true", "false"}:
        return np.array([c == "true" for c in cells], dtype=bool)
    categories = list(dict.fromkeys(filled))
    return pd.Categorical([c if c != "" else None for c in cells], categories=categories)


def frame(data: bytes, caption: str, path: str) -> Any:
    """A data CSV as a DataFrame, cell for cell; ``attrs`` holds its caption and its path in the report."""
    pd = _need("pandas")
    header, rows = parse(data)
    cols = {}
    for j, name in enumerate(header):
        key = name
        k = 2
        while key in cols:  # a CSV header is unique as written; guard all the same
            key = f"{name}_{k}"
            k += 1
        cols[key] = column([r[j] for r in rows])
    df = pd.DataFrame(cols)
    df.attrs["caption"] = caption
    df.attrs["csv"] = path
    return df


def key(path: str) -> str:
    """A data CSV's name within its analysis: ``table-1``, ``figure-2-1``, ``study/samples``."""
    parts = path.split("/")
    name = "/".join(parts[2:]) if parts[0] == "files" else parts[-1]
    return name[:-4] if name.endswith(".csv") else name


def primary(keys: Sequence[str]) -> Optional[str]:
    """The table a result's ``to_pandas()`` gives: its first table of results (``table-0`` is the
    expectations' checks), else its first figure's data, else the checks."""
    for prefix in ("table-", "figure-", "study/"):
        for k in keys:
            if k.startswith(prefix) and k != "table-0":
                return k
    return keys[0] if keys else None


# --- gridded results as xarray -------------------------------------------------------------------------


def _branches(xr: Any, d: dict, list_key: str, fields: dict) -> Any:
    """A Dataset over speed × branch of the fields (name in the result → (variable, units)) of each entry
    of ``d[list_key]``, with the branches' type and starting frequency as coordinates."""
    branches = d[list_key]
    speeds = np.asarray(d["speeds_rpm"], dtype=float)
    coords = {"speed_rpm": ("speed_rpm", speeds, {"units": "rpm"}), "branch": np.arange(1, len(branches) + 1)}
    if branches and "type" in branches[0]:
        coords["type"] = ("branch", [b["type"] for b in branches])
    for start in ("frequency_hz_at_start", "frequency_hz_at_0"):
        if branches and start in branches[0]:
            coords[start] = ("branch", [b[start] for b in branches], {"units": "Hz"})
    data = {}
    for field, (name, units) in fields.items():
        values = np.array([[np.nan if v is None else v for v in b[field]] for b in branches], dtype=float)
        data[name] = (("speed_rpm", "branch"), values.T.reshape(len(speeds), len(branches)), {"units": units})
    return xr.Dataset(data, coords=coords, attrs={"kind": d["kind"], "frame": d.get("frame", "rotating")})


def _campbell(xr: Any, d: dict) -> Any:
    return _branches(xr, d, "branches", {"frequencies_hz": ("frequency_hz", "Hz")})


def _frf(xr: Any, d: dict) -> Any:
    curves = d["curves"]
    speeds = np.asarray(d["speeds_rpm"], dtype=float)
    freqs = np.asarray(d["frequencies_hz"], dtype=float)
    shape = (len(speeds), len(freqs), len(curves))
    mag, phase = np.empty(shape), np.empty(shape)
    for c, curve in enumerate(curves):
        for s, at in enumerate(curve["speeds"]):
            mag[s, :, c] = [np.nan if v is None else v for v in at["magnitude_db"]]
            phase[s, :, c] = [np.nan if v is None else v for v in at["phase_deg"]]
    coords = {
        "speed_rpm": ("speed_rpm", speeds, {"units": "rpm"}),
        "frequency_hz": ("frequency_hz", freqs, {"units": "Hz"}),
        "channel": [c["label"] for c in curves],
    }
    dims = ("speed_rpm", "frequency_hz", "channel")
    return xr.Dataset(
        {
            "magnitude_db": (dims, mag, {"units": "dB re 1 m/N"}),
            "phase_deg": (dims, phase, {"units": "deg"}),
        },
        coords=coords,
        attrs={"kind": "frf", "frame": d.get("frame", "")},
    )


def _spectra(xr: Any, d: dict) -> Any:
    recs = d["recordings"]
    grids = [tuple(r["frequencies_hz"]) for r in recs]
    if len(set(grids)) != 1:
        raise ValueError(
            "the recordings of this spectra analysis have different frequency lines (different sample rates): "
            "give one with to_xarray(recording=ID)"
        )
    freqs = np.asarray(grids[0], dtype=float)
    channels = list(d["channels"])
    psd = np.full((len(recs), len(channels), len(freqs)), np.nan)
    for r, rec in enumerate(recs):
        for c, ch in enumerate(channels):
            if ch in rec["channels"]:
                psd[r, c] = [np.nan if v is None else v for v in rec["channels"][ch]]
    units = d.get("units") or "unit²/Hz"
    return xr.DataArray(
        psd,
        dims=("recording", "channel", "frequency_hz"),
        coords={
            "recording": [rec["id"] for rec in recs],
            "channel": channels,
            "frequency_hz": ("frequency_hz", freqs, {"units": "Hz"}),
        },
        name="psd",
        attrs={"units": units, "kind": "spectra", "welch": str(d.get("welch", ""))},
    )


def _study(xr: Any, samples: Any) -> Any:
    mode_cols = [c for c in samples.columns if c.endswith(" (Hz)")]
    params = [c for c in samples.columns[1:] if c not in mode_cols]
    values = samples[mode_cols].to_numpy(dtype=float)
    coords = {"case": samples.iloc[:, 0].to_numpy(), "mode": [c[: -len(" (Hz)")] for c in mode_cols]}
    for p in params:
        coords[p] = ("case", samples[p].to_numpy())
    return xr.DataArray(values, dims=("case", "mode"), coords=coords, name="frequency_hz", attrs={"units": "Hz", "kind": "study"})


GRIDDED = ("campbell", "train_campbell", "damping_vs_speed", "frf", "spectra", "study")


def to_xarray(d: dict, frames: Any, recording: Optional[str] = None) -> Any:
    """A gridded result as xarray (see :meth:`gearlab.Result.to_xarray`)."""
    xr = _need("xarray")
    kind = d.get("kind")
    if kind in ("campbell", "train_campbell"):
        return _campbell(xr, d)
    if kind == "damping_vs_speed":
        fields = {"frequencies_hz": ("frequency_hz", "Hz"), "damping_ratio": ("damping_ratio", "1")}
        return _branches(xr, d, "modes", fields)
    if kind == "frf":
        return _frf(xr, d)
    if kind == "spectra":
        if recording is not None:
            d = dict(d, recordings=[r for r in d["recordings"] if r["id"] == recording])
            if not d["recordings"]:
                raise KeyError(f"no recording `{recording}` in this spectra analysis")
        return _spectra(xr, d)
    if kind == "study":
        samples = frames().get("study/samples")
        if samples is None:
            raise ValueError("a study's cases are gridded only when it writes them: set `write_samples: true` on the study")
        return _study(xr, samples)
    raise ValueError(f"a `{kind}` result is not gridded; its tables are DataFrames: to_pandas()")
