"""Type stubs of the extension module (PyO3); the public API is `gearlab` (`__init__.py`, fully annotated)."""

from typing import Optional

__version__: str

class NativeError(Exception):
    """args: (kind, message, file, line, column, path, hint); kind is "spec", "output" or "analysis"."""

class NativeReport:
    def results_json(self) -> str: ...
    def failures(self) -> list[tuple[str, str]]: ...
    def html(self) -> str: ...
    def write(self, out: str) -> str: ...

def check(name: str, text: str, overrides: list[tuple[str, float]]) -> str: ...
def run(
    name: str,
    text: str,
    overrides: list[tuple[str, float]],
    analyses: Optional[list[str]] = None,
    progress: bool = False,
) -> NativeReport: ...
def results_schema() -> str: ...
