"""3-D straight-line tracking of seed 003 sec. 3.1 (line_tracking controller on the auv5 plant).

auv-line-3d: the 5-DOF REMUS (auv5 defaults: REMUS 100 diagonal, constant surge u_c = 1.5 m/s, no pitch
    restoring) starts 5 m to the right of the line and 3 m below it, 30 deg off the line's heading, pitch 0;
    the line is the north axis (line_origin 0, line_psi 0). Controller defaults: k_theta = k_psi = 0.02 1/m
    (the seed's bound d33/(3 m11 u_c) = 0.0211 1/m), k_M1 = 1, k_M2 = 2, k_N1 = 1, k_N2 = 20. 400 s.
auv-line-3d-current: the same in a constant 0.3 m/s current flowing north, along the line (auv5 input v_c[1]
    bound to 0.3 m/s; u_c is then the speed through the water). The controller is not told: it reads the velocity
    over ground.
auv-remus-depth-heading: the 6-DOF REMUS 100 (auv6, torpedo actuation, all defaults, propeller roll moment
    on) starting at 1.5 m/s with the shaft at its trim speed, with the depth_heading autopilot (successive loops, not from the seeds):
    u_d = 1.5 m/s, schedule 0 s: 10 m, 0 deg; 80 s: 10 m, 90 deg; 160 s: 5 m, 90 deg. 260 s.
"""
import math

from ssd import connections, system

PLANT_OUT = ["p[1]", "p[2]", "p[3]", "euler[2]", "euler[3]", "nu[2]", "nu[3]", "nu[5]", "nu[6]"]
CONTROLS = ["tau[5]", "tau[6]"]
STOP = 400.0
START = {"p0[2]": 5.0, "p0[3]": 3.0, "euler0[3]": 0.5235987755982988}


def line_loop(name, description, plant_params, ctrl_params):
    comps = [("ctrl", "line_tracking", ctrl_params), ("auv", "auv5", plant_params)]
    conns = connections("auv", "ctrl", PLANT_OUT) + connections("ctrl", "auv", CONTROLS)
    system(name, description, STOP, comps, conns)


def build():
    line_loop("auv-line-3d",
              "Seed 003 sec. 3.1 straight-line tracking: auv5 (REMUS 100 diagonal, u_c = 1.5 m/s) from y = 5 m, "
              "z = 3 m, heading 30 deg off, to the north axis with the line_tracking controller",
              dict(START), {})
    line_loop("auv-line-3d-current",
              "auv-line-3d in a 0.3 m/s current flowing north, along the line (auv5 input v_c[1] = 0.3 m/s; the "
              "controller does not know it): the offsets still vanish, more slowly",
              dict(START, **{"v_c[1]": 0.3}), {})
    build_depth_heading()


# --- depth_heading autopilot on the 6-DOF REMUS 100 ---------------------------------------------------
REMUS_OUT = ["p[3]", "euler[2]", "euler[3]", "nu[1]", "nu[5]", "nu[6]"]
REMUS_IN = ["n_cmd", "delta_r_cmd", "delta_s_cmd"]
REMUS_SCHEDULE = "0,10,0; 80,10,90; 160,5,90"


def remus_trim_shaft_speed(u):
    """Shaft speed [rad/s] of the REMUS 100 thrust-drag balance at u (REFERENCE.md data, the auv6 defaults):
    (1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max (0.944 u / D) n) = (M11/20 exp(-3u) + 1/2 rho S CD0 u) u."""
    rho, length, diam, d_prop = 1026.0, 1.6, 0.19, 0.14
    m11 = 4.0 / 3.0 * math.pi * rho * (length / 2) * (diam / 2) ** 2 + 0.83891
    drag = (m11 / 20.0 * math.exp(-3.0 * u) + 0.5 * rho * 0.7 * length * diam * 0.05596 * u) * u
    a, b = 0.4566, (0.1798 - 0.4566) / 0.6632 * 0.944 * u / d_prop
    rhs = drag / (0.9 * rho * d_prop**4)
    return 2.0 * math.pi * (-b + math.sqrt(b * b + 4.0 * a * rhs)) / (2.0 * a)


def build_depth_heading():
    comps = [("ctrl", "depth_heading", {"u_d": 1.5, "schedule": REMUS_SCHEDULE}),
             ("auv", "auv6", {"actuation": 2, "nu0[1]": 1.5, "n0": remus_trim_shaft_speed(1.5)})]
    conns = connections("auv", "ctrl", REMUS_OUT) + connections("ctrl", "auv", REMUS_IN)
    system("auv-remus-depth-heading",
           "REMUS 100 (auv6, torpedo, all defaults) at 1.5 m/s with the depth_heading autopilot: dive from 0 to "
           "10 m, turn 90 deg at 80 s, back up to 5 m at 160 s", 260.0, comps, conns)
