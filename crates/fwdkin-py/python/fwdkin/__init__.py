"""fwdkin: forward kinematics of robot manipulators, numpy in and out.

Load a model (URDF, xacro, MJCF, fwdkin TOML, or ``builtin:NAME``), then ask
for poses as plain float64 arrays::

    >>> import fwdkin, numpy as np
    >>> panda = fwdkin.load("builtin:puma560")
    >>> panda.fk([0] * 6).shape                      # world_T_tool
    (4, 4)
    >>> q = np.zeros((1000, 6))
    >>> panda.fk(q).shape                            # batched, all cores, GIL released
    (1000, 4, 4)

Shapes: ``q`` is ``(n,)`` for one configuration or ``(..., n)`` for any
batch shape (``n = model.dof``, in ``model.variables`` order, radians and
metres); results are new C-contiguous float64 arrays of shape
``(..., 4, 4)`` (``fk``, ``relative``), ``(..., 3)`` (``positions``),
``(..., k)`` (``pose_vector``) or ``(..., 6, n)`` (``jacobian``), with a
frame axis ``(..., F, ...)`` when ``frames=`` is given, or written into
``out=``. The package does no kinematics of its own: every number comes
from the fwdkin Rust library.

Errors: :class:`fwdkin.Error` (a ``ValueError``) carries the library's
one-line message (``file:line:column: ...`` for model files);
``FileNotFoundError`` for a missing file; a wrong shape is a ``ValueError``
naming the expected one. Joint values outside their limits issue a
:class:`fwdkin.LimitWarning` (an error with ``strict=True``); front-end
warnings while loading are :class:`fwdkin.LoadWarning`.
"""

from ._fwdkin import (
    Error,
    LimitWarning,
    LoadWarning,
    Model,
    __version__,
    builtins,
    load,
)

__all__ = [
    "Error",
    "LimitWarning",
    "LoadWarning",
    "Model",
    "__version__",
    "builtins",
    "load",
]
