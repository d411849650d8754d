//! The documentation fragment of the `hybrid_adaptive` FMU.

/// HTML fragment for documentation/index.html.
pub const HTML: &str = r#"
<h2>Tuning-function adaptive hybrid position and heading tracking (seed 002)</h2>
<p>Source: Basso, Schmidt-Didlaukies, Pettersen, <i>Global Asymptotic Position and Heading Tracking for
Multirotors using Tuning Function-based Adaptive Hybrid Feedback</i> (seed 002), eq. (1)-(36).</p>
<h3>Frames and plant</h3>
<p>World NED (e3 down), body FRD, thrust f &gt; 0 along -b3, scalar-first quaternions. The plant (the
<code>multirotor</code> FMU, wrench mode) is m v' = m g e3 - f R e3 + b, I w' = mu - w x I w + theta with
constant unknown b (world, N) and theta (body, N.m): exactly the paper's eq. (1)/(12).
Heading: psi = atan2(R21, R11); nu_d = (cos psi_d, sin psi_d) (eq. 39).</p>
<h3>Law</h3>
<ul>
<li>Translational (eq. 14-15, 32): xi = v~ - zeta, Lambda zeta' = -k1 theta(p~) - Xi theta(zeta),
theta(x) = tanh|x|/|x| x, u = b^ + m g e3 - m (zeta' + p_d'') + k1 theta(p~) + K theta(xi), f = |u|.</li>
<li>Desired rotation (eq. 16-17) R_d = (r, rho x r, rho), rho = u/|u|, and A(w) of eq. (18).</li>
<li>Lifted error quaternion z of R R_d^T: the path-lifting of [22] with memory (the quaternion of
R R_d^T closest to the previous one), which is the continuous solution of eq. (19). Integrating (19)
directly would need omega_d, which contains the unknown b.</li>
<li>beta_2, h, alpha_q = beta_2 + q R_d^T h (eq. 21-23), tuning functions tau_1 = xi, tau_2 (eq. 25),
tau_3 = tau_2 - W I (w - alpha_q) (eq. 26).</li>
<li>W^T (eq. 27) is the coefficient of b~ in the time derivative of alpha_q; gamma_q (eq. 33) its known part.
Both are computed as directional derivatives of the one function alpha_q(p~, v~, zeta, z, b^, p_d'', p_d''', psi_d, psi_d')
along (v~' : e_k/m, z' : -(1/m) T(z) R_d A dw/du du/dxi e_k) and along the known vector field
(v~' with b^ for b, z' = T(z) R_d (w - omega_d,known), b^' as integrated, reference derivatives), by
forward-mode automatic differentiation with nested dual numbers (second order exact). The paper's
term-by-term sums (27), (33) are the chain rule of exactly these derivatives.</li>
<li>mu (eq. 32) = -theta^ + w x I w - K2 (w - alpha_q) - q kz R_d^T eps + I gamma_q - q kz I W^T Gamma (dw/du)^T A^T R_d^T eps.</li>
<li>Adaptation: b^' = Proj(Gamma tau_3), theta^' = Proj(Gamma2 (w - alpha_q)), componentwise
saturation (eq. 7), as in the experiment; after each RK4 step the estimates are clamped to the boxes.</li>
<li>Hybrid logic (eq. 28-31): Psi = eta + 1/(2 kz) (w - beta_2 + A dw/du Gamma (tau_2 - tau_1))^T I o,
jump q+ = -q when q Psi &lt;= -delta (checked at initialization and after every substep). Default delta = 0.2
(not stated in the paper).</li>
</ul>
<p>Known part of z' in gamma_q: T(z) R_d (w - A dw/du (b^' + N) - A dw/dnu_d nu_d'), which is the paper's
T(z) R_d (w - beta_3) whenever the projection is inactive (b^' = Gamma tau_3) and stays exact when it is active.</p>
<h3>Checks (crate tests)</h3>
<p>W, gamma_q, N against 8th-order differences of alpha_q and u (relative error below 1e-10, measured ~1e-12);
omega_d = A(w) w' against vee(R_d^T R_d') (5e-14); J(x) against its closed form; V(x,-q) - V(x,q) = 4 kz q Psi
(6e-16); Lemma 1 and box invariance of the projection; V non-increasing in closed loop with the multirotor
plant and the reference trajectory.</p>
<h3>Corrections to the seed's transcription</h3>
<ul>
<li>Eq. (19): the scalar row of T(z) is -eps^T/2 (the standard kinematics for R(z) = I + 2 eta eps x + 2 eps x^2);
with +eps^T/2 the cross term of h would not cancel the coupling xi^T (I - R(z)) u.</li>
<li>Eq. (34): p~' = v~ (the printed R(z) v~ is a slip).</li>
<li>With eq. (23) as printed, V' &lt;= -xi^T K theta(xi) - zeta^T Xi theta(zeta) - k2 kz^2 |eps|^2 - (w-alpha)^T K2 (w-alpha),
and V(x,-q) - V(x,q) = 4 kz q Psi (the paper prints kz and 2 kz: positive factors only).</li>
</ul>
<h3>Gain condition</h3>
<p>Eq. (36), k1 + K33 + m k1/Lambda33 + m Xi33/Lambda33 &lt; c = m (g - accel_bound) + b_min3 (eq. 10), is checked at
initialization (fmi2Error otherwise). Paper values: 13.2 &lt; 13.259.</p>
<h3>Integration</h3>
<p>zeta, b^, theta^ by RK4 with substeps &lt;= h_max and the inputs held over the communication step; z memory,
q and the jump counter are discrete states. All are part of the FMU state (get/set/serialize).</p>
"#;
