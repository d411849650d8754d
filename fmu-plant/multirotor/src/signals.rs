//! The input blocks every multirotor controller declares: the plant's measured state (`p`,
//! `v`, `R`, `omega`, the names of the multirotor and tailsitter outputs) and the reference's
//! flat outputs (`p_d`, `v_d`, `a_d`, optionally `j_d`, `s_d`), with the heading inputs some
//! laws read (`b1d`, `b1d_dot`, `b1d_ddot` or `psi_d`, `psi_d_dot`, `psi_d_ddot`). Each
//! controller places a block at its own value references (the pattern of
//! [`crate::rotor_params`]), so names, units and descriptions agree across controllers. The
//! same holds for the rigid-body parameters most laws assume (`m`, `g`, `J`: [`LawBodyVrs`]).
//!
//! The blocks also read what they declare ([`StateVrs::read`] a [`RigidBodyState`],
//! [`FlatVrs::read`] a [`FlatReference`], [`HeadingVrs::read`], [`YawVrs::read`]), and
//! [`CommandVrs`] writes the thrust, torque and rotor-speed commands a controller sends to the
//! plant; [`gains`] holds the parameter checks the finite-time laws share.

pub mod gains;

use fmu_export::{Store, Variable, matrix3, vector};
use nalgebra::Vector3;
use plant_physics::linalg::{mat3, v3};
use plant_physics::rotors::MAX_ROTORS;
use plant_physics::{RigidBodyState, RotorFrame};

/// The world axes (NED) in variable descriptions.
pub const AXES: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];
/// The body axes (FRD) in variable descriptions.
pub const BODY: [&str; 3] = ["forward (body x)", "right (body y)", "down (body z)"];

/// Mass of the Lee, Leok, McClamroch 2010 quadrotor (REFERENCE.md; seeds 001 and 004) [kg].
pub const LEE_MASS: f64 = 4.34;
/// Inertia diagonal of the same quadrotor, body frame [kg m2].
pub const LEE_J: [f64; 3] = [0.0820, 0.0845, 0.1377];

/// `base[1]` .. `base[n]`: the element names of a vector variable.
pub fn names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

/// `base[1,1]` .. `base[3,3]` row-major: the element names of a 3x3 matrix variable.
pub fn matrix_names(base: &str) -> Vec<String> {
    (1..=3)
        .flat_map(|i| (1..=3).map(move |j| format!("{base}[{i},{j}]")))
        .collect()
}

fn world3(vr: u32, name: &str, what: &str, unit: &'static str) -> Vec<Variable> {
    vector(vr, name, 3, |vr, n, i| {
        Variable::input(vr, n, &format!("{what}, NED, {}", AXES[i]), 0.0).unit(unit)
    })
}

/// Where a controller keeps the measured state (first value references of `p[3]`, `v[3]`,
/// `R[3,3]` row-major, `omega[3]`).
#[derive(Debug, Clone, Copy)]
pub struct StateVrs {
    /// Real `p[1..3]` [m].
    pub p: u32,
    /// Real `v[1..3]` [m/s].
    pub v: u32,
    /// Real `R[1,1..3,3]`.
    pub r: u32,
    /// Real `omega[1..3]` [rad/s].
    pub omega: u32,
}

impl StateVrs {
    /// The block at `p`, `v`, `r`, `omega`.
    pub const fn new(p: u32, v: u32, r: u32, omega: u32) -> Self {
        StateVrs { p, v, r, omega }
    }

    /// The inputs of the block (start: at rest at the origin, level).
    pub fn inputs(&self) -> Vec<Variable> {
        let mut t = world3(self.p, "p", "Measured position (centre of mass)", "m");
        t.extend(world3(self.v, "v", "Measured velocity", "m/s"));
        t.extend(matrix3(self.r, "R", |vr, n, i, j| {
            Variable::input(
                vr,
                n,
                &format!(
                    "Measured attitude world_from_body (NED from FRD), element ({},{})",
                    i + 1,
                    j + 1
                ),
                if i == j { 1.0 } else { 0.0 },
            )
        }));
        t.extend(vector(self.omega, "omega", 3, |vr, n, i| {
            Variable::input(
                vr,
                n,
                &format!("Measured angular velocity, body frame FRD, {}", BODY[i]),
                0.0,
            )
            .unit("rad/s")
        }));
        t
    }

    /// The measured state in the store.
    pub fn read(&self, s: &Store) -> RigidBodyState {
        RigidBodyState {
            p: v3(s.vec3(self.p)),
            v: v3(s.vec3(self.v)),
            r: mat3(s.mat3(self.r)),
            omega: v3(s.vec3(self.omega)),
        }
    }
}

/// The reference's flat outputs as a law reads them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatReference {
    /// Desired position, velocity, acceleration, jerk, snap, NED \[m/s^k\] (jerk and snap 0
    /// when the block has none).
    pub x: [Vector3<f64>; 5],
}

/// Where a controller keeps the reference's flat outputs (first value references of each
/// `[3]` vector; jerk and snap only for the laws that read them).
#[derive(Debug, Clone, Copy)]
pub struct FlatVrs {
    /// Real `p_d[1..3]` [m].
    pub p_d: u32,
    /// Real `v_d[1..3]` [m/s].
    pub v_d: u32,
    /// Real `a_d[1..3]` [m/s2].
    pub a_d: u32,
    /// Real `j_d[1..3]` [m/s3], if read.
    pub j_d: Option<u32>,
    /// Real `s_d[1..3]` [m/s4], if read.
    pub s_d: Option<u32>,
}

impl FlatVrs {
    /// Position, velocity and acceleration at `p_d`, `v_d`, `a_d` (no jerk, no snap).
    pub const fn new(p_d: u32, v_d: u32, a_d: u32) -> Self {
        FlatVrs {
            p_d,
            v_d,
            a_d,
            j_d: None,
            s_d: None,
        }
    }

    /// The block with jerk at `j_d` and snap at `s_d` too.
    pub const fn with_jerk_snap(self, j_d: u32, s_d: u32) -> Self {
        FlatVrs {
            j_d: Some(j_d),
            s_d: Some(s_d),
            ..self
        }
    }

    /// The inputs of the block (start 0).
    pub fn inputs(&self) -> Vec<Variable> {
        let mut t = world3(self.p_d, "p_d", "Desired position", "m");
        t.extend(world3(self.v_d, "v_d", "Desired velocity", "m/s"));
        t.extend(world3(self.a_d, "a_d", "Desired acceleration", "m/s2"));
        if let Some(vr) = self.j_d {
            t.extend(world3(vr, "j_d", "Desired jerk", "m/s3"));
        }
        if let Some(vr) = self.s_d {
            t.extend(world3(vr, "s_d", "Desired snap", "m/s4"));
        }
        t
    }

    /// The flat reference in the store (jerk and snap 0 when the block has none).
    pub fn read(&self, s: &Store) -> FlatReference {
        let at = |vr: Option<u32>| vr.map_or_else(Vector3::zeros, |vr| v3(s.vec3(vr)));
        FlatReference {
            x: [Some(self.p_d), Some(self.v_d), Some(self.a_d), self.j_d, self.s_d].map(at),
        }
    }
}

/// Where a controller keeps the desired heading direction `b1d[3]` and its first two time
/// derivatives (Lee et al.).
#[derive(Debug, Clone, Copy)]
pub struct HeadingVrs {
    /// Real `b1d[1..3]`.
    pub b1d: u32,
    /// Real `b1d_dot[1..3]` [1/s].
    pub b1d_dot: u32,
    /// Real `b1d_ddot[1..3]` [1/s2].
    pub b1d_ddot: u32,
}

impl HeadingVrs {
    /// The block at `b1d`, `b1d_dot`, `b1d_ddot`.
    pub const fn new(b1d: u32, b1d_dot: u32, b1d_ddot: u32) -> Self {
        HeadingVrs { b1d, b1d_dot, b1d_ddot }
    }

    /// The inputs of the block (start: `b1d` = north, derivatives 0).
    pub fn inputs(&self) -> Vec<Variable> {
        let mut t = vector(self.b1d, "b1d", 3, |vr, n, i| {
            Variable::input(
                vr,
                n,
                &format!(
                    "Desired heading direction (need not be unit or horizontal), NED, {}",
                    AXES[i]
                ),
                if i == 0 { 1.0 } else { 0.0 },
            )
        });
        t.extend(world3(self.b1d_dot, "b1d_dot", "Time derivative of b1d", "1/s"));
        t.extend(world3(
            self.b1d_ddot,
            "b1d_ddot",
            "Second time derivative of b1d",
            "1/s2",
        ));
        t
    }

    /// `b1d` and its two time derivatives in the store.
    pub fn read(&self, s: &Store) -> [Vector3<f64>; 3] {
        [self.b1d, self.b1d_dot, self.b1d_ddot].map(|vr| v3(s.vec3(vr)))
    }
}

/// Where a controller keeps the desired yaw `psi_d` and its first two time derivatives.
#[derive(Debug, Clone, Copy)]
pub struct YawVrs {
    /// Real `psi_d` [rad].
    pub psi_d: u32,
    /// Real `psi_d_dot` [rad/s].
    pub psi_d_dot: u32,
    /// Real `psi_d_ddot` [rad/s2].
    pub psi_d_ddot: u32,
}

impl YawVrs {
    /// The block at `psi_d`, `psi_d_dot`, `psi_d_ddot`.
    pub const fn new(psi_d: u32, psi_d_dot: u32, psi_d_ddot: u32) -> Self {
        YawVrs {
            psi_d,
            psi_d_dot,
            psi_d_ddot,
        }
    }

    /// The inputs of the block (start 0).
    pub fn inputs(&self) -> Vec<Variable> {
        vec![
            Variable::input(self.psi_d, "psi_d", "Desired yaw (ZYX, from north towards east)", 0.0).unit("rad"),
            Variable::input(self.psi_d_dot, "psi_d_dot", "Desired yaw rate", 0.0).unit("rad/s"),
            Variable::input(self.psi_d_ddot, "psi_d_ddot", "Desired yaw acceleration", 0.0).unit("rad/s2"),
        ]
    }

    /// `psi_d` and its two time derivatives in the store.
    pub fn read(&self, s: &Store) -> [f64; 3] {
        [self.psi_d, self.psi_d_dot, self.psi_d_ddot].map(|vr| s.real[vr as usize])
    }
}

/// Where a controller writes its commands to the plant: the thrust `f`, the torque `tau[3]`
/// (wrench mode) and the rotor speeds `w_cmd[MAX_ROTORS]` (rotor mode). The controller
/// declares these outputs itself (their feedthrough is its own).
#[derive(Debug, Clone, Copy)]
pub struct CommandVrs {
    /// Real `f` [N].
    pub f: u32,
    /// Real `tau[1..3]` [N.m].
    pub tau: u32,
    /// Real `w_cmd[1..MAX_ROTORS]` [rad/s].
    pub w_cmd: u32,
}

impl CommandVrs {
    /// The block at `f`, `tau`, `w_cmd`.
    pub const fn new(f: u32, tau: u32, w_cmd: u32) -> Self {
        CommandVrs { f, tau, w_cmd }
    }

    /// Writes the thrust `f`, the torque `tau` and the rotor speeds of the inverse allocation
    /// of `frame`, `sqrt(max(T_i, 0)/k_f)` with `T = A^+ [f; tau]` (0 beyond its rotors).
    pub fn write(&self, s: &mut Store, frame: &RotorFrame, f: f64, tau: &Vector3<f64>) {
        s.real[self.f as usize] = f;
        s.set_vec3(self.tau, (*tau).into());
        let w = frame.speeds_from_thrusts(&frame.thrusts_from_wrench(f, tau));
        s.real[self.w_cmd as usize..self.w_cmd as usize + MAX_ROTORS].copy_from_slice(&w);
    }
}

/// Where a controller keeps the rigid-body parameters its law assumes (`m`, `g`, `J[3,3]`
/// row-major), with the Lee et al. quadrotor as default.
#[derive(Debug, Clone, Copy)]
pub struct LawBodyVrs {
    /// Real `m` [kg].
    pub m: u32,
    /// Real `g` [m/s2].
    pub g: u32,
    /// Real `J[1,1..3,3]` [kg.m2].
    pub j: u32,
}

impl LawBodyVrs {
    /// The block at `m`, `g`, `j`.
    pub const fn new(m: u32, g: u32, j: u32) -> Self {
        LawBodyVrs { m, g, j }
    }

    /// The parameters of the block.
    pub fn parameters(&self) -> Vec<Variable> {
        let mut t = vec![
            Variable::parameter(
                self.m,
                "m",
                "Vehicle mass used by the law (default: Lee et al. 2010 quadrotor, seeds 001 and 004)",
                LEE_MASS,
            )
            .unit("kg")
            .min(1e-9),
            Variable::parameter(
                self.g,
                "g",
                "Gravitational acceleration along +e3 (down) used by the law",
                9.81,
            )
            .unit("m/s2")
            .min(0.0),
        ];
        t.extend(matrix3(self.j, "J", |vr, n, i, j| {
            Variable::parameter(
                vr,
                n,
                &format!(
                    "Inertia tensor used by the law, body frame, element ({},{}) (default: Lee et al. 2010); \
                     symmetric positive definite",
                    i + 1,
                    j + 1
                ),
                if i == j { LEE_J[i] } else { 0.0 },
            )
            .unit("kg.m2")
        }));
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_export::Table;

    #[test]
    fn blocks_declare_the_plant_and_reference_names_at_their_value_references() {
        let state = StateVrs {
            p: 10,
            v: 13,
            r: 16,
            omega: 25,
        };
        let flat = FlatVrs {
            p_d: 28,
            v_d: 31,
            a_d: 34,
            j_d: Some(37),
            s_d: Some(40),
        };
        let heading = HeadingVrs {
            b1d: 43,
            b1d_dot: 46,
            b1d_ddot: 49,
        };
        let yaw = YawVrs {
            psi_d: 52,
            psi_d_dot: 53,
            psi_d_ddot: 54,
        };
        let mut vars = state.inputs();
        vars.extend(flat.inputs());
        vars.extend(heading.inputs());
        vars.extend(yaw.inputs());
        assert_eq!(vars.len(), 3 + 3 + 9 + 3 + 5 * 3 + 3 * 3 + 3);
        let t = Table::new(vars).unwrap();
        for (name, vr) in [
            ("p[1]", 10),
            ("v[3]", 15),
            ("R[1,1]", 16),
            ("R[2,3]", 21),
            ("omega[3]", 27),
            ("p_d[1]", 28),
            ("s_d[3]", 42),
            ("b1d_ddot[1]", 49),
            ("psi_d_ddot", 54),
        ] {
            assert_eq!(t.by_name(name).unwrap().vr, vr, "{name}");
        }
        // identity attitude and a northward heading at start
        let s = t.start_store();
        assert_eq!(s.mat3(16), [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        assert_eq!(s.vec3(43), [1.0, 0.0, 0.0]);
        let without = FlatVrs {
            j_d: None,
            s_d: None,
            ..flat
        };
        assert_eq!(without.inputs().len(), 9);
        // the readers see what the blocks declare
        let mut s = s;
        s.set_vec3(10, [1.0, 2.0, 3.0]);
        s.set_vec3(37, [4.0, 5.0, 6.0]);
        s.real[53] = 0.5;
        let x = state.read(&s);
        assert_eq!(x.p, nalgebra::Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(x.r, nalgebra::Matrix3::identity());
        assert_eq!(flat.read(&s).x[3], nalgebra::Vector3::new(4.0, 5.0, 6.0));
        assert_eq!(without.read(&s).x[3], nalgebra::Vector3::zeros());
        assert_eq!(heading.read(&s)[0], nalgebra::Vector3::x());
        assert_eq!(yaw.read(&s), [0.0, 0.5, 0.0]);
        assert_eq!(names("w", 2), ["w[1]", "w[2]"]);
        assert_eq!(matrix_names("R")[5], "R[2,3]");
    }
}
