//! Workspace estimates against closed-form volumes and areas of classic arms.

use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::workspace::{self, Method, Options, RangeOverride, Workspace};
use fwdkin::Model;
use std::f64::consts::{FRAC_PI_2, PI};

/// PPP with orthogonal axes z, y, −x: a box of the three ranges.
fn cartesian() -> Model {
    DhTable::new(
        "ppp",
        Convention::Standard,
        vec![
            DhRow::prismatic(0.0, 0.0, -FRAC_PI_2).with_limits(0.0, 0.5),
            DhRow::prismatic(-FRAC_PI_2, 0.0, FRAC_PI_2).with_limits(0.0, 0.4),
            DhRow::prismatic(0.0, 0.0, 0.0).with_limits(0.0, 0.3),
        ],
    )
    .to_model()
    .unwrap()
}

/// RPP: rotation about z, height along z, radius along a horizontal axis.
fn cylindrical(theta: (f64, f64), h: f64, r: (f64, f64)) -> Model {
    DhTable::new(
        "rpp",
        Convention::Standard,
        vec![
            DhRow::revolute(0.0, 0.0, 0.0).with_limits(theta.0, theta.1),
            DhRow::prismatic(0.0, 0.0, -FRAC_PI_2).with_limits(0.0, h),
            DhRow::prismatic(0.0, 0.0, 0.0).with_limits(r.0, r.1),
        ],
    )
    .to_model()
    .unwrap()
}

/// RRP: azimuth about z, polar angle from +z, radius.
fn spherical(r: (f64, f64)) -> Model {
    DhTable::new(
        "rrp",
        Convention::Standard,
        vec![
            DhRow::revolute(0.0, 0.0, -FRAC_PI_2).with_limits(-PI, PI),
            DhRow::revolute(0.0, 0.0, FRAC_PI_2).with_limits(0.0, PI),
            DhRow::prismatic(0.0, 0.0, 0.0).with_limits(r.0, r.1),
        ],
    )
    .to_model()
    .unwrap()
}

/// Planar 2R without limits.
fn planar2r(a1: f64, a2: f64) -> Model {
    DhTable::new(
        "2r",
        Convention::Standard,
        vec![DhRow::revolute(0.0, a1, 0.0), DhRow::revolute(0.0, a2, 0.0)],
    )
    .to_model()
    .unwrap()
}

fn run(model: &Model, method: Method, samples: u64, ranges: &[&str]) -> Workspace {
    let options = Options {
        method,
        samples,
        seed: 42,
        ranges: ranges
            .iter()
            .map(|r| RangeOverride::parse(r).unwrap())
            .collect(),
        ..Options::default()
    };
    workspace::sample(model, &options, None).unwrap()
}

/// Prints the estimate, checks that the error estimate covers the actual
/// error (within twice the estimate), and returns the relative error.
fn report(name: &str, w: &Workspace, exact: f64) -> f64 {
    let (v, e) = match &w.size {
        workspace::Size::Volume { m3, error } => (*m3, *error),
        workspace::Size::Area { m2, error, .. } => (*m2, *error),
    };
    let rel = (v - exact) / exact;
    eprintln!(
        "{name}: {} samples {}: {v:.5} ± {e:.5} exact {exact:.5} rel {rel:+.4} cells {} faces {} h {:?}",
        w.samples, w.method, w.occupied_cells, w.boundary_faces, w.cell
    );
    assert!(
        (v - exact).abs() <= 2.0 * e,
        "{name}: error estimate {e} below actual {}",
        v - exact
    );
    rel
}

#[test]
fn cartesian_arm_volume_is_its_box() {
    let exact = 0.5 * 0.4 * 0.3;
    for method in [Method::Random, Method::Sobol, Method::Grid] {
        let w = run(&cartesian(), method, 200_000, &[]);
        let rel = report("box", &w, exact);
        assert!(w.size.volume().is_some());
        assert!(rel.abs() < 0.03, "{method}: {rel}");
        for a in 0..3 {
            let ext = w.bbox_max[a] - w.bbox_min[a];
            assert!(
                [0.5, 0.4, 0.3].iter().any(|e| (ext - e).abs() < 0.01),
                "{ext}"
            );
        }
    }
}

#[test]
fn cylindrical_arm_volume_is_an_annular_sector() {
    let (dt, h, r0, r1) = (1.5 * PI, 0.5, 0.2, 0.6);
    let exact = dt / 2.0 * (r1 * r1 - r0 * r0) * h;
    for method in [Method::Random, Method::Sobol] {
        let w = run(&cylindrical((0.0, dt), h, (r0, r1)), method, 200_000, &[]);
        let rel = report("cylinder", &w, exact);
        assert!(rel.abs() < 0.03, "{method}: {rel}");
        assert!((w.max_reach - (r1 * r1 + h * h).sqrt()).abs() < 0.01);
    }
}

#[test]
fn full_turn_planar_2r_area_is_an_annulus() {
    let (a1, a2) = (1.0, 0.6);
    let exact = PI * ((a1 + a2) * (a1 + a2) - (a1 - a2) * (a1 - a2));
    for method in [Method::Random, Method::Sobol, Method::Grid] {
        let w = run(
            &planar2r(a1, a2),
            method,
            200_000,
            &["q1=-180deg:180deg", "q2=-180deg:180deg"],
        );
        let rel = report("annulus", &w, exact);
        let workspace::Size::Area { normal, .. } = w.size else {
            panic!("a planar arm has an area: {:?}", w.size)
        };
        assert!((normal[2].abs() - 1.0).abs() < 1e-9);
        assert!(rel.abs() < 0.03, "{method}: {rel}");
        assert!((w.max_reach - 1.6).abs() < 1e-3);
    }
}

#[test]
fn limited_planar_2r_area_is_the_integral_of_its_jacobian() {
    // |det J| = a1·a2·|sin q2|; for q2 in (0, π) and Δq1 < 2π the map is
    // one-to-one, so the area is Δq1·a1·a2·(cos q2min − cos q2max).
    let (a1, a2) = (1.0, 0.6);
    let exact = 2.5 * a1 * a2 * (0.3f64.cos() - 2.6f64.cos());
    for method in [Method::Random, Method::Sobol] {
        let w = run(
            &planar2r(a1, a2),
            method,
            200_000,
            &["q1=-1:1.5", "q2=0.3:2.6"],
        );
        let rel = report("2r limits", &w, exact);
        assert!(w.size.area().is_some());
        assert!(rel.abs() < 0.03, "{method}: {rel}");
    }
}

#[test]
fn spherical_arm_volume_is_a_shell() {
    let (r0, r1) = (0.3, 0.8);
    let exact = 4.0 / 3.0 * PI * (r1 * r1 * r1 - r0 * r0 * r0);
    for method in [Method::Random, Method::Sobol] {
        let w = run(&spherical((r0, r1)), method, 300_000, &[]);
        let rel = report("shell", &w, exact);
        assert!(rel.abs() < 0.03, "{method}: {rel}");
    }
}

fn sample_with_threads(threads: usize, method: Method) -> Workspace {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| run(&spherical((0.3, 0.8)), method, 50_000, &[]))
}

#[test]
fn results_are_identical_on_one_and_two_threads() {
    for method in [Method::Random, Method::Sobol, Method::Grid] {
        let one = sample_with_threads(1, method);
        let two = sample_with_threads(2, method);
        // Byte-identical: compare the printed f64 bits too.
        assert_eq!(format!("{one:?}"), format!("{two:?}"));
        assert_eq!(one, two);
    }
}

#[test]
fn seed_changes_random_samples_but_not_the_grid() {
    let m = spherical((0.3, 0.8));
    let at = |seed, method| {
        let o = Options {
            method,
            samples: 20_000,
            seed,
            ..Options::default()
        };
        workspace::sample(&m, &o, None).unwrap()
    };
    assert_ne!(
        at(1, Method::Random).bbox_min,
        at(2, Method::Random).bbox_min
    );
    assert_eq!(at(1, Method::Grid).bbox_min, at(2, Method::Grid).bbox_min);
}

#[test]
fn unlimited_joint_without_range_is_an_error() {
    let o = Options {
        samples: 1000,
        ..Options::default()
    };
    let e = workspace::sample(&planar2r(1.0, 1.0), &o, None)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "joint 'q1' (revolute) has no limits: give it a range");
}

#[test]
fn unknown_frame_is_an_error_naming_it() {
    let o = Options {
        frame: Some("flange".into()),
        samples: 1000,
        ..Options::default()
    };
    let e = workspace::sample(&cartesian(), &o, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("unknown frame 'flange' (frames: link0,"),
        "{e}"
    );
}

#[test]
fn observer_sees_every_sample_once() {
    use std::sync::atomic::{AtomicU64, Ordering};
    let seen = AtomicU64::new(0);
    let sum = AtomicU64::new(0);
    let obs = |c: &workspace::Chunk<'_>| {
        assert_eq!(c.q.len(), c.positions.len() * c.dof);
        seen.fetch_add(c.positions.len() as u64, Ordering::Relaxed);
        sum.fetch_add(c.first, Ordering::Relaxed);
    };
    let o = Options {
        samples: 10_000,
        ..Options::default()
    };
    let w = workspace::sample(&cartesian(), &o, Some(&obs)).unwrap();
    assert_eq!(seen.into_inner(), w.samples);
    // Chunks start at 0, 4096, 8192.
    assert_eq!(sum.into_inner(), 4096 + 8192);
}

#[test]
fn a_point_workspace_has_zero_area() {
    let m = DhTable::new(
        "fixed",
        Convention::Standard,
        vec![DhRow::revolute(0.0, 0.0, 0.0).with_limits(0.0, 1.0)],
    )
    .to_model()
    .unwrap();
    let w = workspace::sample(
        &m,
        &Options {
            samples: 1000,
            ..Options::default()
        },
        None,
    )
    .unwrap();
    assert_eq!(w.size.area(), Some(0.0));
    assert_eq!(w.max_reach, 0.0);
}
