//! `fwdkin explain`: the lecture's worked examples step by step, the DH
//! arms against Corke's toolbox references, answer checks, escaping.
#![allow(clippy::needless_range_loop)] // matrices indexed (row, column) as written

use fwdkin::explain::{check, explain, Difference, Explanation, Format, Options, Verdict};
use fwdkin::symbolic::{forward_kinematics, SymExpr, SymbolicFk};
use fwdkin::Model;
use serde_json::Value;

fn load(name: &str) -> Model {
    fwdkin::builtin::load(name).unwrap()
}

fn derivation(model: &Model) -> Explanation {
    explain(model, "tool", &Options::default()).unwrap()
}

/// Asserts that step `label` is the textbook's matrix (rows of expressions
/// in the output's notation), term by term.
fn assert_step(ex: &Explanation, label: &str, textbook: &[&[&str]]) {
    let got = ex
        .matrix(label)
        .unwrap_or_else(|| panic!("no step {label}"));
    assert_eq!(got.len(), textbook.len(), "{label}: rows");
    for (i, (row, want)) in got.iter().zip(textbook).enumerate() {
        for (j, (e, w)) in row.iter().zip(*want).enumerate() {
            let w = ex.fk.parse(w).unwrap();
            assert_eq!(
                e,
                &w,
                "{label} ({}, {}) is {}, the textbook has {}",
                i + 1,
                j + 1,
                ex.fk.expr_text(e),
                ex.fk.expr_text(&w)
            );
        }
    }
}

fn reference(path: &str) -> Value {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/reference/");
    serde_json::from_str(&std::fs::read_to_string(format!("{dir}{path}")).unwrap()).unwrap()
}

fn matrix_of(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

fn eval(ex: &Explanation, m: &[Vec<SymExpr>], q: &[f64]) -> Vec<Vec<f64>> {
    let v = ex.fk.symbol_values(q, &Default::default()).unwrap();
    m.iter()
        .map(|r| r.iter().map(|e| e.eval(&v)).collect())
        .collect()
}

#[test]
fn scara_rotational_and_translational_steps_are_the_lectures() {
    let ex = derivation(&load("scara"));
    assert_step(
        &ex,
        "R_01",
        &[&["c1", "-s1", "0"], &["s1", "c1", "0"], &["0", "0", "1"]],
    );
    assert_step(
        &ex,
        "R_02",
        &[
            &["c12", "-s12", "0"],
            &["s12", "c12", "0"],
            &["0", "0", "1"],
        ],
    );
    assert_step(
        &ex,
        "R_04",
        &[
            &["c124", "-s124", "0"],
            &["s124", "c124", "0"],
            &["0", "0", "1"],
        ],
    );
    // Each p_{i-1,i} in its own frame: l1 y1 + d1 z1, …
    assert_step(&ex, "(p_01)_0", &[&["0"], &["0"], &["d0"]]);
    assert_step(&ex, "(p_12)_1", &[&["0"], &["l1"], &["d1"]]);
    assert_step(&ex, "(p_23)_2", &[&["0"], &["l2"], &["-θ3"]]);
    assert_step(&ex, "(p_34)_3", &[&["0"], &["0"], &["-d3"]]);
    // … then in frame 0.
    assert_step(&ex, "R_01(p_12)_1", &[&["-l1s1"], &["l1c1"], &["d1"]]);
    assert_step(&ex, "R_02(p_23)_2", &[&["-l2s12"], &["l2c12"], &["-θ3"]]);
    // The running sum of the POE procedure.
    assert_step(&ex, "(p_02)_0", &[&["-l1s1"], &["l1c1"], &["d0 + d1"]]);
    assert_step(
        &ex,
        "(p_03)_0",
        &[&["−l1s1 − l2s12"], &["l1c1 + l2c12"], &["d0 + d1 − θ3"]],
    );
    assert_step(
        &ex,
        "(p_04)_0",
        &[
            &["−l1s1 − l2s12"],
            &["l1c1 + l2c12"],
            &["d0 + d1 − θ3 − d3"],
        ],
    );
    assert_step(
        &ex,
        "T_04",
        &[
            &["c124", "-s124", "0", "−l1s1 − l2s12"],
            &["s124", "c124", "0", "l1c1 + l2c12"],
            &["0", "0", "1", "d0 + d1 − θ3 − d3"],
            &["0", "0", "0", "1"],
        ],
    );
    let text = ex.render(Format::Text);
    assert!(text.contains("R₀₁ = e^(ĥ₁θ₁)"), "{text}");
    assert!(text.contains("(p₂₃)₂ = p₂₃ + ĥ₃θ₃"), "{text}");
    assert!(text.contains("d0 + d1 − θ3 − d3"), "{text}");
}

#[test]
fn planar_2r_with_its_tool_frame() {
    let ex = derivation(&load("planar2r"));
    assert_eq!(ex.notation, fwdkin::explain::Notation::StandardDh);
    assert_step(
        &ex,
        "A_1",
        &[
            &["c1", "-s1", "0", "c1"],
            &["s1", "c1", "0", "s1"],
            &["0", "0", "1", "0"],
            &["0", "0", "0", "1"],
        ],
    );
    assert_step(
        &ex,
        "T_02",
        &[
            &["c12", "-s12", "0", "c1 + c12"],
            &["s12", "c12", "0", "s1 + s12"],
            &["0", "0", "1", "0"],
            &["0", "0", "0", "1"],
        ],
    );
    // Siciliano's tool frame: n = z0, a along link 2.
    assert_step(
        &ex,
        "T_0e",
        &[
            &["0", "s12", "c12", "c1 + c12"],
            &["0", "-c12", "s12", "s1 + s12"],
            &["1", "0", "0", "0"],
            &["0", "0", "0", "1"],
        ],
    );
}

#[test]
fn planar_3r_operational_vector() {
    let ex = derivation(&load("planar3r"));
    assert_step(
        &ex,
        "x",
        &[
            &["c1 + 0.8c12 + 0.4c123"],
            &["s1 + 0.8s12 + 0.4s123"],
            &["θ1 + θ2 + θ3"],
        ],
    );
}

#[test]
fn rhino_p06_completed_matches_the_poe_reference_poses() {
    let model = load("rhino");
    let ex = derivation(&model);
    // The lecture leaves this one with a "?": here it is.
    assert_step(
        &ex,
        "(p_06)_0",
        &[
            &["−s2c3 − s2c34"],
            &["1 + θ1 + c2c3 + c2c34"],
            &["1 − s3 − s34"],
        ],
    );
    let p06 = ex.matrix("(p_06)_0").unwrap();
    let r06 = ex.matrix("R_06").unwrap();
    let cases = reference("poe/rhino_prrrrr.json")["cases"]
        .as_array()
        .unwrap()
        .clone();
    assert!(cases.len() >= 10);
    for case in cases {
        let q: Vec<f64> = case["q"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let t = matrix_of(&case["T"]);
        let p = eval(&ex, &p06, &q);
        let r = eval(&ex, &r06, &q);
        for i in 0..3 {
            assert!(
                (p[i][0] - t[i][3]).abs() < 1e-12,
                "q = {q:?}: p{i} {} vs {}",
                p[i][0],
                t[i][3]
            );
            for j in 0..3 {
                assert!((r[i][j] - t[i][j]).abs() < 1e-12, "q = {q:?}: r{i}{j}");
            }
        }
    }
}

/// A_i of a standard DH row, written out independently.
fn dh_a(theta: f64, d: f64, a: f64, alpha: f64) -> [[f64; 4]; 4] {
    let (ct, st, ca, sa) = (theta.cos(), theta.sin(), alpha.cos(), alpha.sin());
    [
        [ct, -st * ca, st * sa, a * ct],
        [st, ct * ca, -ct * sa, a * st],
        [0.0, sa, ca, d],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn dh_arm_against_reference(name: &str, file: &str) {
    let model = load(name);
    let ex = derivation(&model);
    assert_eq!(ex.notation, fwdkin::explain::Notation::StandardDh, "{name}");
    let r = reference(file);
    let links = r["links"].as_array().unwrap();
    let n = links.len();
    let a_steps: Vec<_> = (1..=n)
        .map(|i| ex.matrix(&format!("A_{i}")).unwrap())
        .collect();
    for case in r["cases"].as_array().unwrap() {
        let q: Vec<f64> = case["q"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let all = case["fkine_all"].as_array().unwrap();
        let mut t0i = [[0.0; 4]; 4];
        for (i, row) in t0i.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        for (i, l) in links.iter().enumerate() {
            let f = |k: &str| l[k].as_f64().unwrap();
            let prismatic = l["type"] == "prismatic";
            let (theta, d) = if prismatic {
                (f("theta"), q[i] + f("offset"))
            } else {
                (q[i] + f("offset"), f("d"))
            };
            let want = dh_a(theta, d, f("a"), f("alpha"));
            let got = eval(&ex, &a_steps[i], &q);
            for r in 0..4 {
                for c in 0..4 {
                    assert!(
                        (got[r][c] - want[r][c]).abs() < 1e-12,
                        "{name} A_{} ({r},{c}) at {q:?}",
                        i + 1
                    );
                }
            }
            // T_0i against the toolbox's fkine_all (its first entry is the base).
            let expected = matrix_of(&all[i + 1]);
            let step = format!("T_0{}", i + 1);
            if let Some(m) = ex.matrix(&step) {
                let got = eval(&ex, &m, &q);
                for r in 0..3 {
                    for c in 0..4 {
                        assert!(
                            (got[r][c] - expected[r][c]).abs() < 1e-9,
                            "{name} {step} at {q:?}"
                        );
                    }
                }
            }
            let mut next = [[0.0; 4]; 4];
            for r in 0..4 {
                for c in 0..4 {
                    next[r][c] = (0..4).map(|k| t0i[r][k] * want[k][c]).sum();
                }
            }
            t0i = next;
        }
        let fkine = matrix_of(&case["fkine"]);
        let fk = ex.fk.eval(&q, &Default::default()).unwrap();
        for r in 0..3 {
            for c in 0..4 {
                assert!((fk[r][c] - fkine[r][c]).abs() < 1e-9, "{name} T at {q:?}");
                assert!(
                    (t0i[r][c] - fkine[r][c]).abs() < 1e-9,
                    "{name} product at {q:?}"
                );
            }
        }
    }
}

#[test]
fn puma560_a_i_and_t_0i_match_corkes_toolbox() {
    dh_arm_against_reference("puma560", "dh/puma560.json");
    let ex = derivation(&load("puma560"));
    // Exact right angles: A_1 = Rz(θ1) Tz(d1) Rx(π/2).
    assert_step(
        &ex,
        "A_1",
        &[
            &["c1", "0", "s1", "0"],
            &["s1", "0", "-c1", "0"],
            &["0", "1", "0", "0.6718299999999999"],
            &["0", "0", "0", "1"],
        ],
    );
}

#[test]
fn stanford_a_i_and_t_0i_match_corkes_toolbox() {
    dh_arm_against_reference("stanford", "dh/stanford.json");
}

#[test]
fn long_chains_go_through_named_intermediate_transforms() {
    let ex = derivation(&load("puma560"));
    let t06 = ex.equation("T_06").unwrap();
    // Not a wall of terms: T_06 is a product of named transforms …
    assert!(t06.rhs.iter().all(|m| m.expressions().is_none()), "{t06:?}");
    let text = ex.render(Format::Text);
    assert!(text.contains("T₀₆ = T₀"), "{text}");
    // … and the pose follows entry by entry, equal to the closed form.
    let fk = forward_kinematics(&load("puma560"), "tool", &Default::default()).unwrap();
    let r11 = ex.matrix("r_11").unwrap();
    assert_eq!(r11[0][0], fk.matrix[0][0]);
}

#[test]
fn every_step_has_its_value_at_q() {
    let model = load("scara");
    let q = [0.3, -0.5, 0.1, 0.7];
    let options = Options {
        q: Some(q.to_vec()),
        ..Default::default()
    };
    let ex = explain(&model, "tool", &options).unwrap();
    let t = model.frame_pose(&q, "tool").unwrap();
    let e = ex.equation("T_04").unwrap();
    let fwdkin::explain::math::Math::Matrix(rows) = e.value.as_ref().unwrap() else {
        panic!("no value")
    };
    let px = match &rows[0][3] {
        fwdkin::explain::math::Math::Num(n) => n.parse::<f64>().unwrap(),
        m => panic!("{m:?}"),
    };
    assert!((px - t.translation[0]).abs() < 1e-6);
    assert!(ex.render(Format::Text).contains("at q:"));
    // A wrong length is an error, not a panic.
    let bad = Options {
        q: Some(vec![0.0]),
        ..Default::default()
    };
    assert!(explain(&model, "tool", &bad).is_err());
}

fn fk(name: &str) -> (Model, SymbolicFk) {
    let m = load(name);
    let f = forward_kinematics(&m, "tool", &Default::default()).unwrap();
    (m, f)
}

fn difference(m: &Model, f: &SymbolicFk, spec: &str) -> Option<Difference> {
    match check(m, f, spec).unwrap().verdict {
        Verdict::Differs {
            difference,
            expected,
            got,
            ..
        } => {
            assert!((expected - got).abs() > 1e-9);
            difference
        }
        Verdict::Equal => panic!("{spec} is not equal"),
    }
}

#[test]
fn checks_accept_equivalent_forms() {
    let (m, f) = fk("scara");
    for spec in [
        "px = -l1*sin(q1) - l2*s12",
        "px = −l1s1 − l2(s1c2 + c1s2)",
        "py = cos(q1)*l1 + l2*(c1c2 - s1s2)",
        "r11 = cos(θ1 + θ2 + θ4)",
        "r11 = c12c4 - s12s4",
        "pz = d0 + d1 - q3 - d3",
        "r33 = sin(q1)^2 + cos(q1)^2",
    ] {
        let c = check(&m, &f, spec).unwrap();
        assert_eq!(c.verdict, Verdict::Equal, "{spec}");
        assert_eq!(c.comparison, fwdkin::explain::Comparison::Exact, "{spec}");
    }
    // No exact form: decided numerically, and said so.
    let c = check(&m, &f, "px = -sqrt(l1^2)*s1 - l2*s12").unwrap();
    assert_eq!(c.verdict, Verdict::Equal);
    let c = check(&m, &f, "px = -sqrt(l1)*s1 - l2*s12").unwrap();
    assert!(matches!(
        c.comparison,
        fwdkin::explain::Comparison::Numeric { .. }
    ));
    // An identity the simplifier does not fold: numeric, equal.
    let (m2, f2) = fk("planar2r");
    let c = check(
        &m2,
        &f2,
        "px = c1 + c1*c2 - sqrt(1 - c2^2)*s1*sqrt(s2^2)/s2",
    )
    .unwrap();
    assert_eq!(c.verdict, Verdict::Equal);
}

#[test]
fn checks_name_each_kind_of_mistake() {
    let (m, f) = fk("scara");
    assert_eq!(
        difference(&m, &f, "px = -l1*s1"),
        Some(Difference::MissingTerm("−l2s12".into()))
    );
    assert_eq!(
        difference(&m, &f, "py = l1c1 + l2c12 + d1"),
        Some(Difference::ExtraTerm("d1".into()))
    );
    assert_eq!(
        difference(&m, &f, "px = l1s1 + l2s12"),
        Some(Difference::Sign)
    );
    assert_eq!(
        difference(&m, &f, "py = l1c1 - l2c12"),
        Some(Difference::TermSign("l2c12".into()))
    );
    assert_eq!(
        difference(&m, &f, "py = l1s1 + l2s12"),
        Some(Difference::SwappedSinCos)
    );
    let (m3, f3) = fk("planar3r");
    assert_eq!(
        difference(&m3, &f3, "phi = θ1 + θ2"),
        Some(Difference::MissingTerm("θ3".into()))
    );
    // The configuration reported reproduces the two values.
    let c = check(&m, &f, "px = -l1*s1").unwrap();
    if let Verdict::Differs {
        q, expected, got, ..
    } = c.verdict
    {
        let pose = m.frame_pose(&q, "tool").unwrap();
        assert!((expected - pose.translation[0]).abs() < 1e-12);
        assert!((got - (-q[0].sin())).abs() < 1e-12);
    }
}

#[test]
fn bad_answers_are_errors_with_a_column() {
    let (m, f) = fk("scara");
    let e = check(&m, &f, "px = l1*c1 + zz").unwrap_err().to_string();
    assert!(
        e.contains("column 14") && e.contains("unknown name 'zz'"),
        "{e}"
    );
    assert!(check(&m, &f, "pw = c1")
        .unwrap_err()
        .to_string()
        .contains("unknown entry"));
    assert!(check(&m, &f, "c1")
        .unwrap_err()
        .to_string()
        .contains("ENTRY = EXPRESSION"));
    assert!(check(&m, &f, "x = c1")
        .unwrap_err()
        .to_string()
        .contains("plane"));
}

#[test]
fn hostile_names_are_escaped_in_every_format() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/explain/hostile_names.toml"
    );
    let model = fwdkin::load(path).unwrap();
    let ex = explain(&model, "tool", &Options::default()).unwrap();
    let html = ex.render(Format::Html);
    assert!(
        !html.contains("<script>") && !html.contains("</math><script"),
        "{html}"
    );
    assert!(html.contains("&lt;/math&gt;&lt;script&gt;"));
    let latex = ex.render(Format::Latex);
    assert!(
        !latex.contains("}\\input{") && !latex.contains("\\input{"),
        "{latex}"
    );
    let md = ex.render(Format::Markdown);
    assert!(!md.contains("<script>") && !md.contains("</math>"), "{md}");
    let text = ex.render(Format::Text);
    assert!(!text.contains("evil\nname"));
}

fn matmul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<Vec<f64>> {
    (0..4)
        .map(|i| {
            (0..4)
                .map(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum())
                .collect()
        })
        .collect()
}

#[test]
fn every_builtins_steps_multiply_to_its_numeric_pose() {
    for (name, _) in fwdkin::builtin::BUILTINS {
        steps_multiply_to_the_pose(&load(name), "tool");
    }
}

#[test]
fn a_urdf_chain_in_general_notation() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/iiwa14.urdf");
    let model = fwdkin::load(path).unwrap();
    let frame = fwdkin::derive::default_end(&model).unwrap();
    let ex = explain(&model, &frame, &Options::default()).unwrap();
    assert_eq!(ex.notation, fwdkin::explain::Notation::General);
    steps_multiply_to_the_pose(&model, &frame);
}

fn steps_multiply_to_the_pose(model: &Model, frame: &str) {
    let name = model.name();
    {
        let ex = explain(model, frame, &Options::default()).unwrap();
        let dh = matches!(
            ex.notation,
            fwdkin::explain::Notation::StandardDh | fwdkin::explain::Notation::ModifiedDh
        );
        let step = |i: usize| {
            let label = if dh {
                format!("A_{i}")
            } else if i < 10 {
                format!("T_{}{i}", i - 1)
            } else {
                format!("T_{},{i}", i - 1)
            };
            ex.matrix(&label)
        };
        let steps: Vec<_> = (1..).map_while(step).collect();
        assert!(!steps.is_empty(), "{name}");
        for k in 0..5 {
            let q: Vec<f64> = (0..model.dof())
                .map(|i| 0.3 + 0.37 * (k * 7 + i) as f64 % 1.1 - 0.5)
                .collect();
            let mut t: Vec<Vec<f64>> = (0..4)
                .map(|i| (0..4).map(|j| f64::from(u8::from(i == j))).collect())
                .collect();
            if let Some(b) = ex.matrix("T_b0") {
                t = eval(&ex, &b, &q);
            }
            for s in &steps {
                t = matmul(&t, &eval(&ex, s, &q));
            }
            let n = steps.len();
            if let Some(e) = ex.matrix(&format!("T_{n}e")) {
                t = matmul(&t, &eval(&ex, &e, &q));
            }
            let pose = model.frame_pose(&q, frame).unwrap();
            for i in 0..3 {
                assert!(
                    (t[i][3] - pose.translation[i]).abs() < 1e-9,
                    "{name} at {q:?}: p{i}"
                );
                for j in 0..3 {
                    assert!(
                        (t[i][j] - pose.rotation[i][j]).abs() < 1e-9,
                        "{name} at {q:?}: r{i}{j}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_notation_follows_the_front_end() {
    use fwdkin::explain::Notation;
    for (name, want) in [
        ("puma560", Notation::StandardDh),
        ("puma560-mdh", Notation::ModifiedDh),
        ("panda-mdh", Notation::ModifiedDh),
        ("scara-poe", Notation::Poe),
        ("rhino", Notation::Poe),
        ("scara", Notation::Poe),
    ] {
        assert_eq!(derivation(&load(name)).notation, want, "{name}");
    }
}
