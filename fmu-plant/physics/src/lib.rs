//! # plant-physics
//!
//! Shared, FFI-free physics for the Tern plant FMUs (multirotors now, AUVs later): rotation
//! utilities on SO(3), a 6-DOF rigid body with a 4th-order Lie-group integrator, rotor
//! allocation and first-order motor lag, ground/ceiling effect ratios, and Jacobi elliptic
//! functions used to test the integrator against closed-form torque-free motion.
//!
//! Everything is `f64` and uses nalgebra's fixed-size types; no per-step function allocates.
//!
//! ## Conventions (used by every module)
//!
//! * **World frame: NED** (North, East, Down). `e3 = (0, 0, 1)` points **down**, along
//!   gravity, so gravity is `+m g e3` (seed 004; REFERENCE.md "Frames and signs").
//! * **Body frame: FRD** (Forward, Right, Down): `b1` forward, `b2` right, `b3` down.
//! * **Thrust** `f > 0` acts along `-b3` (upwards for a level vehicle), so the translational
//!   equation of a multirotor is `m p'' = m g e3 - f R e3 + f_ext` (seed 004, Lee et al. 2010).
//! * **Rotation matrix** `R` maps body coordinates to world coordinates (`world_from_body`):
//!   `x_world = R x_body`. Its columns are the body axes `b1, b2, b3` expressed in NED.
//! * **Quaternions** are **scalar-first** `[w, x, y, z]` (Hamilton product), unit norm,
//!   representing the same `world_from_body` rotation; [`so3::quat_from_rotation`] returns the
//!   representative with `w >= 0`.
//! * **Euler angles** are **ZYX** (yaw-pitch-roll): roll `phi` about `b1`, pitch `theta`, yaw
//!   `psi`, with `R = Rz(psi) Ry(theta) Rx(phi)` (seed 004's `R_b(eta_b)`, with the seed's
//!   row-2/column-3 typo `s_p s_i` read as `s_psi`).
//! * **Angular velocity** `omega` is expressed in the **body** frame: `R' = R hat(omega)`.
//! * Units are SI throughout: m, s, kg, N, N m, rad, rad/s.
//!
//! ## Modules
//!
//! * [`arm`]: a multirotor carrying a serial arm of 1 to 3 revolute joints: kinematics,
//!   Jacobians, RNEA mass matrix and bias, forward dynamics, arm reaction wrench, energy,
//!   momenta and an RK4 step on SO(3) (seed 004's UAM model).
//! * [`linalg`]: `mat3`, `v3`, `rows`: the store's row-major arrays to nalgebra and back.
//! * [`so3`]: `hat`/`vee`, `exp`/`log`, `dexp`/`dexp_inv`, quaternion and Euler conversions,
//!   orthonormality checks and re-orthonormalisation.
//! * [`rigid_body`]: state, mass properties, wrench, dynamics and the RKMK4 integrator.
//! * [`rotors`]: rotor frames (quad +, quad x, hexa, custom), allocation matrix and its
//!   pseudo-inverse, motor first-order lag with exact solution, iris default data.
//! * [`quat`]: unit-quaternion kinematics `q' = 1/2 q (x) [0, omega]`, Hamilton product,
//!   exact constant-rate step, Euler conversions (for integrators that carry a quaternion).
//! * [`rpy`]: attitude dynamics in ZYX Euler coordinates (seed 004): `Q(eta)`, `M = Q^T J Q`, a
//!   skew-compatible `C(eta, eta')`, the RPY generalised momentum and its rate.
//! * [`ground_effect`]: Cheeseman-Bennett, Sanchez-Cuevas multirotor and ceiling-effect thrust
//!   ratios with documented clamping near their singularities.
//! * [`elliptic`]: Jacobi elliptic functions `sn, cn, dn` and the complete elliptic integral
//!   `K(m)` (test support for the intermediate-axis flip, public for reuse).
#![forbid(unsafe_code)]

pub mod arm;
pub mod elliptic;
pub mod ground_effect;
pub mod linalg;
pub mod quat;
pub mod rigid_body;
pub mod rotors;
pub mod rpy;
pub mod so3;

pub use nalgebra;
pub use rigid_body::{RigidBody, RigidBodyState, Wrench};
pub use rotors::{FramePreset, Motor, RotorData, RotorFrame};

/// Standard gravity \[m/s^2\] (REFERENCE.md uses g = 9.81 for the Lee et al. parameter set; this is
/// the ISO 80000 standard value, use whichever your scenario specifies).
pub const STANDARD_GRAVITY: f64 = 9.806_65;
