//! The documentation fragment of `documentation/index.html`.

/// Conventions, the estimator, its discretisation and timing, the checks.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (e3 down), body frame FRD, SI units; thrust f &gt; 0 along -b3. ZYX Euler angles
eta = [phi, theta, psi], R = Rz(psi) Ry(theta) Rx(phi), omega = Q(eta) eta' (seed 004).</li>
<li>Inputs: v, R, omega (the multirotor's outputs) and f, tau (the applied thrust and torque: connect the
controller's outputs to both the plant and the estimator). Outputs: f_ext_hat (external force, world frame:
the plant's b + f_ext), tau_ext_hat (external torque, body frame: the plant's theta + tau_ext), tau_e_hat
(the generalised torque Q^T tau_ext of the RPY model). Names equal the hierarchical and passivity
controllers' inputs.</li>
</ul>
<h2>Momentum and its rate (seed 004)</h2>
<pre>
q    = [ m v ; M(eta) eta' ] = [ m v ; Q^T J omega ]                     (formulation 0, RPY)
beta = [ m g e3 - f R e3 ; C^T eta' + Q^T tau ]
     = [ m g e3 - f R e3 ; Q'^T J omega - Q^T (omega x J omega) + Q^T tau ]
q'   = beta + [ f_e ; tau_e ],    tau_e = Q^T tau_ext

q    = [ m v ; J omega ],   beta = [ m g e3 - f R e3 ; tau - omega x J omega ]   (formulation 1)
</pre>
<p>Seed 004 writes q' = C^T eta' + Q^T tau + tau_e using M' = C + C^T. The C it prints,
Q^T S(Q eta') J Q + Q^T J Q', has the right product C eta' but does not satisfy M' = C + C^T (the
difference is Q^T (S(omega) J - J S(omega)) Q); with it the formula would be wrong by Q^T (omega x J omega).
We use C = -Q^T S(J Q eta') Q + Q^T J Q', which has the same C eta' and satisfies the identity (tests in
plant-physics rpy).</p>
<h2>Estimator of order r (seed 004)</h2>
<pre>
gamma_1 = K_1 (q - int (w_hat + beta) dt),   gamma_i = K_i int (gamma_{i-1} - w_hat) dt,   w_hat = gamma_r
  =>  w_hat = G(s) w_e,   G(s) = c_0 / (s^r + c_{r-1} s^{r-1} + ... + c_0),   c_j = K_{j+1} ... K_r
</pre>
<p>Per channel (three force channels with gains k_force, three torque channels with k_torque). r = 1:
G(s) = K/(s + K), the seed's k_o = c_o (unity gain), time constant 1/K. r = 2: K_2 = 2 zeta omega_n,
K_1 K_2 = omega_n^2. Gains from the parameter poles: 0 (s + w)^r, 1 Butterworth with cutoff w (w =
bandwidth_force, bandwidth_torque), 2 the K_i given. In the RPY formulation the generalised torque obeys
G(s); the body torque is Q^-T of it, so a constant body torque is estimated exactly once roll and pitch are
constant. In the coordinate-free formulation the body torque obeys G(s) at any attitude.</p>
<h2>Discretisation and timing</h2>
<p>In the coordinates gamma the estimator is the linear system gamma_1' = K_1 (w_e - gamma_r),
gamma_i' = K_i (gamma_{i-1} - gamma_r), whose input w_e = q' - beta is known over a step through its integral
q(t+h) - q(t) - int beta dt. With w_e taken constant over the step, gamma(t+h) = Phi gamma(t) + Gamma e_bar
is exact: [[Phi, Gamma], [0, 1]] = exp([[A, B], [0, 0]] h), e_bar = (q(t+h) - q(t))/h - (beta(x(t), u(t)) +
beta(x(t+h), u(t)))/2 (applied f, tau held as the plant holds them; trapezoidal rule for the state-dependent
part). So the estimate of a constant wrench follows the continuous step response of G(s) at the
samples.</p>
<p>The update of the step from t needs the sample at t+h, which the estimator sees only at the next
communication point. fmi2DoStep(t) takes the applied wrench from the inputs then present and, as the sample at
t, the one the outputs at t were last computed from (the inputs present if no output was read at t), and
commits the update of the previous step with it; the outputs at t+h are computed from the pending update with
the current inputs (direct feedthrough of v, R, omega). After the master's exchange at t the last evaluated
outputs come from the plant state at t, so the estimate is the same under Jacobi and under a Gauss-Seidel sweep
that steps the plant first. The applied wrench must be the command of t: the estimator steps before the
controller that reads its estimate (declare it first if the estimate is not fed back). The estimate starts at
0 from any initial momentum (the seed's q(0) = 0 is not required: the first sample is the reference). The state
(the gammas, the pending step, the last sample) is saved and restored with the FMU state.</p>
<h2>Checks at initialization</h2>
<ul>
<li>Error: m &gt; 0, g &ge; 0, J symmetric positive definite, order 1 to 6, bandwidths or explicit gains
positive, and the estimator polynomial Hurwitz (Routh; positive gains are not enough from r = 3 on).</li>
<li>Warning: RPY formulation with the initial pitch near +-pi/2 (M(eta) singular; the pitch used in Q is
clamped to |cos theta| &ge; 1e-6 so outputs stay finite).</li>
<li>Information: the gains K_i and the coefficients c_j of G(s).</li>
</ul>
"#;
