"""pace, the motion preview renderer, from Python (docs/python.md).

pace.anim       motion curves: Path x(u) with its arc length, Curve v(t), DistanceTiming s(t),
                TimeWarp w(t) (sampled motion retimed by distance)
pace.load       a scene file or glTF asset -> Scene (.speed(), .render(), .render_sequence())
pace.measure_positions   sampled world positions measured as `pace speed` measures them
pace.retime     a glTF node's motion retimed by distance, as `pace retime`
pace.speed_from_frames   an object's speed from EXR frames' Cryptomatte, as `pace speed --from-frames`
pace.InputError bad input (a ValueError) naming the file and the place
"""


class InputError(ValueError):
    """Bad input: the message `pace` prints (and exits 2 with), naming the file and the place.

    file: the file at fault, or None; pointer: the JSON pointer in it ("/objects/0/radius"), or
    None; line, column: 1-based, where the JSON parser knows them, else None.
    """

    def __init__(self, message, file=None, pointer=None, line=None, column=None):
        super().__init__(message)
        self.file = file
        self.pointer = pointer
        self.line = line
        self.column = column


import sys as _sys

from . import _pace
from ._pace import Scene, __version__, load, measure_positions, retime, speed_from_frames

anim = _pace.anim
_sys.modules[__name__ + ".anim"] = anim  # `import pace.anim` and `from pace.anim import Path`

__all__ = ["InputError", "Scene", "__version__", "anim", "load", "measure_positions", "retime", "speed_from_frames"]
