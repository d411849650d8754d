//! The documentation fragment of `documentation/index.html`.

/// Conventions and the trajectory.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (e3 down), SI units. Time is the FMU time. Every output at time t is an analytic function of
t (no state, no inputs, no direct feedthrough); during initialization the outputs are those at t = 0.</li>
<li>Output names are those of the reference FMU (p_d, v_d, a_d, j_d, s_d), so it connects to the same
controller inputs.</li>
</ul>
<h2>Trajectory</h2>
<pre>
p_d(t) = center + (a sin(phi), b sin(2 phi), c sin(phi))         (Gerono lemniscate, optional vertical part)
phi'   = w S((t - t_start)/t_ramp)        ramp up
phi'   = w                                 for 2 pi loops / w - t_ramp
phi'   = w S((t_end - t)/t_ramp)          ramp down, ending at phi = 2 pi loops
S(x)   = 35 x^4 - 84 x^5 + 70 x^6 - 20 x^7   (septic smooth step: S', S'', S''' vanish at both ends)
</pre>
<p>phi is C^4, so velocity, acceleration, jerk and snap are continuous everywhere and vanish at the start and the
end, where the reference is at rest at the centre. Derivatives by Faa di Bruno's formula from those of phi
(phi = w t_ramp Q(x) on the ramp, Q the integral of S). At full rate the peak speed is w sqrt(a^2 + 4 b^2) (at the
crossing) and the peak cross acceleration 4 b w^2 (at the tips of the loops). Defaults: a 4 m x 2 m figure at
w = 1.6 rad/s (3.9 s per loop, 4.5 m/s, up to about 1 g), two loops with 2.5 s ramps.</p>
"#;
