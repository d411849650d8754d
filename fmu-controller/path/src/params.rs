//! The shared path parameter block: `path_shape`, `path_origin[1..3]`,
//! `path_direction[1..3]`, `path_radius`, `path_climb`, `path_phase0`, `path_clockwise`,
//! `path_waypoints`. Every FMU that needs a path (the `path` FMU, path-following and
//! consensus controllers) declares this block at its own value references and parses it
//! with [`PathVrs::parse`], so all of them agree on the geometry.

use crate::{Path, Shape};
use fmu_export::{Store, Variable};
use nalgebra::Vector3;

/// Where a model keeps the block. `shape` is an Integer, `clockwise` a Boolean,
/// `waypoints` a String, the others Reals (`origin`, `direction`: three consecutive).
#[derive(Debug, Clone, Copy)]
pub struct PathVrs {
    /// Integer `path_shape` (0 line, 1 circle, 2 helix, 3 spline).
    pub shape: u32,
    /// Real `path_origin[1..3]` [m]: line origin, circle/helix centre.
    pub origin: u32,
    /// Real `path_direction[1..3]`: line direction.
    pub direction: u32,
    /// Real `path_radius` [m].
    pub radius: u32,
    /// Real `path_climb` [m/rad].
    pub climb: u32,
    /// Real `path_phase0` [rad].
    pub phase0: u32,
    /// Boolean `path_clockwise`.
    pub clockwise: u32,
    /// String `path_waypoints`.
    pub waypoints: u32,
}

/// Default waypoints of the spline shape.
pub const DEFAULT_WAYPOINTS: &str = "0,0,0; 20,0,0; 30,10,0; 30,30,0";

/// The block's declarations, at the value references of the `path` FMU (`vr::PATH`);
/// `PathVrs::variables` moves them to a model's own.
mod block {
    use super::DEFAULT_WAYPOINTS;

    const AXES: &[&str] = &["north", "east", "down"];

    fmu_export::variables! {
        SHAPE = 0: parameter Integer "path_shape" = 1,
            "Path shape: 0 line (path_origin, path_direction), 1 horizontal circle (path_origin = centre, \
             path_radius, path_phase0, path_clockwise), 2 helix (also path_climb), 3 natural cubic spline \
             through path_waypoints (path parameter w in [0, n-1]); NED world frame",
            min 0.0, max 3.0;
        ORIGIN = 0: parameter Real "path_origin"[3] = 0.0, "Line origin / circle and helix centre, {label} (NED world)",
            unit "m", labels AXES;
        DIRECTION = 3: parameter Real "path_direction"[3] = [1.0, 0.0, 0.0],
            "Line direction (normalised internally), {label} component (NED world)", labels AXES;
        RADIUS = 6: parameter Real "path_radius" = 15.0, "Circle / helix radius", unit "m", min 1e-9;
        CLIMB = 7: parameter Real "path_climb" = 0.0, "Helix: dz per rad of turn (NED: positive = descending)",
            unit "m/rad";
        PHASE0 = 8: parameter Real "path_phase0" = 0.0,
            "Circle / helix: polar angle of the start point about the centre, from north towards east", unit "rad";
        CLOCKWISE = 0: parameter Boolean "path_clockwise" = true,
            "Circle / helix turning direction seen from above (true: clockwise, heading increases, \
             kappa_h > 0)";
        WAYPOINTS = 0: parameter String "path_waypoints" = DEFAULT_WAYPOINTS,
            "Spline waypoints 'x,y,z; x,y,z; ...' in m (NED world), at least 2, consecutive distinct";
    }
}

impl PathVrs {
    /// The parameters of the block. Default: clockwise horizontal circle of radius 15 m
    /// about the origin starting due north of it.
    pub fn variables(&self) -> Vec<Variable> {
        use block::vr;
        let mut t = block::table();
        for v in &mut t {
            let (declared, here) = match v.name.split('[').next().unwrap_or_default() {
                "path_shape" => (vr::SHAPE, self.shape),
                "path_origin" => (vr::ORIGIN, self.origin),
                "path_direction" => (vr::DIRECTION, self.direction),
                "path_radius" => (vr::RADIUS, self.radius),
                "path_climb" => (vr::CLIMB, self.climb),
                "path_phase0" => (vr::PHASE0, self.phase0),
                "path_clockwise" => (vr::CLOCKWISE, self.clockwise),
                _ => (vr::WAYPOINTS, self.waypoints),
            };
            v.vr = here + (v.vr - declared);
        }
        t
    }

    /// The path these parameters describe, or a message naming the parameter.
    pub fn parse(&self, s: &Store) -> Result<Path, String> {
        let v = |vr: u32| Vector3::from(s.vec3(vr));
        let origin = v(self.origin);
        let radius = s.real[self.radius as usize];
        let phase0 = s.real[self.phase0 as usize];
        let clockwise = s.boolean[self.clockwise as usize];
        let shape = match s.integer[self.shape as usize] {
            0 => Shape::Line {
                origin,
                direction: v(self.direction),
            },
            1 => Shape::Circle {
                center: origin,
                radius,
                phase0,
                clockwise,
            },
            2 => Shape::Helix {
                center: origin,
                radius,
                climb: s.real[self.climb as usize],
                phase0,
                clockwise,
            },
            3 => Shape::Spline {
                waypoints: parse_waypoints(&s.string[self.waypoints as usize])
                    .map_err(|e| format!("parameter path_waypoints: {e}"))?,
            },
            k => {
                return Err(format!(
                    "parameter path_shape = {k}: 0 line, 1 circle, 2 helix, 3 spline"
                ));
            }
        };
        Path::new(shape).map_err(|e| format!("path parameters (path_shape, path_origin, ...): {e}"))
    }
}

/// Parses "x,y,z; x,y,z; ..." (whitespace ignored, empty trailing item allowed).
pub fn parse_waypoints(text: &str) -> Result<Vec<Vector3<f64>>, String> {
    text.split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .enumerate()
        .map(|(k, item)| {
            let xs: Result<Vec<f64>, _> = item.split(',').map(|x| x.trim().parse::<f64>()).collect();
            match xs {
                Ok(xs) if xs.len() == 3 => Ok(Vector3::new(xs[0], xs[1], xs[2])),
                _ => Err(format!("waypoint {} '{item}' is not 'x,y,z'", k + 1)),
            }
        })
        .collect()
}
