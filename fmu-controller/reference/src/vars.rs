//! The variables of the `reference` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned: they are the interface that scenarios and users rely on.

/// Default waypoints of trajectory 4: a 2 m square at 1 to 1.5 m altitude, turning to face
/// along each leg (psi unwrapped).
pub const DEFAULT_WAYPOINTS: &str =
    "0,0,0,-1,0; 3,2,0,-1.5,0; 6,2,2,-1.5,1.5707963267948966; 9,0,2,-1,3.141592653589793; 12,0,0,-1,3.141592653589793";

fmu_export::variables! {
    TRAJECTORY = 0: parameter Integer "trajectory" = 1,
        "Trajectory: 0 hover at p_set with heading psi_set; 1 Lee et al. 2010 helix [0.4t, 0.4 sin(pi t), \
         0.6 cos(pi t)] with psi = pi t; 2 seed 001 helix [0.4t, 0.4 cos t, 0.6 sin t] with heading psi_set; \
         3 seed 002 eq. 38-40 with the switch at t_switch smoothed over blend_time; 4 minimum-snap polynomial \
         through waypoints",
        min 0.0, max 4.0;
    P_SET = 0: tunable Real "p_set"[3] = 0.0, "Hover set point (trajectory 0), NED, {axis}", unit "m";
    PSI_SET = 3: tunable Real "psi_set" = 0.0, "Constant heading of trajectories 0 and 2, from north towards east",
        unit "rad";
    T_SWITCH = 4: parameter Real "t_switch" = 30.0,
        "Trajectory 3: time of the switch from hover to the circle (seed 002 eq. 38: 30 s)", unit "s";
    BLEND_TIME = 5: parameter Real "blend_time" = 2.0,
        "Trajectory 3: duration of the C^4 smooth-step blend after t_switch; 0 reproduces the paper's \
         discontinuous switch",
        unit "s", min 0.0;
    WAYPOINTS = 0: parameter String "waypoints" = DEFAULT_WAYPOINTS,
        "Trajectory 4: waypoints 't,x,y,z,psi; t,x,y,z,psi; ...' (s, NED m, rad; psi unwrapped), at least 2, \
         strictly increasing times";
    P_D = 100: output Real "p_d"[3], "Desired position, NED, {axis}", unit "m";
    V_D = 103: output Real "v_d"[3], "Desired velocity, NED, {axis}", unit "m/s";
    A_D = 106: output Real "a_d"[3], "Desired acceleration, NED, {axis}", unit "m/s2";
    J_D = 109: output Real "j_d"[3], "Desired jerk (3rd derivative of p_d), NED, {axis}", unit "m/s3";
    S_D = 112: output Real "s_d"[3], "Desired snap (4th derivative of p_d), NED, {axis}", unit "m/s4";
    B1D = 115: output Real "b1d"[3], "Desired heading direction (cos psi_d, sin psi_d, 0), NED, {axis}";
    B1D_DOT = 118: output Real "b1d_dot"[3], "Time derivative of b1d, NED, {axis}", unit "1/s";
    B1D_DDOT = 121: output Real "b1d_ddot"[3], "Second time derivative of b1d, NED, {axis}", unit "1/s2";
    PSI_D = 124: output Real "psi_d", "Desired heading, from north towards east (unwrapped)", unit "rad";
    PSI_D_DOT = 125: output Real "psi_d_dot", "Desired heading rate", unit "rad/s";
    PSI_D_DDOT = 126: output Real "psi_d_ddot", "Desired heading acceleration", unit "rad/s2";
}
