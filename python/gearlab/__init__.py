"""gearlab from Python: planetary-gear vibration experiments (Lin & Parker model) with typed results.

The same core as the ``gearlab`` command line: a spec is checked and run by it, results are the typed
results of each analysis kind (their numeric fields as NumPy arrays), and reports are written with the
CLI's safety rules.

    >>> import gearlab
    >>> spec = gearlab.load("specs/test-rig.yaml")
    >>> report = spec.with_value("gear.mesh.sun_planet.k", 2e8).run(analyses=["modes"])
    >>> report["modes"].modes[0].frequency_hz
"""

from __future__ import annotations

import copy
import html
import json
import math
import numbers
import os
import re
from collections.abc import Mapping
from typing import Any, Callable, Iterable, List, Iterator, NoReturn, Optional, Sequence, Type, TypeVar, Union

import numpy as np

from . import _native
from . import _tables
from ._files import Channel, DataFile, read
from ._model import Model, Modes

__all__ = [
    "GearlabError",
    "SpecError",
    "AnalysisError",
    "OutputError",
    "NotConvergedError",
    "SingularError",
    "NoStablePoleError",
    "DivergedError",
    "InsufficientDataError",
    "UnsupportedError",
    "ParameterError",
    "InternalError",
    "Spec",
    "Report",
    "Result",
    "Records",
    "Model",
    "Modes",
    "Channel",
    "DataFile",
    "read",
    "load",
    "loads",
    "run_many",
    "results",
    "results_schema",
    "__version__",
]

__version__: str = _native.__version__

PathLike = Union[str, "os.PathLike[str]"]


class GearlabError(Exception):
    """Every error gearlab raises. ``str(e)`` is the message the CLI prints."""


class SpecError(GearlabError, ValueError):
    """A spec (or a value set on it) is malformed or asks for something impossible.

    ``file``, ``line`` and ``column`` locate it (1-based; ``None`` where unknown), ``path`` is the field
    (``gear.carrier.mass``, ``analyses[1].frame``) and ``hint`` says what is allowed.
    """

    def __init__(
        self,
        message: str,
        file: Optional[str] = None,
        line: Optional[int] = None,
        column: Optional[int] = None,
        path: Optional[str] = None,
        hint: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column
        self.path = path
        self.hint = hint


class AnalysisError(GearlabError, RuntimeError):
    """An analysis failed (a numerical method did not converge, a matrix was singular, ...)."""

    def __init__(self, message: str, analysis: Optional[str] = None) -> None:
        super().__init__(message)
        self.analysis = analysis


class NotConvergedError(AnalysisError):
    """A numerical method did not converge (an eigen-solver, an integrator, an optimiser)."""


class SingularError(AnalysisError):
    """A matrix that must be invertible (or positive definite) is not: an undamped resonance, a
    rigid-body mode, a singular mass matrix, coinciding poles."""


class NoStablePoleError(AnalysisError):
    """An identification found no pole stable over the required successive orders in its band."""


class DivergedError(AnalysisError):
    """A response or a solution grew without bound or became non-finite."""


class InsufficientDataError(AnalysisError):
    """The data holds too little for the method (points in a band, frequency lines, tacho pulses)."""


class UnsupportedError(AnalysisError):
    """The method does not apply to this model or these inputs."""


class ParameterError(AnalysisError):
    """A model parameter could not be set to a value (an optimiser's trial, a study's case)."""


class InternalError(AnalysisError):
    """Something gearlab's checks should have made impossible: a bug in gearlab, please report it."""


#: The exception class of each kind of analysis error (``Error::kind`` in the core, ``failure`` of a
#: failed analysis in results.json).
_ANALYSIS_ERRORS = {
    "not_converged": NotConvergedError,
    "singular": SingularError,
    "no_stable_pole": NoStablePoleError,
    "diverged": DivergedError,
    "insufficient_data": InsufficientDataError,
    "unsupported": UnsupportedError,
    "parameter": ParameterError,
    "internal": InternalError,
}


class OutputError(GearlabError, OSError):
    """A report could not be written, or gearlab refused to write it (it never replaces a folder it did
    not create)."""


def _raise(e: Exception) -> NoReturn:
    kind, message, file, line, column, path, hint = e.args
    if kind == "spec":
        raise SpecError(message, file, line, column, path, hint) from None
    if kind in ("io", "usage", "output"):
        raise OutputError(message) from None
    raise _ANALYSIS_ERRORS.get(kind, AnalysisError)(message) from None


def _number(x: Any) -> bool:
    return x is None or (isinstance(x, (int, float)) and not isinstance(x, bool))


def _array(v: Any) -> Any:
    """A JSON value with its numeric lists as NumPy arrays: a list of numbers (``null`` read as NaN) is a
    1-D array, int64 when every entry is a whole JSON integer and float64 otherwise; a list of such lists
    of one length is a 2-D array; objects become :class:`Result`; everything else stays as it is."""
    if isinstance(v, dict):
        return Result(v)
    if isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
        return Records(Result(x) for x in v)
    if isinstance(v, list):
        if v and all(_number(x) for x in v) and any(x is not None for x in v):
            if all(isinstance(x, int) for x in v):
                return _frozen(np.asarray(v, dtype=np.int64))
            return _frozen(np.asarray([np.nan if x is None else x for x in v], dtype=np.float64))
        if (
            v
            and all(isinstance(r, list) and r and all(_number(x) for x in r) for r in v)
            and len({len(r) for r in v}) == 1
            and any(x is not None for r in v for x in r)
        ):
            return _frozen(np.asarray([[np.nan if x is None else x for x in r] for r in v], dtype=np.float64))
        return [_array(x) for x in v]
    return v


def _frozen(a: np.ndarray) -> np.ndarray:
    """A result's array, read-only: a result is what the run computed, so writing into it raises instead
    of changing what later reads of the same result return (``a.copy()`` gives a writable one)."""
    a.flags.writeable = False
    return a


T = TypeVar("T")
R = TypeVar("R", bound="Result")


class Records(List[T]):
    """A list of results of one shape (the modes of a modal analysis, the branches of a Campbell
    diagram): a field by attribute gives that field of every entry, as an array where it is numeric
    (``modes.frequency_hz`` is a float64 array, one entry per mode; ``branches.frequencies_hz`` a
    branch × speed array)."""

    def __getattr__(self, key: str) -> Any:
        if key.startswith("_") or not self:
            raise AttributeError(key)
        if not all(key in r for r in self):
            raise AttributeError(f"no field `{key}` in every entry; fields: {', '.join(self[0])}")
        return _array([r.to_dict()[key] for r in self])


class Result(Mapping):
    """One typed result (an analysis's, or a nested part of it): its fields by attribute or by key, as
    results.json names them; numeric lists are NumPy arrays (see :func:`_array`)."""

    def __init__(self, data: dict, frames: Optional[Any] = None) -> None:
        self._data = data
        self._cache: dict = {}
        # An analysis's own result can give its report's tables (a nested part cannot).
        self._frames = frames

    def __getitem__(self, key: str) -> Any:
        if key not in self._cache:
            self._cache[key] = _array(self._data[key])
        return self._cache[key]

    def _field(self, key: str, cls: Optional[type] = None, how: Optional[str] = None) -> Any:
        """A field for a typed property: absent as None; an object as ``cls``, a list of objects as
        :class:`Records` of ``cls``; anything else as ``self[key]``."""
        if key not in self._data or self._data[key] is None:
            return None
        if cls is None:
            return self[key]
        if key not in self._cache:
            v = self._data[key]
            if how == "many" and isinstance(v, list):
                self._cache[key] = Records(cls(x) if isinstance(x, dict) else _array(x) for x in v)
            elif how == "one" and isinstance(v, dict):
                self._cache[key] = cls(v)
            else:
                self._cache[key] = _array(v)
        return self._cache[key]

    def __getattr__(self, key: str) -> Any:
        if key.startswith("_"):
            raise AttributeError(key)
        try:
            return self[key]
        except KeyError:
            raise AttributeError(f"no field `{key}`; fields: {', '.join(self._data)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __dir__(self) -> Iterable[str]:
        return list(self._data) + ["to_dict", "to_pandas", "to_xarray", "frames", "plot"]

    def plot(self, ax: Any = None) -> Any:
        """A matplotlib figure of the result, with the report's conventions and colours, on ``ax`` (a new
        figure when None); returns the Axes. For ``campbell`` and ``train_campbell`` (branches coloured by
        mode type, excitation lines, crossings, the operating range), ``damping_vs_speed``, ``pole_map``,
        ``frf`` (magnitude), ``spectra`` (PSD), ``modal_identification`` (the stabilisation diagram with
        the selected poles) and ``mac``. Needs matplotlib."""
        from . import _plots

        try:
            return _plots.plot(self._data, ax)
        except ValueError as e:
            raise UnsupportedError(str(e)) from None

    def frames(self) -> dict:
        """Every data CSV of this analysis in the report, as pandas DataFrames by name: ``table-K`` (the
        tables, ``table-0`` the ``expect:`` checks), ``figure-K-J`` (each figure panel's numbers) and files
        that are tables (``study/samples``). Each equals its CSV cell for cell (whole numbers int64, numbers
        float64 with an empty cell NaN, true/false bool, text categorical); ``df.attrs`` holds the caption
        and the CSV's path in the report folder. Needs pandas."""
        if self._frames is None:
            raise TypeError("only an analysis's own result has tables: report[id].frames()")
        return self._frames()

    def to_pandas(self, name: Optional[str] = None) -> Any:
        """One of :meth:`frames` (by name), or the analysis's main table: its first table of results, else
        its first figure's numbers. Needs pandas."""
        frames = self.frames()
        key = _tables.primary(list(frames)) if name is None else name
        if key is None:
            raise KeyError("this analysis has no tables in its report")
        if key not in frames:
            raise KeyError(f"no table `{key}`; tables: {', '.join(frames)}")
        return frames[key]

    def to_xarray(self, recording: Optional[str] = None) -> Any:
        """A gridded result as xarray, with coordinates and units as attributes: ``campbell`` and
        ``train_campbell`` (speed × branch), ``damping_vs_speed`` (speed × mode: frequency and damping
        ratio), ``frf`` (speed × frequency × channel: magnitude and phase), ``spectra`` (recording ×
        channel × frequency), ``study`` (case × mode, from its cases when it writes them). Needs xarray."""
        frames = self._frames if self._frames is not None else dict
        try:
            return _tables.to_xarray(self._data, frames, recording)
        except ValueError as e:
            raise UnsupportedError(str(e)) from None

    def to_dict(self) -> dict:
        """The plain JSON value (as in results.json), a copy of its own: changing it changes no result."""
        return copy.deepcopy(self._data)

    def __repr__(self) -> str:
        head = ", ".join(list(self._data)[:8])
        more = ", …" if len(self._data) > 8 else ""
        kind = f"{self._data['kind']} " if "kind" in self._data else ""
        return f"<gearlab.Result {kind}{{{head}{more}}}>"


class Report:
    """The outcome of :meth:`Spec.run`: each analysis's typed result by id, results.json as a dict, and
    the HTML report on request."""

    def __init__(self, native: Any) -> None:
        self._native = native
        self._failed = dict(native.failures())
        outline = native.outline()
        if outline is None:
            # A report that came back through pickle: its results.json holds everything.
            whole = json.loads(native.results_json())
            self._title = whole["title"]
            self._kinds = {a["id"]: a["kind"] for a in whole["analyses"]}
            self._parsed: dict = {a["id"]: a for a in whole["analyses"]}
        else:
            # Each analysis's results are parsed when first asked for (a sweep's are megabytes of JSON).
            self._title, kinds = outline
            self._kinds = dict(kinds)
            self._parsed = {}
        self._html: Optional[str] = None
        self._files: Optional[dict] = None
        self._index: Optional[list] = None
        self._frame_cache: dict = {}

    def __getstate__(self) -> dict:
        # A report travels (pickle, multiprocessing, copy.deepcopy) as its rendered files, results.json,
        # its failures and its inputs: a copy writes the same folder, with the same checks.
        files, data = self._rendered()
        return {
            "files": [(name, bytes(b)) for name, b in files.items()],
            "data": list(data),
            "json": self._native.results_json(),
            "failures": list(self._native.failures()),
            "inputs": list(self._native.inputs()),
        }

    def __setstate__(self, state: dict) -> None:
        native = _native.NativeReport(
            state["files"], state.get("data", []), state["json"], state["failures"], state["inputs"]
        )
        self.__init__(native)  # type: ignore[misc]

    def _analysis(self, id: str) -> dict:
        """An analysis's object of results.json (parsed once)."""
        if id not in self._parsed:
            self._parsed[id] = json.loads(self._native.analysis_json(id))
        return self._parsed[id]

    @property
    def title(self) -> str:
        """The spec's title."""
        return str(self._title)

    @property
    def ids(self) -> list:
        """The analysis ids, in the spec's order."""
        return list(self._kinds)

    @property
    def failed(self) -> dict:
        """The analyses that failed: id → message."""
        return dict(self._failed)

    def __getitem__(self, id: str) -> Result:
        if id in self._failed:
            cls = _ANALYSIS_ERRORS.get(self._analysis(id).get("failure", ""), AnalysisError)
            raise cls(f"analysis `{id}` failed: {self._failed[id]}", analysis=id)
        if id not in self._kinds:
            raise KeyError(f"no analysis `{id}`; ids: {', '.join(self._kinds)}")
        data = copy.deepcopy(self._analysis(id))
        cls = results.KINDS.get(data.get("kind", ""), Result)
        return cls(data, frames=lambda: self._frames_of(id))

    def result(self, id: str, cls: Type[R]) -> R:
        """``report[id]`` typed as its kind's class (``gearlab.results.CampbellResult``), for editors and
        type checkers; a :class:`TypeError` when the analysis is of another kind."""
        r = self[id]
        if not isinstance(r, cls):
            raise TypeError(f"analysis `{id}` is a `{self._kinds[id]}`, not a {cls.__name__}")
        return r

    def _rendered(self) -> tuple:
        """The report's files (path → bytes) and data index, rendered once."""
        if self._files is None or self._index is None:
            try:
                files, index = self._native.files_and_data()
                self._files, self._index = dict(files), list(index)
            except _native.NativeError as e:
                _raise(e)
        return self._files, self._index

    def _frames_of(self, id: Optional[str]) -> dict:
        if id not in self._frame_cache:
            files, index = self._rendered()
            self._frame_cache[id] = {
                _tables.key(path): _tables.frame(files[path], caption, path)
                for analysis, path, caption in index
                if analysis == id and path in files
            }
        return dict(self._frame_cache[id])

    def tables(self) -> dict:
        """The gear's own tables (its bodies, supports and meshes; a train's stages) as DataFrames, by
        name (``table-1``, …), equal to the report's ``tables/gear/`` CSVs, and the CSV of each simulated
        recording the spec writes (``recordings/<id>.csv``, by its id). Needs pandas."""
        return self._frames_of(None)

    def __contains__(self, id: object) -> bool:
        return id in self._kinds

    def __iter__(self) -> Iterator[str]:
        return iter(self._kinds)

    def __len__(self) -> int:
        return len(self._kinds)

    def to_dict(self) -> dict:
        """results.json as a dict (equal to the file the CLI writes for the same spec)."""
        return json.loads(self._native.results_json())

    def html(self) -> str:
        """index.html's text: one self-contained page (inline CSS and SVG, no script)."""
        if self._html is None:
            try:
                self._html = self._native.html()
            except _native.NativeError as e:
                _raise(e)
        return self._html

    def write(self, out: PathLike) -> str:
        """Writes the report folder (index.html, results.json, CSVs, SVGs) and returns its path. An
        existing folder is replaced only when it is a gearlab report or empty: anything else raises
        :class:`OutputError` and nothing is written."""
        try:
            return self._native.write(os.fspath(out))
        except _native.NativeError as e:
            _raise(e)

    def _repr_html_(self) -> str:
        return _inline(self.html())

    def analysis_html(self, id: str) -> str:
        """One analysis's section of the report, as a self-contained page (for Jupyter)."""
        page = self.html()
        # The section's anchor is the report's own (unique) slug of the id: found through the contents link.
        links = re.findall(r'<a href="#(a-[^"]+)">(.*?)</a>', page)
        anchor = next((a for a, text in links if html.unescape(text) == id), "a-" + id)
        m = re.search(r'<section id="' + re.escape(anchor) + r'">.*?</section>', page, re.S)
        if m is None:
            raise KeyError(f"no analysis `{id}`; ids: {', '.join(self._kinds)}")
        head = page[: page.index("<body")]
        return _inline(head + "<body><main>" + m.group(0) + "</main></body></html>")

    def __repr__(self) -> str:
        return f"<gearlab.Report {self._title!r}: {', '.join(self._kinds)}>"


def _inline(page: str) -> str:
    """A page shown inside a notebook cell: an iframe of its own, so its styles stay in it."""
    escaped = page.replace("&", "&amp;").replace('"', "&quot;")
    return f'<iframe srcdoc="{escaped}" style="width:100%;height:640px;border:0"></iframe>'


class Spec:
    """A spec's text (with values set on it by :meth:`with_value`), checked and run by the gearlab core.

    ``name`` stands for the spec's file in messages and results.json, and data files named in the spec are
    read relative to its folder.
    """

    def __init__(self, text: str, name: PathLike = "spec.yaml", overrides: Sequence[tuple] = ()) -> None:
        if not isinstance(text, str):
            raise SpecError(f"a spec is YAML text (str), got {type(text).__name__}", path="")
        self.text = text
        # Absolute from the start: data files named in the spec are read from its folder, and a report
        # written after an `os.chdir` still knows which files were its inputs.
        self.name = os.path.abspath(_path_name(name))
        self.overrides = tuple((str(p), _value(str(p), v)) for p, v in overrides)

    @classmethod
    def from_dict(cls, d: Mapping, name: PathLike = "spec.yaml") -> "Spec":
        """A spec from a dict shaped like the YAML. Values are plain JSON values: numbers (NumPy numeric
        scalars and arrays are taken as numbers and lists), strings, booleans, lists (tuples too) and
        dicts with string keys; anything else (bytes, complex, NaN or infinity, a non-string key, a dict
        that contains itself) raises :class:`SpecError` with the ``path`` of the value."""
        if not isinstance(d, Mapping):
            raise SpecError(f"a spec is a mapping, got {type(d).__name__}", path="")
        plain = _plain(d, "", set())
        _numbers_not_text(plain, _spec_schema(), _spec_schema(), "")
        return cls(json.dumps(plain, indent=1, allow_nan=False), name)

    def validate(self) -> dict:
        """Checks the spec as ``gearlab run`` does before computing anything; raises :class:`SpecError`.
        Returns its title, analyses (id and kind) and warnings."""
        try:
            return json.loads(_native.check(self.name, self.text, list(self.overrides)))
        except _native.NativeError as e:
            _raise(e)

    def with_value(self, path: str, value: float) -> "Spec":
        """A copy with one parameter set (the paths of ``over:``, e.g. ``gear.mesh.sun_planet.k``);
        checked when the copy is validated or run. The value is a real number: an ``int``, a ``float`` or
        a NumPy numeric scalar; a bool, a string, bytes or a complex number raises :class:`SpecError`
        with the ``path``."""
        if not isinstance(path, str):
            raise SpecError(f"a parameter path is a str such as `gear.carrier.mass`, got {type(path).__name__}", path="")
        copy_ = Spec(self.text, self.name, self.overrides)
        copy_.overrides = self.overrides + ((path, _value(path, value)),)
        return copy_

    def model(self, speed_rpm: float = 0.0, frame: str = "rotating", coriolis: bool = True) -> Model:
        """The spec's model (its gear, train or ``system:``) at a carrier speed (a train's input speed) in a
        frame: the matrices the CLI assembles, as NumPy arrays labelled by coordinate (see :class:`Model`),
        with ``modes()`` and ``frf()`` by the CLI's solvers. Raises :class:`SpecError` for a spec that does
        not check."""
        speed = _value("speed_rpm", speed_rpm)
        if frame not in ("fixed", "rotating"):
            raise SpecError(f"frame `{frame}`: the frames are `fixed` and `rotating`", path="frame")
        try:
            native = _native.model(self.name, self.text, list(self.overrides))
            return Model(native, speed, frame, bool(coriolis))
        except _native.NativeError as e:
            _raise(e)

    def run(
        self,
        analyses: Optional[Sequence[str]] = None,
        out: Optional[PathLike] = None,
        progress: Union[bool, Callable[[str, int, int], Any]] = False,
    ) -> Report:
        """Runs the spec's analyses (or only those named), with the GIL released; writes the report to
        ``out`` when given. Ctrl-C (KeyboardInterrupt) stops the run at its next step, nothing written.

        ``progress=True`` shows the progress of each long loop: as tqdm bars where tqdm is installed (in a
        notebook too), else as lines on stderr. A callable is called as ``progress(label, done, total)``
        whenever a loop advances (from the calling thread, at most every 50 ms); its exception stops the
        run and is raised here."""
        if isinstance(analyses, str):
            analyses = [analyses]
        if analyses is not None and not all(isinstance(a, str) for a in analyses):
            raise SpecError("analyses are given by their ids (str)", path="analyses")
        watch, close = _watcher(progress)
        try:
            native = _native.run(
                self.name,
                self.text,
                list(self.overrides),
                None if analyses is None else list(analyses),
                progress is True and watch is None,
                None if out is None else os.path.abspath(os.fspath(out)),
                watch,
            )
        except _native.NativeError as e:
            _raise(e)
        finally:
            close()
        report = Report(native)
        if out is not None:
            report.write(out)
        return report

    def __repr__(self) -> str:
        sets = "".join(f", {p}={v!r}" for p, v in self.overrides)
        return f"<gearlab.Spec {self.name}{sets}>"


def _watcher(progress: Any) -> tuple:
    """The native run's watcher for ``progress`` (None for none or stderr lines) and what closes it."""
    if callable(progress) and not isinstance(progress, bool):
        seen: dict = {}

        def call(bars: list) -> None:
            for k, (label, done, total) in enumerate(bars):
                if seen.get(k) != done:
                    seen[k] = done
                    progress(label, done, total)

        return call, lambda: None
    if progress is True:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            return None, lambda: None
        bars: list = []

        def show(now: list) -> None:
            for k, (label, done, total) in enumerate(now):
                if k == len(bars):
                    bars.append(tqdm(total=total, desc=label, leave=False))
                bars[k].update(done - bars[k].n)

        return show, lambda: [b.close() for b in bars]
    if progress is not False and progress is not None:
        raise SpecError(f"progress is True, False or a callable, got {type(progress).__name__}", path="progress")
    return None, lambda: None


def run_many(
    specs: Iterable[Union["Spec", PathLike]],
    workers: Optional[int] = None,
    analyses: Optional[Sequence[str]] = None,
) -> list:
    """Runs several specs (:class:`Spec` objects or spec files) on ``workers`` threads (default: the
    machine's cores), each with the GIL released, so they compute in parallel; returns their reports in
    the order given. The first failure (a :class:`SpecError`, an :class:`OutputError`) is raised once every
    run has stopped; an analysis that fails stays in its report (``report.failed``), as with :meth:`Spec.run`."""
    from concurrent.futures import ThreadPoolExecutor

    todo = [s if isinstance(s, Spec) else load(s) for s in specs]
    if workers is not None and (not isinstance(workers, int) or isinstance(workers, bool) or workers < 1):
        raise SpecError(f"workers is a whole number ≥ 1, got {workers!r}", path="workers")
    n = workers or os.cpu_count() or 1
    with ThreadPoolExecutor(max_workers=min(n, max(1, len(todo)))) as pool:
        futures = [pool.submit(s.run, analyses) for s in todo]
        return [f.result() for f in futures]


def load(path: PathLike) -> Spec:
    """Reads a spec file (its folder is where relative data paths are read from; the path is made
    absolute now, so a later ``os.chdir`` changes neither)."""
    p = os.path.abspath(_path_name(path))
    with open(p, encoding="utf-8") as f:
        return Spec(f.read(), p)


def loads(text: str, name: PathLike = "spec.yaml") -> Spec:
    """A spec from YAML text; ``name`` (a str or a path) stands for its file: data files are read from
    its folder, taken from the current folder now."""
    return Spec(text, name)


def _path_name(name: Any) -> str:
    """A spec's name as a str (a str or an ``os.PathLike``); a :class:`SpecError` for anything else."""
    try:
        name = os.fspath(name)
    except TypeError:
        raise SpecError(f"a spec's name is a str or a path, got {type(name).__name__}", path="") from None
    if isinstance(name, bytes):
        raise SpecError("a spec's name is a str or a path, got bytes", path="")
    return name


def _value(path: str, v: Any) -> float:
    """A parameter value as the core takes it: a finite real number (int, float, NumPy integer or float
    scalar); anything else is a :class:`SpecError` naming the path and what was given."""
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Integral, numbers.Real)):
        raise SpecError(
            f"`{path}` takes a number (int or float), got {type(v).__name__} {_shown(v)}",
            path=path,
            hint="give the value in SI units as a number, e.g. 2e8",
        )
    try:
        x = float(v)
    except OverflowError:
        raise SpecError(f"`{path}`: {_shown(v)} is too large for a floating-point number", path=path) from None
    if not math.isfinite(x):
        raise SpecError(f"`{path}` takes a finite number, got {x}", path=path)
    return x


_SCHEMA: Optional[dict] = None


def _spec_schema() -> dict:
    """The spec's JSON Schema (read once)."""
    global _SCHEMA
    if _SCHEMA is None:
        _SCHEMA = json.loads(_native.spec_schema())
    return _SCHEMA


def _numeric_only(schema: dict, root: dict, depth: int = 0) -> bool:
    """Whether every value the schema allows (other than null) is a number."""
    if depth > 20:
        return False
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[-1]
        return _numeric_only(root.get("definitions", {}).get(name, {}), root, depth + 1)
    for key in ("anyOf", "oneOf"):
        if key in schema:
            branches = [b for b in schema[key] if b.get("type") != "null"]
            return bool(branches) and all(_numeric_only(b, root, depth + 1) for b in branches)
    t = schema.get("type")
    types = set(t) if isinstance(t, list) else {t}
    types.discard("null")
    return bool(types) and types <= {"number", "integer"}


def _resolve(schema: dict, root: dict) -> list:
    """The object or array schemas a value may match (through `$ref`, `anyOf`, `oneOf`)."""
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[-1]
        return _resolve(root.get("definitions", {}).get(name, {}), root)
    out = []
    for key in ("anyOf", "oneOf", "allOf"):
        for b in schema.get(key, []):
            out += _resolve(b, root)
    return out + [schema]


def _numbers_not_text(v: Any, schema: dict, root: dict, path: str) -> None:
    """A :class:`SpecError` where a string stands for a field that takes only numbers (``"mass": "5.43"``:
    a number in quotes is text, and a typed caller means a number)."""
    if isinstance(v, str):
        if _numeric_only(schema, root):
            raise SpecError(
                f"`{path}` takes a number, got the text {_shown(v)}",
                path=path,
                hint="give the number itself, not in quotes, e.g. 5.43",
            )
        return
    for s in _resolve(schema, root):
        if isinstance(v, dict) and "properties" in s:
            props = s["properties"]
            const = props.get("kind", {}).get("const") if isinstance(props.get("kind"), dict) else None
            if const is not None and v.get("kind") != const:
                continue  # another analysis kind's fields
            extra = s.get("additionalProperties")
            for k, x in v.items():
                sub = props.get(k, extra if isinstance(extra, dict) else None)
                if sub is not None:
                    _numbers_not_text(x, sub, root, f"{path}.{k}" if path else k)
        elif isinstance(v, list) and isinstance(s.get("items"), dict):
            for i, x in enumerate(v):
                _numbers_not_text(x, s["items"], root, f"{path}[{i}]")


def _shown(v: Any) -> str:
    """A value for a message, at most 60 characters."""
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "…"


def _plain(v: Any, path: str, seen: set) -> Any:
    """``v`` as plain JSON (see :meth:`Spec.from_dict`), or a :class:`SpecError` at its ``path``."""
    at = path or "(the spec)"
    if isinstance(v, (dict, list, tuple, np.ndarray)) or isinstance(v, Mapping):
        if id(v) in seen:
            raise SpecError(f"`{at}` contains itself", path=path)
        seen = seen | {id(v)}
    if isinstance(v, Mapping):
        out = {}
        for k, x in v.items():
            if not isinstance(k, str):
                raise SpecError(f"`{at}` has the key {_shown(k)}; keys are str", path=path)
            out[k] = _plain(x, f"{path}.{k}" if path else k, seen)
        return out
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return [_plain(x, f"{path}[{i}]", seen) for i, x in enumerate(v)]
    if v is None or isinstance(v, (str, bool)):
        return v
    if isinstance(v, os.PathLike):
        # A data file's path (pathlib.Path) as its text.
        p = os.fspath(v)
        if isinstance(p, str):
            return p
    if isinstance(v, np.bool_):
        return bool(v)
    if isinstance(v, (numbers.Integral, numbers.Real)):
        if isinstance(v, numbers.Integral):
            if abs(int(v)) > 2**63:
                raise SpecError(f"`{at}` is {_shown(v)}, too large for a number of the spec", path=path)
            return int(v)
        x = float(v)
        if not math.isfinite(x):
            raise SpecError(f"`{at}` is {x}; values are finite numbers", path=path)
        return x
    raise SpecError(
        f"`{at}` is {type(v).__name__} {_shown(v)}; a spec holds numbers, strings, booleans, lists and maps",
        path=path,
    )


def results_schema() -> dict:
    """The JSON Schema (draft-07) of results.json, as ``gearlab schema --results`` prints it."""
    return json.loads(_native.results_schema())


from . import results  # noqa: E402  (the typed classes derive from Result and Records, defined above)
