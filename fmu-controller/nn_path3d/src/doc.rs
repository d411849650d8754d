//! The documentation fragment of `documentation/index.html`.

/// Conventions, equations and their sources, derivation choices.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (e3 down), body frame FRD, ZYX Euler angles [phi, theta, psi] with
R = Rz(psi) Ry(theta) Rx(phi) = world_from_body; SI units, angles in rad.</li>
<li>SF: the Serret-Frenet frame {t, n, b} of the path at the path parameter varpi (inputs from the
<code>path</code> FMU), kappa the curvature, tau the torsion, varpi' = U_p the path speed (arc length per
second). W: the velocity frame, x along the velocity over ground v = R nu1 (seed 003 sec. 3.3,
"Velocity Coordinate Frame").</li>
<li>Inputs carry the names of the <code>auv6</code> outputs (p, euler, nu, nu_dot, U) and of the
<code>path</code> outputs (p_d, t, n, b, kappa, torsion, varpi); outputs the names of the inputs they drive
(U_p of the path FMU; n_cmd, delta_r_cmd, delta_s_cmd of auv6 in torpedo mode). Channel 1 = pitch (stern
planes), channel 2 = yaw (rudder).</li>
</ul>
<h2>Outer loop: Serret-Frenet kinematics (seed 003 sec. 3.3, "The kinematics model")</h2>
<pre>
d = p - p_d,  l_n = n . d,  l_b = b . d,  s_1 = t . d          (cross-track errors; s_1 the along-track error)
v_SF = [t.v, n.v, b.v] = V_t [cos(theta_e) cos(psi_e), cos(theta_e) sin(psi_e), -sin(theta_e)]
   =>  psi_e = atan2(n.v, t.v),  theta_e = -asin(b.v / V_t)     (first column of the seed's R_W^SF)
t' = kappa n w',  n' = (-kappa t + tau b) w',  b' = -tau n w'  (Frenet-Serret, w = arc length)
s_1' = t.v - w'(1 - kappa l_n)
l_n' = V_t cos(theta_e) sin(psi_e) + tau l_b w' - kappa s_1 w'
l_b' = -V_t sin(theta_e) - tau l_n w'
</pre>
<p>At s_1 = 0 these are the seed's equations. The path-parameter law of the seed,
w' = V_t cos(theta_e) cos(psi_e)/(1 - kappa l_n), keeps s_1 = 0 only in continuous time; the path FMU
integrates varpi over communication steps, so the output is
<b>U_p = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/max(1 - kappa l_n, min_denominator)</b>, which gives
s_1' = -k_s s_1 (a virtual-target correction; k_s = 0 is the seed's law).</p>
<p><b>Desired attitude errors (line of sight)</b>. The seed linearises the non-affine f_1(x_1, u_1) about
u_1* and designs an NN controller on the affine model (its figures and gains are missing). Here the outer
loop is the line-of-sight law psi_e_d = -atan(l_n/Delta), theta_e_d = atan(l_b/Delta). With
V_1 = (l_n^2 + l_b^2)/2 the torsion terms cancel, tau w' (l_n l_b - l_b l_n) = 0, so at
theta_e = theta_e_d, psi_e = psi_e_d, s_1 = 0:
V_1' = -V_t cos(theta_e) l_n^2/sqrt(Delta^2 + l_n^2) - V_t l_b^2/sqrt(Delta^2 + l_b^2) &lt; 0 for
(l_n, l_b) &ne; 0, V_t &gt; 0 (tested). The inner loop needs y_r' and y_r'': they are computed from the exact
l_n', l_b' above and l_n'' = d(n.v)/dt + (tau l_b' - kappa s_1') w', l_b'' = d(b.v)/dt - tau l_n' w' (rates
of kappa, tau, w' neglected), with d(v_SF)/dt from a = R (nu1' + nu2 x nu1) (input nu_dot) and the
Frenet-Serret rates.</p>
<h2>Inner loop: RBF neural-network adaptive control (seed 003 sec. 3.3)</h2>
<p>The seed's cascade (theta_e, psi_e driven by p, q, r; p, q, r driven by the fins) is written per channel
as one relative-degree-2 system y'' = f(x) + g(x) u, with
y_1 = sigma theta_e (stern planes), y_2 = sigma psi_e (rudder), sigma = sign(b . e3): +1 when the binormal
points down (normal to the right of the tangent), -1 otherwise, so that g &gt; 0 in both channels for
every path orientation (the stern planes raise the velocity, the rudder turns it to starboard).
The rates y' are exact (from v, a and the SF rates above), not the Euler rates: the angles of attack and
sideslip of the seed's omega_{W,B} are included.</p>
<pre>
e = [y_r - y, y_r' - y']       y_r = sigma [theta_e_d or psi_e_d]
u = (1/g_hat) (-f_hat + y_r'' + K_c^T e - u_r),    u_r = -B^T P e / eta,   K_c = [k1, k2],  B = [0, 1]^T   (seed 003)
f_hat = w_f^T phi(z),  g_hat = w_g^T phi(z),  z = e                                                     (seed 003)
w_f' = -mu1 phi B^T P e,   w_g' = -mu2 phi B^T P e u                                                   (seed 003; u: see below)
A^T P + P A = -Q,  A = [[0, 1], [-k1, -k2]],  Q = diag(q1, q2)
   =>  p12 = q1/(2 k1),  p22 = (p12 + q2/2)/k2,  p11 = k1 p22 + k2 p12                                  (solved at initialization)
</pre>
<p>Error dynamics: e' = A e + B (u_r + (f_hat - f) + (g_hat - g) u). With
V_2 = e^T P e/2 + |w_f - w_f*|^2/(2 mu1) + |w_g - w_g*|^2/(2 mu2):
V_2' = -e^T Q e/2 - (B^T P e)^2/eta - B^T P e epsilon, where epsilon is the network's approximation error;
the terms in the weight errors vanish with the laws above. The g law therefore carries the factor u
(the applied channel control, after fin saturation), which the seed's text omits (a transcription slip,
derived here). The robust term -(B^T P e)^2/eta dominates epsilon outside a ball, so e is uniformly
ultimately bounded.</p>
<p><b>RBF network</b>: normalized Gaussians on a grid of rbf_nodes x rbf_nodes centres spanning
[-rbf_span[1], rbf_span[1]] x [-rbf_span[2], rbf_span[2]] in z = [e, e'], widths rbf_width grid spacings:
phi_i = exp(-|z - c_i|^2_Sigma/2)/sum_j exp(-|z - c_j|^2_Sigma/2), so phi_i &ge; 0, sum phi_i = 1 and
f_hat, g_hat are convex combinations of the weights. <b>Projection</b>: after each step the weights are
clamped, w_f,i in [-f_max, f_max], w_g,i in [g_min, g_max] with g_min &gt; 0. This is the Euclidean
projection onto a box that contains the ideal weights, so it does not increase V_2, and it keeps
g_hat &ge; g_min (u finite) and |f_hat| &le; f_max for every input. The weights start at w_f = 0,
w_g = g0 (default: the REMUS 100 fin effectiveness -x_fin rho A CL U^2/M_jj at 1.5 m/s: 1.148 and
0.821 1/s2). They are the controller's state (saved and restored with the FMU state), integrated by
explicit Euler with the inputs of the step (substeps of at most 0.05 s).</p>
<p><b>Fin mixing with roll</b>: the REMUS heels about 4 deg under its propeller torque. The channel controls
act on theta'' and psi'' cos(theta), which the body rates reach through theta' = q cos(phi) - r sin(phi),
psi' cos(theta) = q sin(phi) + r cos(phi), so [delta_s, delta_r] = [[c, s], [-s, c]] [u_1, u_2]
(c = cos(phi), s = sin(phi)), then clamped to &plusmn;delta_max. The applied channel controls of the g law
are recovered from the clamped fins by the inverse rotation.</p>
<h2>Surge speed</h2>
<p>n_cmd = clamp(n_ff(U_d) + kp_U e_U + ki_U int e_U, 0, n_max), e_U = U_d - U (speed over ground), the
integral frozen while the command is saturated in the direction of e_U (anti-windup). The feed-forward is
the steady thrust-drag balance of the REMUS 100 (REFERENCE.md; auv6 defaults):
(1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max (V_a/D) n) = d_lin exp(-d_decay U_d) U_d + d_quad U_d^2,
V_a = (1 - w) U_d, n in rev/s: the positive root of a quadratic (93.85 rad/s at 1.5 m/s; 159.7 rad/s =
1525 rpm at the auv6 top speed 2.554 m/s, tested).</p>
<h2>Direct feedthrough</h2>
<p>Every output except w_f_norm, w_g_norm and n_ff is computed from the current inputs: the fin commands,
f_hat, g_hat and e_att depend on p, euler, nu[1..6], nu_dot[1..3], p_d, t, n, b, kappa, torsion; U_p on
p, euler, nu[1..3], p_d, t, n, kappa; the errors on the inputs their formula reads; n_cmd and e_U on U.
There is no algebraic loop with auv6 (its fins and shaft are stateful; nu_dot does not depend on the torpedo
commands) nor with the path FMU (p_d, t, n, b do not depend on U_p).</p>
<h2>Measured (scenarios auv-path-helix-3d, auv-path-helix-3d-still; 200 s at 0.05 s)</h2>
<p>Helix of radius 25 m descending 4 m per turn, start 4 m beside and 3 m above the path:
after 100 s |l_n| &lt; 0.035 m, |l_b| &lt; 0.11 m in a 0.3 m/s current, both &lt; 0.003 m in still water;
|U_d - U| &lt; 0.055 m/s in current. With unknown constant disturbance moments of 0.3 N.m in pitch and yaw
the errors stay below 0.001 m with adaptation and settle at 0.24 m (l_n) and 0.68 m (l_b) with mu = 0.</p>
"#;
