//! The documentation fragment of `documentation/index.html`.

/// Conventions, equations and their sources, derivation choices.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (e3 down), body frame FRD, ZYX Euler angles (roll 0), SI units. Inputs carry the
names of the <code>auv5</code> (and <code>auv6</code>) outputs, outputs the names of the plant inputs
<code>tau[5]</code> (M) and <code>tau[6]</code> (N).</li>
<li>Line frame: the horizontal line through <code>line_origin</code> with azimuth <code>line_psi</code>
(direction of travel) is the seed's x axis. With dn, de the north and east offsets from the origin:
x = c dn + s de, y = -s dn + c de (y &gt; 0 to the right of the line), z = p_down - origin_down,
psi = wrap(euler[3] - line_psi). The dynamics of the 5-DOF model are invariant under this rotation about
the vertical and the translation, so the seed's equations hold in the line frame unchanged.</li>
</ul>
<h2>Vertical plane (seed 003 sec. 3.1, "Control Design - vertical plane")</h2>
<pre>
theta_d = arctan(k_theta z)
q_d     = k_theta z' / (1 + k_theta^2 z^2),            z'  = -u_c sin(theta) + w cos(theta)
theta_d'' = k_theta z'' / (1 + k_theta^2 z^2) - 2 k_theta^3 z z'^2 / (1 + k_theta^2 z^2)^2
z'' = -(u_c cos(theta) + w sin(theta)) q + w' cos(theta),   m33 w' = m11 u_c q - d33 w
theta_e = theta - theta_d,  q_e = q - q_d
M = m55 theta_d'' - k_M1 m55 theta_e - k_M2 m55 q_e + (m11 - m33) u_c w + d55 q
</pre>
<p>theta_d'' is analytic: w' is the model's heave rate, which does not depend on M, so there is no
algebraic loop. On the seed's model this gives theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0 exactly.
The theorem needs k_theta &lt; d33 / (3 m11 u_c); this is exactly the condition under which the interval
m11/m33 u_c^2 k_theta^2 &lt; lambda_z &lt; u_c k_theta (d33/m33 - 2 m11/m33 u_c k_theta) of the proof's weight
is not empty. Outputs: V_z = lambda_z/2 z^2 + 1/2 w^2 with lambda_z the middle of that interval
(output <code>lambda_z</code>), and the proof's rate c = min(u_c k_theta lambda_z / sqrt(1 + (k_theta R)^2),
d33/m33) (output <code>c_z</code>) with R = sqrt(z0^2 + w0^2/lambda_z), the largest |z| allowed by
V_z &lt;= V_z(0). On the nominal system V_z(t) &lt;= V_z(0) exp(-c t), so |z| decays at least at c/2.</p>
<h2>Horizontal plane (seed 003 "Control Design - horizontal plane", Step 1 and 2)</h2>
<p>The slides use psi_d in Sigma_H1 without giving it. Derivation choice: at theta = 0,
y' = u_c sin(psi) + v cos(psi), the mirror image of z' = -u_c sin(theta) + w cos(theta), so</p>
<pre>
psi_d = -arctan(k_psi y),   psi_d' = -k_psi y' / (1 + k_psi^2 y^2)
psi_d'' = -k_psi y'' / (1 + k_psi^2 y^2) + 2 k_psi^3 y y'^2 / (1 + k_psi^2 y^2)^2
y'  = u_c sin(psi) cos(theta) + v cos(psi) + w sin(theta) sin(psi)
y'' = u_c (cos(psi) psi' cos(theta) - sin(psi) sin(theta) q) + v' cos(psi) - v sin(psi) psi'
      + w' sin(theta) sin(psi) + w (cos(theta) q sin(psi) + sin(theta) cos(psi) psi')
psi' = r / cos(theta),  m22 v' = -m11 u_c r - d22 v
r_d = cos(theta) psi_d',  r_d' = cos(theta) psi_d'' - sin(theta) q psi_d'
psi_e = wrap(psi - psi_d),  r_e = r - r_d,  alpha = -k_N1 psi_e
N = cos(theta) (-k_N2 (r_e - alpha) - (m11 - m22) u_c v + d66 r + m66 r_d') - m66 k_N1 r_e - psi_e
</pre>
<p>Check of the sign: with r = r_d and theta = 0, v' = -m11/m22 u_c r_d - d22/m22 v equals the seed's
second row of Sigma_H1, m11/m22 u_c k_psi/(1 + (k_psi y)^2) (u_c sin psi_d + v cos psi_d) - d22/m22 v;
and y &gt; 0 gives psi_d &lt; 0, y' &lt; 0. r_d = cos(theta) psi_d' is chosen so that r = r_d gives
psi' = psi_d' (then psi_e' = r_e / cos(theta) = r_e + g_{psi_e,theta}, the seed's perturbation that vanishes
with theta). N is the seed's "Step 1" law as printed. At theta = 0 (which the vertical loop reaches
exponentially) it gives V_psi' = -k_N1 psi_e^2 - k_N2 (r_e - alpha)^2 for
V_psi = 1/2 psi_e^2 + m66/2 (r_e - alpha)^2; for theta != 0 the printed placement of cos(theta) leaves a
perturbation of order (1 - cos theta), which the cascade argument covers. Step 2 needs
k_psi &lt; d22 / (3 m11 u_c), checked at initialization as k_theta's bound.</p>
<h2>Parameters and checks</h2>
<p>m11 .. m66, d11 .. d66 are the auv5 parameter block (same names, defaults, descriptions; d11 unused by the law) with the auv5 defaults (marine crate, REMUS 100
diagonal, <code>Auv5::remus100()</code>); u_c defaults to the auv5 default 1.5 m/s. With these,
d33/(3 m11 u_c) = d22/(3 m11 u_c) = 0.0211 1/m: the seed's conditions allow only gentle guidance
(defaults k_theta = k_psi = 0.02 1/m). Initialization fails (fmi2Error) when k_theta or k_psi is not in
(0, bound), naming the parameter, the bound and its data, when u_c &lt;= 0 or any k_M1, k_M2, k_N1, k_N2
&lt;= 0. The controller compensates the seed's model: the plant's optional pitch restoring k_theta of
auv5 (a different quantity with the same name there) must be 0, its default.</p>
"#;
