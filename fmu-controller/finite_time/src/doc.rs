//! The documentation fragment of `documentation/index.html`.

/// Conventions, the law, its reading, regularisation, fallbacks and gain checks.
pub const HTML: &str = r#"
<h2>Source</h2>
<p>Seed 001, second talk: Prabhakaran, Sanyal, Warier, "Integrated guidance and nonlinear feedback control
of underactuated unmanned aerial vehicles in SE(3)": translational error dynamics (eq. 4), the
finite-time translational law (eq. 5-6), the desired attitude from the thrust direction (eq. 7-8), the
finite-time attitude law on TSO(3) (eq. 9-10) and the Lyapunov functions (eq. 11-12). The vehicle is the
seed's (m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377) kg m^2); the helix test of the first talk
(b_d = [0.4 t, 0.4 cos t, 0.6 sin t] m, b(0) = [0, 0.35, 0] m, Omega(0) = [0, 0, 1] rad/s) is its
scenario.</p>
<h2>Conventions</h2>
<ul>
<li>World frame NED: e3 points down, along gravity. Body frame FRD. SI units. The seed uses the same signs:
m v' = m g e3 - f R e3 (thrust f &gt; 0 along -b3), R' = R hat(Omega), J Omega' = J Omega x Omega + tau.</li>
<li>R and R_d map body to world coordinates (world_from_body). Omega, omega, Psi, s_K and tau are body-frame
vectors; Omega_d, Omega_d' are in the desired body frame (R_d' = R_d hat(Omega_d)).</li>
<li>Inputs carry the names of the multirotor outputs (p = b, v, R, omega = Omega) and of the reference
outputs (p_d, v_d, a_d, j_d, s_d = snap, b1d, b1d_dot, b1d_ddot); outputs f, tau, w_cmd carry the names of
the multirotor inputs. The input s_d is the reference's snap, not eq. (8)'s transverse vector.</li>
<li>The controller is stateless: every output is a direct function of the current inputs (declared per
output in the ModelStructure, as the union over the heading and thrust modes).</li>
</ul>
<h2>Translational law (eq. 4-6, 11)</h2>
<pre>
b~ = b - b_d,  v~ = v - v_d,  v~' = g e3 - v_d' - u,  m u = f R e3                       (eq. 4)
z  = b~ / (b~^T b~ + eps_b^2)^(1-1/p)                                                    (eq. 5)
sigma = v~ + k z
u  = g e3 - v_d' + k z' + k b~ + k P sigma / (sigma^T P sigma + eps_sigma^2)^(1-1/p)     (eq. 6)
z' = (b~^T b~ + eps_b^2)^-(1-1/p) (I - 2 (1-1/p) b~ b~^T / (b~^T b~ + eps_b^2)) v~
V_tr = 1/2 (k b~^T b~ + sigma^T sigma)                                                  (eq. 11)
V_tr' = -k^2 b~ . z - k sigma^T P sigma / (sigma^T P sigma + eps_sigma^2)^(1-1/p)
f  = m u . R e3  (thrust_projection, default)   or   f = m |u|
</pre>
<p>With eps = 0 this is the seed's law and V_tr' = -k^2 |b~|^(2/p) - k (sigma^T P sigma)^(1/p): finite-time
convergence. <b>Regularisation (this FMU's choice):</b> z' is unbounded as b~ &rarr; 0 with v~ &ne; 0 and the
attitude command needs u' and u'' (so z'''); the norms carry eps_b^2, eps_sigma^2 (parameters, default
1e-3). The Lyapunov identity keeps its form (tested): finite-time convergence into the eps balls,
exponential inside. eps = 0 is allowed (warned); the exact law's terms are then 0 at exactly zero error.</p>
<h2>Desired attitude (eq. 7-8)</h2>
<pre>
r3d = R_d e3 = u / |u|                                                                  (eq. 7)
s_d = (a2 + a3, a3 - a1, -a1 - a2) = r3d x (1, -1, 1),   r3d = (a1, a2, a3)              (eq. 8)
r2d = r3d x s_d / |r3d x s_d|,   r1d = r2d x r3d,   R_d = [r1d, r2d, r3d]
Omega_d = (R_d^T R_d')^vee,   Omega_d' = (R_d^T R_d'')^vee
</pre>
<p>Eq. (8) fixes the heading by the world vector (1, -1, 1): at hover R_d is a 45 degree yaw (b1 towards
north-east). Parameter heading = 1 uses the reference heading b1d in place of s_d (R_d = I at hover with
b1d = e1). R_d' and R_d'' are exact: u is evaluated on truncated Taylor series (jets of order 3) of
b~ (with v~, v~', v~''), v~ and v_d' (with j_d, s_d), where the model gives
v~' = g e3 - v_d' - (f/m) R e3 and v~'' = -v_d'' - (f' R e3 + f R (Omega x e3))/m with the commanded
thrust and its rate f' (from u'), and the measured Omega. No numerical differentiation.</p>
<h2>Attitude law on TSO(3) (eq. 9-10, 12)</h2>
<pre>
Q = R_d^T R,   omega = Omega - Q^T Omega_d                    (Q' = Q hat(omega))
s_K = sum_i K_i (Q^T e_i) x e_i = (K Q - Q^T K)^vee           (d/dt &lt;K, I - Q&gt; = omega . s_K)
w   = s_K' = sum_i K_i ((Q^T e_i) x omega) x e_i
z_K = s_K / (s_K^T s_K + eps_s^2)^(1-1/p),   z_K' = H(s_K) w / (s_K^T s_K + eps_s^2)^(1-1/p)
H(x) = I - 2 (1 - 1/p) x x^T / (x^T x + eps_s^2)                                        (eq. 10)
Psi = omega + kappa z_K                                                                 (eq. 10)
tau = J (Q^T Omega_d' - kappa z_K') + (Q^T Omega_d) x J (Q^T Omega_d - kappa z_K)
      + kappa J (z_K x Q^T Omega_d) + kappa (J (omega + Q^T Omega_d)) x z_K
      - k_p s_K - L Psi / (Psi^T L Psi)^(1-1/p)                                        (eq. 9)
V_rot = k_p &lt;K, I - Q&gt; + 1/2 Psi^T J Psi                                              (eq. 12)
V_rot' = -k_p kappa s_K . z_K - (Psi^T L Psi)^(1/p)
</pre>
<p><b>Reading of eq. (9).</b> The term "kappa J (omega + Q^T Omega_d) x z_K" is read as
kappa (J Omega) x z_K. With it the closed loop is J Psi' = X - k_p s_K - L Psi/(Psi^T L Psi)^(1-1/p) with
Psi . X = 0 identically (the gyroscopic remainder): a derivation, checked by a test of V_rot' along the
continuous closed loop. The other reading, kappa J ((omega + Q^T Omega_d) x z_K), leaves a remainder that is
not orthogonal to Psi. <b>Eq. (12)</b> prints Psi^T J Psi without the factor 1/2; with eq. (9)'s -k_p s_K the
cross terms cancel only with the 1/2, so the diagnostic V_rot uses it.</p>
<h2>Defaults</h2>
<p>The seed's slides print no gain values (their figures are missing from the text). Defaults, this FMU's
choice: k = 1, P = 1.5 I, kappa = 2, k_p = 2, K = diag(0.9, 1.0, 1.1), L = 0.5 I, p = 1.25 for both laws,
eps = 1e-3. With p = 1.5 the arrival of the translational sliding motion at b~ = 0 demands torque spikes
of hundreds of N m (z''' grows as the error vanishes) and the sampled attitude term chatters at
4e-4 rad/s; p = 1.25 keeps the torque below 0.6 N m after 0.5 s on the seed's helix and the chatter near
1e-6 rad/s (measured at 1 kHz).</p>
<h2>Degenerate commands</h2>
<ul>
<li>|u| &le; 1e-9 (1 + g) (free fall demanded): r3d is the current body axis R e3 (zero derivatives).</li>
<li>|r3d x s_d| &le; 1e-9 (thrust direction along (1, -1, 1) with eq. 8, or b1d along the thrust axis):
the transverse hint is the body axis R e1 (R e2 if that is parallel too), with zero derivatives.</li>
</ul>
<h2>Gain checks at initialization</h2>
<ul>
<li>Error (fmi2Error): m &gt; 0, J symmetric positive definite; k &gt; 0, P symmetric positive definite,
p_tr in the open interval (1, 2) (translational theorem); kappa &gt; 0, k_p &gt; 0, K_i &gt; 0, L symmetric
positive definite, p_att in (1, 2) (attitude theorem); eps &ge; 0; heading 0 or 1; f_min &le; f_max; also
when a tunable gain changes.</li>
<li>Warning: K entries not pairwise distinct (&lt;K, I - Q&gt; is then not a Morse function); eps = 0; an
initial attitude error at a critical point of &lt;K, I - Q&gt; other than Q = I (s_K = 0).</li>
<li>Information: the initial V_tr and V_rot.</li>
</ul>
<h2>Rotor speeds</h2>
<p>w_cmd[i] = sqrt(max(T_i, 0)/k_f) with T = A^+ [f; tau], A^+ the minimum-norm pseudo-inverse of the
allocation matrix of the frame (identical to the multirotor plant's, same parameter names and defaults).</p>
"#;
