//! The `path` FMU model: integrates the path parameter varpi for a commanded path speed U_p,
//! varpi' = U_p / |p_d'(varpi)| (RK4, substeps of at most `h_max`), and outputs the path point
//! and its Serret-Frenet frame at varpi.

use crate::{Frame, Path};
use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};

/// Value references (per base type).
pub mod vr {
    use crate::params::PathVrs;

    pub use super::decl::vr::*;

    /// The path block: Integer `path_shape` 0, Real `path_origin` 0..2, `path_direction`
    /// 3..5, `path_radius` 6, `path_climb` 7, `path_phase0` 8, Boolean `path_clockwise` 0,
    /// String `path_waypoints` 0.
    pub const PATH: PathVrs = PathVrs {
        shape: PATH_SHAPE,
        origin: PATH_ORIGIN,
        direction: PATH_DIRECTION,
        radius: PATH_RADIUS,
        climb: PATH_CLIMB,
        phase0: PATH_PHASE0,
        clockwise: PATH_CLOCKWISE,
        waypoints: PATH_WAYPOINTS,
    };
}

/// The declarations; their value references are re-exported by `vr`, which adds the path
/// block's `vr::PATH`.
mod decl {
    const AXES: &[&str] = &["north", "east", "down"];

    fmu_export::variables! {
        use [
            PATH_SHAPE = 0, PATH_ORIGIN = 0, PATH_DIRECTION = 3, PATH_RADIUS = 6, PATH_CLIMB = 7,
            PATH_PHASE0 = 8, PATH_CLOCKWISE = 0, PATH_WAYPOINTS = 0,
        ] super::vr::PATH.variables();
        VARPI0 = 9: parameter Real "varpi0" = 0.0,
            "Initial path parameter varpi(0) (arc length in m for line, circle and helix; waypoint index for the spline)";
        H_MAX = 10: parameter Real "h_max" = 0.01, "Longest internal RK4 step of the varpi integration", unit "s",
            min 1e-6;
        U_P = 100: input Real "U_p" = 1.0, "Path speed: arc length per second along the path, U_p = speed varpi'",
            unit "m/s";
        VARPI = 200: output Real "varpi", "Path parameter varpi (arc length in m except for the spline)";
        VARPI_DOT = 201: output Real "varpi_dot", "Path parameter rate varpi' = U_p / speed(varpi)", feeds &["U_p"];
        P_D = 202: output Real "p_d"[3], "Desired path point p_d(varpi), {label} (NED world)", unit "m", labels AXES;
        T = 205: output Real "t"[3], "Unit tangent t = p_d' / |p_d'|, {label} (NED world)", labels AXES;
        N = 208: output Real "n"[3],
            "Unit principal normal (straight path: horizontal, to the right of t), {label} (NED world)", labels AXES;
        B = 211: output Real "b"[3], "Unit binormal b = t x n, {label} (NED world)", labels AXES;
        KAPPA = 214: output Real "kappa", "Curvature |p' x p''| / |p'|^3 >= 0", unit "1/m";
        TORSION = 215: output Real "torsion", "Torsion (p' x p'') . p''' / |p' x p''|^2", unit "1/m";
        PSI_P = 216: output Real "psi_p", "Azimuth of the tangent atan2(t_y, t_x), in [-pi, pi]", unit "rad";
        THETA_P = 217: output Real "theta_p", "Elevation of the tangent -asin(t_z) (positive = climbing)", unit "rad";
        KAPPA_H = 218: output Real "kappa_h",
            "Signed horizontal curvature d(psi_p)/ds (> 0 turning clockwise seen from above)", unit "1/m";
        DKAPPA_H = 219: output Real "dkappa_h", "Arc-length derivative of kappa_h", unit "1/m2";
        SPEED = 220: output Real "speed", "|dp_d / dvarpi| (1 for line, circle and helix)";
    }
}

/// The path-parameter integrator.
#[derive(Debug, Clone)]
pub struct PathModel {
    varpi: f64,
}

/// The path of the parameters and the longest internal step (rebuilt from the store).
#[derive(Debug, Clone)]
pub struct Config {
    path: Path,
    h_max: f64,
}

fn config(s: &Store) -> Result<Config, String> {
    let path = vr::PATH.parse(s)?;
    let h = s.real[vr::H_MAX as usize];
    if !(h > 0.0 && h.is_finite()) {
        return Err(format!("parameter h_max = {h} s must be positive"));
    }
    Ok(Config { path, h_max: h })
}

/// varpi' = U_p / speed(varpi).
fn rate(path: &Path, varpi: f64, u_p: f64) -> f64 {
    u_p / path.speed(varpi)
}

fn write_frame(s: &mut Store, f: &Frame) {
    use vr::*;
    s.set_vec3(P_D, f.p.into());
    s.set_vec3(T, f.t.into());
    s.set_vec3(N, f.n.into());
    s.set_vec3(B, f.b.into());
    for (v, x) in [
        (KAPPA, f.kappa),
        (TORSION, f.torsion),
        (PSI_P, f.psi_p),
        (THETA_P, f.theta_p),
        (KAPPA_H, f.kappa_h),
        (DKAPPA_H, f.dkappa_h),
        (SPEED, f.speed),
    ] {
        s.real[v as usize] = x;
    }
}

impl Model for PathModel {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "path",
            name: "Tern path generator (path parameter integrator with Serret-Frenet frame)",
            description: "Integrates the path parameter varpi' = U_p / |dp_d/dvarpi| of a line, circle, helix or natural cubic \
                          spline in the NED world frame for a commanded path speed U_p and outputs the desired point p_d, the \
                          Serret-Frenet frame (t, n, b), curvature, torsion, tangent azimuth/elevation and the signed horizontal \
                          curvature with its arc-length derivative (seed 003 sec. 3.2, 3.3, 4.2). With a constant U_p it is the \
                          virtual leader of the consensus formations.",
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 0.05,
            documentation: crate::doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        decl::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        config(s).map_err(ModelError::Error)
    }

    fn new(store: &Store) -> Self {
        PathModel {
            varpi: store.real[vr::VARPI0 as usize],
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.varpi = s.real[vr::VARPI0 as usize];
        if !self.varpi.is_finite() {
            return Err(ModelError::Error(format!(
                "parameter varpi0 = {} must be finite",
                self.varpi
            )));
        }
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let u_p = s.real[vr::U_P as usize];
        let [y] = marine::rk4::step(&[self.varpi], t, dt, |_, x| [rate(&cfg.path, x[0], u_p)]);
        if !y.is_finite() {
            return Err(ModelError::Discard(format!(
                "varpi is not finite after a step of {dt} s at t = {t} s"
            )));
        }
        self.varpi = y;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        let f = cfg.path.frame(self.varpi);
        s.real[vr::VARPI as usize] = self.varpi;
        s.real[vr::VARPI_DOT as usize] = s.real[vr::U_P as usize] / f.speed;
        write_frame(s, &f);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&[self.varpi]);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let mut x = [0.0];
        r.f64s_into(&mut x)?;
        self.varpi = x[0];
        Ok(())
    }
}
