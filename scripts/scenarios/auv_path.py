"""2-D path following in a Serret-Frenet frame of seed 003 sec. 3.2 (sf_path controller, crate
sf-path) on the auv3 plant (formation-paper data set, the controller's model defaults),
with the path FMU integrating the path parameter at the controller's path speed U_p.

Controller defaults: u_d = 0.5 m/s, k_tau = 1 1/s, k_n = 0.5 1/m (gain condition k_tau > U_d k_n),
k_u = 1 1/s, k_R = 3 1/s, k_Psi = 2 1/s^2 (Psi_e modes -1 and -2 1/s).

auv-path-line: the north axis (path_shape 0); the vehicle starts 5 m to the right of it (east), heading
    0.3 rad, surge 0.2 m/s. 60 s.
auv-path-circle: clockwise circle of radius 15 m about the origin starting due north of the centre at
    (15, 0) with the tangent pointing east; the vehicle starts 3 m outside at (18, 0), heading 1.8 rad,
    surge 0.3 m/s. 120 s.
auv-path-circle-current: the same in a 0.3 m/s current flowing north (auv3 input v_c[1]), 400 s (two
    laps); the law has no current compensation. Here the controller's velocity inputs nu[1], nu[2] are
    wired to the plant's water-relative velocity nu_r[1], nu_r[2] (a speed log / DVL water track): the
    law's model terms (damping, sway dynamics) then match the plant and the current is an unmodelled
    kinematic drift. Wired to the velocity over ground nu[1], nu[2] instead, the model terms see the
    wrong velocity (d22 v alone is off by d22 |v_c| = 3.9 N) and the vehicle loses the path (n_e grows
    past 30 m in 120 s at k_u = 1).
"""
from ssd import connections, link, system

PLANT_TO_CTRL = ["p[1]", "p[2]", "euler[3]", "nu[1]", "nu[2]", "nu[6]"]
PATH_TO_CTRL = ["p_d[1]", "p_d[2]", "psi_p", "kappa_h", "dkappa_h"]
CTRL_TO_PLANT = ["tau[1]", "tau[6]"]
RADIUS = 15.0


def path_loop(name, description, stop, path, plant, water_relative=False):
    comps = [("path", "path", path), ("ctrl", "sf_path", {}), ("auv", "auv3", plant)]
    plant_to_ctrl = connections("auv", "ctrl", PLANT_TO_CTRL)
    if water_relative:
        relative = {"nu[1]": "nu_r[1]", "nu[2]": "nu_r[2]"}
        plant_to_ctrl = [link(a, relative.get(ya, ya), b, yb) for a, ya, b, yb, _ in plant_to_ctrl]
    conns = (plant_to_ctrl + connections("path", "ctrl", PATH_TO_CTRL)
             + connections("ctrl", "path", ["U_p"]) + connections("ctrl", "auv", CTRL_TO_PLANT))
    system(name, description, stop, comps, conns)


def build():
    line = {"path_shape": 0, "path_origin[1]": 0.0, "path_origin[2]": 0.0, "path_direction[1]": 1.0,
            "path_direction[2]": 0.0}
    path_loop("auv-path-line",
              "Seed 003 sec. 3.2 2-D path following (sf_path on auv3): the north axis from 5 m to its right, "
              "heading 0.3 rad, u0 = 0.2 m/s, u_d = 0.5 m/s, 60 s",
              60.0, line, {"p0[2]": 5.0, "euler0[3]": 0.3, "nu0[1]": 0.2})
    circle = {"path_shape": 1, "path_origin[1]": 0.0, "path_origin[2]": 0.0, "path_radius": RADIUS,
              "path_phase0": 0.0, "path_clockwise": True}
    start = {"p0[1]": RADIUS + 3.0, "euler0[3]": 1.8, "nu0[1]": 0.3}
    path_loop("auv-path-circle",
              "Seed 003 sec. 3.2 2-D path following (sf_path on auv3): clockwise circle R = 15 m from 3 m "
              "outside, heading 1.8 rad, u0 = 0.3 m/s, u_d = 0.5 m/s, 120 s",
              120.0, circle, start)
    path_loop("auv-path-circle-current",
              "auv-path-circle in a 0.3 m/s current flowing north (auv3 v_c[1]), 400 s; the sf_path law has no "
              "current compensation and reads the water-relative velocity nu_r[1], nu_r[2]",
              400.0, circle, dict(start, **{"v_c[1]": 0.3}), water_relative=True)
