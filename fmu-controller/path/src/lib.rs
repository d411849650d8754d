//! Parametric paths for guidance (line, circle, helix, natural cubic spline) with their
//! Serret-Frenet frames, the shared path parameter block [`params::PathVrs`] and the `path`
//! FMU model [`PathModel`] that integrates the path parameter for a commanded path speed.
//!
//! Frames: NED world frame (x north, y east, z down); all lengths m, angles rad.
#![forbid(unsafe_code)]

mod doc;
pub mod geometry;
mod model;
pub mod params;

pub use geometry::{Frame, Path, Shape};
pub use model::{Config, PathModel, vr};

#[cfg(test)]
mod tests;
