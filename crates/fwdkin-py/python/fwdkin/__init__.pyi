"""Type stubs of fwdkin (see the module docstring for shapes and errors)."""

from os import PathLike
from typing import Any, Literal, Mapping, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Float64Array = npt.NDArray[np.float64]
#: One configuration as ``{joint name: value}`` (missing joints are 0).
JointDict = Mapping[str, float]
Frames = Union[Literal["all", "ee"], Sequence[str]]
Repr = Literal["quat", "rpy", "zyz", "axis-angle", "axis_angle", "rotvec", "planar"]

class Error(ValueError):
    """A fwdkin error, with the library's one-line message."""

class LoadWarning(UserWarning):
    """A front end's warning while loading a model."""

class LimitWarning(UserWarning):
    """Joint values outside their limits."""

def load(
    spec: Union[str, PathLike[str]],
    *,
    xacro_args: Mapping[str, str] | None = None,
    package_paths: Sequence[Union[str, PathLike[str]]] | None = None,
) -> Model:
    """A model from ``builtin:NAME`` or a URDF, xacro, MJCF or TOML model file."""

def builtins() -> dict[str, str]:
    """The built-in models (``builtin:NAME``) and their descriptions."""

class Model:
    """A kinematic model: links, joints, frames and joint variables."""

    @staticmethod
    def from_urdf_string(text: str, file_name: str | None = None) -> Model:
        """A model from URDF text."""
    @staticmethod
    def from_dh(
        table: ArrayLike,
        modified: bool = False,
        types: Sequence[str] | None = None,
        offsets: Sequence[float] | None = None,
        base: ArrayLike | None = None,
        tool: ArrayLike | None = None,
        limits: Sequence[tuple[float, float]] | None = None,
        name: str = "dh",
    ) -> Model:
        """A model from an (n, 4) DH table of rows θ, d, a, α."""
    @staticmethod
    def from_ets(text: str, params: Mapping[str, float] | None = None, name: str = "ets") -> Model:
        """A model from an ETS string such as ``"Rz(q1) Tx(l1) Rz(q2) Tx(0.5)"``."""

    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int:
        """Number of joint variables n."""
    @property
    def variables(self) -> list[str]:
        """Joint variable names in q order."""
    @property
    def frames(self) -> list[str]:
        """Frame names in model order."""
    @property
    def links(self) -> list[str]: ...
    @property
    def joints(self) -> list[str]: ...
    @property
    def end_effectors(self) -> list[str]: ...
    @property
    def limits(self) -> Float64Array:
        """(n, 2) lower, upper; ±inf where unlimited."""
    def info(self) -> dict[str, Any]: ...

    def fk(
        self,
        q: Union[ArrayLike, JointDict],
        frame: str | None = None,
        *,
        frames: Frames | None = None,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Float64Array:
        """world_T_frame: (4, 4), (..., 4, 4) or with frames= (..., F, 4, 4)."""
    def positions(
        self,
        q: Union[ArrayLike, JointDict],
        frame: str | None = None,
        *,
        frames: Frames | None = None,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Float64Array:
        """World positions: (3,), (..., 3) or with frames= (..., F, 3)."""
    def pose_vector(
        self,
        q: Union[ArrayLike, JointDict],
        frame: str | None = None,
        repr: Repr = "quat",
        *,
        frames: Frames | None = None,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Float64Array:
        """x = [p; φ]: (k,) or (..., k) (k = 7 quat, 6 rpy/zyz/rotvec, 7 axis-angle, 3 planar)."""
    def relative(
        self,
        q: Union[ArrayLike, JointDict],
        a: str,
        b: str,
        *,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Float64Array:
        """a_T_b: (4, 4) or (..., 4, 4)."""
    def jacobian(
        self,
        q: Union[ArrayLike, JointDict],
        frame: str | None = None,
        reference: Literal["world", "frame"] = "world",
        *,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Float64Array:
        """Geometric Jacobian [v; ω]: (6, n) or (..., 6, n)."""
    @overload
    def manipulability(
        self,
        q: Union[Sequence[float], JointDict],
        frame: str | None = None,
        task: str | None = None,
        *,
        out: None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> float: ...
    @overload
    def manipulability(
        self,
        q: ArrayLike,
        frame: str | None = None,
        task: str | None = None,
        *,
        out: Float64Array | None = None,
        strict: bool = False,
        threads: int | None = None,
    ) -> Union[float, Float64Array]: ...
    def workspace(
        self,
        frame: str | None = None,
        samples: int = 100_000,
        method: Literal["random", "sobol", "grid"] = "random",
        seed: int = 0,
        ranges: Mapping[str, tuple[float, float]] | None = None,
        return_points: bool = False,
        threads: int | None = None,
    ) -> dict[str, Any]:
        """volume or area, error, bbox (2, 3), reach, ...; points (N, 3) if asked."""
    def symbolic(
        self,
        frame: str | None = None,
        format: Literal["text", "latex", "python", "rust", "c"] = "text",
        *,
        name: str = "fk",
        substitute_params: bool = False,
    ) -> str: ...
    def convert(
        self,
        to: Literal["dh", "mdh", "poe", "ets", "urdf"],
        frame: str | None = None,
        *,
        format: Literal["toml", "text"] | None = None,
        tolerance: float = 1e-9,
    ) -> str: ...
    def analyze(
        self,
        task: str | None = None,
        frame: str | None = None,
        *,
        samples: int = 64,
        seed: int = 0x5EEDC0DE,
        singularities: bool = False,
    ) -> dict[str, Any]: ...
    def __reduce__(self) -> tuple[Any, ...]: ...
