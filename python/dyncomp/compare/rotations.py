"""Re-export of :mod:`dyncomp.rotations` (the rotation helpers moved down a layer, so that the
importers and the analytic references use them without importing the comparison engine)."""

from dyncomp.rotations import (
    AXIS_NAMES,
    SEQUENCE_AXES,
    SHORT_SEQUENCES,
    euler_to_mat,
    lvlh_matrix,
    mat_to_euler,
    mat_to_quat,
    passive_rot,
    quat_to_mat,
    quiet,
    rotation_angle,
    slerp,
    wrap_pi,
)

__all__ = [
    "AXIS_NAMES",
    "SEQUENCE_AXES",
    "SHORT_SEQUENCES",
    "euler_to_mat",
    "lvlh_matrix",
    "mat_to_euler",
    "mat_to_quat",
    "passive_rot",
    "quat_to_mat",
    "quiet",
    "rotation_angle",
    "slerp",
    "wrap_pi",
]
