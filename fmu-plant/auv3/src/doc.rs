//! The documentation fragment of `documentation/index.html`.

/// Conventions, equations and their sources, data sets, integrator.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>NED horizontal plane: x north, y east, heading psi from north towards east; body frame FRD
(surge forward, sway to starboard); r &gt; 0 turns the bow to starboard. SI units.</li>
<li>Names are the horizontal subset of the 6-DOF plant auv6: p[1], p[2], euler[3], nu[1] = u,
nu[2] = v, nu[6] = r, v_world[1..2], and the inputs tau[1] = X, tau[2] = Y, tau[6] = N, so a
horizontal-plane controller connects to auv3, auv5 and auv6 by the same names.</li>
</ul>
<h2>Equations (seed 003 sections 3.2, 4.1, 4.2)</h2>
<pre>
x' = u cos(psi) - v sin(psi),  y' = u sin(psi) + v cos(psi),  psi' = r
M nu' + C(nu) nu + D(nu) nu = tau + tau_d + R(psi)^T [b1, b2, 0]
M = [[m11, 0, 0], [0, m22, m23], [0, m23, m33]]
C(nu) = [[0, 0, -m22 v - m23 r], [0, 0, m11 u], [m22 v + m23 r, -m11 u, 0]]      (skew-symmetric)
</pre>
<p>With the diagonal data this is exactly seed 003 sec. 3.2: u' = m22/m11 v r - d11/m11 u + X/m11,
v' = -m11/m22 u r - d22/m22 v, r' = (m11 - m22)/m33 u v - d33/m33 r + N/m33 (no sway control, Y = 0,
in the seed: tau[2] is there for fully actuated vessels and tests), and, with the disturbances,
sec. 4.1 (w1, w3 = tau_d[1], tau_d[6]) and sec. 4.2 (R^T(psi) b_i, b in the world frame).</p>
<h3>Ocean current (inputs v_c[1], v_c[2])</h3>
<p>A constant irrotational current v_c (world frame, north and east, m/s; seed 003 sec. 2 "currents";
Fossen's relative-velocity model) enters through the velocity relative to the water
nu_r = nu - R(psi)^T [v_c1, v_c2, 0]:</p>
<pre>
M nu_r' + C(nu_r) nu_r + D(nu_r) nu_r = tau + tau_d + R(psi)^T b
[x', y'] = R(psi) [u_r, v_r] + v_c,   psi' = r,   nu = nu_r + R(psi)^T v_c
</pre>
<p>The state is (x, y, psi, u_r, v_r, r); nu0 are the initial velocities relative to the water. The outputs
nu[1], nu[2] and v_world are over ground, nu_r[1], nu_r[2] relative to the water, energy is
1/2 nu_r^T M nu_r, nu_dot = nu_r' + r [(R^T v_c)_2, -(R^T v_c)_1]. With v_c = 0 (the default) everything is
exactly the model above.</p>
<h3>Data sets (parameter data_set)</h3>
<p><b>0</b> (default): M = diag(m11, m22, m33), D = diag(d11, d22, d33) from the parameters, by default the
set of the formation papers, m11, m22, m33 = 1.412, 1.982, 0.354; d11, d22, d33 = 3.436, 12.99, 0.864
(REFERENCE.md).</p>
<p><b>1</b>: CyberShip II (Skjetne, Fossen, Kokotovic 2005; REFERENCE.md): m = 23.8 kg, I_z = 1.76 kg m2,
x_g = 0.046 m, X_u' = -2, Y_v' = -10, N_r' = -1 (Y_r' = N_v' = 0), so m11 = 25.8, m22 = 33.8,
m23 = m x_g = 1.0948, m33 = 2.76; D(nu) = [[d11, 0, 0], [0, d22, d23], [0, d32, d33]] with
d11 = -X_u - X_|u|u |u| - X_uuu u^2, d22 = -Y_v - Y_|v|v |v| - Y_|r|v |r|,
d23 = -Y_r - Y_|v|r |v| - Y_|r|r |r|, d32 = -N_v - N_|v|v |v| - N_|r|v |r|,
d33 = -N_r - N_|v|r |v| - N_|r|r |r|; X_u = -0.72253, X_|u|u = -1.32742, X_uuu = -5.8664,
Y_v = -0.88965, Y_|v|v = -36.47287, Y_r = 0.1079, Y_|r|v = -0.805, Y_|v|r = -0.845, Y_|r|r = -3.45,
N_v = 0.1052, N_|v|v = 5.0437, N_r = -1.9, N_|r|v = 0.13, N_|v|r = 0.08, N_|r|r = -0.75.
The m11..d33 parameters are not used by this set.</p>
<h2>Integrator</h2>
<p>Each communication step is split into equal substeps no longer than h_max; each substep is one classical
RK4 step on (x, y, psi, u_r, v_r, r) with the inputs held (b is rotated into the body frame at every stage).</p>
<h2>Outputs with direct feedthrough</h2>
<p>nu_dot[1], nu_dot[2], nu_dot[6] depend on every input; nu[1], nu[2] on the current
v_c[1], v_c[2], v_world[i] on v_c[i]; all other outputs depend on the state only.</p>
"#;
