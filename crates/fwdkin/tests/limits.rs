//! Hostile and huge inputs, in the library: symbolic expansion
//! stops at its bound and the nested form is right; workspace sampling stops
//! when asked; long chains of frames and parameters load right.

#[path = "support/chains.rs"]
mod chains;

use fwdkin::frontend::model_file::load_str;
use fwdkin::symbolic::{
    forward_kinematics, forward_kinematics_bounded, nested_forward_kinematics, Options, MAX_TERMS,
};
use std::sync::atomic::AtomicBool;

/// A general DH chain of `n` revolute joints (alternating skew twists).
fn dh_chain(n: usize) -> fwdkin::Model {
    load_str(&chains::skew_dh_chain_toml(n), "chain.toml").unwrap()
}

/// The textbook DH product `Π Rz(θi) Tz(d) Tx(a) Rx(αi)`, written out here
/// independently of fwdkin.
fn dh_product(q: &[f64]) -> [[f64; 4]; 4] {
    let mut t = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for (i, &th) in q.iter().enumerate() {
        let al: f64 = if i % 2 == 1 {
            std::f64::consts::FRAC_PI_2
        } else {
            0.7
        };
        let (st, ct, sa, ca) = (th.sin(), th.cos(), al.sin(), al.cos());
        let a = [
            [ct, -st * ca, st * sa, 0.3 * ct],
            [st, ct * ca, -ct * sa, 0.3 * st],
            [0.0, sa, ca, 0.1],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let mut n = [[0.0; 4]; 4];
        for r in 0..4 {
            for c in 0..4 {
                n[r][c] = (0..4).map(|k| t[r][k] * a[k][c]).sum();
            }
        }
        t = n;
    }
    t
}

#[test]
fn symbolic_of_a_20_joint_dh_chain_stops_at_the_bound_in_bounded_time() {
    let model = dh_chain(20);
    let start = std::time::Instant::now();
    let e = forward_kinematics(&model, "tool", &Options::default()).unwrap_err();
    assert!(start.elapsed().as_secs() < 30, "{:?}", start.elapsed());
    let e = e.to_string();
    assert!(e.contains(&format!("over the bound of {MAX_TERMS}")), "{e}");
    assert!(e.contains("fwdkin symbolic --nested"), "{e}");
    // A small chain stays within any reasonable bound and expands as before.
    let small = dh_chain(3);
    assert!(forward_kinematics_bounded(&small, "tool", &Options::default(), 1000).is_ok());
    let e = forward_kinematics_bounded(&small, "tool", &Options::default(), 1).unwrap_err();
    assert!(e.to_string().contains("over the bound of 1"), "{e}");
}

#[test]
fn nested_form_of_a_20_joint_chain_matches_the_textbook_product() {
    let model = dh_chain(20);
    let nested = nested_forward_kinematics(&model, "tool", &Options::default()).unwrap();
    assert_eq!(nested.factors.len(), 22, "base, 20 joints, placement");
    for k in 0..5 {
        let q: Vec<f64> = (0..20)
            .map(|i| ((i * 7 + k * 13) % 17) as f64 * 0.37 - 2.9)
            .collect();
        let got = nested.eval(&q, &Default::default()).unwrap();
        let want = dh_product(&q);
        for r in 0..4 {
            for c in 0..4 {
                assert!(
                    (got[r][c] - want[r][c]).abs() < 1e-12,
                    "({r},{c}) {} vs {}",
                    got[r][c],
                    want[r][c]
                );
            }
        }
    }
    let text = nested.to_text();
    assert!(text.contains("T1 = T0 · A1   (joint q1)"), "{text}");
    assert!(
        text.len() < 20_000,
        "linear in the joints: {} bytes",
        text.len()
    );
}

#[test]
fn nested_form_refuses_paths_past_its_joint_bound() {
    let ets: Vec<String> = (0..fwdkin::symbolic::MAX_NESTED_JOINTS + 1)
        .map(|i| format!("Rz(q{i}) Tx(0.01)"))
        .collect();
    let model = load_str(&format!("ets = \"{}\"\n", ets.join(" ")), "long.toml").unwrap();
    let e = nested_forward_kinematics(&model, "tool", &Options::default()).unwrap_err();
    assert!(e.to_string().contains("supports up to 1000 joints"), "{e}");
    // The expanded form of the same 10³-joint planar chain (quadratic in
    // size) stops at its bound in bounded time.
    let start = std::time::Instant::now();
    let e = forward_kinematics(&model, "tool", &Options::default()).unwrap_err();
    assert!(e.to_string().contains("over the bound of"), "{e}");
    assert!(start.elapsed().as_secs() < 30, "{:?}", start.elapsed());
}

#[test]
fn workspace_sampling_stops_between_waves_when_asked() {
    let model = fwdkin::builtin::load("puma560").unwrap();
    let options = fwdkin::workspace::Options {
        samples: 1_000_000_000,
        ..Default::default()
    };
    let stop = AtomicBool::new(true);
    // "after 0 of": no wave ran. (No wall-clock bound here: on a loaded
    // 2-core machine the model load alone passed 10 s; time is the benches'.)
    let e = fwdkin::workspace::sample_until(&model, &options, None, &stop).unwrap_err();
    assert_eq!(e.to_string(), "interrupted after 0 of 1000000000 samples");
}

#[test]
fn workspace_in_waves_is_the_same_as_before_for_any_count() {
    // 3 waves and a partial chunk: the measure of a 2R arm's annulus
    // (a1 = a2 = 1, q2 within ±π) is the disc of radius 2: area 4π.
    let model = fwdkin::builtin::load("planar2r").unwrap();
    let ranges = ["q1=-3.1416:3.1416", "q2=-3.1416:3.1416"]
        .map(|r| fwdkin::workspace::RangeOverride::parse(r).unwrap())
        .to_vec();
    let n = 3 * fwdkin::workspace::WAVE_CHUNKS * fwdkin::workspace::CHUNK as u64 + 1234;
    let options = fwdkin::workspace::Options {
        samples: n,
        ranges,
        ..Default::default()
    };
    let w = fwdkin::workspace::sample(&model, &options, None).unwrap();
    assert_eq!(w.samples, n);
    let area = w.size.area().unwrap();
    let exact = 4.0 * std::f64::consts::PI;
    assert!((area - exact).abs() < 0.01 * exact, "{area}");
    assert!((w.max_reach - 2.0).abs() < 1e-3);
}

#[test]
fn chained_frames_past_the_fold_are_where_the_chain_puts_them() {
    // 500 frames, alternately turned 0.01 rad about z and moved 1 cm along x:
    // the folded placements must give the same pose as composing them by hand.
    let mut text = String::from("ets = \"Rz(q1) Tx(1)\"\n");
    let mut parent = "tool".to_string();
    for i in 0..500 {
        text.push_str(&format!(
            "[[frames]]\nname = \"f{i}\"\nparent = \"{parent}\"\nxyz = [0.01, 0, 0]\nrpy = [0, 0, 0.01]\n"
        ));
        parent = format!("f{i}");
    }
    let model = load_str(&text, "frames.toml").unwrap();
    let q1: f64 = 0.3;
    let p = model.frame_pose(&[q1], "f499").unwrap();
    // By hand: the tool at (cos q1, sin q1) heading q1, then 500 × (step 0.01, turn 0.01).
    let (mut x, mut y, mut heading) = (q1.cos(), q1.sin(), q1);
    for _ in 0..500 {
        x += 0.01 * heading.cos();
        y += 0.01 * heading.sin();
        heading += 0.01;
    }
    assert!(
        (p.translation[0] - x).abs() < 1e-12,
        "{} vs {x}",
        p.translation[0]
    );
    assert!(
        (p.translation[1] - y).abs() < 1e-12,
        "{} vs {y}",
        p.translation[1]
    );
    assert!((p.rotation[1][0] - heading.sin()).abs() < 1e-12);
}

#[test]
fn params_chain_is_valued_in_dependency_order() {
    // z = y + 1, y = x + 1, ..., a = 1: every name before the ones it uses.
    let names: Vec<String> = (0..2000).map(|i| format!("p{:04}", i)).collect();
    let mut text = String::from("ets = \"Rz(q1) Tx(l)\"\n[params]\nl = \"p0000 / 1000\"\n");
    for w in names.windows(2) {
        text.push_str(&format!("{} = \"{} + 1\"\n", w[0], w[1]));
    }
    text.push_str(&format!("{} = 1\n", names[names.len() - 1]));
    let model = load_str(&text, "params.toml").unwrap();
    let p = model.frame_pose(&[0.0], "tool").unwrap();
    assert!(
        (p.translation[0] - 2.0).abs() < 1e-12,
        "{}",
        p.translation[0]
    );
}

/// A TOML model with `n` frames, each on the one before.
fn chained_frames(n: usize) -> String {
    let mut text = String::from("ets = \"Rz(q1) Tx(1)\"\n");
    let mut parent = "tool".to_string();
    for i in 0..n {
        text.push_str(&format!(
            "[[frames]]\nname = \"f{i}\"\nparent = \"{parent}\"\nxyz = [0.001, 0, 0]\n"
        ));
        parent = format!("f{i}");
    }
    text
}

#[test]
fn chained_frames_load_in_linear_time_not_quadratic() {
    // The loader asked `frame_id(name).is_ok()` per frame, and a miss built
    // the list of every known name: 10⁴ chained frames took 4 s. The ratio
    // of two sizes 10× apart tells linear (≈10) from quadratic (≈100).
    let time = |n: usize| {
        let text = chained_frames(n);
        let start = std::time::Instant::now();
        let m = fwdkin::frontend::model_file::load_str(&text, "frames.toml").unwrap();
        let t = start.elapsed().as_secs_f64();
        let last = m
            .frame_pose(&[0.0], format!("f{}", n - 1).as_str())
            .unwrap();
        // Every frame 1 mm further along x from the tool at x = 1.
        assert!((last.translation[0] - (1.0 + 0.001 * n as f64)).abs() < 1e-9);
        t
    };
    let (small, large) = (time(1_000), time(10_000));
    assert!(large < 40.0 * small.max(1e-4), "{small} s, {large} s");
}

#[test]
fn chained_frames_on_a_dh_table_keep_bounded_placements() {
    // A DH link frame sits off its link's origin, so the loader's fold onto
    // the link did not apply: each frame kept its parent's whole sequence,
    // n² elementary transforms (10⁴ frames: 2 GB, then an abort), and
    // `check` copied the model per frame (4 000 frames: six minutes).
    let n = 3_000;
    let mut text = String::from(
        "[dh]\njoints = [{ type = \"revolute\", theta = 0.0, d = 0.1, a = 0.3, alpha = 0.0 }]\n",
    );
    let mut parent = "link1".to_string();
    for i in 0..n {
        text.push_str(&format!(
            "[[frames]]\nname = \"f{i}\"\nparent = \"{parent}\"\nxyz = [0.001, 0, 0]\n"
        ));
        parent = format!("f{i}");
    }
    let m = load_str(&text, "frames.toml").unwrap();
    let longest = m
        .frames()
        .iter()
        .map(|f| f.placement.sequence.len())
        .max()
        .unwrap();
    assert!(
        longest <= 100,
        "a placement of {longest} elementary transforms"
    );
    // link1 at a = 0.3 along x (q1 = 0), then n steps of 1 mm.
    let last = m
        .frame_pose(&[0.0], format!("f{}", n - 1).as_str())
        .unwrap();
    assert!((last.translation[0] - (0.3 + 0.001 * n as f64)).abs() < 1e-9);
    assert!((last.translation[2] - 0.1).abs() < 1e-12);
    assert!(fwdkin::frontend::model_file::check_str(&text, "frames.toml").is_empty());
}
