# Type stubs of pace.anim. Every evaluator takes a float or an array and returns the same shape;
# points add a last axis of 3.
from typing import Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]

class Path:
    """A space curve x(u): "catmull-rom", "hermite" (with tangents dx/du) or "bspline"."""

    def __init__(
        self,
        type: str,
        points: npt.ArrayLike,
        tangents: Optional[npt.ArrayLike] = None,
        params: Optional[npt.ArrayLike] = None,
        tolerance: float = 1e-9,
    ) -> None: ...
    @property
    def u_begin(self) -> float: ...
    @property
    def u_end(self) -> float: ...
    def point(self, u: Union[float, npt.ArrayLike]) -> Array:
        """x(u), scene units."""
    def tangent(self, u: Union[float, npt.ArrayLike]) -> Array:
        """dx/du."""
    def length(self) -> float:
        """Arc length, scene units."""
    @overload
    def distance(self, u: float) -> float: ...
    @overload
    def distance(self, u: npt.ArrayLike) -> Array:
        """s(u), scene units."""
    @overload
    def param(self, s: float) -> float: ...
    @overload
    def param(self, s: npt.ArrayLike) -> Array:
        """u(s), s in scene units."""
    def point_at_distance(self, s: Union[float, npt.ArrayLike]) -> Array:
        """x(u(s)), scene units."""

class Curve:
    """A scalar curve v(t) through knots [(t, value)] or [(t, value, slope)]."""

    def __init__(
        self,
        knots: Union[Sequence[Sequence[float]], npt.ArrayLike],
        slopes: str = "catmull-rom",
        interpolation: str = "hermite",
        extrapolation: str = "held",
    ) -> None: ...
    @property
    def start_time(self) -> float: ...
    @property
    def end_time(self) -> float: ...
    @overload
    def value(self, t: float) -> float: ...
    @overload
    def value(self, t: npt.ArrayLike) -> Array: ...
    @overload
    def slope(self, t: float) -> float: ...
    @overload
    def slope(self, t: npt.ArrayLike) -> Array:
        """dv/dt."""

class DistanceTiming:
    """s(t) along a path of `length` scene units, t in frames."""

    length: float
    def __init__(
        self,
        type: str,
        frames: Optional[Tuple[float, float]] = None,
        length: float = 1.0,
        knots: Optional[Sequence[Tuple[float, float]]] = None,
        ease: Optional[str] = None,
        ease_in: Optional[float] = None,
        ease_out: Optional[float] = None,
        distance: str = "fraction",
    ) -> None: ...
    @overload
    def distance(self, t: float) -> float: ...
    @overload
    def distance(self, t: npt.ArrayLike) -> Array:
        """s(t), scene units."""

class TimeWarp:
    """w(t) = tau(s(t)): motion sampled at times tau (frames) retimed by distance, as pace retime."""

    def __init__(
        self,
        times: npt.ArrayLike,
        positions: npt.ArrayLike,
        timing: str = "constant-speed",
        ease: Optional[str] = None,
        ease_in: Optional[float] = None,
        ease_out: Optional[float] = None,
        knots: Optional[Sequence[Tuple[float, float]]] = None,
    ) -> None: ...
    @property
    def length(self) -> float:
        """Arc length of the sampled trajectory, scene units."""
    @property
    def start(self) -> float: ...
    @property
    def end(self) -> float: ...
    @overload
    def warp(self, t: float) -> float: ...
    @overload
    def warp(self, t: npt.ArrayLike) -> Array:
        """w(t), original frames."""
    @overload
    def rate(self, t: float, side: str = "right") -> float: ...
    @overload
    def rate(self, t: npt.ArrayLike, side: str = "right") -> Array:
        """w'(t), original frames per frame; side "left" or "right" at a kink."""
    @overload
    def distance(self, t: float) -> float: ...
    @overload
    def distance(self, t: npt.ArrayLike) -> Array:
        """s(t), scene units."""
