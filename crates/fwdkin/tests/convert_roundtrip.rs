//! Every model converted to DH, modified DH, POE and ETS and back: the
//! converted model's tool pose equals the original chain's end pose.

mod support;

use fwdkin::derive::{DeriveOptions, SerialChain};
use fwdkin::export::{dh, ets, poe};
use fwdkin::frontend::dh::Convention;
use fwdkin::frontend::model_file::load_str;
use fwdkin::{JointType, Model};
use std::f64::consts::FRAC_PI_2;

/// Largest difference between the original end pose and the converted
/// model's `tool` over 30 random configurations (and q = 0); the converted
/// model's variables are the chain's joints in chain order.
fn max_diff(original: &Model, chain: &SerialChain, converted: &Model) -> f64 {
    assert_eq!(converted.dof(), chain.joints.len());
    let mut rng = support::Rng::new(11);
    let mut worst: f64 = 0.0;
    for case in 0..31 {
        let mut q = rng.config(original);
        if case == 0 {
            q.iter_mut().for_each(|v| *v = 0.0);
        }
        let qc: Vec<f64> = chain
            .joints
            .iter()
            .map(|j| q[original.variable_id(&j.name).unwrap().index()])
            .collect();
        let a = original.frame_pose(&q, &chain.end).unwrap();
        let b = converted.frame_pose(&qc, "tool").unwrap();
        worst = worst.max(a.max_abs_diff(&b));
    }
    worst
}

/// Converts the chain to every description and checks each against the original.
fn check_all_conversions(original: &Model, end: Option<&str>, what: &str) {
    let chain = SerialChain::extract(original, end).unwrap();
    let opts = DeriveOptions::default();
    let toml = |text: &str, via: &str| {
        let m = load_str(text, "converted.toml")
            .unwrap_or_else(|e| panic!("{what} as {via} does not load back: {e}\n{text}"));
        let d = max_diff(original, &chain, &m);
        assert!(d < 1e-9, "{what} as a {via} model file: {d:e}\n{text}");
        m
    };
    for conv in [Convention::Standard, Convention::Modified] {
        let t = chain.dh(conv, &opts).unwrap().table;
        let d = max_diff(original, &chain, &t.to_model().unwrap());
        assert!(d < 1e-9, "{what} {conv:?}: {d:e}");
        if conv == Convention::Standard {
            // Frame n sits at the end frame's origin: the tool only turns.
            let p = t.tool.value.translation;
            assert!(p.iter().all(|x| x.abs() < 1e-9), "{what}: tool {p:?}");
        }
        let back = toml(&dh::to_toml(&t), &format!("{conv:?} DH"));
        let names: Vec<String> = chain.joints.iter().map(|j| j.name.clone()).collect();
        assert_eq!(back.variable_names(), names, "{what}: names kept");
        for (v, j) in back.variables().iter().zip(&chain.joints) {
            assert_eq!(v.limits, j.limits, "{what}: limits kept");
        }
    }
    let poe_chain = poe::from_chain(&chain);
    let p = poe_chain.to_model().unwrap();
    let d = max_diff(original, &chain, &p);
    assert!(d < 1e-9, "{what} POE: {d:e}");
    toml(&poe::to_toml(&poe_chain), "POE");
    let e = ets::ets_chain(&chain).unwrap().to_model().unwrap();
    let d = max_diff(original, &chain, &e);
    assert!(d < 1e-9, "{what} ETS: {d:e}\n{}", ets::to_ets(&chain));
    toml(&ets::to_toml(&chain), "ETS");
    // And back: DH derived from the POE and ETS forms still reproduces the original.
    for (via, m) in [("POE", &p), ("ETS", &e)] {
        let c2 = SerialChain::extract(m, None).unwrap();
        for conv in [Convention::Standard, Convention::Modified] {
            let t = c2.dh(conv, &opts).unwrap().table;
            let d = max_diff(original, &chain, &t.to_model().unwrap());
            assert!(d < 1e-9, "{what} via {via} to {conv:?}: {d:e}");
        }
    }
}

#[test]
fn every_builtin_converts_to_dh_mdh_poe_ets_and_back() {
    for name in fwdkin::builtin::names() {
        let m = fwdkin::builtin::load(&name).unwrap();
        check_all_conversions(&m, None, &name);
    }
}

#[test]
fn puma560_from_its_poe_ets_and_urdf_forms_gives_the_textbook_table() {
    let puma = fwdkin::builtin::load("puma560").unwrap();
    let chain = SerialChain::extract(&puma, None).unwrap();
    let from_poe = poe::from_chain(&chain).to_model().unwrap();
    let from_ets = ets::ets_chain(&chain).unwrap().to_model().unwrap();
    let urdf_text = fwdkin::export::urdf::to_urdf(&puma).unwrap().text;
    let from_urdf = fwdkin::frontend::urdf::load_str(&urdf_text, None).unwrap();
    for m in [from_poe, from_ets, from_urdf] {
        let t = SerialChain::extract(&m, None)
            .unwrap()
            .dh(Convention::Standard, &DeriveOptions::default())
            .unwrap()
            .table;
        for r in &t.rows {
            assert_eq!(r.joint_type, JointType::Revolute);
        }
        support::models::assert_dh_params(&t, &support::models::PUMA560_TEXTBOOK_DH);
    }
}

#[test]
fn ets_export_turns_general_axes_onto_z_exactly() {
    let m = fwdkin::builtin::load("rhino").unwrap();
    let chain = SerialChain::extract(&m, None).unwrap();
    let s = ets::to_ets(&chain);
    // Rhino: h = y, z, -x, -x, -x, y; p01 = y, p12 = 0, p23 = z, p34 = p45 = y, p56 = 0.
    assert_eq!(
        s,
        "Ty(1) Ty(q1) Rz(q2) Tz(1) Rx(-q3) Ty(1) Rx(-q4) Ty(1) Rx(-q5) Ry(q6)"
    );
    // General axes get Rz(φ) Ry(ψ) before the joint; the chain still matches.
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    };
    let axes = vec![
        unit([0.3, -0.5, 0.8]),
        unit([0.0, 1.0, 1.0]),
        unit([-1.0, 0.2, 0.0]),
        [0.0, 0.0, -1.0],
    ];
    let offsets = vec![
        [0.1, 0.0, 0.3],
        [0.0, 0.2, 0.1],
        [0.4, 0.0, -0.1],
        [0.0, 0.3, 0.0],
        [0.05, 0.0, 0.1],
    ];
    use JointType::{Prismatic as P, Revolute as R};
    let m = fwdkin::frontend::poe::PoeChain::new("general", axes, offsets, vec![R, P, R, R])
        .to_model()
        .unwrap();
    let s = ets::to_ets(&SerialChain::extract(&m, None).unwrap());
    assert!(s.contains("Tz(q2)") && s.contains("Rz(-q4)"), "{s}");
    check_all_conversions(&m, None, "general axes");
}

/// The converted chains' tool poses against the reference poses of the end
/// link (computed with Pinocchio), at the reference's 50 configurations.
fn check_against_reference(robot: &str, end: &str, converted: &Model, what: &str) {
    let r = support::reference(&format!("{robot}.json"));
    let mut worst: f64 = 0.0;
    for case in r["cases"].as_array().unwrap() {
        let q: Vec<f64> = converted
            .variable_names()
            .iter()
            .map(|n| case["q"][n.as_str()].as_f64().unwrap())
            .collect();
        let got = converted.frame_pose(&q, "tool").unwrap();
        worst = worst.max(got.max_abs_diff(&support::pose(&case["poses"][end])));
    }
    assert!(worst < 1e-9, "{robot} to {end} as {what}: {worst:e}");
}

const URDF_CHAINS: [(&str, &str); 12] = [
    ("ur5", "tool0"),
    ("ur5", "ee_link"),
    ("panda", "panda_hand_tcp"),
    ("panda", "panda_link8"),
    ("panda", "panda_leftfinger"),
    ("iiwa14", "tool0"),
    ("kinova_j2s6s200", "j2s6s200_end_effector"),
    ("kinova_j2s6s200", "j2s6s200_link_finger_tip_1"),
    ("solo12", "FL_FOOT"),
    ("solo12", "FR_FOOT"),
    ("solo12", "HL_FOOT"),
    ("solo12", "HR_FOOT"),
];

#[test]
fn urdf_robot_chains_convert_to_every_description_and_match_the_reference() {
    for (robot, end) in URDF_CHAINS {
        let m = support::robot(robot);
        check_all_conversions(&m, Some(end), &format!("{robot} to {end}"));
        let chain = SerialChain::extract(&m, Some(end)).unwrap();
        let opts = DeriveOptions::default();
        for conv in [Convention::Standard, Convention::Modified] {
            let t = chain.dh(conv, &opts).unwrap().table;
            check_against_reference(robot, end, &t.to_model().unwrap(), &format!("{conv:?}"));
        }
        let p = poe::from_chain(&chain).to_model().unwrap();
        check_against_reference(robot, end, &p, "POE");
    }
}

#[test]
fn a_mimic_joint_on_the_chain_is_an_error_that_says_so() {
    let m = support::robot("panda");
    let e = SerialChain::extract(&m, Some("panda_rightfinger"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("'panda_finger_joint2'") && e.contains("mimics 'panda_finger_joint1'"),
        "{e}"
    );
    let e = SerialChain::extract(&support::robot("solo12"), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT"), "{e}");
}

#[test]
fn ur5_urdf_gives_the_familiar_ur5_table() {
    // The URDF's zero pose has the arm stretched along y with shoulder and
    // elbow offsets; the derived table is the UR5's usual one, with the
    // URDF's own lengths (0.089159, 0.425, 0.39225, 0.10915, 0.09465, 0.0823).
    let m = support::robot("ur5");
    let chain = SerialChain::extract(&m, Some("tool0")).unwrap();
    let t = chain
        .dh(Convention::Standard, &DeriveOptions::default())
        .unwrap()
        .table;
    let d: Vec<f64> = t.rows.iter().map(|r| r.d.as_number().unwrap()).collect();
    let a: Vec<f64> = t.rows.iter().map(|r| r.a.as_number().unwrap()).collect();
    let alpha: Vec<f64> = t
        .rows
        .iter()
        .map(|r| r.alpha.as_number().unwrap())
        .collect();
    // The URDF writes π/2 as 1.57079632679 (5e-12 short): lengths come out
    // within 1e-11 of the nominal ones.
    let close = |x: &[f64], y: &[f64]| x.iter().zip(y).all(|(a, b)| (a.abs() - b).abs() < 1e-11);
    assert!(close(&a, &[0.0, 0.425, 0.39225, 0.0, 0.0, 0.0]), "{a:?}");
    assert!(
        close(&d, &[0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823]),
        "{d:?}"
    );
    assert!(
        close(&alpha, &[FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, FRAC_PI_2, 0.0]),
        "{alpha:?}"
    );
    let names: Vec<&str> = t.rows.iter().map(|r| r.name.as_deref().unwrap()).collect();
    assert_eq!(names[0], "shoulder_pan_joint");
}

#[test]
fn panda_urdf_gives_frankas_published_modified_table() {
    // Franka's published Craig parameters (as in Corke's Panda model,
    // tests/data/reference/dh/panda.json): the URDF's geometry gives them back.
    // The one free choice that differs: Corke puts the flange's 0.107 in d7,
    // Craig's rule (d_n = 0 on the last axis) puts it in the tool.
    let m = support::robot("panda");
    let chain = SerialChain::extract(&m, Some("panda_link8")).unwrap();
    let t = chain
        .dh(Convention::Modified, &DeriveOptions::default())
        .unwrap()
        .table;
    let r = support::reference("dh/panda.json");
    for (i, (row, l)) in t
        .rows
        .iter()
        .zip(r["links"].as_array().unwrap())
        .enumerate()
    {
        for (got, key) in [(&row.d, "d"), (&row.a, "a"), (&row.alpha, "alpha")] {
            let want = if i == 6 && key == "d" {
                0.0
            } else {
                l[key].as_f64().unwrap()
            };
            assert!(
                (got.as_number().unwrap() - want).abs() < 1e-12,
                "{:?} {key}: {got} vs {want}",
                row.name
            );
        }
        assert_eq!(row.offset, l["offset"].as_f64().unwrap());
    }
    assert!(
        t.tool
            .value
            .max_abs_diff(&fwdkin::Pose::trans(0.0, 0.0, 0.107))
            < 1e-12
    );
}

#[test]
fn screw_models_convert_and_match_modern_robotics() {
    for file in ["ur5_space", "ur5_body", "rrprrr_space"] {
        let (m, r) = support::models::screw_chain(file);
        check_all_conversions(&m, None, file);
        let chain = SerialChain::extract(&m, None).unwrap();
        let opts = DeriveOptions::default();
        let converted = [
            chain
                .dh(Convention::Standard, &opts)
                .unwrap()
                .table
                .to_model()
                .unwrap(),
            chain
                .dh(Convention::Modified, &opts)
                .unwrap()
                .table
                .to_model()
                .unwrap(),
            poe::from_chain(&chain).to_model().unwrap(),
        ];
        for c in &converted {
            for case in r["cases"].as_array().unwrap() {
                let q = support::floats(&case["q"]);
                let got = c.frame_pose(&q, "tool").unwrap();
                support::assert_pose(&got, &support::pose(&case["T"]), 1e-9, file);
            }
        }
    }
}

#[test]
fn flips_and_offsets_survive_every_conversion() {
    // The table of `examples/models/dh-columns.toml`: a flipped joint with an offset, a prismatic
    // joint with an offset, alpha = 3.14159 (not quite π).
    let text = r#"
name = "scara"
[dh]
joints = [
  { type = "revolute",  theta = 0.0, d = 0.0, a = 1.0, alpha = 0.0, limits = [-2.6, 2.6] },
  { type = "prismatic", theta = 0.0, d = 0.0, a = 0.0, alpha = 0.0, offset = 0.1, limits = [0.0, 0.3] },
  { type = "revolute",  d = 0.2, a = 0.0, alpha = 3.14159, offset = 0.5, flip = true },
]
"#;
    let m = load_str(text, "scara.toml").unwrap();
    check_all_conversions(&m, None, "dh-columns scara");
    let chain = SerialChain::extract(&m, None).unwrap();
    let t = chain
        .dh(Convention::Standard, &DeriveOptions::default())
        .unwrap()
        .table;
    assert!(t.rows[2].flip && !t.rows[0].flip);
    assert!(dh::to_toml(&t).contains("flip = true"));
    assert!(ets::to_ets(&chain).contains("Rz(-q3)"));
}
