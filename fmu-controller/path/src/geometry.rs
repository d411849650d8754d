//! Parametric paths p_d(w) in the NED world frame and their Serret-Frenet frames.
//!
//! Every shape gives the point and its first three derivatives with respect to the path
//! parameter w in closed form; [`Frame::from_derivatives`] turns them into the unit tangent,
//! normal and binormal, the curvature kappa = |d1 x d2| / |d1|^3, the torsion
//! tau = (d1 x d2) . d3 / |d1 x d2|^2, the tangent's azimuth and elevation and the signed
//! horizontal curvature kappa_h = d(psi_p)/ds with its arc-length derivative.

use nalgebra::Vector3;

/// The geometric primitive of a path. All lengths m, angles rad, NED world frame (z down).
///
/// Turning direction: `clockwise` is seen from above (looking down along +z, north up,
/// east right), i.e. the heading psi_p increases along the path (a right turn, yaw rate
/// r > 0, kappa_h > 0). With sigma = +1 for clockwise and -1 otherwise, the circle is
/// p = center + R [cos theta, sin theta, 0], theta = phase0 + sigma w / R.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// p = origin + w direction / |direction| (w = arc length).
    Line {
        /// Point at w = 0 [m].
        origin: Vector3<f64>,
        /// Direction (any length > 0).
        direction: Vector3<f64>,
    },
    /// Horizontal circle at z = center.z; w = arc length; phase0 = polar angle of p(0)
    /// measured from north towards east.
    Circle {
        /// Centre [m].
        center: Vector3<f64>,
        /// Radius [m] (> 0).
        radius: f64,
        /// Polar angle of the start point [rad].
        phase0: f64,
        /// Turning direction seen from above (true: heading increases).
        clockwise: bool,
    },
    /// Helix about the vertical axis through `center`; w = arc length;
    /// p = center + [R cos theta, R sin theta, climb phi], phi = w / sqrt(R^2 + climb^2) the
    /// angle turned, theta = phase0 + sigma phi.
    Helix {
        /// Centre of the start circle [m].
        center: Vector3<f64>,
        /// Radius [m] (> 0).
        radius: f64,
        /// dz per rad of turn [m/rad] (NED: positive = descending).
        climb: f64,
        /// Polar angle of the start point [rad].
        phase0: f64,
        /// Turning direction seen from above (true: heading increases).
        clockwise: bool,
    },
    /// Natural cubic spline (second derivative zero at the ends, uniform knots) through the
    /// waypoints: p(i) = waypoints[i], w in [0, n-1]; outside that range the path continues
    /// along the end tangent (a C^2 extension because the end second derivatives vanish).
    Spline {
        /// At least two points, consecutive points distinct [m].
        waypoints: Vec<Vector3<f64>>,
    },
}

/// A validated path with its cached data (the spline's knot second derivatives).
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    shape: Shape,
    /// Spline: second derivatives at the knots (zero at both ends).
    moments: Vec<Vector3<f64>>,
}

/// Everything about the path at one path parameter w.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Point p_d(w) [m].
    pub p: Vector3<f64>,
    /// dp/dw.
    pub d1: Vector3<f64>,
    /// d^2p/dw^2.
    pub d2: Vector3<f64>,
    /// d^3p/dw^3.
    pub d3: Vector3<f64>,
    /// |dp/dw| (so U_p = speed * w_dot).
    pub speed: f64,
    /// Unit tangent.
    pub t: Vector3<f64>,
    /// Unit principal normal (straight: horizontal, to the right of t).
    pub n: Vector3<f64>,
    /// Unit binormal t x n.
    pub b: Vector3<f64>,
    /// Curvature >= 0 [1/m].
    pub kappa: f64,
    /// Torsion [1/m].
    pub torsion: f64,
    /// Azimuth of the tangent atan2(t_y, t_x) [rad].
    pub psi_p: f64,
    /// Elevation of the tangent -asin(t_z) (NED: positive = climbing) [rad].
    pub theta_p: f64,
    /// Signed horizontal curvature d(psi_p)/ds [1/m].
    pub kappa_h: f64,
    /// d(kappa_h)/ds [1/m^2].
    pub dkappa_h: f64,
}

/// Relative size of |d1 x d2| below which the path counts as straight at that point.
const STRAIGHT: f64 = 1e-12;

impl Path {
    /// Validates the shape (radius > 0, |direction| > 0, >= 2 waypoints with consecutive
    /// points distinct, finite numbers) and caches what the shape needs.
    pub fn new(shape: Shape) -> Result<Path, String> {
        let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        let mut moments = Vec::new();
        match &shape {
            Shape::Line { origin, direction } => {
                if !finite(origin) || !finite(direction) {
                    return Err("line: origin and direction must be finite".into());
                }
                if direction.norm() <= 0.0 {
                    return Err("line: |direction| must be > 0".into());
                }
            }
            Shape::Circle {
                center, radius, phase0, ..
            } => {
                if !finite(center) || !phase0.is_finite() {
                    return Err("circle: center and phase0 must be finite".into());
                }
                if !(radius.is_finite() && *radius > 0.0) {
                    return Err(format!("circle: radius = {radius} must be > 0"));
                }
            }
            Shape::Helix {
                center,
                radius,
                climb,
                phase0,
                ..
            } => {
                if !finite(center) || !phase0.is_finite() || !climb.is_finite() {
                    return Err("helix: center, climb and phase0 must be finite".into());
                }
                if !(radius.is_finite() && *radius > 0.0) {
                    return Err(format!("helix: radius = {radius} must be > 0"));
                }
            }
            Shape::Spline { waypoints } => {
                if waypoints.len() < 2 {
                    return Err(format!("spline: {} waypoints, need at least 2", waypoints.len()));
                }
                if !waypoints.iter().all(finite) {
                    return Err("spline: waypoints must be finite".into());
                }
                if let Some(i) = waypoints.windows(2).position(|p| (p[1] - p[0]).norm() <= 0.0) {
                    return Err(format!("spline: waypoints {} and {} coincide", i + 1, i + 2));
                }
                moments = natural_moments(waypoints);
            }
        }
        Ok(Path { shape, moments })
    }

    /// The shape this path was built from.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// Point and its first three w-derivatives.
    pub fn derivatives(&self, w: f64) -> [Vector3<f64>; 4] {
        match &self.shape {
            Shape::Line { origin, direction } => {
                let u = direction / direction.norm();
                [origin + w * u, u, Vector3::zeros(), Vector3::zeros()]
            }
            Shape::Circle {
                center,
                radius,
                phase0,
                clockwise,
            } => turn(center, *radius, 0.0, *phase0, *clockwise, w),
            Shape::Helix {
                center,
                radius,
                climb,
                phase0,
                clockwise,
            } => turn(center, *radius, *climb, *phase0, *clockwise, w),
            Shape::Spline { waypoints } => spline(waypoints, &self.moments, w),
        }
    }

    /// Everything at path parameter w.
    pub fn frame(&self, w: f64) -> Frame {
        let [p, d1, d2, d3] = self.derivatives(w);
        Frame::from_derivatives(p, d1, d2, d3)
    }

    /// Arc length per unit path parameter at w (|dp/dw|).
    pub fn speed(&self, w: f64) -> f64 {
        self.derivatives(w)[1].norm()
    }
}

/// Circle (climb = 0) and helix, parametrised by arc length.
fn turn(c: &Vector3<f64>, r: f64, climb: f64, phase0: f64, clockwise: bool, w: f64) -> [Vector3<f64>; 4] {
    let sg = if clockwise { 1.0 } else { -1.0 };
    let l = (r * r + climb * climb).sqrt();
    let phi = w / l;
    let (s, co) = (phase0 + sg * phi).sin_cos();
    let k = 1.0 / l;
    [
        c + Vector3::new(r * co, r * s, climb * phi),
        Vector3::new(-sg * r * s * k, sg * r * co * k, climb * k),
        Vector3::new(-r * co * k * k, -r * s * k * k, 0.0),
        Vector3::new(sg * r * s * k * k * k, -sg * r * co * k * k * k, 0.0),
    ]
}

/// Second derivatives M_i of the natural cubic spline with unit knot spacing:
/// M_0 = M_{n-1} = 0, M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i+1} - 2 y_i + y_{i-1}) (Thomas algorithm).
fn natural_moments(y: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let n = y.len();
    let mut m = vec![Vector3::zeros(); n];
    if n < 3 {
        return m;
    }
    let k = n - 2; // interior unknowns 1..=n-2
    let mut cp = vec![0.0; k];
    let mut dp = vec![Vector3::zeros(); k];
    for j in 0..k {
        let i = j + 1;
        let rhs = 6.0 * (y[i + 1] - 2.0 * y[i] + y[i - 1]);
        if j == 0 {
            cp[j] = 1.0 / 4.0;
            dp[j] = rhs / 4.0;
        } else {
            let den = 4.0 - cp[j - 1];
            cp[j] = 1.0 / den;
            dp[j] = (rhs - dp[j - 1]) / den;
        }
    }
    m[k] = dp[k - 1];
    for j in (0..k - 1).rev() {
        m[j + 1] = dp[j] - cp[j] * m[j + 2];
    }
    m
}

/// Natural cubic spline value and derivatives; linear continuation beyond the ends.
fn spline(y: &[Vector3<f64>], m: &[Vector3<f64>], w: f64) -> [Vector3<f64>; 4] {
    let last = (y.len() - 1) as f64;
    let seg = |i: usize, u: f64| {
        let (a, b) = (1.0 - u, u);
        [
            a * y[i] + b * y[i + 1] + (a * a * a - a) * m[i] / 6.0 + (b * b * b - b) * m[i + 1] / 6.0,
            y[i + 1] - y[i] + (1.0 - 3.0 * a * a) * m[i] / 6.0 + (3.0 * b * b - 1.0) * m[i + 1] / 6.0,
            a * m[i] + b * m[i + 1],
            m[i + 1] - m[i],
        ]
    };
    if w < 0.0 {
        let [p, d1, ..] = seg(0, 0.0);
        [p + w * d1, d1, Vector3::zeros(), Vector3::zeros()]
    } else if w > last {
        let [p, d1, ..] = seg(y.len() - 2, 1.0);
        [p + (w - last) * d1, d1, Vector3::zeros(), Vector3::zeros()]
    } else {
        let i = (w.floor() as usize).min(y.len() - 2);
        seg(i, w - i as f64)
    }
}

impl Frame {
    /// The Serret-Frenet frame and the scalar path quantities from p and its derivatives.
    pub fn from_derivatives(p: Vector3<f64>, d1: Vector3<f64>, d2: Vector3<f64>, d3: Vector3<f64>) -> Frame {
        let speed = d1.norm();
        let t = d1 / speed;
        let cross = d1.cross(&d2);
        let cn = cross.norm();
        let straight = cn <= STRAIGHT * speed * speed.max(d2.norm());
        let (n, b, kappa, torsion) = if straight {
            let right = Vector3::z().cross(&t);
            let n = if right.norm() > 1e-9 {
                right.normalize()
            } else {
                Vector3::y()
            };
            (n, t.cross(&n), 0.0, 0.0)
        } else {
            let b = cross / cn;
            (b.cross(&t), b, cn / (speed * speed * speed), cross.dot(&d3) / (cn * cn))
        };
        let psi_p = t.y.atan2(t.x);
        let theta_p = -t.z.clamp(-1.0, 1.0).asin();
        // psi_p = atan2(d1y, d1x): d(psi_p)/dw = (d1x d2y - d1y d2x) / h, h = d1x^2 + d1y^2;
        // kappa_h = that / speed, dkappa_h = (1/speed) d(kappa_h)/dw.
        let h = d1.x * d1.x + d1.y * d1.y;
        let (kappa_h, dkappa_h) = if h > 1e-18 * speed * speed {
            let num = d1.x * d2.y - d1.y * d2.x;
            let dnum = d1.x * d3.y - d1.y * d3.x;
            let dh = 2.0 * (d1.x * d2.x + d1.y * d2.y);
            let dspeed = d1.dot(&d2) / speed;
            let den = h * speed;
            let kh = num / den;
            let dkh = (dnum - kh * (dh * speed + h * dspeed)) / den;
            (kh, dkh / speed)
        } else {
            (0.0, 0.0)
        };
        Frame {
            p,
            d1,
            d2,
            d3,
            speed,
            t,
            n,
            b,
            kappa,
            torsion,
            psi_p,
            theta_p,
            kappa_h,
            dkappa_h,
        }
    }
}
