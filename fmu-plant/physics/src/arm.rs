//! A multirotor (one rigid body) carrying a serial arm of 1 to 3 revolute joints: kinematics,
//! the coupled floating-base dynamics, energy and momenta, and an RK4 step on SO(3).
//!
//! ## Bodies, frames and parameters
//!
//! Body 0 is the multirotor, a [`RigidBody`] (mass `m_b`, inertia `J_b` about its centre of
//! mass, FRD body axes). Its state is a [`RigidBodyState`] whose `p` is the **multirotor's own
//! centre of mass** (without the arm), `v = p'` in world (NED), `R = world_from_body`, `omega` in
//! body axes (crate conventions). Links `1..=n` hang below it, each turning about one revolute
//! joint:
//!
//! ```text
//! joint i: axis a_i (unit, parent-link axes), origin offset d_i (parent-link axes, from the
//!          parent's frame origin; the parent of joint 1 is the body, its frame origin is p, so
//!          d_1 is the arm-base offset), angle q_i [rad] (right-hand rule about a_i).
//! link i : frame origin o_i = origin of joint i; axes R^b_i = R^b_{i-1} exp(hat(a_i) q_i)
//!          (so at q = 0 every link frame is parallel to the body's), mass m_i >= 0,
//!          centre of mass c_i and inertia I_i about it in link-i axes (PSD; 0 allowed).
//! end effector: the point o_n + R^b_n e (e in last-link axes), axes those of link n.
//! ```
//!
//! In body axes (the superscript `b`, dropped below): `o_i = o_{i-1} + R_{i-1} d_i` (`o_0 = 0`,
//! `R_0 = I`), joint axis `z_i = R_{i-1} a_i = R_i a_i`, link CoM `x_i = o_i + R_i c_i`.
//! The body-frame Jacobians (body held still) of a point `x` fixed in link `i` are
//! `J_p[:, j] = z_j x (x - o_j)`, `J_o[:, j] = z_j` for `j <= i`, zero columns otherwise.
//!
//! ## Quasi-velocities and the energy form (seed 004, UAM model)
//!
//! `nu = (v [m/s] world, omega [rad/s] body, q' [rad/s])`, `6 + n` entries. The world velocity of
//! the CoM of link `i` and its angular velocity in link axes are
//!
//! ```text
//! v_ci = v + R (omega x x_i + J_p^(i) q')        w_i = R_i^T (omega + J_o^(i) q')
//! T = m_b |v|^2 / 2 + omega^T J_b omega / 2 + sum_i ( m_i |v_ci|^2 / 2 + w_i^T I_i w_i / 2 )
//!   = nu^T M(R, q) nu / 2
//! U = -g e3^T ( m_b p + sum_i m_i (p + R x_i) )        (NED: e3 down, gravity +g e3)
//! ```
//!
//! This is the seed's `K_b + sum K_li` and `U_b + sum U_li` written in `nu` instead of
//! `zeta' = (p', eta', q')`: the seed's `B(zeta) = T^T M T` with `T = diag(I_3, Q(eta), I_n)`,
//! `omega = Q eta'`. Three slips of the seed are corrected here: `K_b` reads `1/2 m p'^T p'`
//! (not `p'^T p_b`), the link angular velocity is `omega_b + R_b J_o q'` (the seed's minus sign
//! is wrong), and the seed's `U = m g e3^T p` belongs to an up-pointing `e3`; in NED the
//! potential is `-m g e3^T p`.
//!
//! ## Equations of motion (Boltzmann-Hamel form, equivalent to the seed's `B zeta'' + C zeta' + g`)
//!
//! ```text
//! M(R, q) nu' + h(R, q, nu) = u + J_e^T w_e
//! u   = (F [N] world force on the body, tau [N m] body torque about p, tau_q [N m] joint torques)
//!       (gravity NOT included in u: it is in h)
//! w_e = (f_e [N] world force at the end effector, m_e [N m] world moment about the end effector)
//! J_e = world Jacobian of the end effector: (v_e, omega_e world) = J_e nu
//! h   = Coriolis/centrifugal + gravity terms = RNEA(nu, nu' = 0, g)
//! M   = column k is RNEA(nu = 0, nu' = e_k, g = 0)  ("unit-vector method", 6 + n passes)
//! ```
//!
//! **Method: recursive Newton-Euler (RNEA)** with the base as a free 6-DOF "joint"; the mass
//! matrix by the unit-vector method (Walker-Orin method 1), not the composite-rigid-body
//! algorithm. Vectors are world-oriented, positions relative to `p`; gravity enters as the
//! base pseudo-acceleration `a - g e3`. Forward pass (`W`, `alpha` angular velocity and
//! acceleration, `A` linear accelerations; `Z_i = R z_i`, `O_i = R o_i`, `C_i = R x_i`):
//!
//! ```text
//! W_0 = R omega, alpha_0 = R omega', A_O0 = a - g e3
//! A_Oi = A_O(i-1) + alpha_(i-1) x (O_i - O_(i-1)) + W_(i-1) x (W_(i-1) x (O_i - O_(i-1)))
//! W_i = W_(i-1) + Z_i q_i',  alpha_i = alpha_(i-1) + Z_i q_i'' + W_(i-1) x Z_i q_i'
//! A_ci = A_Oi + alpha_i x r_i + W_i x (W_i x r_i),  r_i = C_i - O_i
//! ```
//!
//! backward pass (`f_i`, `N_i`: force and moment about `O_i` on link `i` from its parent;
//! `I^w_i = R R_i I_i (R R_i)^T`):
//!
//! ```text
//! f_i = m_i A_ci + f_(i+1)
//! N_i = I^w_i alpha_i + W_i x I^w_i W_i + r_i x m_i A_ci + N_(i+1) + (O_(i+1) - O_i) x f_(i+1)
//! tau_qi = Z_i . N_i
//! F   = m_b A_O0 + f_1,   tau = R^T ( J^w alpha_0 + W_0 x J^w W_0 + N_1 + O_1 x f_1 ),  J^w = R J_b R^T
//! ```
//!
//! The generalised forces of `nu` are the world force at `p`, the body torque about `p` and the
//! joint torques because the power they deliver is `u^T nu`. [`Uam::reaction_wrench`] returns
//! `(-f_1, R^T(-N_1 - O_1 x f_1))`: what the arm exerts on the body (its weight and inertial
//! reaction and the joint-1 motor reaction), given the accelerations.
//!
//! Forward dynamics: `nu' = M^-1 (u + J_e^T w_e - h)` by Cholesky. A joint whose distal links
//! carry no mass and no inertia has a zero row and column in `M` (PSD): its acceleration is
//! indeterminate, so it is set to 0 and that joint's equation (its torque, which must then be 0
//! to be physical) is dropped; the rest is solved exactly. That makes a massless arm reduce
//! exactly to [`RigidBody`].
//!
//! ## Integrator
//!
//! As [`RigidBody::step`]: the attitude within a step is `R0 exp(hat(sigma))`,
//! `sigma' = dexp^{-1}_{-sigma}(omega)`, and the classical RK4 tableau advances
//! `(p, v, sigma, omega, q, q')`; the new attitude is re-orthonormalised once. Joint limits are
//! parameters only (validated, exposed); the dynamics here do not enforce them.
//!
//! ## Sizes, allocation and cost
//!
//! Joint vectors are `Vector3` (entries past `n` are ignored on input and 0 on output);
//! `nu`-sized quantities are fixed 9-vectors / 9x9 matrices, `6 + n` of them used, the rest 0.
//! Nothing on the stepping path allocates. [`Uam::mass_matrix`] returns the `(6+n)` square.
//! The hot path (world-axes kinematics, RNEA, Cholesky) is written on plain `[f64; 3]` arrays,
//! which kept the unoptimised test build fast enough for the tests below; a forward-dynamics
//! call is `6 + n + 1` RNEA passes and a 9x9 Cholesky. Its cost in a release build is not
//! measured yet (a benchmark belongs with the `uam` FMU).
//!
//! ## Tests (`src/arm/tests.rs`, random states from SplitMix64; measured worst values)
//!
//! * `M` symmetric (asymmetry 4e-17 of max|M|, tol 1e-14), positive definite (Cholesky, min
//!   eigenvalue > 1e-6; condition number up to 1.2e3), n = 1, 2, 3, massive links.
//! * `M` equals the energy form entry by entry by polarisation of the kinetic energy computed
//!   independently (nalgebra body-frame kinematics, link-axes angular velocity): 2e-16, tol 1e-13;
//!   and `T^T M T` equals the seed's printed blocks `B11..B33`: 7e-17, tol 1e-13.
//! * Link-CoM and end-effector Jacobians against central differences of the kinematics along
//!   the motion: 8e-10, tol 1e-8; `generalized_input` of an end-effector wrench is `J_e^T w_e`.
//! * Power identities (quasi-velocity form of "B' - 2C skew"): `nu^T h_v = nu^T M' nu / 2` with
//!   `M'` by central differences (step 1e-4 s): 2.5e-9 of `|nu|^2 max|M|`, tol 1e-7 (each side
//!   at least 1.7e-4 of that scale); `nu^T h_g = U'`.
//! * Energy, zero inputs, `g = 0`, 3 links, `dt` = 1 ms, 10 s: 1.0e-11 relative (tol 1e-9);
//!   linear and angular momentum 6e-12, 1.0e-11 (tol 1e-9).
//! * With gravity and all inputs (end-effector wrench included), 3 s: `|E - E0 - int P dt|` =
//!   1.4e-5 J against a tolerance of 1.4e-4 J (twice the trapezoid error estimate
//!   `dt^2/12 int |P''|` plus 1e-9 of the energy), for a work of 372 J.
//! * Free fall, 3 s: linear momentum follows `m g e3 t` to 2e-15, angular momentum about the
//!   centre of mass constant to 2e-12 (tol 1e-9).
//! * Massless arm: `nu'` equals [`RigidBody::acceleration`] / `angular_acceleration` to 5e-15
//!   (tol 1e-12), `q'' = 0`; 200 steps equal [`RigidBody::step`]'s to 1e-12.
//! * Locked arm: the 6x6 base block of `M` is the composite body's (parallel-axis theorem) to
//!   4e-14 relative; with the RNEA holding torques, forward dynamics gives `q'' = 0` and the
//!   composite [`RigidBody`]'s accelerations; the RNEA base wrench of that motion is the applied one.
//! * The reaction wrench drives the body alone ([`RigidBody`]) to the coupled accelerations: 2e-14.
//!
//! Each of 15 deliberate errors in the equations (signs of Coriolis, lever and gravity terms,
//! dropped gyroscopic or centripetal terms, unrotated inertia or offset, wrong `dexp^{-1}`
//! sign, reaction lever, end-effector torque, massless-joint handling) fails at least one test.

use nalgebra::{DMatrix, Matrix3, SMatrix, SVector, Vector3};

use crate::rigid_body::{RigidBody, RigidBodyState, Wrench};
use crate::so3;

/// Largest number of joints.
pub const MAX_JOINTS: usize = 3;
/// Size of the padded quasi-velocity vector `6 + MAX_JOINTS`.
pub const NU: usize = 6 + MAX_JOINTS;

/// A quasi-velocity-sized vector (`6 + MAX_JOINTS`, padded with zeros past `6 + n`).
pub type VecNu = SVector<f64, NU>;
/// A quasi-velocity-sized square matrix (padded with zeros past `6 + n`).
pub type MatNu = SMatrix<f64, NU, NU>;

/// One revolute joint and the link it moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// Joint axis, unit, in the parent link's axes (the body's for joint 1) \[-\].
    pub axis: Vector3<f64>,
    /// Joint origin from the parent frame's origin, parent axes \[m\] (joint 1: the arm-base
    /// offset from the multirotor's centre of mass, body axes; "below" is `+z` in FRD).
    pub offset: Vector3<f64>,
    /// Link mass \[kg\], `>= 0`.
    pub mass: f64,
    /// Link centre of mass from the joint origin, link axes \[m\].
    pub com: Vector3<f64>,
    /// Link inertia about its centre of mass, link axes \[kg m^2\], symmetric PSD.
    pub inertia: Matrix3<f64>,
    /// Optional joint limits `[lower, upper]` \[rad\] (parameters only, not enforced here).
    pub limits: Option<[f64; 2]>,
}

impl Joint {
    /// A massless link (mass 0, inertia 0, CoM at the joint) about `axis` at `offset`, no limits.
    pub fn massless(axis: Vector3<f64>, offset: Vector3<f64>) -> Self {
        Self {
            axis,
            offset,
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
            limits: None,
        }
    }
}

/// The arm: 1 to 3 joints from the body outwards, and the end-effector offset.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmParams {
    /// Joints and links, joint 1 (on the body) first.
    pub joints: Vec<Joint>,
    /// End-effector point from the last joint's origin, last-link axes \[m\].
    pub ee_offset: Vector3<f64>,
}

impl ArmParams {
    /// Checks the parameters; the error names the joint and the violated condition: joint
    /// count in `1..=3`, finite entries, unit axis (`| |a| - 1 | <= 1e-9`), mass `>= 0`,
    /// inertia symmetric (to `1e-12` of its largest entry) and PSD (eigenvalues `>= -1e-12` of
    /// its largest entry), limits `lower < upper`.
    pub fn validate(&self) -> Result<(), String> {
        let n = self.joints.len();
        if !(1..=MAX_JOINTS).contains(&n) {
            return Err(format!("the arm needs 1 to {MAX_JOINTS} joints, got {n}"));
        }
        if self.ee_offset.iter().any(|x| !x.is_finite()) {
            return Err(format!("end-effector offset is not finite: {:?}", self.ee_offset));
        }
        for (k, j) in self.joints.iter().enumerate() {
            let i = k + 1;
            let finite = j
                .axis
                .iter()
                .chain(j.offset.iter())
                .chain(j.com.iter())
                .chain(j.inertia.iter())
                .all(|x| x.is_finite())
                && j.mass.is_finite();
            if !finite {
                return Err(format!("joint {i}: non-finite parameter"));
            }
            let na = j.axis.norm();
            if (na - 1.0).abs() > 1e-9 {
                return Err(format!(
                    "joint {i}: axis {:?} is not unit (norm {na:.12})",
                    j.axis.as_slice()
                ));
            }
            if j.mass < 0.0 {
                return Err(format!("joint {i}: negative link mass {} kg", j.mass));
            }
            let scale = j.inertia.amax();
            let asym = (j.inertia - j.inertia.transpose()).amax();
            if asym > 1e-12 * scale {
                return Err(format!(
                    "joint {i}: link inertia is not symmetric: max |I - I^T| = {asym:.3e} kg m^2"
                ));
            }
            let ev = ((j.inertia + j.inertia.transpose()) * 0.5).symmetric_eigenvalues();
            if ev.min() < -1e-12 * scale {
                return Err(format!(
                    "joint {i}: link inertia is not positive semidefinite: eigenvalues {:?} kg m^2",
                    ev.as_slice()
                ));
            }
            if let Some([lo, hi]) = j.limits
                && lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less)
            {
                return Err(format!("joint {i}: limits [{lo}, {hi}] rad need lower < upper"));
            }
        }
        Ok(())
    }
}

/// State of the multirotor with its arm.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UamState {
    /// Body state; `p` is the multirotor's own centre of mass (see the module docs).
    pub base: RigidBodyState,
    /// Joint angles \[rad\] (entries past `n` ignored).
    pub q: Vector3<f64>,
    /// Joint rates \[rad/s\] (entries past `n` ignored).
    pub qd: Vector3<f64>,
}

/// Inputs at one instant (gravity excluded: it is a parameter of the dynamics).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UamInput {
    /// Force on the body (thrust, drag, ...), world axes \[N\]; gravity excluded.
    pub force_world: Vector3<f64>,
    /// Torque on the body about `p`, body axes \[N m\].
    pub torque_body: Vector3<f64>,
    /// Joint torques \[N m\] (on link i from link i-1 about `a_i`).
    pub joint_torque: Vector3<f64>,
    /// External force at the end effector, world axes \[N\].
    pub ee_force_world: Vector3<f64>,
    /// External moment on the last link about the end effector, world axes \[N m\].
    pub ee_moment_world: Vector3<f64>,
}

/// Accelerations `nu'`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UamAccel {
    /// `v'`, world \[m/s^2\].
    pub a: Vector3<f64>,
    /// `omega'`, body \[rad/s^2\].
    pub omega_dot: Vector3<f64>,
    /// `q''` \[rad/s^2\] (0 past `n` and for indeterminate massless joints).
    pub qdd: Vector3<f64>,
}

impl UamAccel {
    /// As a padded quasi-velocity vector `(a, omega', q'')`.
    pub fn to_vec(&self) -> VecNu {
        let mut x = VecNu::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&self.a);
        x.fixed_rows_mut::<3>(3).copy_from(&self.omega_dot);
        x.fixed_rows_mut::<3>(6).copy_from(&self.qdd);
        x
    }

    /// From a padded quasi-velocity vector.
    pub fn from_vec(x: &VecNu) -> Self {
        Self {
            a: x.fixed_rows::<3>(0).into_owned(),
            omega_dot: x.fixed_rows::<3>(3).into_owned(),
            qdd: x.fixed_rows::<3>(6).into_owned(),
        }
    }
}

/// Link frames and points in **body** axes, relative to `p`, for one `q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    /// Number of joints.
    pub n: usize,
    /// `R^b_i`: link-i axes to body axes (identity past `n`).
    pub rot: [Matrix3<f64>; MAX_JOINTS],
    /// `o_i`: joint-i origin (link-i frame origin) \[m\].
    pub origin: [Vector3<f64>; MAX_JOINTS],
    /// `z_i`: joint-i axis, unit.
    pub axis: [Vector3<f64>; MAX_JOINTS],
    /// `x_i`: link-i centre of mass \[m\].
    pub com: [Vector3<f64>; MAX_JOINTS],
    /// End-effector point \[m\].
    pub ee_pos: Vector3<f64>,
    /// End-effector axes to body axes (those of link n).
    pub ee_rot: Matrix3<f64>,
}

impl Kinematics {
    /// Body-frame Jacobians `(J_p, J_o)` (3 x `MAX_JOINTS`, column j for joint j+1) of a point
    /// `x` (body axes, \[m\]) fixed in link `link` (0-based): `J_p[:, j] = z_j x (x - o_j)`,
    /// `J_o[:, j] = z_j` for `j <= link`, zero otherwise. `x'_rel = J_p q'`, `w_rel = J_o q'`.
    pub fn point_jacobian(&self, link: usize, x: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
        let mut jp = Matrix3::zeros();
        let mut jo = Matrix3::zeros();
        for j in 0..=link.min(self.n - 1) {
            jp.set_column(j, &self.axis[j].cross(&(x - self.origin[j])));
            jo.set_column(j, &self.axis[j]);
        }
        (jp, jo)
    }

    /// Body-frame Jacobians of the centre of mass of link `link` (0-based).
    pub fn com_jacobian(&self, link: usize) -> (Matrix3<f64>, Matrix3<f64>) {
        self.point_jacobian(link, &self.com[link])
    }

    /// Body-frame Jacobians of the end effector.
    pub fn ee_jacobian(&self) -> (Matrix3<f64>, Matrix3<f64>) {
        self.point_jacobian(self.n - 1, &self.ee_pos)
    }
}

/// Plain `[f64; 3]` arithmetic for the hot path: nalgebra's generic code is ~100x slower in the
/// unoptimised (debug/test) builds this project runs its tests in, and these are the same
/// operations, so results agree with nalgebra to round-off.
mod sa {
    use nalgebra::{Matrix3, Vector3};

    pub type V = [f64; 3];
    /// Row-major 3x3.
    pub type M = [[f64; 3]; 3];
    pub const Z: V = [0.0; 3];

    #[inline]
    pub fn add(a: V, b: V) -> V {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
    }
    #[inline]
    pub fn sub(a: V, b: V) -> V {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    #[inline]
    pub fn scl(a: V, s: f64) -> V {
        [a[0] * s, a[1] * s, a[2] * s]
    }
    #[inline]
    pub fn cross(a: V, b: V) -> V {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    #[inline]
    pub fn dot(a: V, b: V) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    /// `m v`.
    #[inline]
    pub fn mv(m: &M, v: V) -> V {
        [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
    }
    /// `m^T v`.
    #[inline]
    pub fn mtv(m: &M, v: V) -> V {
        [
            m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
            m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
            m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
        ]
    }
    /// `a b`.
    #[inline]
    pub fn mm(a: &M, b: &M) -> M {
        let mut c = [[0.0; 3]; 3];
        for (i, row) in c.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
            }
        }
        c
    }
    /// `r i r^T`.
    #[inline]
    pub fn congr(r: &M, i: &M) -> M {
        let ri = mm(r, i);
        let mut c = [[0.0; 3]; 3];
        for (a, row) in c.iter_mut().enumerate() {
            for (b, x) in row.iter_mut().enumerate() {
                *x = dot(ri[a], r[b]);
            }
        }
        c
    }
    pub fn v(x: &Vector3<f64>) -> V {
        [x[0], x[1], x[2]]
    }
    pub fn nv(a: V) -> Vector3<f64> {
        Vector3::new(a[0], a[1], a[2])
    }
    /// Rotation by `angle` about the unit `axis` (Rodrigues, `I + sin K + (1 - cos) K^2`).
    pub fn rot_axis(axis: V, angle: f64) -> M {
        let (s, c) = angle.sin_cos();
        let t = 1.0 - c;
        let [x, y, z] = axis;
        [
            [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, c + t * z * z],
        ]
    }
    pub fn m(x: &Matrix3<f64>) -> M {
        crate::linalg::rows(x)
    }
    pub fn nm(a: &M) -> Matrix3<f64> {
        crate::linalg::mat3(*a)
    }
}

use sa::{V, Z, add, cross, dot, mtv, mv, scl, sub};

/// Link geometry in world axes, positions relative to `p` (one per state; shared by all RNEA
/// passes of a forward-dynamics call).
#[derive(Clone, Copy, Debug)]
struct Geom {
    /// `R` (row-major).
    r: sa::M,
    /// Joint origins `O_i = R o_i`.
    o: [V; MAX_JOINTS],
    /// Joint axes `Z_i = R z_i`.
    z: [V; MAX_JOINTS],
    /// Link CoMs `C_i = R x_i`.
    c: [V; MAX_JOINTS],
    /// Link inertias in world axes `(R R_i) I_i (R R_i)^T`.
    iw: [sa::M; MAX_JOINTS],
    /// Body inertia in world axes `R J_b R^T`.
    jw: sa::M,
    /// End-effector point `R x_e`.
    ee: V,
    /// Link-n axes in world axes `R R_n`.
    ee_rot: sa::M,
}

/// Forces of one RNEA pass.
#[derive(Clone, Copy, Debug)]
struct Rnea {
    /// Generalised forces `(F world, tau body, tau_q)`, padded.
    u: [f64; NU],
    /// Force on link 1 from the body, world \[N\].
    f1: V,
    /// Moment on link 1 from the body about joint 1's origin, world \[N m\].
    n1: V,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct LinkS {
    axis: V,
    offset: V,
    mass: f64,
    com: V,
    inertia: sa::M,
}

/// A multirotor with a serial arm (validated at construction).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uam {
    body: RigidBody,
    body_inertia: sa::M,
    n: usize,
    joints: [Joint; MAX_JOINTS],
    links: [LinkS; MAX_JOINTS],
    ee_offset: Vector3<f64>,
}

fn vec_nu(x: &[f64; NU]) -> VecNu {
    VecNu::from_column_slice(x)
}

impl Uam {
    /// The body (mass, inertia about its own CoM) and the arm; errors as [`ArmParams::validate`].
    /// Link inertias are stored as their exactly symmetric part.
    pub fn new(body: RigidBody, arm: &ArmParams) -> Result<Self, String> {
        arm.validate()?;
        let pad = Joint::massless(Vector3::new(0.0, 0.0, 1.0), Vector3::zeros());
        let mut joints = [pad; MAX_JOINTS];
        for (k, j) in arm.joints.iter().enumerate() {
            joints[k] = Joint {
                inertia: (j.inertia + j.inertia.transpose()) * 0.5,
                ..*j
            };
        }
        let links = joints.map(|j| LinkS {
            axis: sa::v(&j.axis),
            offset: sa::v(&j.offset),
            mass: j.mass,
            com: sa::v(&j.com),
            inertia: sa::m(&j.inertia),
        });
        Ok(Self {
            body,
            body_inertia: sa::m(body.inertia()),
            n: arm.joints.len(),
            joints,
            links,
            ee_offset: arm.ee_offset,
        })
    }

    /// Number of joints `n`.
    pub fn n(&self) -> usize {
        self.n
    }

    /// The multirotor body.
    pub fn body(&self) -> &RigidBody {
        &self.body
    }

    /// The joints (the first `n` are real).
    pub fn joints(&self) -> &[Joint] {
        &self.joints[..self.n]
    }

    /// Total mass `m_b + sum m_i` \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.body.mass() + self.joints().iter().map(|j| j.mass).sum::<f64>()
    }

    /// Forward kinematics in body axes (see the module docs).
    pub fn kinematics(&self, q: &Vector3<f64>) -> Kinematics {
        let mut k = Kinematics {
            n: self.n,
            rot: [Matrix3::identity(); MAX_JOINTS],
            origin: [Vector3::zeros(); MAX_JOINTS],
            axis: [Vector3::zeros(); MAX_JOINTS],
            com: [Vector3::zeros(); MAX_JOINTS],
            ee_pos: Vector3::zeros(),
            ee_rot: Matrix3::identity(),
        };
        let mut r_prev = Matrix3::identity();
        let mut o_prev = Vector3::zeros();
        for i in 0..self.n {
            let j = &self.joints[i];
            let o = o_prev + r_prev * j.offset;
            let z = r_prev * j.axis;
            let r = r_prev * so3::exp(&(j.axis * q[i]));
            k.origin[i] = o;
            k.axis[i] = z;
            k.rot[i] = r;
            k.com[i] = o + r * j.com;
            r_prev = r;
            o_prev = o;
        }
        k.ee_pos = o_prev + r_prev * self.ee_offset;
        k.ee_rot = r_prev;
        k
    }

    /// The same kinematics as [`Uam::kinematics`], directly in world axes (relative to `p`).
    fn geom(&self, r: &Matrix3<f64>, q: &Vector3<f64>) -> Geom {
        let rr = sa::m(r);
        let mut g = Geom {
            r: rr,
            o: [Z; MAX_JOINTS],
            z: [Z; MAX_JOINTS],
            c: [Z; MAX_JOINTS],
            iw: [[Z; 3]; MAX_JOINTS],
            jw: sa::congr(&rr, &self.body_inertia),
            ee: Z,
            ee_rot: rr,
        };
        let mut r_prev = rr;
        let mut o_prev = Z;
        for i in 0..self.n {
            let l = &self.links[i];
            let o = add(o_prev, mv(&r_prev, l.offset));
            g.z[i] = mv(&r_prev, l.axis);
            let ri = sa::mm(&r_prev, &sa::rot_axis(l.axis, q[i]));
            g.o[i] = o;
            g.c[i] = add(o, mv(&ri, l.com));
            g.iw[i] = sa::congr(&ri, &l.inertia);
            r_prev = ri;
            o_prev = o;
        }
        g.ee = add(o_prev, mv(&r_prev, sa::v(&self.ee_offset)));
        g.ee_rot = r_prev;
        g
    }

    /// World pose of the end effector: (position \[m\], `world_from_ee` rotation).
    pub fn ee_pose(&self, s: &UamState) -> (Vector3<f64>, Matrix3<f64>) {
        let g = self.geom(&s.base.r, &s.q);
        (s.base.p + sa::nv(g.ee), sa::nm(&g.ee_rot))
    }

    /// World Jacobian of the end effector: `(v_e, omega_e)` (world \[m/s\], \[rad/s\]) `= J_e nu`,
    /// `J_e = [[I, -R hat(x_e), R J_p], [0, R, R J_o]]` (6 x 9, columns past `6 + n` zero).
    pub fn ee_jacobian_world(&self, r: &Matrix3<f64>, q: &Vector3<f64>) -> SMatrix<f64, 6, NU> {
        let k = self.kinematics(q);
        let (jp, jo) = k.ee_jacobian();
        let mut j = SMatrix::<f64, 6, NU>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
        j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-r * so3::hat(&k.ee_pos)));
        j.fixed_view_mut::<3, 3>(0, 6).copy_from(&(r * jp));
        j.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
        j.fixed_view_mut::<3, 3>(3, 6).copy_from(&(r * jo));
        j
    }

    /// The RNEA pass of the module docs: generalised forces for body rate `omega` (body axes),
    /// joint rates `qd` (the linear velocity does not enter), accelerations `acc` (padded
    /// `(a, omega', q'')`) and gravity `grav`.
    fn rnea(&self, g: &Geom, omega: V, qd: V, acc: &[f64; NU], grav: f64) -> Rnea {
        let n = self.n;
        let w0 = mv(&g.r, omega);
        let al0 = mv(&g.r, [acc[3], acc[4], acc[5]]);
        let a0 = [acc[0], acc[1], acc[2] - grav];

        // Forward pass: link CoM force m A_c and moment about the CoM.
        let mut fc = [Z; MAX_JOINTS];
        let mut nc = [Z; MAX_JOINTS];
        let mut rc = [Z; MAX_JOINTS];
        let (mut wp, mut alp, mut ap, mut op) = (w0, al0, a0, Z);
        for i in 0..n {
            let l = &self.links[i];
            let (o, z) = (g.o[i], g.z[i]);
            let d = sub(o, op);
            let ao = add(ap, add(cross(alp, d), cross(wp, cross(wp, d))));
            let wi = add(wp, scl(z, qd[i]));
            let ali = add(alp, add(scl(z, acc[6 + i]), scl(cross(wp, z), qd[i])));
            let r = sub(g.c[i], o);
            let aci = add(ao, add(cross(ali, r), cross(wi, cross(wi, r))));
            fc[i] = scl(aci, l.mass);
            nc[i] = add(mv(&g.iw[i], ali), cross(wi, mv(&g.iw[i], wi)));
            rc[i] = r;
            (wp, alp, ap, op) = (wi, ali, ao, o);
        }

        // Backward pass: force and moment (about O_i) on link i from its parent.
        let mut u = [0.0; NU];
        let (mut f_next, mut n_next) = (Z, Z);
        for i in (0..n).rev() {
            let lever = if i + 1 < n { sub(g.o[i + 1], g.o[i]) } else { Z };
            let ni = add(add(nc[i], cross(rc[i], fc[i])), add(n_next, cross(lever, f_next)));
            f_next = add(fc[i], f_next);
            n_next = ni;
            u[6 + i] = dot(g.z[i], ni);
        }
        let (f1, n1) = (f_next, n_next);
        let o1 = if n > 0 { g.o[0] } else { Z };
        let f = add(scl(a0, self.body.mass()), f1);
        let nb = add(add(mv(&g.jw, al0), cross(w0, mv(&g.jw, w0))), add(n1, cross(o1, f1)));
        let tau = mtv(&g.r, nb);
        u[..3].copy_from_slice(&f);
        u[3..6].copy_from_slice(&tau);
        Rnea { u, f1, n1 }
    }

    fn mass_matrix_geom(&self, g: &Geom) -> [[f64; NU]; NU] {
        let mut m = [[0.0; NU]; NU];
        for c in 0..6 + self.n {
            let mut e = [0.0; NU];
            e[c] = 1.0;
            let col = self.rnea(g, Z, Z, &e, 0.0).u;
            for (row, x) in m.iter_mut().zip(col) {
                row[c] = x;
            }
        }
        m
    }

    /// Inverse dynamics: the generalised forces `M nu' + h` \[N, N m, N m\] (padded) that give the
    /// accelerations `acc` in state `s` under gravity `g` \[m/s^2\] (no end-effector wrench).
    pub fn inverse_dynamics(&self, s: &UamState, acc: &UamAccel, g: f64) -> VecNu {
        let geo = self.geom(&s.base.r, &s.q);
        let mut a = [0.0; NU];
        a.copy_from_slice(acc.to_vec().as_slice());
        vec_nu(&self.rnea(&geo, sa::v(&s.base.omega), sa::v(&s.qd), &a, g).u)
    }

    /// Mass matrix `M(R, q)`, padded 9 x 9 (rows and columns past `6 + n` zero), by the
    /// unit-vector method: column `k` is the RNEA at zero velocity, zero gravity, `nu' = e_k`.
    pub fn mass_matrix_padded(&self, r: &Matrix3<f64>, q: &Vector3<f64>) -> MatNu {
        let m = self.mass_matrix_geom(&self.geom(r, q));
        MatNu::from_fn(|i, j| m[i][j])
    }

    /// Mass matrix `M(R, q)`, `(6+n)` square \[kg, kg m, kg m^2\] (allocates; for analysis).
    pub fn mass_matrix(&self, r: &Matrix3<f64>, q: &Vector3<f64>) -> DMatrix<f64> {
        let d = 6 + self.n;
        self.mass_matrix_padded(r, q).view((0, 0), (d, d)).into_owned()
    }

    /// Bias `h(R, q, nu)` = Coriolis/centrifugal + gravity forces, padded: RNEA with `nu' = 0`.
    pub fn bias(&self, s: &UamState, g: f64) -> VecNu {
        let geo = self.geom(&s.base.r, &s.q);
        vec_nu(&self.rnea(&geo, sa::v(&s.base.omega), sa::v(&s.qd), &[0.0; NU], g).u)
    }

    /// Generalised forces of the inputs `u + J_e^T w_e` (padded), computed directly: the
    /// end-effector force `f_e` and moment `m_e` add `f_e` to the world force,
    /// `R^T (R x_e x f_e + m_e)` to the body torque and `(Z_i x (X_e - O_i)) . f_e + Z_i . m_e` to
    /// joint `i` (world vectors relative to `p`).
    pub fn generalized_input(&self, s: &UamState, u: &UamInput) -> VecNu {
        vec_nu(&self.generalized_input_geom(&self.geom(&s.base.r, &s.q), u))
    }

    fn generalized_input_geom(&self, g: &Geom, u: &UamInput) -> [f64; NU] {
        let (fe, me) = (sa::v(&u.ee_force_world), sa::v(&u.ee_moment_world));
        let mut x = [0.0; NU];
        x[..3].copy_from_slice(&add(sa::v(&u.force_world), fe));
        x[3..6].copy_from_slice(&add(sa::v(&u.torque_body), mtv(&g.r, add(cross(g.ee, fe), me))));
        for i in 0..self.n {
            x[6 + i] = u.joint_torque[i] + dot(cross(g.z[i], sub(g.ee, g.o[i])), fe) + dot(g.z[i], me);
        }
        x
    }

    /// Forward dynamics `nu' = M^-1 (u + J_e^T w_e - h)` under gravity `g` \[m/s^2\] along `+e3`
    /// (NED down), by Cholesky. Indeterminate massless joints get `q'' = 0` (module docs).
    pub fn forward_dynamics(&self, s: &UamState, u: &UamInput, g: f64) -> UamAccel {
        let geo = self.geom(&s.base.r, &s.q);
        let mut m = self.mass_matrix_geom(&geo);
        let h = self.rnea(&geo, sa::v(&s.base.omega), sa::v(&s.qd), &[0.0; NU], g).u;
        let mut rhs = self.generalized_input_geom(&geo, u);
        for (x, hx) in rhs.iter_mut().zip(h) {
            *x -= hx;
        }
        for c in 6..NU {
            if c >= 6 + self.n || m[c][c] <= 0.0 {
                m[c] = [0.0; NU];
                for row in m.iter_mut() {
                    row[c] = 0.0;
                }
                m[c][c] = 1.0;
                rhs[c] = 0.0;
            }
        }
        let x = match cholesky_solve(&m, &rhs) {
            Some(x) => vec_nu(&x),
            // Not PD (cannot happen for validated parameters with m_b > 0 and J_b PD, except for
            // a nearly-massless distal chain at round-off): LU on the symmetric part.
            None => {
                let mm = MatNu::from_fn(|i, j| 0.5 * (m[i][j] + m[j][i]));
                mm.lu().solve(&vec_nu(&rhs)).unwrap_or_else(VecNu::zeros)
            }
        };
        UamAccel::from_vec(&x)
    }

    /// The wrench the arm exerts on the body, given the state and the accelerations `acc`
    /// (e.g. from [`Uam::forward_dynamics`], or measured), gravity `g` and the end-effector
    /// wrench in `ee` (only its `ee_*` fields are used): force world \[N\] (the arm's weight
    /// included) and torque about `p` in body axes \[N m\] (the joint-1 motor reaction included).
    /// With it the body alone obeys [`RigidBody`]'s equations:
    /// `m_b a = F + m_b g e3 + force`, `J_b omega' + omega x J_b omega = tau + torque`.
    pub fn reaction_wrench(&self, s: &UamState, acc: &UamAccel, g: f64, ee: &UamInput) -> Wrench {
        let geo = self.geom(&s.base.r, &s.q);
        let mut a = [0.0; NU];
        a.copy_from_slice(acc.to_vec().as_slice());
        let rn = self.rnea(&geo, sa::v(&s.base.omega), sa::v(&s.qd), &a, g);
        // The end-effector wrench carried through the chain to joint 1.
        let o1 = geo.o[0];
        let fe = sa::v(&ee.ee_force_world);
        let ne = add(sa::v(&ee.ee_moment_world), cross(sub(geo.ee, o1), fe));
        let f1 = sub(rn.f1, fe);
        let n1 = sub(rn.n1, ne);
        Wrench {
            force_world: -sa::nv(f1),
            torque_body: -sa::nv(mtv(&geo.r, add(n1, cross(o1, f1)))),
        }
    }

    /// World velocity of the CoM of link `i` (0-based) and the link's angular velocity, world
    /// axes: `v + W x C_i + sum_{j<=i} Z_j x (C_i - O_j) q_j'` and `W + sum_{j<=i} Z_j q_j'`,
    /// `W = R omega` (the world-axes form of the body-frame Jacobians).
    pub fn link_velocities(&self, s: &UamState, i: usize) -> (Vector3<f64>, Vector3<f64>) {
        let g = self.geom(&s.base.r, &s.q);
        let (v, w) = self.link_vel(&g, s, i);
        (sa::nv(v), sa::nv(w))
    }

    fn link_vel(&self, g: &Geom, s: &UamState, i: usize) -> (V, V) {
        let mut w = mv(&g.r, sa::v(&s.base.omega));
        let mut v = add(sa::v(&s.base.v), cross(w, g.c[i]));
        for j in 0..=i {
            v = add(v, scl(cross(g.z[j], sub(g.c[i], g.o[j])), s.qd[j]));
            w = add(w, scl(g.z[j], s.qd[j]));
        }
        (v, w)
    }

    /// Kinetic energy summed over the bodies, `m v_c^2 / 2 + W^T I^w W / 2` (the energy form of
    /// the module docs) \[J\].
    pub fn kinetic_energy(&self, s: &UamState) -> f64 {
        let g = self.geom(&s.base.r, &s.q);
        let mut t = self.body.energy(&s.base);
        for i in 0..self.n {
            let (v, w) = self.link_vel(&g, s, i);
            t += 0.5 * self.links[i].mass * dot(v, v) + 0.5 * dot(w, mv(&g.iw[i], w));
        }
        t
    }

    /// Potential energy `-g e3^T sum m x` \[J\] (zero at `z = 0`; NED, gravity `g` along `+e3`).
    pub fn potential_energy(&self, s: &UamState, g: f64) -> f64 {
        -g * self.total_mass() * self.center_of_mass(s).z
    }

    /// Total energy `T + U` \[J\].
    pub fn energy(&self, s: &UamState, g: f64) -> f64 {
        self.kinetic_energy(s) + self.potential_energy(s, g)
    }

    /// World position of the centre of mass of the whole system \[m\].
    pub fn center_of_mass(&self, s: &UamState) -> Vector3<f64> {
        let g = self.geom(&s.base.r, &s.q);
        let mut x = Z;
        for i in 0..self.n {
            x = add(x, scl(g.c[i], self.links[i].mass));
        }
        s.base.p + sa::nv(x) / self.total_mass()
    }

    /// Total linear momentum, world \[kg m/s\].
    pub fn linear_momentum(&self, s: &UamState) -> Vector3<f64> {
        let g = self.geom(&s.base.r, &s.q);
        let mut p = scl(sa::v(&s.base.v), self.body.mass());
        for i in 0..self.n {
            p = add(p, scl(self.link_vel(&g, s, i).0, self.links[i].mass));
        }
        sa::nv(p)
    }

    /// Total angular momentum about the world origin, world axes \[kg m^2/s\].
    pub fn angular_momentum(&self, s: &UamState) -> Vector3<f64> {
        let g = self.geom(&s.base.r, &s.q);
        let b = &s.base;
        let pb = sa::v(&b.p);
        let mut l = add(
            scl(cross(pb, sa::v(&b.v)), self.body.mass()),
            sa::v(&self.body.angular_momentum_world(b)),
        );
        for i in 0..self.n {
            let (v, w) = self.link_vel(&g, s, i);
            let x = add(pb, g.c[i]);
            l = add(l, add(scl(cross(x, v), self.links[i].mass), mv(&g.iw[i], w)));
        }
        sa::nv(l)
    }

    /// Input power `u^T nu` plus the end-effector wrench's power \[W\] (gravity excluded).
    pub fn input_power(&self, s: &UamState, u: &UamInput) -> f64 {
        self.generalized_input(s, u).dot(&nu_of(s, self.n))
    }

    /// Advances `s` by `dt` \[s\] with RK4 on `(p, v, sigma, omega, q, q')`, the attitude through
    /// `R0 exp(hat(sigma))` as [`RigidBody::step`]; `input(t, stage_state)` gives the inputs at
    /// stage time offset `t in {0, dt/2, dt}`; gravity `g` \[m/s^2\] along `+e3`.
    pub fn step(&self, s: &UamState, dt: f64, g: f64, mut input: impl FnMut(f64, &UamState) -> UamInput) -> UamState {
        let half = 0.5 * dt;
        let rate = |sigma: &Vector3<f64>, st: &UamState, u: &UamInput| -> [Vector3<f64>; 6] {
            let acc = self.forward_dynamics(st, u, g);
            [
                st.base.v,
                acc.a,
                so3::dexp_inv(&(-sigma), &st.base.omega),
                acc.omega_dot,
                st.qd,
                acc.qdd,
            ]
        };
        let stage = |k: &[Vector3<f64>; 6], h: f64| -> UamState {
            UamState {
                base: RigidBodyState {
                    p: s.base.p + k[0] * h,
                    v: s.base.v + k[1] * h,
                    r: s.base.r * so3::exp(&(k[2] * h)),
                    omega: s.base.omega + k[3] * h,
                },
                q: s.q + k[4] * h,
                qd: s.qd + k[5] * h,
            }
        };
        let zero = Vector3::zeros();
        let k1 = rate(&zero, s, &input(0.0, s));
        let s2 = stage(&k1, half);
        let k2 = rate(&(k1[2] * half), &s2, &input(half, &s2));
        let s3 = stage(&k2, half);
        let k3 = rate(&(k2[2] * half), &s3, &input(half, &s3));
        let s4 = stage(&k3, dt);
        let k4 = rate(&(k3[2] * dt), &s4, &input(dt, &s4));
        let sixth = dt / 6.0;
        let k: [Vector3<f64>; 6] = std::array::from_fn(|i| k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]);
        let mut out = stage(&k, sixth);
        out.base.r = so3::reorthonormalize(&out.base.r);
        for i in self.n..MAX_JOINTS {
            out.q[i] = 0.0;
            out.qd[i] = 0.0;
        }
        out
    }
}

/// Solves `m x = b` for symmetric positive definite `m` (lower Cholesky factor, in place);
/// `None` if a pivot is not positive.
fn cholesky_solve(m: &[[f64; NU]; NU], b: &[f64; NU]) -> Option<[f64; NU]> {
    let mut l = [[0.0; NU]; NU];
    for i in 0..NU {
        for j in 0..=i {
            let s = m[i][j] - l[i][..j].iter().zip(&l[j][..j]).map(|(a, b)| a * b).sum::<f64>();
            if i == j {
                if s.is_nan() || s <= 0.0 {
                    return None;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = [0.0; NU];
    for i in 0..NU {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [0.0; NU];
    for i in (0..NU).rev() {
        let mut s = y[i];
        for k in i + 1..NU {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    Some(x)
}

/// The padded quasi-velocity `nu = (v, omega, q')` of a state with `n` joints.
pub fn nu_of(s: &UamState, n: usize) -> VecNu {
    let mut x = VecNu::zeros();
    x.fixed_rows_mut::<3>(0).copy_from(&s.base.v);
    x.fixed_rows_mut::<3>(3).copy_from(&s.base.omega);
    for i in 0..n.min(MAX_JOINTS) {
        x[6 + i] = s.qd[i];
    }
    x
}

#[cfg(test)]
mod tests;
