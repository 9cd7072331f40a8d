"""One declaration of every signal a controlled run records and of every summary metric: name,
size, shape, unit and description. Everything else is generated from it: the C record layout
(derive/planar/kernels.py RECORD_PLANT/RECORD_CTRL, the record offsets and metric indices #defined in
templates/run_common.c), the result's names and shapes (`coopdyn.RUN_SIGNALS`,
`RunResult.signals`), the metrics table (`coopdyn.metrics`) and docs/signals.md
(``python -m coopdyn.signals docs/signals.md``; a test checks the committed page is current).
A law's own SIGNALS join the record after these (docs/laws.md).

Sizes are in terms of: nq coordinates, nj joints, nw grasp-wrench components, ni internal forces,
n arms, c contact pairs (1 for the single legacy wall).
"""
from __future__ import annotations

import sys
from dataclasses import dataclass


@dataclass(frozen=True)
class Signal:
    """One recorded signal: `size` values per record row, shown as `shape` per sample."""
    name: str
    size: str          # nq, nj, nw, ni, 2n, 1, 2, 3, 2c, c
    shape: str         # per sample, e.g. "(n, 2)"; "()" for a scalar
    unit: str
    description: str
    part: str          # "plant": the plant kernel's part of the row (crecord); "control": the loop's


RECORD = (
    Signal("q", "nq", "(nq,)", "rad, m", "full coordinates: per arm its joint angles (theta_i1 absolute, then "
           "relative), then the object's x, y, phi", "plant"),
    Signal("qd", "nq", "(nq,)", "rad/s, m/s", "their rates", "plant"),
    Signal("f_grasp", "nw", "(n, 2)", "N", "force of each end-effector on the object (world frame); with welds "
           "also grasp_wrenches (n, 3) with the moment [N m]", "plant"),
    Signal("internal", "ni", "(ni,)", "N, N m", "internal forces: virtual-link tensions (> 0 pulling apart), then "
           "one moment per weld", "plant"),
    Signal("energy", "1", "()", "J", "mechanical energy: kinetic, gravity and grasp springs (the wall outside it)",
           "plant"),
    Signal("constraint_residual", "1", "()", "m", "rigid-grasp residual: max over rigid arms of the gap between "
           "the forward kinematics and the grasp point (and, for welds, the angle gap in rad)", "plant"),
    Signal("ee_pos", "2n", "(n, 2)", "m", "end-effector positions", "plant"),
    Signal("f_contact", "2c", "(2,) or (c, 2)", "N", "force of the wall(s) on the object, per contact pair with "
           "[[obstacles]]", "plant"),
    Signal("contact_point", "2c", "(2,) or (c, 2)", "m", "world contact point(s)", "plant"),
    Signal("penetration", "c", "() or (c,)", "m", "depth of the contact point(s) behind the wall (> 0 in contact)",
           "plant"),
    Signal("pose_des", "3", "(3,)", "m, rad", "desired object pose at the last control sample: the task, or the "
           "control law's own target", "control"),
    Signal("vel_des", "3", "(3,)", "m/s, rad/s", "desired object velocity (the task's, or the law's own)", "control"),
    Signal("acc_des", "3", "(3,)", "m/s^2, rad/s^2", "desired object acceleration (the task's, or the law's own)",
           "control"),
    Signal("ee_pos_des", "2n", "(n, 2)", "m", "desired end-effector positions: the grasp points on the desired pose",
           "control"),
    Signal("internal_des", "ni", "(ni,)", "N, N m", "desired internal forces (the schedule of internal.t_des ..., "
           "or the law's own target)", "control"),
    Signal("tau_cmd", "nj", "(nj,)", "N m", "commanded torques before saturation", "control"),
    Signal("tau", "nj", "(nj,)", "N m", "applied torques (saturated at the torque limits)", "control"),
    Signal("saturated", "nj", "(nj,)", "1", "1 where the command exceeded the limit", "control"),
)
# Derived from the record (no columns of their own), and per run rather than per sample.
DERIVED_SIGNALS = {
    "t": "(T,) s, time of each record row",
    "pose": "(T, 3) the object's pose x, y [m], phi [rad] (the last 3 of q)",
    "grasp_wrenches": "(T, n, 3) force [N] and moment [N m] of each end-effector on the object (systems with weld "
                      "grasps only)",
}
FINALS = {
    "saturation_time": "(n_joints,) s each joint spent saturated",
    "y_final": "(2 nz,) the minimal state (z, zdot) where the run stopped (its end, or the last good step)",
}


@dataclass(frozen=True)
class Metric:
    name: str
    unit: str
    description: str


# In the compiled loop's output order (the manifest's metric_names); then PER_ARM, per arm.
METRICS = (
    Metric("pos_err_max", "m", "max |object position error|"),
    Metric("pos_err_rms", "m", "RMS object position error"),
    Metric("phi_err_max", "deg", "max |object orientation error|"),
    Metric("y_err_steady", "m", "mean object y error (desired - real) over the last 2 s"),
    Metric("phi_err_steady", "deg", "mean object orientation error over the last 2 s"),
    Metric("ee_err_max", "m", "max end-effector tracking error |p_des - p| over arms"),
    Metric("ee_err_rms", "m", "RMS end-effector tracking error"),
    Metric("contact_force_peak", "N", "peak |wall force| (the resultant over contact pairs)"),
    Metric("contact_force_steady", "N", "mean |wall force| over the last 2 s"),
    Metric("contact_start", "s", "first time in contact (NaN if never)"),
    Metric("internal_err_max", "N", "max |internal force error| after the first 2 s"),
    Metric("internal_err_rms", "N", "RMS internal force error after the first 2 s"),
    Metric("internal_err_peak_time", "s", "when the internal force error peaks (after 2 s)"),
    Metric("internal_err_max_post_impact", "N", "the same without the first 0.1 s of contact (the impact's "
           "one-sample spikes)"),
    Metric("err_max_inflection", "m", "max object position error within 2 s of the middle of the motion (the S "
           "path's inflection point)"),
    Metric("grasp_force_peak", "N", "peak |grasp force| over arms"),
    Metric("torque_peak", "N m", "peak |applied torque|"),
    Metric("saturation_time_max", "s", "longest time any joint spent saturated"),
    Metric("constraint_residual_max", "m", "max rigid-grasp residual"),
    Metric("vel_err_steady_max", "m/s", "max |object velocity error| (desired - real) over the last 2 s"),
    Metric("omega_err_steady_max", "deg/s", "max |object angular velocity error| over the last 2 s"),
    Metric("energy_max", "J", "max total mechanical energy (kinetic, gravity and grasp springs; the wall is "
           "outside it)"),
    Metric("energy_final", "J", "total mechanical energy at the last sample"),
    Metric("phi_err_rms", "deg", "RMS object orientation error"),
    # integral costs (the objectives' terms of coopdyn.sensitivity and coopdyn.tune): the left rectangle
    # sum over the control samples before the end, each weighted by the control period
    Metric("pose_err_sq", "m^2 s", "integral of ex^2 + ey^2 + rho^2 ephi^2 over the run (rho the law's rho, "
           "else the object's radius of gyration)"),
    Metric("ee_err_sq", "m^2 s", "integral of the sum over arms of |p_des - p|^2"),
    Metric("internal_err_sq", "N^2 s", "integral of |internal force error|^2 (weld moments in N m)"),
    Metric("torque_sq", "N^2 m^2 s", "integral of |applied torques|^2"),
    Metric("contact_force_sq", "N^2 s", "integral of |contact force|^2 (the resultant over contact pairs)"),
)
PER_ARM = (
    Metric("torque_peak_arm{i}", "N m", "peak |applied torque| of arm i's joints"),
    Metric("saturation_time_arm{i}", "s", "longest time one of arm i's joints spent saturated"),
)


def record(part: str) -> tuple:
    """(name, size) of the record's plant or control part, in row order."""
    return tuple((s.name, s.size) for s in RECORD if s.part == part)


def run_signal_docs() -> dict:
    """name: "(T, shape) unit: description" of every per-sample signal (coopdyn.RUN_SIGNALS)."""
    out = {"t": DERIVED_SIGNALS["t"]}
    for s in RECORD:
        shape = s.shape.strip("()")
        out[s.name] = f"(T{', ' + shape if shape else ''}) {s.unit}: {s.description}"
        if s.name == "q":
            out["pose"] = DERIVED_SIGNALS["pose"]
        if s.name == "f_grasp":
            out["grasp_wrenches"] = DERIVED_SIGNALS["grasp_wrenches"]
    return out


def c_defines(prefix: str, layout) -> str:
    """C #defines of the record offsets (<prefix>_R_<signal>) and metric indices
    (<prefix>_M_<metric>) of one system, for templates/run_common.c."""
    lines, off = [], 0
    for nm, sz in layout:
        lines.append(f"#define {prefix}_R_{nm} {off}")
        off += sz
    lines.append(f"#define {prefix}_R_END {off}")
    names = [m.name for m in METRICS]
    lines += [f"#define {prefix}_M_{nm} {k}" for k, nm in enumerate(names)]
    lines.append(f"#define {prefix}_M_END {len(names)}")
    return "\n".join(lines) + "\n"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")  # a bar inside a table cell (|x|) would end the cell


def markdown() -> str:
    """docs/signals.md: the tables of signals and metrics."""
    L = ["# Signals and metrics", "",
         "Generated from `coopdyn.signals` (`python -m coopdyn.signals docs/signals.md`): the one declaration "
         "of every signal a controlled run records and of every summary metric. Sizes: nq coordinates, nj "
         "joints, nw grasp-wrench components, ni internal forces, n arms, c contact pairs. A law's own "
         "`SIGNALS` are recorded after these ([Writing your own control law](laws.md)).", "",
         "## Recorded signals (`RunResult.signals`, time first)", "",
         "| name | per sample | unit | description |", "|---|---|---|---|"]
    for s in RECORD:
        L.append(f"| `{s.name}` | {s.shape} | {s.unit} | {_cell(s.description)} |")
    for k, v in DERIVED_SIGNALS.items():
        L.append(f"| `{k}` | {v} | | derived from the record |")
    L += ["", "## Per run", "", "| name | value |", "|---|---|"]
    L += [f"| `{k}` | {v} |" for k, v in FINALS.items()]
    L += ["", "## Metrics (`RunResult.metrics`, rollout and sweep tables)", "",
          "Accumulated in the compiled loop at every control period and at the last step.", "",
          "| name | unit | description |", "|---|---|---|"]
    L += [f"| `{m.name}` | {m.unit} | {_cell(m.description)} |" for m in METRICS + PER_ARM]
    L.append("| `stable` | 1 | 1 completed and settled, 0 failed or not settled, NaN refused (coopdyn.metrics) |")
    return "\n".join(L) + "\n"


if __name__ == "__main__":
    text = markdown()
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            f.write(text)
    else:
        print(text, end="")
