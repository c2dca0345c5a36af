"""Polylines of the interfaces and the angles measured on them (docs/theory.md section 7).

Every interface starts at the contact line and ends in a straight ray.  The
angles are measured on chords of arclength ``ell`` from the line (the paper
uses ``ell = a``): ``theta_S`` between the wet and the dry solid chords,
``theta_L`` between the far-field liquid-vapour direction and the wet
chord, ``theta_SL`` and ``theta_SV`` the inclinations of the wet and dry
chords below the undeformed surface.  The liquid lies on the side x < 0.
"""

import math

import numpy as np

TWO_PI = 2.0 * math.pi


def direction(angle):
    """Unit vector of a direction angle (rad, from +x, counter-clockwise)."""
    return np.array([math.cos(angle), math.sin(angle)])


def angle_of(vector):
    return math.atan2(vector[1], vector[0])


def point_at_arclength(nodes, far_direction, ell):
    """Point at arclength ``ell`` along a polyline ``nodes`` (from nodes[0]) continued by its
    ray."""
    steps = np.diff(nodes, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    walked = 0.0
    for start, step, length in zip(nodes[:-1], steps, lengths):
        if walked + length >= ell:
            return start + step * ((ell - walked) / length)
        walked += length
    return nodes[-1] + far_direction * (ell - walked)


def chord_angle(nodes, far_direction, ell, start=0.0):
    """Direction angle of the chord from the point at arclength ``start`` (the line,
    ``nodes[0]``, by default) to the point at arclength ``ell``."""
    return angle_of(point_at_arclength(nodes, far_direction, ell)
                    - point_at_arclength(nodes, far_direction, start))


def contact_angles(wet, wet_direction, dry, dry_direction, lv_direction, ell, start=0.0):
    """``theta_L, theta_S, theta_SL, theta_SV`` (rad) from the chords of the two solid faces
    between arclengths ``start`` and ``ell`` (from the line by default)."""
    wet_angle = chord_angle(wet, wet_direction, ell, start)
    dry_angle = chord_angle(dry, dry_direction, ell, start)
    theta_S = (dry_angle - wet_angle) % TWO_PI
    theta_L = (wet_angle - angle_of(lv_direction)) % TWO_PI
    theta_SL = (wet_angle - math.pi + math.pi) % TWO_PI - math.pi
    theta_SV = (-dry_angle + math.pi) % TWO_PI - math.pi
    return theta_L, theta_S, theta_SL, theta_SV


def first_crossing(path, other):
    """Where the polyline ``path`` first crosses ``other`` (both (N, 2), from a common
    first node: their first segments may touch there): ``(segment of path, point)``, or
    None.  Segments that only touch do not cross."""
    p, r = path[:-1], np.diff(path, axis=0)
    q, s = other[:-1], np.diff(other, axis=0)
    d = q[None, :, :] - p[:, None, :]
    r_cross_s = r[:, None, 0] * s[None, :, 1] - r[:, None, 1] * s[None, :, 0]
    with np.errstate(divide="ignore", invalid="ignore"):      # parallel segments: no crossing
        t = (d[..., 0] * s[None, :, 1] - d[..., 1] * s[None, :, 0]) / r_cross_s
        u = (d[..., 0] * r[:, None, 1] - d[..., 1] * r[:, None, 0]) / r_cross_s
    crossed = (t > 0.0) & (t < 1.0) & (u > 0.0) & (u < 1.0)
    crossed[0, 0] = False
    if not crossed.any():
        return None
    i, j = np.argwhere(crossed)[0]
    return int(i), p[i] + t[i, j] * r[i]
