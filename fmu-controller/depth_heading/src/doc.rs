//! The documentation fragment of `documentation/index.html`.

/// Conventions, equations, sources, design choices.
pub const HTML: &str = r#"
<h2>Conventions</h2>
<ul>
<li>World frame NED (depth z = p[3] down positive), body frame FRD, ZYX Euler angles, SI units. Inputs carry
the names of the <code>auv6</code> outputs (p[3], euler[2], euler[3], nu[1], nu[5], nu[6]); outputs the names
of its torpedo inputs (n_cmd, delta_r_cmd, delta_s_cmd; actuation = 2).</li>
<li>Signs of auv6: delta_s &gt; 0 pitches the bow up (M &gt; 0), delta_r &gt; 0 turns the bow to starboard
(N &gt; 0, psi increasing).</li>
</ul>
<h2>Source</h2>
<p>Not from the seeds. A classic successive-loop (cascaded PID) autopilot as in Fossen, "Handbook of Marine
Craft Hydrodynamics and Motion Control" (2nd ed., Wiley 2021), chapters on autopilot design by successive
loop closure (depth and heading autopilots for underwater vehicles), and the loops of Fossen's
<code>remus100.py</code>. Gains were tuned by simulation on the auv6 REMUS 100 at 1.5 m/s.</p>
<h2>Equations</h2>
<pre>
depth (outer):  e_z = z - z_ref,            theta_c = sat(kp_z e_z + ki_z int e_z, +-theta_max)
pitch (inner):  e_theta = theta_c - theta,  delta_s_cmd = sat(kp_theta e_theta + ki_theta int e_theta - kd_theta q, +-delta_max)
heading:        e_psi = wrap(psi_ref - psi) in [-pi, pi]
                delta_r_cmd = sat(kp_psi e_psi + ki_psi int e_psi - kd_psi r, +-delta_max)
speed:          e_u = u_d - u
                n_cmd = sat(n_ff + kp_u e_u + ki_u int e_u, [0, n_max])
n_ff: (1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max ((1 - w) u_d / D) n) = d_x(u_d) u_d   (n in rev/s)
</pre>
<p>n_ff is the positive root of this quadratic: the shaft speed at which the REMUS 100 propeller's surge force
balances the hull's surge drag d_x(u) u = (d_lin,1 exp(-3 u) + d_quad,1 u) u in straight, level flight
(marine crate data = the auv6 defaults; the fins' induced drag and any changed plant parameters are left
to the PI). The pitch loop's derivative acts on q (no derivative kick at set-point steps); a too deep
vehicle gets a bow-up pitch command. Anti-windup: conditional integration (an integrator is frozen while
its loop's output is at a limit and the error pushes it further), and integral zones for the outer loops
(int e_z only while |e_z| &lt; z_band, int e_psi only while |e_psi| &lt; psi_band): during a 10 m dive the
depth error stays large for tens of seconds without saturating the pitch command and would wind the
integrator up (measured: 0.9 m overshoot without the zone). What limits the depth loop: this hull model has no lift,
so its flight path turns only as the heave velocity decays, and the stern planes' own heave force opposes
the depth change (holding a nose-up trim takes a bow-up stern-plane angle whose force pushes the hull
down); a depth-rate term did not reduce the 0.3 m overshoot of a 10 m step in simulation and was left out.
Gains (defaults): the pitch loop m55 theta'' = -d55 q - W z_g theta + b_s delta_s with b_s = 8.6 N m/rad
at 1.5 m/s (fins of the marine crate) gives natural frequency 2.3 rad/s and damping ratio 0.9 for
kp_theta = 4, kd_theta = 2.4 s; the depth loop z' = -u theta_c is then e'' + u kp_z e' + u ki_z e = 0,
critically damped for kp_z = 0.2 rad/m, ki_z = 0.015 rad/(m s) at u = 1.5 m/s. Integrators: explicit Euler over each
communication step with the errors at its start; they are the FMU state (saved and restored).</p>
<h2>Set-points</h2>
<p>u_d, depth_d, heading_d are parameters; the String parameter <code>schedule</code>
"t,depth,heading_deg; t,depth,heading_deg; ..." replaces depth and heading from each entry's time on
(times strictly increasing; heading in degrees). Outputs depth_ref, heading_ref show the set-points in
force. A malformed schedule is an initialization error naming the entry.</p>
"#;
