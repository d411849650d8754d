//! The documentation fragment of `documentation/index.html`.

/// Conventions, the laws, the derivation choices.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>NED world frame, horizontal plane: positions [x, y] (north, east) [m], headings psi from north towards east
[rad]; body frame FRD: surge u, sway v [m/s], yaw rate r [rad/s]. SI units.</li>
<li>Inputs: the follower's auv3 outputs (p[1], p[2], euler[3], nu[1], nu[2], nu[6]) and the leader's
(leader_p[1], leader_p[2], leader_psi, leader_nu[1], leader_nu[2], leader_nu[6]); outputs tau[1], tau[6] drive the
follower's auv3. Every output is direct feedthrough of these twelve inputs.</li>
</ul>
<h2>Plant (seed 003 sec. 4.1)</h2>
<pre>
m11 u' = m22 v r - d11 u + tau1 + w1,  m22 v' = -m11 u r - d22 v + w2,  m33 r' = (m11 - m22) u v - d33 r + tau2 + w3
</pre>
<h2>Reference and line of sight</h2>
<pre>
eta_r = eta_m + R(psi_m) l,  l = [d cos theta, d sin theta]      (leader body frame; theta = pi: straight behind)
v_r = [u_m - d_y r_m, v_m + d_x r_m],  U_r = |v_r|,  psi_w = psi_m + atan2(v_r2, v_r1)
rho = |p_r - p_f|,  alpha = atan2(y_r - y_f, x_r - x_f) - psi_f,  chi = alpha + psi_f - psi_w
rho'   = -u cos(alpha) - v sin(alpha) + U_r cos(chi)
alpha' = sin(alpha) u / rho - cos(alpha) v / rho - r - U_r sin(chi) / rho
</pre>
<h2>Kinematic control</h2>
<pre>
alpha_r = sin(alpha) u / rho - cos(alpha) v / rho - U_r sin(chi) / rho + k4 alpha      (alpha' = -k4 alpha)
alpha_u = k5 (rho - delta) + U_r cos(chi)                                              (rho_bar' = -k5 rho_bar + O(alpha))
0 &lt; k5 &lt; d22/m11 - U_r_max/delta   (checked at initialization; m11, d22 are nominal parameters)
</pre>
<p>Derived sign: the seed prints u_f = -k5 (rho - delta) + U cos chi, which with its own rho' gives
rho_bar' = +k5 rho_bar (unstable) at alpha = 0; the cascade form it states, rho_bar' = -k5 rho_bar + g alpha, needs +k5.</p>
<h2>Dynamic control with RBF-NN compensation</h2>
<pre>
z1 = u - alpha_u,  z2 = r - alpha_r
rho_bar' = -k5 rho_bar + g alpha - cos(alpha) z1,   alpha' = -k4 alpha + sin(alpha)/rho z1 - z2
tau1 = -k6 z1 + rho_bar cos(alpha) - alpha sin(alpha)/rho + W_hat_1^T S(Z)
tau2 = -k7 z2 + alpha + W_hat_2^T S(Z)
W_hat_i' = -Gamma_i (S(Z) z_i + sigma_i W_hat_i)
</pre>
<p>The cross terms cancel the couplings of z into the kinematic errors in V3 = 1/2 rho_bar^2 + 1/2 alpha^2 +
1/2 m11 z1^2 + 1/2 m33 z2^2 + sum 1/2 W~_i^T Gamma_i^-1 W~_i (the seed lists -sin(alpha) alpha / rho and alpha;
the rho_bar cos(alpha) term comes from writing u = z1 + alpha_u in rho'). W*^T S(Z) approximates
[-m22 v r + d11 u + m11 alpha_u' - sgn(z1) w1_bar, -(m11 - m22) u v + d33 r + m33 alpha_r' - sgn(z2) w3_bar]:
the NN input is Z = [u, v, r, alpha_u', alpha_r'], each normalised by nn_range[k]; S(Z) is a constant node plus
Gaussian nodes exp(-|Z/range - c_j|^2 / nn_width^2) on a regular grid of nn_levels^5 centres in [-1, 1]^5
(default 3^5 + 1 = 244 nodes per channel). alpha_u', alpha_r' come from dirty derivatives (time constant
t_filter) instead of the analytic expressions, so no leader accelerations are needed. Gamma_i = 0 switches the NN
off (W_hat stays 0). The tracking error [rho_bar, alpha] converges to a set of radius sqrt(2C/mu), mu = min{2 k5 - J,
2 k4 - J, (2 k6 - 1)/m11, (2 k7 - 1)/m33, sigma_i Gamma_i}, C = sum sigma_i/2 |W_i*|^2 + 1/2 |eps_bar|^2.</p>
<p>W_hat is integrated by explicit Euler over each step with the inputs held (a sampled controller).</p>
"#;
