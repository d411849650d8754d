//! The documentation fragment of `documentation/index.html`.

/// Conventions, the path-following law and its derivation, the consensus laws, choices.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>NED world frame, horizontal plane: eta = [x, y] (north, east) [m], heading psi from north towards east
[rad]; body frame FRD: nu = [u, v] (surge, sway) [m/s], r yaw rate [rad/s]. SI units.</li>
<li>R(psi) = [[cos, -sin], [sin, cos]] maps body to world; S = [[0, -1], [1, 0]], so R' = R S r.</li>
<li>Inputs carry the names of the auv3 outputs (p[1], p[2], euler[3], nu[1], nu[2], nu[6]); the outputs tau[1],
tau[6] the names of its inputs. Neighbours: nbr_varpi[k], nbr_varpi_dot[k], nbr_ok[k] (k = 1..8) and the virtual
leader leader_varpi, leader_varpi_dot, leader_ok (the path FMU with constant U_p); the links (delay, sampling,
loss, switching) are modelled by the master.</li>
<li>The path is the shared path block (path_shape, path_origin[i], ...); w (varpi) is its parameter
(arc length for lines, circles, helices).</li>
</ul>
<h2>Plant model (seed 003 sec. 4.2)</h2>
<pre>
M nu' + S M nu r + D nu = [tau_u, 0]^T + R^T(psi) b,      M = diag(m11, m22), D = diag(d11, d22)
m33 r' + (m22 - m11) u v + d33 r = tau_r + w3
</pre>
<p>b: constant world-frame current force (auv3 input b[1], b[2]); w3: constant yaw disturbance (auv3 tau_d[6]).
The controller's m11..d33 are its own parameters (default: the auv3 formation set).</p>
<h2>Formation reference</h2>
<pre>
eta_id(w) = eta_d(w) + R(psi_d(w)) l,     l = [l[1] along the tangent, l[2] to its right]
eta_id^w  = p_d' + R S l psi_d',   eta_id^ww = p_d'' - R l psi_d'^2 + R S l psi_d''
psi_d = atan2(y', x'),  psi_d' = (x' y'' - y' x'') / (x'^2 + y'^2),  psi_d'' its w-derivative (uses p_d''')
</pre>
<h2>Path following by backstepping (seed 003 sec. 4.2, V1i, V2i, V3i)</h2>
<pre>
e   = R^T (eta - eta_id)                        e' = -S r e + nu - v_r R^T eta_id^w     (w' = v_r)
z1  = nu - v_r R^T eta_id^w + k_e M^-1 e        V1' = -k_e e^T M^-1 e + e^T z1
mu  = z1 - delta                                 (delta: constant design vector, parameter delta[1], delta[2])
M mu' = [tau_u, 0]^T + gamma r - S M mu r + h2 + R^T b
gamma = -S M delta + v_r (M S - S M) R^T eta_id^w
h2    = -D nu - v_r^2 M R^T eta_id^ww + k_e (nu - v_r R^T eta_id^w)      (v_r' = 0 within a step)
[[1, gamma1], [0, gamma2]] [tau_u, r_d]^T = -M^-1 e - h2 - R^T b_hat - k_mu mu
b_hat' = Lambda^-1 R M mu
z2 = r - r_d
tau_r = (m22 - m11) u v + d33 r - w3_hat + m33 r_d' - k_z2 z2 - gamma^T M mu
w3_hat' = z2 / sigma
</pre>
<p>With V2 = V1 + 1/2 mu^T M^2 mu + 1/2 (b - b_hat)^T Lambda (b - b_hat) and V3 = V2 + 1/2 m33 z2^2 +
1/2 sigma (w3 - w3_hat)^2: V3' = -k_e e^T M^-1 e + e^T delta - k_mu mu^T M mu - k_z2 z2^2 (the skew term
mu^T M S M mu r vanishes because S is skew; -gamma^T M mu in tau_r cancels the cross term mu^T M gamma z2, which
the seed's slide omits). The path-following error is ISS with respect to delta; on a straight path the
equilibrium is e = M delta / k_e and b_hat carries the bias -R delta / k_e, the price for gamma2 = m11 |delta1| +
(m22 - m11) v_r (R^T eta^w)_1 staying away from 0 at low speed. The default delta = 0 relies on m22 &gt; m11 and
forward motion along the path (gamma2 = (m22 - m11) v_r (R^T eta^w)_1 &gt; 0) and on the regularisation
|gamma2| &gt;= gamma2_min and |r_d| &lt;= r_max during transients; then e, mu, z2 -&gt; 0 and b_hat -&gt; b, w3_hat -&gt; w3.
Added to the seed (robust adaptation): after each update b_hat is projected onto the disc |b_hat| &lt;= b_max and
w3_hat onto |w3_hat| &lt;= w3_max (projection keeps V3 non-increasing when the true b, w3 lie inside). Without it, a
vehicle far from the leader in a large ring (1000 vehicles, sampled sign law chattering at 10 Hz) wound b_hat up to
700 N and diverged at t = 165 s; with it the same fleet runs 600 s.
v_r is the path-parameter rate w_i' low-pass filtered with time constant t_speed (the difference w_i' - v_r is the
seed's perturbation xi~ of the cascade: the path follower is ISS with respect to it). Derived choices: r_d' comes from a dirty derivative
(time constant t_filter) instead of the lengthy analytic expression; |gamma2| is bounded below by gamma2_min.</p>
<h2>Path-parameter consensus</h2>
<pre>
law 0 (fixed and switching topology, seed 003 sec. 4.2):
  s_i = sum_j a_ij ok_ij (w_i - w_j) + a0 ok_0 (w_i - w_0),   w_i' = -alpha s_i - beta sgn(s_i)
  beta > v_l_max >= |w_0'| (checked at init); finite-time bound for M_g = L + diag(a_i0):
  t_bar = lambda_max |w~(0)| / ((beta - v_l) lambda_min)   (seed; Cao-Ren form sqrt(w~^T M_g w~) sqrt(lambda_max) / (...) is tighter)
law 1 (communication delay tau, sign corrected):
  w_i' = (1 / sum a_ij) sum a_ij { w_j'(t - tau) - gamma [w_i - w_j(t - tau)] },   gamma = alpha
</pre>
<p>The seed prints w_i' = -(1/sum a) sum a {w_j'(t-tau) - [w_i - w_j(t-tau)]}: at consensus that gives
w_i' = -w_j', i.e. the followers would run backwards against the leader. With the sign corrected, the error
w~ = w_i - w_0 of a follower of the leader obeys w~' = -gamma w~ (no delay) and the delayed fleet is the
neutral system of the seed's proof. If no edge is up, law 1 holds the last rate (dead reckoning); law 0 gives
w' = 0 (s = 0), as the seed's switching law does.</p>
<p><b>Delayed law, sampled.</b> Law 1 uses the received w_j(t - tau), w_j'(t - tau) as they are (no
extrapolation): w_j' is the rate j applied over [t - tau, t - tau + h] and the rate computed at the end of the
step is applied over [t + h, t + 2h], so both delayed values lag by tau + h and the characteristic equation keeps
the factorisation of the continuous one: s = -gamma (sampled: z = 1 - gamma h, so gamma h &lt; 2 is needed) and
e^{s (tau + h)} = lambda(D^-1 A) (|lambda| &lt; 1 when the graph has a spanning tree rooted at the leader): stable
for every delay. At steady state every rate equals the leader's v_l and the lags c = w_0 - w_i solve
M_g c = v_l (tau + h) deg (deg: the degrees including the leader edge): the fleet agrees on the delayed leader
(the seed's residual R_fft), not on w_0 itself. Measured in the crate's tests on a ring of 5 with one leader
edge: tau = 0.3, 0.5, 1.0 s converge to exactly these lags (1e-3); gamma h = 2.5 diverges.</p>
<p><b>Sampling.</b> The law is evaluated once per step: at the end of a step from t to t+h, w_i(t+h) and the
neighbours' values received at t extrapolated to t+h with their announced rate (w_j + h w_j'; exact for
neighbours running this law and for the path FMU with constant U_p) give the rate held over the next step. So
varpi_dot has no direct feedthrough and the path-following law uses exactly the rate w_i moves with. The sampled
sign term chatters: near consensus s_i changes sign every step and w_i' alternates between about
-beta + w_0' and beta + w_0', so |w_i - w_0| settles in a band of the order beta h instead of reaching 0
exactly; the reference point jumps accordingly and the vehicle filters it. sign_eps &gt; 0 replaces sgn(s) by
sat(s / sign_eps) (boundary layer: no chattering, but with a moving leader a steady lag
M_g^-1 1 v_l sign_eps / (beta + alpha sign_eps)); the default sign_eps = 0 is the seed's discontinuous law.
Measured (5 followers on a ring, all linked to the leader, v_l = 0.5, beta = 1, h = 0.05 s): max |w_i - w_0| settles
at 0.12 (band of order beta h |M_g^-1 1|_inf); on a 5-vehicle line with the leader at one end (|M_g^-1 1|_inf = 15)
and h = 0.1 s the band grows to about 1.5: the sampled sign law needs h small against lambda_min(M_g) / beta. The
delayed law (law 1) has no sign term and converges exactly.</p>
"#;
