//! Geometry tests: closed forms, finite differences, continuity, orthonormality.

use crate::params::parse_waypoints;
use crate::{Frame, Path, Shape};
use fmu_export::Store;
use nalgebra::Vector3;

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tol {tol})");
}

fn close_v(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64, what: &str) {
    assert!((a - b).norm() <= tol, "{what}: {a:?} vs {b:?} (tol {tol})");
}

/// Closed forms of the brief: tangent, curvature and torsion from the derivatives.
fn check_formulas(f: &Frame) {
    close_v(&f.t, &(f.d1 / f.d1.norm()), 1e-12, "tangent");
    let c = f.d1.cross(&f.d2);
    close(f.kappa, c.norm() / f.d1.norm().powi(3), 1e-12, "kappa");
    if c.norm() > 1e-9 {
        close(f.torsion, c.dot(&f.d3) / c.norm_squared(), 1e-12, "torsion");
    }
}

fn check_orthonormal(f: &Frame) {
    let m = nalgebra::Matrix3::from_columns(&[f.t, f.n, f.b]);
    let e = (m.transpose() * m - nalgebra::Matrix3::identity()).norm();
    assert!(e < 1e-12, "frame not orthonormal: {e}");
    close(m.determinant(), 1.0, 1e-12, "right-handed");
}

/// Central finite differences of p, d1, d2 against d1, d2, d3; and of psi_p, kappa_h
/// (with respect to arc length) against kappa_h, dkappa_h.
fn check_fd(path: &Path, w: f64) {
    let h = 1e-5;
    let (a, b, f) = (path.frame(w - h), path.frame(w + h), path.frame(w));
    close_v(&((b.p - a.p) / (2.0 * h)), &f.d1, 1e-7, "d1 vs fd");
    close_v(&((b.d1 - a.d1) / (2.0 * h)), &f.d2, 1e-7, "d2 vs fd");
    close_v(&((b.d2 - a.d2) / (2.0 * h)), &f.d3, 1e-7, "d3 vs fd");
    let ds = 2.0 * h * f.speed;
    let dpsi = plant_wrap(b.psi_p - a.psi_p);
    close(dpsi / ds, f.kappa_h, 1e-6, "kappa_h vs fd");
    close((b.kappa_h - a.kappa_h) / ds, f.dkappa_h, 1e-6, "dkappa_h vs fd");
}

fn plant_wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
}

#[test]
fn line_is_straight_with_right_hand_normal() {
    let p = Path::new(Shape::Line {
        origin: v(1.0, 2.0, 3.0),
        direction: v(0.0, 2.0, 0.0),
    })
    .unwrap();
    let f = p.frame(5.0);
    close_v(&f.p, &v(1.0, 7.0, 3.0), 1e-12, "p");
    close(f.kappa, 0.0, 0.0, "kappa");
    close(f.torsion, 0.0, 0.0, "torsion");
    close(f.speed, 1.0, 1e-15, "speed");
    close_v(&f.t, &v(0.0, 1.0, 0.0), 1e-15, "t");
    // to the right of east is south
    close_v(&f.n, &v(-1.0, 0.0, 0.0), 1e-15, "n");
    close_v(&f.b, &v(0.0, 0.0, 1.0), 1e-15, "b");
    close(f.psi_p, std::f64::consts::FRAC_PI_2, 1e-15, "psi_p");
    close(f.kappa_h, 0.0, 0.0, "kappa_h");
    check_orthonormal(&f);
    // climbing line: theta_p positive when going up (z decreasing)
    let p = Path::new(Shape::Line {
        origin: v(0.0, 0.0, 0.0),
        direction: v(1.0, 0.0, -1.0),
    })
    .unwrap();
    let f = p.frame(1.0);
    close(f.theta_p, std::f64::consts::FRAC_PI_4, 1e-12, "theta_p");
    check_orthonormal(&f);
    // vertical line still gets a frame
    let p = Path::new(Shape::Line {
        origin: v(0.0, 0.0, 0.0),
        direction: v(0.0, 0.0, 1.0),
    })
    .unwrap();
    check_orthonormal(&p.frame(0.3));
}

#[test]
fn circle_closed_form() {
    let r = 12.0;
    for cw in [true, false] {
        let p = Path::new(Shape::Circle {
            center: v(3.0, -4.0, 5.0),
            radius: r,
            phase0: 0.7,
            clockwise: cw,
        })
        .unwrap();
        let sg = if cw { 1.0 } else { -1.0 };
        for w in [0.0, 1.3, 20.0, 80.0, -7.0] {
            let f = p.frame(w);
            check_formulas(&f);
            check_orthonormal(&f);
            check_fd(&p, w);
            let th = 0.7 + sg * w / r;
            close_v(&f.p, &v(3.0 + r * th.cos(), -4.0 + r * th.sin(), 5.0), 1e-12, "p");
            close(f.speed, 1.0, 1e-12, "unit speed");
            close(f.kappa, 1.0 / r, 1e-12, "kappa = 1/R");
            close(f.torsion, 0.0, 1e-12, "torsion = 0");
            close(f.kappa_h, sg / r, 1e-12, "kappa_h = +-1/R");
            close(f.dkappa_h, 0.0, 1e-12, "dkappa_h = 0");
            close(f.theta_p, 0.0, 1e-12, "horizontal");
            // normal points to the centre
            close_v(&f.n, &((v(3.0, -4.0, 5.0) - f.p) / r), 1e-12, "n to centre");
            close(
                plant_wrap(f.psi_p - (th + sg * std::f64::consts::FRAC_PI_2)),
                0.0,
                1e-12,
                "psi_p",
            );
        }
    }
}

#[test]
fn helix_closed_form() {
    let (r, c) = (8.0, 1.5);
    let l2 = r * r + c * c;
    for cw in [true, false] {
        let p = Path::new(Shape::Helix {
            center: v(0.0, 1.0, 2.0),
            radius: r,
            climb: c,
            phase0: -0.3,
            clockwise: cw,
        })
        .unwrap();
        let sg = if cw { 1.0 } else { -1.0 };
        for w in [0.0, 2.0, 33.0] {
            let f = p.frame(w);
            check_formulas(&f);
            check_orthonormal(&f);
            check_fd(&p, w);
            close(f.speed, 1.0, 1e-12, "unit speed");
            close(f.kappa, r / l2, 1e-12, "kappa = R/(R^2+c^2)");
            close(f.torsion, sg * c / l2, 1e-12, "torsion = c/(R^2+c^2)");
            close(f.p.z, 2.0 + c * w / l2.sqrt(), 1e-12, "z = climb * angle");
            close(f.theta_p, -(c / l2.sqrt()).asin(), 1e-12, "theta_p (descending)");
            close(
                f.kappa_h,
                sg / l2.sqrt(),
                1e-12,
                "kappa_h = dpsi/ds = +-1/sqrt(R^2+c^2)",
            );
        }
    }
}

#[test]
fn spline_through_waypoints_and_c2() {
    let wps = parse_waypoints("0,0,0; 10,2,0; 15,12,-1; 5,20,-2; 0,25,0").unwrap();
    let p = Path::new(Shape::Spline { waypoints: wps.clone() }).unwrap();
    for (i, q) in wps.iter().enumerate() {
        close_v(&p.frame(i as f64).p, q, 1e-12, "through waypoint");
    }
    // natural ends
    close_v(&p.frame(0.0).d2, &Vector3::zeros(), 1e-12, "natural start");
    close_v(&p.frame(4.0).d2, &Vector3::zeros(), 1e-12, "natural end");
    // C^2 at every knot, including the linear extensions
    for k in 0..wps.len() {
        let e = 1e-9;
        let (a, b) = (p.frame(k as f64 - e), p.frame(k as f64 + e));
        close_v(&a.p, &b.p, 1e-7, "C0");
        close_v(&a.d1, &b.d1, 1e-7, "C1");
        close_v(&a.d2, &b.d2, 1e-7, "C2");
    }
    for w in [0.2, 0.5, 1.7, 2.5, 3.1, 3.9, -1.0, 5.5] {
        let f = p.frame(w);
        check_formulas(&f);
        check_orthonormal(&f);
        if (0.0..=4.0).contains(&(w - 1e-4)) && (0.0..=4.0).contains(&(w + 1e-4)) {
            check_fd(&p, w);
        }
    }
    // two waypoints: a straight segment
    let p = Path::new(Shape::Spline {
        waypoints: vec![v(0.0, 0.0, 0.0), v(3.0, 4.0, 0.0)],
    })
    .unwrap();
    let f = p.frame(0.5);
    close_v(&f.p, &v(1.5, 2.0, 0.0), 1e-12, "two-point spline");
    close(f.speed, 5.0, 1e-12, "speed");
    close(f.kappa, 0.0, 0.0, "kappa");
}

#[test]
fn validation_errors() {
    assert!(
        Path::new(Shape::Line {
            origin: v(0.0, 0.0, 0.0),
            direction: v(0.0, 0.0, 0.0)
        })
        .is_err()
    );
    assert!(
        Path::new(Shape::Circle {
            center: v(0.0, 0.0, 0.0),
            radius: 0.0,
            phase0: 0.0,
            clockwise: true
        })
        .is_err()
    );
    assert!(
        Path::new(Shape::Helix {
            center: v(0.0, 0.0, 0.0),
            radius: -1.0,
            climb: 1.0,
            phase0: 0.0,
            clockwise: true
        })
        .is_err()
    );
    assert!(
        Path::new(Shape::Spline {
            waypoints: vec![v(0.0, 0.0, 0.0)]
        })
        .is_err()
    );
    assert!(
        Path::new(Shape::Spline {
            waypoints: vec![v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0)]
        })
        .is_err()
    );
    assert!(parse_waypoints("1,2; 3,4,5").is_err());
    assert_eq!(
        parse_waypoints(" 1,2,3 ;4, 5,6; ").unwrap(),
        vec![v(1.0, 2.0, 3.0), v(4.0, 5.0, 6.0)]
    );
}

#[test]
fn params_block_parses_every_shape() {
    let vrs = crate::vr::PATH;
    let vars = vrs.variables();
    let names: Vec<&str> = vars.iter().map(|x| x.name.as_str()).collect();
    for n in [
        "path_shape",
        "path_origin[1]",
        "path_origin[3]",
        "path_direction[2]",
        "path_radius",
        "path_climb",
        "path_phase0",
        "path_clockwise",
        "path_waypoints",
    ] {
        assert!(names.contains(&n), "{n} missing");
    }
    let mut s = Store {
        real: vec![0.0; 9],
        integer: vec![1],
        boolean: vec![true],
        string: vec![String::new()],
    };
    for var in &vars {
        match &var.start {
            fmu_export::Value::Real(x) => s.real[var.vr as usize] = *x,
            fmu_export::Value::Integer(x) => s.integer[var.vr as usize] = *x,
            fmu_export::Value::Boolean(x) => s.boolean[var.vr as usize] = *x,
            fmu_export::Value::String(x) => s.string[var.vr as usize] = x.clone(),
        }
    }
    for k in 0..4 {
        s.integer[0] = k;
        assert!(vrs.parse(&s).is_ok(), "default shape {k} invalid");
    }
    s.integer[0] = 1;
    s.real[6] = 0.0;
    assert!(vrs.parse(&s).unwrap_err().contains("radius"));
    s.integer[0] = 9;
    assert!(vrs.parse(&s).unwrap_err().contains("path_shape"));
}

mod fmu {
    use crate::{PathModel, vr};
    use fmu_export::local::Local;

    fn run(set: impl FnOnce(&mut fmu_export::Store), u_p: f64, h: f64, n: usize) -> Local<PathModel> {
        let mut m = Local::<PathModel>::new(|s| {
            set(s);
            s.real[vr::U_P as usize] = u_p;
        })
        .unwrap();
        for _ in 0..n {
            m.step(h).unwrap();
        }
        m
    }

    /// Arc length of the path between two parameters (composite Simpson on the speed).
    fn arc(m: &Local<PathModel>, a: f64, b: f64) -> f64 {
        let path = vr::PATH.parse(&m.store).unwrap();
        let k = 2000;
        let h = (b - a) / k as f64;
        (0..=k)
            .map(|i| {
                let c = if i == 0 || i == k {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                c * path.speed(a + i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0
    }

    #[test]
    fn arc_length_travelled_is_u_p_times_t() {
        let (u_p, h, n) = (1.7, 0.05, 400); // 20 s
        for shape in 0..4 {
            let m = run(|s| s.integer[vr::PATH.shape as usize] = shape, u_p, h, n);
            let w = m.get("varpi");
            let s = arc(&m, 0.0, w);
            assert!(
                (s - u_p * 20.0).abs() < 1e-6,
                "shape {shape}: arc {s} vs {}",
                u_p * 20.0
            );
            let sp = m.get("speed");
            assert!((m.get("varpi_dot") * sp - u_p).abs() < 1e-12, "varpi_dot");
        }
    }

    #[test]
    fn circle_varpi_closed_form_and_outputs() {
        let r = 15.0;
        let (u_p, h, n) = (0.8, 0.1, 250);
        let m = run(
            |s| {
                s.integer[vr::PATH.shape as usize] = 1;
                s.real[vr::PATH.radius as usize] = r;
                s.real[vr::VARPI0 as usize] = 2.0;
            },
            u_p,
            h,
            n,
        );
        let t = h * n as f64;
        let w = m.get("varpi");
        assert!((w - (2.0 + u_p * t)).abs() < 1e-9, "varpi {w}");
        let th = w / r; // clockwise, phase0 = 0
        assert!((m.get("p_d[1]") - r * th.cos()).abs() < 1e-9);
        assert!((m.get("p_d[2]") - r * th.sin()).abs() < 1e-9);
        assert!((m.get("kappa") - 1.0 / r).abs() < 1e-12);
        assert!((m.get("kappa_h") - 1.0 / r).abs() < 1e-12);
        let psi = (th + std::f64::consts::FRAC_PI_2 + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        assert!((m.get("psi_p") - psi).abs() < 1e-9, "psi_p");
    }

    #[test]
    fn bad_parameters_are_errors() {
        let e = Local::<PathModel>::new(|s| s.real[vr::PATH.radius as usize] = -1.0).unwrap_err();
        assert!(e.to_string().contains("radius"), "{e}");
        let e = Local::<PathModel>::new(|s| {
            s.integer[vr::PATH.shape as usize] = 3;
            s.string[vr::PATH.waypoints as usize] = "1,2,3".into();
        })
        .unwrap_err();
        assert!(e.to_string().contains("waypoints"), "{e}");
    }
}

#[test]
fn path_fmu_feedthrough_declarations_match() {
    for shape in 0..4 {
        let mut m = fmu_export::local::Local::<crate::PathModel>::new(|s| {
            s.integer[crate::vr::PATH.shape as usize] = shape;
            s.real[crate::vr::U_P as usize] = 0.7;
        })
        .unwrap();
        m.step(0.3).unwrap();
        m.check_feedthrough(&[]);
    }
}
