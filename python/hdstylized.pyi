"""Type stubs of the `hdstylized` extension module (python/*.cpp). docs/python.md."""

from typing import Any, Literal, Mapping, Sequence

import numpy as np
import numpy.typing as npt

Value = None | bool | int | float | str | list[str] | dict[str, Any] | npt.NDArray[Any]

class Diagnostic:
    """An error or warning with where it comes from."""

    @property
    def severity(self) -> Literal["error", "warning"]: ...
    @property
    def file(self) -> str:
        """The layer (or glTF file) as opened; '' when unknown."""
    @property
    def line(self) -> int:
        """1-based; 0 when unknown."""
    @property
    def column(self) -> int: ...
    @property
    def prim(self) -> str:
        """The prim path the problem belongs to; '' when none."""
    @property
    def message(self) -> str: ...
    @property
    def strict_class(self) -> str:
        """'unreadable-layer', 'missing-material', 'skipped-mesh', 'unreadable-texture',
        'nothing-drawn', or '' (advisory)."""
    @property
    def fails_strict(self) -> bool: ...

class Error(Exception):
    """Raised when hdstylized cannot do what was asked."""

    diagnostics: list[Diagnostic]
    file: str
    """The first diagnostic's file ('' when none)."""
    line: int
    prim: str

class Attribute:
    """A composed attribute: the strongest opinion, or the schema fallback."""

    @property
    def name(self) -> str: ...
    @property
    def type_name(self) -> str:
        """The USD type as declared: 'float3[]', 'token'."""
    def get(self, time: float | None = None) -> Value:
        """The value at `time` (default: the stage's start time code): numpy arrays for tuples,
        matrices and numeric arrays (float3[] -> float32 (N, 3)), None when blocked."""
    @property
    def time_samples(self) -> list[float]: ...
    @property
    def is_time_varying(self) -> bool: ...
    @property
    def interpolation(self) -> str: ...
    @property
    def is_fallback(self) -> bool: ...
    @property
    def connections(self) -> list[str]: ...
    @property
    def file(self) -> str: ...
    @property
    def line(self) -> int: ...

class Prim:
    """A composed prim of a Stage."""

    @property
    def path(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def type_name(self) -> str: ...
    @property
    def api_schemas(self) -> list[str]: ...
    def is_a(self, schema_type: str) -> bool: ...
    @property
    def active(self) -> bool: ...
    @property
    def file(self) -> str: ...
    @property
    def line(self) -> int: ...
    @property
    def parent(self) -> Prim | None: ...
    @property
    def children(self) -> list[Prim]: ...
    def attributes(self) -> list[Attribute]:
        """The authored attributes, in name order."""
    def attribute(self, name: str) -> Attribute | None:
        """An authored attribute or the schema fallback; None when neither."""
    def get(self, name: str, time: float | None = None) -> Value: ...
    def relationships(self) -> dict[str, list[str]]: ...

class Stage:
    """A composed USD stage (or glTF asset)."""

    @staticmethod
    def open(path: str, allow_asset_paths: Sequence[str] = ..., strict: bool = False) -> Stage:
        """Opens and composes `path`; raises Error when the root layer cannot be read."""
    @property
    def path(self) -> str: ...
    def prims(self) -> list[Prim]:
        """Every active `def` prim, depth first in authored order."""
    def prim(self, path: str) -> Prim | None: ...
    @property
    def pseudo_root(self) -> Prim: ...
    @property
    def diagnostics(self) -> list[Diagnostic]: ...
    @property
    def warnings(self) -> list[Diagnostic]: ...
    @property
    def errors(self) -> list[Diagnostic]: ...
    @property
    def start_time_code(self) -> float: ...
    @property
    def end_time_code(self) -> float: ...
    @property
    def frames_per_second(self) -> float: ...
    @property
    def up_axis(self) -> Literal["Y", "Z"]: ...
    @property
    def meters_per_unit(self) -> float: ...
    @property
    def default_prim(self) -> str: ...
    @property
    def layers(self) -> list[str]: ...

Aov = Literal["color", "depth", "normal", "id", "position", "lines"]

class RenderSession:
    """Frames of one stage through the session `hdstylized render` uses."""

    def __init__(
        self,
        stage: Stage,
        resolution: tuple[int, int] | None = None,
        camera: str | None = None,
        quality: Literal["preview", "lookdev", "final"] | None = None,
        purposes: Sequence[str] | None = None,
        supersample: int | None = None,
        subdiv: int | None = None,
        edge_method: Literal["exact", "sparse"] | None = None,
        precision: Literal["float", "half"] | None = None,
        relight: bool = True,
        default_lights: Literal["auto", "on", "off"] = "auto",
        window_policy: Literal["matchVertically", "matchHorizontally", "fit", "crop"] = "matchVertically",
        strict: bool = False,
    ) -> None: ...
    def render(
        self,
        time: float | None = None,
        aovs: Sequence[Aov] = ("color",),
        out: str | None = None,
        background: bool = False,
    ) -> dict[str, npt.NDArray[np.float32] | npt.NDArray[np.uint32]]:
        """{aov: (height, width, channels)}: float32, 'id' uint32. out= also writes the file
        `hdstylized render -o` writes; background=True writes it on a writer thread (see
        finish()). Releases the GIL while rendering."""
    def finish(self) -> None:
        """Waits for the background writes; raises Error naming a frame that failed."""
    def set_value(self, prim: str, attribute: str, value: Any) -> None:
        """A live edit; the next frame re-syncs only what it changes."""
    def stats(self) -> dict[str, Any] | None:
        """The last frame's `--stats` entry plus 'relit'."""
    @property
    def prim_paths(self) -> list[str]: ...
    @property
    def diagnostics(self) -> list[Diagnostic]: ...
    @property
    def stage(self) -> Stage: ...
    @property
    def gl_renderer(self) -> str: ...

Stroke = Mapping[str, Any]

def paint(
    stage: Stage, strokes: Sequence[Stroke] | str, out: str | None = None
) -> dict[str, dict[str, dict[float | str, npt.NDArray[np.float32]]]]:
    """Applies `strokes` (dicts in the stroke file format of docs/paint.md, or a stroke file's
    path) in order and returns {mesh: {primvar: {frame or 'default': offsets per vertex}}};
    out= writes the layer `hdstylized paint --out` writes."""
