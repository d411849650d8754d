//! The variables of the `tailsitter` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned: they are the interface that scenarios and users rely on.

/// The body axes (FRD) in descriptions (`{label}`): b3 is the symmetry axis.
const BODY: &[&str] = &["forward (body x)", "right (body y)", "down (body z, the symmetry axis)"];

/// Default vehicle: a 1.5 kg tail-sitter (see the documentation).
pub const DEFAULT_M: f64 = 1.5;
/// Transverse moment of inertia J1 \[kg m^2\].
pub const DEFAULT_J1: f64 = 0.02;
/// Axial moment of inertia J2 \[kg m^2\].
pub const DEFAULT_J2: f64 = 0.01;
/// Distance of the thrust point from the centre of mass \[m\].
pub const DEFAULT_R: f64 = 0.1;

/// The thrust command the limiter outputs depend on directly.
const F_DEPS: &[&str] = &["f"];

fmu_export::variables! {
    M = 0: parameter Real "m" = DEFAULT_M, "Vehicle mass", unit "kg", min 1e-9;
    G = 1: parameter Real "g" = 9.81, "Gravitational acceleration along +e3 (down); zero allowed",
        unit "m/s2", min 0.0;
    J1 = 2: parameter Real "J1" = DEFAULT_J1,
        "Moment of inertia about the transverse axes b1, b2 (J = diag(J1, J1, J2), seed 000 eq. 1)",
        unit "kg.m2", min 1e-12;
    J2 = 3: parameter Real "J2" = DEFAULT_J2, "Moment of inertia about the symmetry axis b3", unit "kg.m2", min 1e-12;
    R_ARM = 4: parameter Real "r" = DEFAULT_R,
        "Distance from the centre of mass to the thrust point, which lies at +r b3 (below the centre of mass \
         when hovering, where the vanes turn the slipstream): torque r (-f2, f1, 0) (seed 000 eq. 1)",
        unit "m", min 1e-9;
    P0 = 5: parameter Real "p0"[3] = 0.0, "Initial position of the centre of mass, NED, {axis}", unit "m";
    V0 = 8: parameter Real "v0"[3] = 0.0, "Initial velocity, NED, {axis}", unit "m/s";
    R0 = 11: parameter Real "R0"[3, 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "Initial attitude world_from_body, element ({i},{j}); orthonormal within 1e-9 with det +1";
    OMEGA0 = 20: parameter Real "omega0"[3] = 0.0, "Initial angular velocity, body frame, {label}", labels BODY,
        unit "rad/s";
    H_MAX = 23: parameter Real "h_max" = 1e-3,
        "Longest internal integration step; each communication step is split into equal substeps no longer than this",
        unit "s", min 1e-6;
    F_MAX = 24: parameter Real "f_max" = 36.8,
        "Largest thrust magnitude |f| (default: thrust-to-weight 2.5 for the default 1.5 kg)", unit "N", min 1e-9;
    DELTA_MAX = 25: parameter Real "delta_max" = 45f64.to_radians(),
        "Largest vectoring angle between f and the thrust axis -b3 (vane deflection limit), at most pi/2",
        unit "rad", min 1e-9, max std::f64::consts::FRAC_PI_2;
    AERO = 0: parameter Boolean "aero" = false,
        "Flat-plate aerodynamic force for cruise flight (plate normal b1, area S at the centre of pressure x_cp b3)";
    RHO = 26: parameter Real "rho" = 1.225, "Air density (aero)", unit "kg/m3", min 0.0;
    AREA = 27: parameter Real "S" = 0.08, "Flat-plate area (aero)", unit "m2", min 0.0;
    C_N = 28: parameter Real "c_n" = 2.0,
        "Flat-plate normal-force slope: C_N = c_n sin(alpha), C_L = c_n sin(alpha) cos(alpha), \
         C_D = c_d0 + c_n sin(alpha)^2 (2: Newtonian flat plate)",
        min 0.0;
    C_D0 = 29: parameter Real "c_d0" = 0.05, "Zero-angle-of-attack drag coefficient (aero)", min 0.0;
    X_CP = 30: parameter Real "x_cp" = 0.0,
        "Centre of pressure on the symmetry axis, along +b3 from the centre of mass (aero)", unit "m";
    WIND = 31: tunable Real "wind"[3] = 0.0, "Wind velocity (aero), NED, {axis}", unit "m/s";

    F = 100: input Real "f"[3] = [0.0, 0.0, -DEFAULT_M * 9.81],
        "Commanded thrust vector, body frame FRD, {label}; hovering f = (0, 0, -m g) (thrust along -b3), applied at \
         +r b3, limited by f_max and delta_max",
        labels BODY, unit "N";
    TAU = 103: input Real "tau" = 0.0, "Axial torque about the symmetry axis b3 (seed 000 eq. 1, tau e3)", unit "N.m";
    F_EXT = 104: input Real "f_ext"[3] = 0.0, "External force at the centre of mass, NED, {axis}", unit "N";
    TAU_EXT = 107: input Real "tau_ext"[3] = 0.0, "External torque, body frame, {label}", labels BODY, unit "N.m";

    P = 200: output Real "p"[3], "Position of the centre of mass, NED, {axis}", unit "m";
    V = 203: output Real "v"[3], "Velocity of the centre of mass, NED, {axis}", unit "m/s";
    R = 206: output Real "R"[3, 3], "Attitude world_from_body (FRD to NED), element ({i},{j})";
    Q = 215: output Real "q"[4],
        "Attitude quaternion world_from_body, scalar first (w, x, y, z), w >= 0: component {label}",
        labels &["w", "x", "y", "z"];
    EULER = 219: output Real "euler"[3], "ZYX Euler angle: {label}", labels &["roll phi", "pitch theta", "yaw psi"],
        unit "rad";
    OMEGA = 222: output Real "omega"[3], "Angular velocity, body frame, {label}", labels BODY, unit "rad/s";
    Y = 225: output Real "y"[3],
        "Huygens centre of oscillation y = p + J1/(r m) (-R e3) (seed 000 eq. 3 in NED), NED, {axis}", unit "m";
    Y_DOT = 228: output Real "y_dot"[3], "Velocity of the Huygens centre of oscillation, NED, {axis}", unit "m/s";
    AXIS = 231: output Real "axis"[3], "Thrust axis -R e3 (the reduced attitude on S^2), NED, {axis}";
    F_APPLIED = 234: output Real "f_applied"[3], "Applied thrust vector after the limits, body frame, {label}",
        labels BODY, unit "N", feeds F_DEPS;
    F_NORM = 237: output Real "f_norm", "Applied thrust magnitude |f_applied|", unit "N", feeds F_DEPS;
    DELTA_CMD = 238: output Real "delta_cmd", "Vectoring angle of the command f (angle to -b3)", unit "rad",
        feeds F_DEPS;
    DELTA_APPLIED = 239: output Real "delta_applied", "Vectoring angle of the applied thrust", unit "rad",
        feeds F_DEPS;
    SAT_THRUST = 1: output Boolean "sat_thrust", "The command's magnitude was cut to f_max", feeds F_DEPS;
    SAT_ANGLE = 2: output Boolean "sat_angle",
        "The command lay outside the vectoring cone delta_max and was projected onto it", feeds F_DEPS;
    F_AERO = 240: output Real "f_aero"[3], "Flat-plate aerodynamic force (0 unless aero), body frame, {label}",
        labels BODY, unit "N";
    ALPHA_AERO = 243: output Real "alpha_aero", "Angle of attack of the flat plate (aero)", unit "rad";
    AIRSPEED = 244: output Real "airspeed", "Airspeed |R^T (v - wind)|", unit "m/s";
    HUYGENS_DISTANCE = 245: output Real "huygens_distance",
        "Distance J1/(r m) from the centre of mass to the Huygens centre of oscillation, along -b3", unit "m";
}
