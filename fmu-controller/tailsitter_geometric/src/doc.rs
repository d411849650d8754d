//! The documentation fragment of `documentation/index.html`.

/// Conventions, the law and its derivation in NED, the planar closed loop, defaults, checks.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED: e3 points down, along gravity. Body frame FRD; the symmetry axis is b3. SI units.</li>
<li>The plant is the tailsitter FMU (seed 000 eq. 1 in NED): m x'' = m g e3 + R f,
J Omega' = J Omega x Omega + r (-f2, f1, 0) + tau e3, J = diag(J1, J1, J2). The thrust axis is -b3 (hovering
f = (0, 0, -m g)) and the thrust acts at +r b3, below the centre of mass when hovering; see the plant's
documentation for why.</li>
<li>The reduced attitude is the thrust axis q = -R e3 on S^2 (the seed's q = R e3 with R e3 read as the thrust
axis); r1 = R e1, r2 = R e2 span T_q S^2. With R' = R hat(Omega): q' = Omega1 r2 - Omega2 r1, which is seed 000
eq. (6) as printed.</li>
<li>Inputs carry the names of the tailsitter outputs (p, v, R, omega) and of the reference outputs (p_d, v_d,
a_d, j_d, s_d); outputs f[i] and tau carry the names of the tailsitter inputs. The controller is stateless: every
output is a direct function of the current inputs (declared per output in the ModelStructure).</li>
</ul>
<h2>Input decoupling (eq. 3-4)</h2>
<p>The Huygens centre of oscillation y = x + l q, l = J1/(r m), obeys
m y'' = m g e3 + T q + alpha_y Omega3 R (Omega1, Omega2, 0) with the pseudo-thrust T = -f3 - (J1/r)(Omega1^2 + Omega2^2)
and alpha_y = -J2/r (derivation in the plant's documentation). On the submanifold Omega3 = 0, y is a flat output
driven by T q alone: the controller tracks y_d with y and commands f3 = -(T + (J1/r)|Omega_12|^2).</p>
<p><b>Reference point</b> (parameter reference_point). 1 (default): p_d is where the centre of mass should be;
y_d = p_d - l e3 with the derivatives of p_d. This is exact when hovering (q = -e3); during a manoeuvre the centre
of mass on the reference is x_d = y_d - l f_d/|f_d| (output x_d; e_p_norm = |p - x_d|). 0: p_d is y_d.</p>
<h2>Position loop with saturated thrust (eq. 23-28), in NED</h2>
<pre>
e_x = y - y_d,  e_v = y' - y_d'
sigma_bar_i = -sigma2( (k1/k2) e_v,i + sigma1( k2 m e_v,i + k1 e_x,i ) ),   i = 1, 2, 3      (eq. 26; row 3 with e_x,3, the seed's e_x4 is a slip)
f_d = m y_d'' - m g e3                                                                         (eq. 25 in NED; the seed's + m g e3 is the e3-up form)
f^  = sigma_bar + f_d,   q_d = f^/|f^|                                                         (eq. 24, 27)
T   = H(&lt;f^, q&gt;)                                                                           (eq. 28)
</pre>
<p>In the linear region of both saturations m e_x'' + (k1/k2 + m k2) e_x' + k1 e_x = 0, whose roots are -k2 and
-k1/(m k2): the position error converges exponentially at min(k2, k1/(m k2)) once the attitude has converged
(defaults 3 and 2 per second). (The seed's theorem writes k_v = k1/k2 + k2; with the m of eq. 26 it is
k1/k2 + m k2.) Since |sigma_bar|_inf &le; b2 &lt; ||f_d||_inf, f^ never vanishes and q_d is always defined.</p>
<p><b>Saturation functions.</b> sigma(s) = s on |s| &le; a, |sigma| &le; b, s sigma(s) &gt; 0: built from the C^3 hinge
h_w(s) = w P((s + w/2)/w) on |s| &lt; w/2 (0 below, s above), P(x) = x^6 - 3x^5 + 5x^4/2 (P' is the quintic smooth
step), as the smooth clip to [-b, b] with w = 2 (b - a); it is constant beyond |s| = 2b - a.
<b>H</b> is the same smooth clip to [T_min, T_max] with width w_H: H(s) = s on [T_min + w_H/2, T_max - w_H/2]. The seed
leaves H open; a positive lower bound keeps some axial thrust while the body is turned away from q_d (a thrust
vector cannot be turned by vanes without slipstream), the upper bound keeps |f| within the propulsion limit.</p>
<h2>Reduced attitude on S^2 (eq. 8-21)</h2>
<pre>
Psi   = 2 - sqrt(2) sqrt(1 + q_d.q) = 2 (1 - cos(theta/2))                 (eq. 8; theta = angle(q, q_d))
e_q   = d1 Psi = q x (q x q_d) / (sqrt 2 sqrt(1 + q_d.q))                   (eq. 10-11)
T(q, q_d) v = (q_d x v) x q                                                (eq. 13)
w     = T(q, q_d) q_d' - k_q e_q                                           (eq. 18; the poster's "T.q_d" means T.q_d')
Omega_d = (&lt;r2, w&gt;, -&lt;r1, w&gt;),   e_Omega = (Omega1, Omega2) - Omega_d      (eq. 19)
U_Delta = e_Omega/|e_Omega| if |e_Omega| &gt; tol, else e_Omega/tol          (eq. 20)
U     = -alpha (&lt;e_q, r2&gt;, -&lt;e_q, r1&gt;) - k_Omega e_Omega + Omega_d' - U_Delta (|Omega| + |Omega|^2) Delta   (eq. 21)
</pre>
<p>With V = alpha Psi + |e_Omega|^2/2: Psi' = &lt;e_q, q' - T q_d'&gt; = e_Omega . (&lt;e_q, r2&gt;, -&lt;e_q, r1&gt;) - k_q |e_q|^2
(eq. 14-16), and with Omega_12' = U + d, V' = -alpha k_q |e_q|^2 - k_Omega |e_Omega|^2 + e_Omega.(d - U_Delta rho) &le;
-alpha k_q |e_q|^2 - k_Omega |e_Omega|^2 + rho tol/4 for |d| &le; rho = (|Omega~| + |Omega~|^2) Delta. The seed does not
define Omega~; we take Omega~ = Omega. The gyroscopic coupling, d = (J1 - J2)/J1 Omega3 (Omega2, -Omega1), obeys
|d| &le; |1 - J2/J1| |Omega|^2/2, so Delta &ge; |1 - J2/J1|/2 covers it (checked; or cancel it exactly with cancel_gyro).
Invariance of Psi &lt; 2 (eq. 22) follows from V(0) &lt; 2 alpha: |e_Omega(0)|^2 &lt; 2 alpha (2 - Psi(0)). The seed prints
|e_Omega(0)| without the square; the check uses the square and reports both.</p>
<h3>Derivatives, analytically</h3>
<p>Omega_d' needs q_d' and q_d'', i.e. f^' and f^'', through the chain rule of eq. (26) (sigma', sigma''), with
y'' = g e3 + (T q + alpha_y Omega3 R (Omega1, Omega2, 0))/m at the current T and y''' = (T' q + T q')/m,
T' = H'(&lt;f^, q&gt;) (&lt;f^', q&gt; + &lt;f^, q'&gt;); unit vector b = u/|u|, n = |u|: n' = b.u', b' = (u' - b n')/n,
n'' = b'.u' + b.u'', b'' = (u'' - 2 b' n' - b n'')/n. The derivative of the Omega3 coupling term in y''' would need
the current torque; it is left out (it vanishes on Omega3 = 0, which eq. 29 makes attractive). Then
e_q' = ((c q)' - q_d')/N - (c q - q_d) N'/N^2 with c = q.q_d, N = sqrt(2(1 + c)), N' = c'/N;
w' = (q_d x q_d'') x q + (q_d x q_d') x q' - k_q e_q'; r1' = R (Omega x e1), r2' = R (Omega x e2);
Omega_d' = (&lt;r2', w&gt; + &lt;r2, w'&gt;, -&lt;r1', w&gt; - &lt;r1, w'&gt;). No numerical differentiation; the reference must supply
jerk and snap (the reference FMU does).</p>
<h2>Axial torque and thrust vector (eq. 29)</h2>
<pre>
tau = -(k3 + k4 (|U|^2 + Delta)) Omega3               (eq. 29; the seed's second gain there is also called k2: renamed k4)
f1  = (J1/r) U2,   f2 = -(J1/r) U1                     (J1 Omega_12' = J1 U + J1 d)
f3  = -(T + (J1/r)(Omega1^2 + Omega2^2))
</pre>
<p>J2 Omega3' = tau exactly for an axis-symmetric body, so Omega3 decays at least at k3/J2.</p>
<h2>The planar case: a damped pendulum in the half angle</h2>
<p>Let q_d be fixed and the body turn about r1 only (Omega = (Omega1, 0, 0), q in a plane), theta the signed angle
from q_d to q, Delta = 0. Then |e_q| = sin(theta/2), Omega_d = -k_q sin(theta/2), U = theta'' and eq. (21) gives</p>
<pre>
theta'' + (k_Omega + (k_q/2) cos(theta/2)) theta' + (alpha + k_Omega k_q) sin(theta/2) = 0
phi = theta/2:   phi'' + (k_Omega + (k_q/2) cos phi) phi' + omega0^2 sin phi = 0,   omega0^2 = (alpha + k_Omega k_q)/2
</pre>
<p>This is the seed's pendulum: Psi = 2 (1 - cos phi) is the pendulum's potential, the antipode q = -q_d is the
pendulum horizontal (phi = pi/2), and eq. (22) keeps it from swinging that far. Without damping
(k_q = k_Omega = 0) from rest at phi0 it is the exact pendulum, sin(phi/2) = k sn(K(k^2) - omega0 t | k^2),
k = sin(phi0/2), period 4 K(k^2)/omega0; for small angles the damped oscillator with omega0 and
2 zeta omega0 = k_Omega + k_q/2. The tests compare the closed loop (plant and law) with all three.</p>
<h2>Default parameters (a 1.5 kg tail-sitter)</h2>
<ul>
<li>Vehicle as the plant's defaults: m = 1.5 kg, J1 = 0.02, J2 = 0.01 kg m2, r = 0.1 m (l = 0.133 m).</li>
<li>Position: k1 = 9 N/m, k2 = 3 1/s: linear-region poles -2 and -3 1/s. Saturations (N): a1 = 1.5, b1 = 3.5,
a2 = 8, b2 = 10: b1 &lt; a2/2 = 4 (eq. 23; the lemma tolerates disturbances below min(a2/2 - b1, a1) = 0.5 N),
b2 &lt; m (g - 3 m/s2) = 10.2 N, so f^ keeps a vertical component of at least 4.7 N. Far from the target sigma_1
saturates and the approach speed is b1 k2/k1 = 1.17 m/s. The transitions are wide (2 (b - a) = 4 N) on purpose:
the feedforward uses sigma'', which peaks at 1.875/(2 (b - a)), and narrow transitions make the commanded
angular acceleration spike whenever an argument crosses them.</li>
<li>Thrust: T_min = 2 N (about 0.14 m g, enough slipstream for the vanes while the body is turned away),
T_max = 30 N, w_H = 4 N (H(s) = s on [4, 28] N); with |f^| &le; |f_d| + sqrt(3) b2 and the lateral part
(J1/r)|U| this keeps |f| below the plant's 36.8 N in the scenarios (measured at most 26 N).</li>
<li>Attitude: k_q = 3 1/s, alpha = 50 1/s2, k_Omega = 12 1/s: small-angle omega0 = sqrt((alpha + k_Omega k_q)/2)
= 6.6 rad/s, zeta = 1.03, about three times faster than the position loop. From rest eq. (22) holds up to about
5 degrees from the antipode (k_q^2 sin^2(theta/2) &lt; 4 alpha cos(theta/2)). Larger attitude gains turn a
near-inverted body faster but command more lateral thrust than the vanes give while T = T_min (the command at
the inverted start is (J1/r)|U| &asymp; (J1/r)(alpha + k_Omega k_q) &asymp; 17 N).</li>
<li>Robust term: Delta = 0.25 = |1 - J2/J1|/2 for the defaults, tol = 0.1 rad/s. Axial: k3 = 0.05 N m s
(Omega3 decays at least at k3/J2 = 5 1/s), k4 = 1e-6.</li>
</ul>
<h2>Checks at initialization</h2>
<ul>
<li>Error: positive m, J1, J2, r, k1, k2, k_q, alpha, k_Omega, tol; 0 &lt; a &lt; b for both saturations;
0 &le; T_min &lt; T_max, w_H &le; T_max - T_min; reference_point 0 or 1.</li>
<li>Warning: eq. (23) b1 &lt; a2/2; b2 &lt; m (g - accel_z_bound) and b2 &lt; ||f_d(0)||_inf; Delta &ge; |1 - J2/J1|/2
(without cancel_gyro); eq. (22) from the inputs at initialization; q(0) = -q_d(0) exactly.</li>
<li>Information: the lemma's disturbance margin min(a2/2 - b1, a1); eq. (31) with W1, W2 of eq. (30)
(k_x = k1, k_v = k1/k2 + m k2, ||f_d|| &le; m (g + accel_bound), c searched on a grid), which is sufficient and
very conservative; the linear-region poles.</li>
</ul>
"#;
