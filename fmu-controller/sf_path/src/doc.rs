//! The documentation fragment of `documentation/index.html`.

/// Conventions, the law of seed 003 sec. 3.2 and the derivation of its derivatives.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>NED horizontal plane: x north, y east, heading psi from north towards east; FRD body frame, nu = (u, v, r);
SI units. Inputs carry the plant's output names (p[1], p[2], euler[3], nu[1], nu[2], nu[6]) and the path FMU's
(p_d[1], p_d[2], psi_p, kappa_h, dkappa_h); outputs the plant's input names tau[1] = X, tau[6] = N and the path
FMU's input U_p. No sway force (Y = 0): the vehicle is underactuated.</li>
<li>Serret-Frenet errors: [tau_e, n_e] = R(psi_p)^T (p - p_d); tau_e along the tangent, n_e &gt; 0 to the right
of the path (starboard when moving along it); psi_e = psi - psi_p (wrapped).</li>
</ul>
<h2>Model the law inverts (seed 003 sec. 3.2, the auv3 diagonal data set)</h2>
<pre>
u' = m22/m11 v r - d11/m11 u + X/m11,  v' = -m11/m22 u r - d22/m22 v,  r' = (m11 - m22)/m33 u v - d33/m33 r + N/m33
tau_e' = -U_p + r_p n_e + u cos psi_e - v sin psi_e,   n_e' = -r_p tau_e + u sin psi_e + v cos psi_e,   psi_e' = r - r_p
</pre>
<p>with r_p = psi_p' = kappa_h U_p (the path point moves at U_p = varpi' |p_d'(varpi)|, the path FMU's input).
Defaults of m11..d33: the auv3 formation-paper set 1.412, 1.982, 0.354 / 3.436, 12.99, 0.864.</p>
<h2>Law (seed 003 sec. 3.2, steps 1 and 2)</h2>
<pre>
u_e = u - u_d,  beta_d = atan(v/u_d),  U_d = sqrt(u_d^2 + v^2),  Psi = psi - psi_p + beta_d
U_p = U_d + k_tau tau_e                                  (path update law, step 1)
Psi_d = -atan(k_n n_e),  Psi_e = Psi - Psi_d (wrapped),  Omega_e = r - r_p + beta_d' - Psi_d'
X = m11(-k_u u_e + u_d') - m22 v r + d11 u               (u_d constant: u_d' = 0)
N = m33(-k_R Omega_e - k_Psi Psi_e + r_p' - beta_d'' + Psi_d'') - (m11 - m22) u v + d33 r
</pre>
<p>With the plant equal to the model the closed loop of Sigma_2 is linear:
u_e' = -k_u u_e and Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0 (for any path). Step 1 requires the gain condition
k_tau &gt; U_d k_n; it is checked at initialization with the v input present then (fmi2Error naming k_tau and k_n
otherwise). Since U_d grows with |v| the margin should be kept generous.</p>
<h2>Analytic derivatives (no numerical differentiation)</h2>
<p>All derivatives follow by the chain rule from the model and the error kinematics above, at the current
inputs (u_dot: the surge equation with the X of the law, i.e. u' = -k_u u_e):</p>
<pre>
v'      = (-m11 u r - d22 v)/m22
U_d'    = v v'/U_d,       U_p' = U_d' + k_tau tau_e',       r_p' = dkappa_h U_p^2 + kappa_h U_p'
beta_d' = u_d v'/U_d^2
Psi_d'  = -k_n n_e'/g,    g = 1 + (k_n n_e)^2
n_e''   = -r_p' tau_e - r_p tau_e' + u' sin psi_e + v' cos psi_e + (u cos psi_e - v sin psi_e)(r - r_p)
Psi_d'' = -k_n n_e''/g + 2 k_n^3 n_e n_e'^2/g^2
beta_d'' = u_d v''/U_d^2 - 2 u_d v v'^2/U_d^4,   v'' = (-m11 (u' r + u r') - d22 v')/m22
</pre>
<p>beta_d'' contains the yaw acceleration r', i.e. the moment N being computed (the sway speed responds to the
yaw rate). Writing beta_d'' = a + b r' with
a = u_d(-m11 u' r - d22 v')/(m22 U_d^2) - 2 u_d v v'^2/U_d^4 and b = -u_d m11 u/(m22 U_d^2), the seed's law
N (which sets r' = -k_R Omega_e - k_Psi Psi_e + r_p' - beta_d'' + Psi_d'') is an equation linear in r', solved
exactly:</p>
<pre>
(1 + b) r' = -k_R Omega_e - k_Psi Psi_e + r_p' - a + Psi_d'',     N = m33 r' - (m11 - m22) u v + d33 r
</pre>
<p>This is the seed's N evaluated with the beta_d'' that the closed loop actually produces. 1 + b vanishes at
u = m22 U_d^2/(m11 u_d) (about 1.4 u_d with the default data): there the heading cannot be assigned through the
sway coupling; |1 + b| is floored at 0.05 (a warning is logged). Starting with u &lt; 1.4 u_d and u_e decaying
monotonically keeps the loop away from it. psi_p is not differentiated numerically either: its rate is
r_p = kappa_h U_p and its second derivative uses dkappa_h from the path FMU.</p>
<h2>Ocean currents</h2>
<p>The law has no current compensation: it uses nu over ground in the model of the water-relative dynamics.
With a current (auv3 inputs v_c) the errors do not converge to zero but stay bounded (measured in the
scenario auv-path-circle-current).</p>
<h2>Direct feedthrough</h2>
<p>The law is static: every output depends directly on the inputs listed in the model description; the
controller has no state.</p>
"#;
