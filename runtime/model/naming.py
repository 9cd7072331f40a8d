"""How coordinates are named, in every model family: each arm's joints ``theta_<arm><joint>``
(or ``theta_<arm>_<joint>`` past 9 arms or links), then the object's coordinates, whose names
each family gives (`OBJECT_TAILS`; `OBJECT_COORDINATES` lists their names, so a joint is never mistaken for one).
"""
from __future__ import annotations

import re

from ..core.errors import StateError

# The object's coordinates of each family, in q's order (planar: x, y, phi), and all their names.
OBJECT_TAILS = (("x", "y", "phi"),)
OBJECT_COORDINATES = tuple(dict.fromkeys(nm for tail in OBJECT_TAILS for nm in tail))


def arm_links(links) -> list[int]:
    return [2] * links if isinstance(links, int) else [int(n) for n in links]


def joint_name(arm: int, joint: int, links) -> str:
    """The coordinate name of one joint (`coordinate_names`' rule).

    Parameters
    ----------
    arm, joint : int
        0-based arm and joint.
    links : int or sequence of int
        The system's number of 2-link arms, or the number of links of each arm.

    Returns
    -------
    str
        ``theta_<arm><joint>`` (1-based, e.g. ``theta_12``), or ``theta_<arm>_<joint>`` (``theta_1_10``)
        in a system with more than 9 arms or an arm of more than 9 links.
    """
    links = arm_links(links)
    if len(links) > 9 or max(links, default=0) > 9:
        return f"theta_{arm + 1}_{joint + 1}"
    return f"theta_{arm + 1}{joint + 1}"


def joint_indices(names) -> list[tuple[int, int]]:
    """(arm, joint), 0-based, of each joint of a coordinate list, in either spelling.

    The list is `coordinate_names`' order: arm by arm, each arm's joints from the first, then
    (optionally) x, y, phi. ``theta_<i>_<j>`` reads one way. ``theta_<i><j>`` (how every joint was
    named before systems of more than 9 arms or links had a spelling of their own, so results
    written then name joint 10 of arm 1 ``theta_110``) is read as the one joint the order allows
    there: the previous arm's next joint or the next arm's first (their spellings never coincide).

    Parameters
    ----------
    names : sequence of str
        Coordinate names, e.g. a result's ``attrs["coordinate_names"]``.

    Returns
    -------
    list of (int, int)
        One pair per joint name (x, y, phi left out).

    Raises
    ------
    coopdyn.StateError
        A name is neither spelling, or not the joint the order allows there (the message names it
        and the joints expected).
    """
    out = []
    for nm in names:
        if nm in OBJECT_COORDINATES:
            continue
        nxt = [(0, 0)] if not out else [(out[-1][0], out[-1][1] + 1), (out[-1][0] + 1, 0)]
        m = re.fullmatch(r"theta_([1-9]\d*)_([1-9]\d*)", str(nm))
        if m:
            got = [(int(m[1]) - 1, int(m[2]) - 1)]
        else:
            got = [(a, j) for a, j in nxt if str(nm) == f"theta_{a + 1}{j + 1}"]
        if not got or got[0] not in nxt:
            want = " or ".join(f"theta_{a + 1}_{j + 1} (theta_{a + 1}{j + 1})" for a, j in nxt)
            raise StateError(f"coordinate names: expected {want} after {out and names[len(out) - 1]!r}, got {nm!r} "
                             f"(joints are theta_<arm><joint> or theta_<arm>_<joint>, arm by arm, joints in order)"
                             if out else f"coordinate names: expected the first joint {want}, got {nm!r}")
        out.append(got[0])
    return out
