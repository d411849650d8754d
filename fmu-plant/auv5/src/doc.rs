//! The documentation fragment of `documentation/index.html`.

/// Conventions, equations and their sources, integrator.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (e3 down), body frame FRD, SI units. Roll is neglected (phi = p = 0), so the
attitude is (theta, psi) with R = Rz(psi) Ry(theta); the outputs q (scalar first, w &ge; 0) and
euler = [0, theta, psi] (psi wrapped to [-pi, pi]) follow the 6-DOF plant auv6, and so do the names of
p[i], nu[i] (nu[4] = p = 0) and tau[i] (no tau[4]): a controller written against auv6's names connects
to this plant by name.</li>
</ul>
<h2>Equations (seed 003 section 3.1, "Decoupled motion model")</h2>
<pre>
x' = u c_th c_psi - v s_psi + w s_th c_psi        theta' = q
y' = u c_th s_psi + v c_psi + w s_th s_psi        psi'   = r / c_th
z' = -u s_th + w c_th
m11 u' = m22 v r - m33 w q - d11 u + X            (constant_surge: u = u_c, u' = 0)
m22 v' = -m11 u r - d22 v + Y
m33 w' = m11 u q - d33 w + Z
m55 q' = (m33 - m11) u w - d55 q - k_theta sin(theta) + M
m66 r' = (m11 - m22) u v - d66 r + N
</pre>
<p>With constant_surge (default), X = Y = Z = 0 and k_theta = 0 these are exactly the seed's horizontal
subsystem Sigma_H (y, v, psi, r) and vertical subsystem Sigma_V (z, w, theta, q), with the control inputs
M = tau[5] and N = tau[6]. The seed's y' and z' are the full kinematics with phi = 0; this model also
integrates x. The dynamics are the diagonal-inertia Kirchhoff equations (the 6-DOF model of auv6 with a
diagonal M, r_g = 0 and linear damping, restricted to p = 0): they agree with auv6 exactly in single-plane
manoeuvres (tested), while in combined turning and pitching the 5-DOF model implicitly sets the roll rate
p = -r tan(theta) needed to keep phi = 0. The inputs tau[2], tau[3] are not actuated in the seed; they are
there for disturbances. k_theta adds the pitch restoring moment of a bottom-heavy hull (W (z_g - z_b)).</p>
<p>Default data: the REMUS 100 diagonal: m_ii from M = M_RB + M_A about CO, d_ii the low-speed linear
damping without its speed decay (marine crate). With these, as with any slender hull, the Munk terms
(m11 - m22) u v and (m33 - m11) u w make the open loop unstable above a few cm/s; the seed's
controllers stabilise it.</p>
<h2>Ocean current (inputs v_c[1..3], NED)</h2>
<p>A constant, irrotational current the Fossen way (Fossen 2021, relative-velocity form; seed 003's
currents): the equations above hold for the velocity relative to the water nu_r = [u_r, v_r, w_r, 0, q, r]
(damping and the Munk/Coriolis terms all see nu_r), which is this plant's state; the kinematics add the
current, p' = R nu_r + v_c. With constant_surge, u_c is the surge speed through the water. Outputs are over
ground: nu = nu_r + R^T v_c, v_world = R nu, U = |[nu_1, nu_2, nu_3]|, and nu_dot is the rate of that nu
(d/dt R^T v_c from theta' and psi'); the initial values nu0 are relative to the water. With v_c = 0 the
model is exactly the one above (tested: in a current, attitude and rates are those of still water and the
position is shifted by v_c t).</p>
<h2>Integrator</h2>
<p>Each communication step is split into equal substeps no longer than h_max; each substep is one classical
RK4 step on (x, y, z, theta, psi, u, v, w, q, r) with the inputs held. psi' = r/cos(theta) is singular at
theta = +-90 deg: a step that ends within 1e-6 of it returns fmi2Discard, and an initial pitch there is an
error.</p>
<h2>Outputs with direct feedthrough</h2>
<p>nu_dot[1], [2], [3], [5], [6] depend on tau[1], [2], [3], [5], [6] respectively; nu[1], nu[3], nu_dot[1],
nu_dot[3] and U also on v_c[1..3], nu[2] and nu_dot[2] on v_c[1..2], v_world[i] on v_c[i]; every other output depends on the state only.</p>
"#;
