//! The documentation fragment of `documentation/index.html`.

/// Conventions, the law with the derivation of the sign the seed prints inconsistently,
/// the discretisation of the dynamic extension, fallbacks and gain checks.
pub const HTML: &str = r#"
<h2>Source</h2>
<p>Seed 001, first talk: Warier, Sanyal, Sukumar, Prabhakaran, "Feedback tracking control schemes for a
class of underactuated vehicles in SE(3)": the translational error dynamics (eq. 2), the position
tracking theorem (thrust rate f' and the desired angular velocity Omega^d), the closed-loop polynomial
(eq. 3), the finite-time angular-velocity theorem with V_rot (eq. 4), and the helix test
b_d = [0.4 t, 0.4 cos t, 0.6 sin t] m, b(0) = [0, 0.35, 0] m, v(0) = 0, R(0) = I,
Omega(0) = [0, 0, 1] rad/s, m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377) kg m^2.</p>
<h2>Conventions</h2>
<ul>
<li>World frame NED: e3 points down, along gravity. Body frame FRD. SI units. The seed uses the same
signs: m v' = m g e3 - f R e3 (thrust f &gt; 0 along -b3), R' = R hat(Omega),
J Omega' = J Omega x Omega + tau.</li>
<li>R maps body to world coordinates (world_from_body). Omega, Omega^d, e_Omega and tau are body-frame
vectors; b~, v~, a~ are NED vectors.</li>
<li>Inputs carry the names of the multirotor outputs (p = b, v, R, omega = Omega) and of the reference
outputs (p_d = b_d, v_d, a_d = v_d', j_d = v_d'', s_d = v_d'''); outputs f, tau, w_cmd carry the names
of the multirotor inputs.</li>
<li>The thrust f is the state of the dynamic extension, integrated inside the FMU and saved with the FMU
state: f has no direct feedthrough; every other output is a direct function of the current inputs and
f (declared per output in the ModelStructure).</li>
</ul>
<h2>Derivation (and the sign the seed prints inconsistently)</h2>
<pre>
b~ = b - b_d,   v~ = v - v_d,   a~ = v~' = g e3 - (f/m) R e3 - v_d'                      (eq. 2)
m a~'                = -f' R e3 - f R (Omega x e3) - m v_d''        (R' e3 = R hat(Omega) e3)
m (a~ + alpha v~)'   = -m (v_d'' + alpha v_d') + alpha m g e3 - (f' + alpha f) R e3 - f R (Omega x e3)
</pre>
<p>(adding alpha m a~ = alpha (m g e3 - f R e3 - m v_d')). The feed-forward term is therefore
<b>- m (v_d'' + alpha v_d')</b>, as in the theorem's f' line; the "- alpha v_d'" printed in the
Omega_(1), Omega_(2) line and in Omega^d is a transcription slip. Define</p>
<pre>
W = m (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)) - m (v_d'' + alpha v_d') + alpha m g e3,   w = R^T W.
</pre>
<p>The closed loop m (a~ + alpha v~)' = -m (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)) holds iff
(f' + alpha f) e3 + f (Omega x e3) = w. With Omega x e3 = (Omega_2, -Omega_1, 0):</p>
<pre>
f'                    = -alpha f + w . e3                         (theorem, f' line)
(Omega_1, Omega_2, 0) = (1/f) e3 x w       = Omega^d              (third component 0)
(d/dt + alpha)(d^2/dt^2 + zeta d/dt + lambda) b~ = 0              (eq. 3)
</pre>
<p>With the other sign the loop would be forced by 2 alpha m v_d' and would not converge on the helix; a
test checks the identity m (a~ + alpha v~)' = -m (zeta (...) + lambda (...)) along the exact kinematics
at random states.</p>
<h2>Omega^d' (analytic, no numerical differentiation)</h2>
<pre>
a~'      = -(f' R e3 + f R (Omega x e3))/m - j_d                  (model, measured Omega)
W'       = m (zeta (a~' + alpha a~) + lambda (a~ + alpha v~)) - m (s_d + alpha j_d)
w'       = -Omega x w + R^T W'
Omega^d' = (e3 x w' - f' Omega^d) / f
</pre>
<p>a~ is computed from the model with the controller's own thrust state (no acceleration measurement,
no algebraic loop through the plant's acceleration output).</p>
<h2>Finite-time angular-velocity tracking (theorem, eq. 4)</h2>
<pre>
e_Omega = Omega - Omega^d
tau     = -(J Omega) x Omega + J Omega^d' - L e_Omega / (e_Omega^T L e_Omega)^(1 - 1/p),   p in (1, 2)
J e_Omega' = -L e_Omega / (e_Omega^T L e_Omega)^(1-1/p)
V_rot   = 1/2 e_Omega^T J e_Omega,   V_rot' = -(e_Omega^T L e_Omega)^(1/p) &lt;= -(c V_rot)^(1/p),
c       = 2 lambda_min(L) / lambda_max(J)
T       &lt;= V_rot(0)^(1-1/p) / ((1 - 1/p) c^(1/p))                 (output T_settle, from the current V_rot)
</pre>
<p>The finite-time term is 0 at e_Omega = 0 (its continuous extension). Once e_Omega = 0 the translational
loop is exactly eq. (3): exponential convergence of b~, v~, a~ (overall theorem). Yaw rate is driven to 0.</p>
<h2>Discretisation of the dynamic extension</h2>
<p>a~ contains -f R e3/m, so f' is affine in f with slope -(alpha + zeta): f' = c(s) - r f, r = alpha + zeta.
Over a step of length h the forcing is extended to first order, c(s) = c_0 + c_1 s with
c_1 = f'' + r f' and f'' = -alpha f' + (R e3)' . W + R e3 . W' (the inputs' drift over the step predicted
from the model, the measured Omega and the reference's jerk and snap: the information Omega^d' uses), and
the affine equation is solved exactly:</p>
<pre>
f(t + h) = f + f' E / r + c_1 (h - E / r) / r,    E = 1 - exp(-r h)
</pre>
<p>(local error O(h^3); with the inputs simply held it would be O(h^2)), then clipped to [f_min, f_max] when
limit_thrust is set (f' is reported 0 while a limit holds it). The step from t integrates with the measured state and the
reference of the last evaluation of the outputs at t (after the master's exchange at t: the plant and
the reference at t, under Jacobi and under a Gauss-Seidel sweep that steps the plant first alike), else with
the inputs present at fmi2DoStep. The initial state is
f(0) = m (g e3 - a_d(0)) . R(0) e3 (the value minimising |a~(0)|, from the inputs at initialization) or the
parameter f0. What remains of the sampling is the zero-order hold of f and tau in the plant: on the seed's
helix at 1 kHz the position error settles at 1.3e-4 m, a floor proportional to the step (3.1e-5 m at
4 kHz), the same under Jacobi and Gauss-Seidel.</p>
<h2>Defaults</h2>
<p>m, J and the helix are the seed's. The seed's slides print no gain values (their figures are missing
from the text): the defaults alpha = 2, zeta = 4, lambda = 5 (roots -2, -2 +- i of eq. 3), L = I, p = 1.25
are this FMU's choice and satisfy every hypothesis. p close to 1 keeps the chatter that a sampled
non-Lipschitz finite-time term leaves at zero error small (measured at 1 kHz on the seed's helix:
|e_Omega| about 3e-6 rad/s with p = 1.25, 5e-4 rad/s with p = 1.5).</p>
<h2>Degenerate thrust</h2>
<p>Omega^d divides by f: below f_eps the divisor is f_eps (and f' = 0 in Omega^d'), keeping every output
finite; a warning is logged when f(0) &lt; f_eps.</p>
<h2>Gain checks at initialization</h2>
<ul>
<li>Error (fmi2Error): m &gt; 0, J symmetric positive definite, alpha &gt; 0, zeta &gt; 0, lambda &gt; 0
(position theorem), L symmetric positive definite and p in the open interval (1, 2) (angular-velocity
theorem), f_eps &gt; 0, f_min &le; f_max; also when a tunable gain changes.</li>
<li>Warning: zeta^2 = 4 lambda, or alpha a root of s^2 - zeta s + lambda (repeated roots of eq. 3: the
theorem's hypothesis fails, the loop is still exponentially stable); f(0) &lt; f_eps.</li>
<li>Information: the roots of eq. (3) and the settling-time bound T of e_Omega.</li>
</ul>
<h2>Rotor speeds</h2>
<p>w_cmd[i] = sqrt(max(T_i, 0)/k_f) with T = A^+ [f; tau], A^+ the minimum-norm pseudo-inverse of the
allocation matrix of the frame (identical to the multirotor plant's, same parameter names and defaults).</p>
"#;
