# Type stubs of `import pace` (docs/python.md), so that editors complete the API. Units: scene
# units for positions and lengths, frames for t, pixels for images and screen positions.
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import anim as anim

__version__: str

class InputError(ValueError):
    """Bad input: the message `pace` prints, naming the file and the place."""

    file: Optional[str]
    pointer: Optional[str]
    line: Optional[int]
    column: Optional[int]
    def __init__(
        self,
        message: str,
        file: Optional[str] = ...,
        pointer: Optional[str] = ...,
        line: Optional[int] = ...,
        column: Optional[int] = ...,
    ) -> None: ...

Frames = Union[None, str, int, Sequence[int]]

class Scene:
    """A scene file or glTF asset as pace reads it."""

    @property
    def fps(self) -> float: ...
    @property
    def frames(self) -> list[int]: ...
    @property
    def objects(self) -> list[str]: ...
    @property
    def file(self) -> str: ...
    def speed(
        self, object: Union[None, str, Sequence[str]] = None, frames: Frames = None
    ) -> dict[str, dict[str, Any]]:
        """{name: {frame, time (s), u, s, position (N, 3), speed, step, screen (N, 2) px,
        screen_step (px), timing, steps, length, summary {mean_step, cv, max_deviation,
        max_deviation_frames}}}, the numbers of `pace speed --json`."""
    def render(
        self,
        frame: int,
        width: Optional[int] = None,
        height: Optional[int] = None,
        samples: Optional[int] = None,
        threads: int = 0,
    ) -> npt.NDArray[np.float32]:
        """(height, width, 4) linear RGBA, row 0 at the top: the EXR's pixels."""
    def render_sequence(
        self,
        frames: Frames = None,
        output: str = "",
        width: Optional[int] = None,
        height: Optional[int] = None,
        samples: Optional[int] = None,
        threads: int = 0,
        skip_existing: bool = False,
        shutter: Optional[float] = None,
        exr_compression: str = "zip",
        aov: Union[None, str, Sequence[str]] = None,
    ) -> dict[str, Any]:
        """Writes the frames as `pace render`: {frames, files, kept, rays, trace_seconds, total_seconds}."""

def load(
    path: str,
    animation: Union[None, str, int] = None,
    fps: Optional[float] = None,
    camera: Optional[str] = None,
) -> Scene:
    """A scene file (JSON) or glTF asset (.gltf, .glb)."""

def measure_positions(
    frames: npt.ArrayLike, positions: npt.ArrayLike, fps: float = 24.0
) -> dict[str, Any]:
    """(N,) whole frames and (N, 3) world positions measured as `pace speed` measures a node."""

def speed_from_frames(
    pattern: str, object: str, frames: str | None = None, fps: float | None = None
) -> dict[str, Any]:
    """An object's speed from EXR frames' Cryptomatte mattes, as `pace speed --from-frames`."""

def retime(
    asset: str,
    node: str,
    output: str,
    timing: str = "constant-speed",
    with_children: bool = False,
    *,
    ease: str = ...,
    ease_in: float = ...,
    ease_out: float = ...,
    knots: Sequence[Tuple[float, float]] = ...,
    frames: Tuple[int, int] = ...,
    fps: float = ...,
    animation: Union[str, int] = ...,
    scope: Optional[str] = None,
) -> dict[str, Any]:
    """A glTF node retimed by distance: {output, node, frames, channels, keys, bytes, notes,
    before, after}, before/after {length, mean_step, cv, max_deviation, max_deviation_frames}."""
