"""3-D path following of a helix by the REMUS 100 with the RBF neural-network adaptive controller
(seed 003 sec. 3.3; nn_path3d FMU, crate nn-path3d).

auv-path-helix-3d: the auv6 plant (REMUS 100, torpedo actuation, all defaults) follows a helix of
    radius 25 m descending 4 m per turn (climb 4/(2 pi) m/rad; curvature 0.0400 1/m, turning rate
    0.06 rad/s at 1.5 m/s, well inside the REMUS turning performance), clockwise seen from above,
    starting at (0, 0, 20) m heading north. The path FMU integrates the path parameter with the path
    speed U_p of the controller. The vehicle starts 4 m to the left of the path and 3 m above it
    (l_n = -4 m, l_b = -3 m) at 1.5 m/s with the propeller at its feed-forward speed, in a 0.3 m/s
    current flowing north on the plant input v_c[1]. Speed set-point U_d = 1.5 m/s over ground.
auv-path-helix-3d-still: the same without current.
"""
import math

from ssd import connections, system, vec

RADIUS = 25.0
CLIMB = 4.0 / (2.0 * math.pi)
STOP = 200.0
N0 = 93.85  # shaft speed at the start [rad/s]: the feed-forward n_ff(1.5 m/s)

PLANT_TO_CTRL = vec("p") + vec("euler") + vec("nu", [f"[{i}]" for i in range(1, 7)]) + \
    vec("nu_dot", [f"[{i}]" for i in range(1, 7)]) + ["U"]
PATH_TO_CTRL = vec("p_d") + vec("t") + vec("n") + vec("b") + ["kappa", "torsion", "varpi"]
CTRL_TO_PLANT = ["n_cmd", "delta_r_cmd", "delta_s_cmd"]


def helix(name, description, current):
    path = {"path_shape": 2, "path_origin[1]": 0.0, "path_origin[2]": RADIUS, "path_origin[3]": 20.0,
            "path_radius": RADIUS, "path_climb": CLIMB, "path_phase0": -math.pi / 2, "path_clockwise": True}
    plant = {"actuation": 2, "p0[1]": 0.0, "p0[2]": -4.0, "p0[3]": 17.0, "nu0[1]": 1.5, "n0": N0,
             "v_c[1]": current}
    comps = [("path", "path", path), ("ctrl", "nn_path3d", {"U_d": 1.5}), ("auv", "auv6", plant)]
    conns = (connections("auv", "ctrl", PLANT_TO_CTRL) + connections("path", "ctrl", PATH_TO_CTRL)
             + connections("ctrl", "path", ["U_p"]) + connections("ctrl", "auv", CTRL_TO_PLANT))
    system(name, description, STOP, comps, conns)


def build():
    helix("auv-path-helix-3d",
          "REMUS 100 (auv6) follows a 25 m radius helix descending 4 m per turn with the RBF-NN adaptive "
          "path-following controller nn_path3d (seed 003 sec. 3.3) in a 0.3 m/s current flowing north, from "
          "4 m beside and 3 m above the path, 200 s", 0.3)
    helix("auv-path-helix-3d-still",
          "The same as auv-path-helix-3d without current", 0.0)
