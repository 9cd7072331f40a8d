"""Pieces the three built-in laws share (docs/controllers.md): the object's designated impedance
and the internal-force loop. A law file may import them: ``from coopdyn.laws.common import ...``."""
import casadi as ca

# The paper's gains (translational; rotational = these times rho^2), the internal-force loop
# (Kt = Kti = 0: the open loop of Eq. 27) and the null-space posture impedance of redundant arms.
PARAMS = {"m_des": 10.0, "Kp": 3000.0, "Kd": 600.0, "rho": 0.0, "Kt": 0.0, "Kti": 0.0,
          "Kp_null": 50.0, "Kd_null": 20.0}
# The integral of the internal-force error, held while a joint saturates (conditional integration).
STATES = {"t_int": {"size": "n_internal", "anti_windup": True}}
SIGNALS = {"internal_meas": {"size": "n_internal", "unit": "N, N m",
                             "description": "internal forces the controller measured at its last sample "
                                            "(NaN with the open loop)"}}


class Impedance:
    """The designated object impedance: mass, damping, stiffness (3,) each, rotational entries
    times rho^2 (rho = p['rho'], or the object's radius of gyration when rho <= 0)."""

    def __init__(self, c):
        p = c.p
        self.rho = ca.if_else(p["rho"] > 0, p["rho"], c.radius_of_gyration)
        s = ca.vertcat(1, 1, self.rho ** 2)
        self.m, self.kd, self.kp = p["m_des"], p["Kd"], p["Kp"]
        self.M3, self.D3, self.K3 = self.m * s, self.kd * s, self.kp * s
        self.rho2 = self.rho ** 2

    def task(self, m):
        """(mass, damping, stiffness) of an m-dimensional end-effector impedance (m = 2, or 3 for
        a weld, whose rotation takes the rotational gains)."""
        if m == 2:
            return self.m, self.kd, self.kp
        s = ca.vertcat(1, 1, self.rho2)
        return self.m * s, self.kd * s, self.kp * s

    def object_accel(self, c):
        """Commanded object acceleration: a_des + (D3 (v_des - v) + K3 (x_des - x) + F_c) / M3 (3,)."""
        e, ed = c.pose_des - c.pose, c.twist_des - c.twist
        return c.accel_des + (self.D3 * ed + self.K3 * e + c.F_c) / self.M3


def internal_loop(c):
    """(t_cmd, t_err, next integral): the commanded internal forces t_des + Kt e + Kti (integral
    + e dt), e = t_des - t_meas, and the integral advanced by e dt while the grasp forces are
    measured (c.measuring), all (n_internal,)."""
    t_int = c.states["t_int"]
    t_err = c.t_des - c.t_meas
    t_cmd = c.t_des + c.p["Kt"] * t_err + c.p["Kti"] * (t_int + t_err * c.dt)
    nxt = ca.if_else(c.measuring != 0, t_int + t_err * c.dt, t_int)
    return t_cmd, t_err, nxt


def measured_signal(c):
    """The measured internal forces, NaN when the law does not measure them."""
    return ca.if_else(c.measuring != 0, c.t_meas, ca.DM.nan(c.n_internal, 1))
