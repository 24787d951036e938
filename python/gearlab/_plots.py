"""One-line matplotlib figures of results (``result.plot(ax=None)``), with the report's conventions: the
same colour for a mode type in every figure (Okabe & Ito's colour-blind-safe set: rotational blue,
translational vermillion, planet bluish green, mixed reddish purple), excitation lines dashed and labelled,
crossings as open circles, stable poles filled and unstable ones red crosses.

matplotlib is optional (``pip install matplotlib``); it is imported only when a figure is asked for.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

#: The report's palette (src/plot/chart.rs), one colour per mode type first.
PALETTE = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#8c564b", "#56b4e9", "#3c3c3c"]
TYPES = ["rotational", "translational", "planet", "mixed"]


def type_colour(t: Optional[str]) -> str:
    """The colour of a mode type (a train's other types share the mixed colour)."""
    return PALETTE[TYPES.index(t)] if t in TYPES else PALETTE[3]


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError("result.plot() needs matplotlib, an optional dependency of gearlab: pip install matplotlib") from None
    return plt.figure(figsize=(7.0, 4.5)).add_subplot()


def _nan(values: Any) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _finish(ax: Any, xlabel: str, ylabel: str, title: str, legend: Optional[str] = "small") -> Any:
    """Labels, title and (with a font size) the legend of a figure; returns the Axes."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    if legend:
        ax.legend(fontsize=legend, frameon=False)
    return ax


def _type_legend(ax: Any, types: list) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=type_colour(t), label=t) for t in dict.fromkeys(types)]
    extra = [h for h in ax.get_legend_handles_labels()[0]]
    ax.legend(handles=handles + extra, fontsize="small", frameon=False)


def campbell(d: dict, ax: Any) -> Any:
    speeds = np.asarray(d["speeds_rpm"], dtype=float)
    types = []
    for b in d["branches"]:
        types.append(b.get("type"))
        ax.plot(speeds, _nan(b["frequencies_hz"]), color=type_colour(b.get("type")), lw=1.2)
    top = d.get("max_frequency_hz") or np.nanmax([np.nanmax(_nan(b["frequencies_hz"])) for b in d["branches"]] or [1.0])
    for k, e in enumerate(d.get("excitations", [])):
        per_rpm = e.get("frequency_hz_per_rpm")
        if per_rpm is None and "carrier_order" in e:
            per_rpm = e["carrier_order"] / 60.0
        if per_rpm is None and "order" in e and "mesh_frequency_per_rpm" in d:
            per_rpm = e["order"] * d["mesh_frequency_per_rpm"]
        if per_rpm is None:
            continue
        ax.plot(speeds, per_rpm * speeds, ls="--", lw=0.9, color=PALETTE[7], alpha=0.7)
        if per_rpm > 0 and per_rpm * speeds[-1] > top:
            # A line that leaves through the top is named along it, just below the top edge.
            end = top / per_rpm
            ax.annotate(e.get("name", ""), (end, top), fontsize="x-small", color=PALETTE[7], rotation=90,
                        ha="right", va="top", xytext=(-1, -3), textcoords="offset points")
        else:
            end = speeds[-1]
            ax.annotate(e.get("name", ""), (end, per_rpm * end), fontsize="x-small", color=PALETTE[7],
                        xytext=(2, 0), textcoords="offset points", va="center")
    cx = [c["speed_rpm"] for c in d.get("crossings", [])]
    cy = [c["frequency_hz"] for c in d.get("crossings", [])]
    if cx:
        ax.plot(cx, cy, "o", mfc="none", mec="black", ms=6, label="crossing")
    lo, hi = (d.get("operating_range_rpm") or [None, None])[:2] if d.get("operating_range_rpm") else (None, None)
    if lo is not None and hi is not None:
        ax.axvspan(lo, hi, color=PALETTE[4], alpha=0.12, lw=0, label="operating range")
    ax.set_xlabel("Carrier speed (rpm)" if d["kind"] == "campbell" else "Input speed (rpm)")
    ax.set_ylabel("Natural frequency (Hz)")
    ax.set_xlim(speeds[0], speeds[-1])
    ax.set_ylim(0, top)
    ax.set_title(f"Campbell diagram ({d.get('frame', 'rotating')} frame)")
    _type_legend(ax, types)
    return ax


def damping_vs_speed(d: dict, ax: Any) -> Any:
    speeds = np.asarray(d["speeds_rpm"], dtype=float)
    types = []
    diverging = []
    for m in d["modes"]:
        zeta = 100 * _nan(m["damping_ratio"])
        # A real pole pair (a rigid-body or divergent motion) has no oscillation to damp: not drawn as a
        # ratio; a divergence is marked on the zero line.
        real = np.array(m.get("real_pole", [False] * len(zeta)), dtype=bool)
        zeta[real] = np.nan
        diverging += [s for s, st in zip(speeds, m.get("stability", [])) if st == "divergence"]
        if np.all(np.isnan(zeta)):
            continue
        types.append(m.get("type"))
        ax.plot(speeds, zeta, color=type_colour(m.get("type")), lw=1.2, marker=".", ms=3)
    if diverging:
        ax.plot(diverging, np.zeros(len(diverging)), "x", color="#c00000", ms=7, mew=1.5, label="divergence (real pole)")
    ax.axhline(0, color="black", lw=0.8)
    _finish(ax, "Carrier speed (rpm)", "Damping ratio ζ (%)", "Damping against speed (below zero: flutter)", None)
    _type_legend(ax, types)
    return ax


def pole_map(d: dict, ax: Any) -> Any:
    for k, speed in enumerate(d["speeds_rpm"]):
        p = np.array(d["poles"][k], dtype=float).reshape(-1, 2)
        colour = PALETTE[k % len(PALETTE)]
        ax.plot(p[:, 0], p[:, 1] / (2 * np.pi), "o", ms=3.5, color=colour, label=f"{speed:g} rpm")
    un = d.get("unstable", [])
    if un:
        u = np.array([x["pole"] for x in un], dtype=float).reshape(-1, 2)
        ax.plot(u[:, 0], u[:, 1] / (2 * np.pi), "x", color="#c00000", ms=7, mew=1.5, label="unstable")
    ax.axvline(0, color="black", lw=0.8)
    return _finish(ax, "Re s (1/s)", "Im s / 2π (Hz)", "Poles (right of the axis: unstable)")


def frf(d: dict, ax: Any) -> Any:
    f = np.asarray(d["frequencies_hz"], dtype=float)
    k = 0
    for curve in d["curves"]:
        for at in curve["speeds"]:
            label = curve["label"] + (f" at {at['speed_rpm']:g} rpm" if len(curve["speeds"]) > 1 else "")
            ax.plot(f, _nan(at["magnitude_db"]), color=PALETTE[k % len(PALETTE)], lw=1.0, label=label)
            k += 1
    ax.set_xscale("log")
    return _finish(ax, "Frequency (Hz)", "Receptance (dB re 1 m/N)", "Frequency response (magnitude)", "x-small")


def spectra(d: dict, ax: Any) -> Any:
    k = 0
    for rec in d["recordings"]:
        f = np.asarray(rec["frequencies_hz"], dtype=float)
        for ch, psd in rec["channels"].items():
            p = _nan(psd)
            label = ch if len(d["recordings"]) == 1 else f"{rec['id']}: {ch}"
            ax.semilogy(f[f > 0] if d.get("log_frequency") else f, p[f > 0] if d.get("log_frequency") else p,
                        color=PALETTE[k % len(PALETTE)], lw=0.9, label=label)
            k += 1
    if d.get("log_frequency"):
        ax.set_xscale("log")
    for m in d.get("markers", []):
        ax.axvline(m["frequency_hz"], color=PALETTE[7], lw=0.6, ls=":")
    units = d.get("units") or "unit"
    return _finish(ax, "Frequency (Hz)", f"PSD ({units}²/Hz)", "Power spectral density (Welch)", "x-small")


def modal_identification(d: dict, ax: Any) -> Any:
    diagram = d["diagram"]
    marks = {"stable": ("o", PALETTE[2]), "frequency": ("s", PALETTE[4]), "new": ("+", PALETTE[7])}
    for status, (marker, colour) in marks.items():
        pts = [(p["frequency_hz"], p["order"]) for p in diagram if p["status"] == status]
        if pts:
            x, y = zip(*pts)
            ax.plot(x, y, marker, ls="none", ms=3.5, color=colour, mfc=colour if marker != "s" else "none", label=status)
    chosen = [(m["frequency_hz"], m["order"]) for m in d.get("modes", []) if m.get("order") is not None]
    if chosen:
        x, y = zip(*chosen)
        ax.plot(x, y, "o", ms=10, mfc="none", mec="black", label="selected")
    ax.set_xlabel("Frequency (Hz)")
    ax.set_ylabel("Model order")
    ax.set_xlim(*d["band_hz"])
    ax.set_title("Stabilisation diagram")
    if d.get("frequencies_hz") and d.get("summed_frf_db"):
        twin = ax.twinx()
        twin.plot(d["frequencies_hz"], _nan(d["summed_frf_db"]), color=PALETTE[0], lw=0.8, alpha=0.6)
        twin.set_ylabel("Summed FRF (dB)")
    ax.legend(fontsize="x-small", frameon=False, loc="upper left")
    return ax


def mac(d: dict, ax: Any) -> Any:
    m = np.asarray(d["mac"], dtype=float)
    image = ax.imshow(m, vmin=0, vmax=1, cmap="viridis", origin="upper")
    labels = [str(x.get("mode", i + 1)) for i, x in enumerate(d.get("modes", []))] or [str(i + 1) for i in range(len(m))]
    ax.set_xticks(range(len(m)), labels, fontsize="x-small")
    ax.set_yticks(range(len(m)), labels, fontsize="x-small")
    ax.figure.colorbar(image, ax=ax, label="MAC")
    return _finish(ax, "Mode", "Mode", "MAC", legend=None)


KINDS = {
    "campbell": campbell,
    "train_campbell": campbell,
    "damping_vs_speed": damping_vs_speed,
    "pole_map": pole_map,
    "frf": frf,
    "spectra": spectra,
    "modal_identification": modal_identification,
    "mac": mac,
}


def plot(d: dict, ax: Any = None) -> Any:
    """The figure of a result (see :meth:`gearlab.Result.plot`)."""
    fn = KINDS.get(d.get("kind", ""))
    if fn is None:
        raise ValueError(f"no plot for a `{d.get('kind')}` result; plots: {', '.join(KINDS)} (the report has every figure)")
    return fn(d, _axes(ax))
