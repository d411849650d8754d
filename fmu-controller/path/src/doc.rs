//! The documentation fragment of `documentation/index.html`.

/// Conventions, shapes, the Serret-Frenet quantities and the integrator.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>NED world frame: x north, y east, z down; SI units, angles in rad. Azimuth psi_p from north
towards east; elevation theta_p = -asin(t_z) positive when climbing (z decreasing).</li>
<li>Turning direction (path_clockwise) is seen from above: clockwise means the heading increases
along the path (a starboard turn, yaw rate r &gt; 0, kappa_h &gt; 0).</li>
</ul>
<h2>Shapes (parameter path_shape)</h2>
<pre>
0 line:   p(w) = o + w d/|d|                                       (w = arc length)
1 circle: p(w) = c + R [cos th, sin th, 0],  th = phase0 + sigma w / R   (sigma = +1 clockwise, -1 otherwise)
2 helix:  p(w) = c + [R cos th, R sin th, climb phi],  phi = w / sqrt(R^2 + climb^2),  th = phase0 + sigma phi
3 spline: natural cubic spline with unit knot spacing through the waypoints, p(i) = waypoint i+1,
          w in [0, n-1]; second derivative zero at the ends, continued along the end tangent outside
          (a C^2 extension)
</pre>
<p>o = path_origin (line origin, circle/helix centre c), d = path_direction, R = path_radius,
climb = path_climb (dz per rad of turn, NED: positive descends), phase0 = path_phase0,
waypoints = path_waypoints ("x,y,z; x,y,z; ...").</p>
<h2>Serret-Frenet quantities (closed-form derivatives p', p'', p''' of each shape)</h2>
<pre>
speed = |p'|,  t = p'/|p'|,  kappa = |p' x p''| / |p'|^3,  b = (p' x p'')/|p' x p''|,  n = b x t
torsion = (p' x p'') . p''' / |p' x p''|^2
straight points (p' x p'' = 0): n = e3 x t / |e3 x t| (horizontal, to the right of t), b = t x n, kappa = torsion = 0
psi_p = atan2(t_y, t_x),  theta_p = -asin(t_z)
kappa_h = d psi_p / ds = (p'_x p''_y - p'_y p''_x) / ((p'_x^2 + p'_y^2) |p'|)
dkappa_h = d kappa_h / ds = (1/|p'|) d kappa_h / dw   (quotient rule, p''' enters)
</pre>
<p>Circle: kappa = 1/R, torsion 0, kappa_h = sigma/R. Helix: kappa = R/(R^2 + climb^2),
torsion = sigma climb/(R^2 + climb^2), kappa_h = sigma/sqrt(R^2 + climb^2). In the 2-D path following of
seed 003 sec. 3.2 the path's yaw rate is r_p = kappa_h U_p.</p>
<h2>Path parameter (seed 003 sec. 3.2, 4.2)</h2>
<pre>
varpi' = U_p / speed(varpi),   varpi(0) = varpi0
</pre>
<p>so that the desired point moves along the path at the commanded speed U_p (arc length per second).
U_p is held over a communication step; classical RK4 with substeps of at most h_max. varpi_dot depends
directly on U_p (feedthrough), every other output only on the state.</p>
"#;
