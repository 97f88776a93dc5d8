//! Symbolic FK against the textbooks' closed forms and against numbers.

mod support;

use fwdkin::expr::Params;
use fwdkin::symbolic::{forward_kinematics, Options, SymbolicFk};
use fwdkin::Model;
use support::models::*;
use support::*;

fn symbolic(m: &Model) -> SymbolicFk {
    forward_kinematics(m, "tool", &Options::default()).unwrap()
}

/// Asserts that entry (i, j) equals the textbook expression, term by term.
fn assert_entry(fk: &SymbolicFk, i: usize, j: usize, textbook: &str) {
    let expected = fk.parse(textbook).unwrap();
    assert_eq!(
        fk.matrix[i][j],
        expected,
        "entry ({}, {}) is {}, the textbook has {textbook}",
        i + 1,
        j + 1,
        fk.entry_text(i, j)
    );
}

fn assert_matrix(fk: &SymbolicFk, rows: [[&str; 4]; 3]) {
    for (i, row) in rows.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            assert_entry(fk, i, j, e);
        }
    }
    for j in 0..4 {
        assert_eq!(
            fk.matrix[3][j].as_constant(),
            Some(if j == 3 { 1.0 } else { 0.0 })
        );
    }
}

/// The symbolic result equals the model's numeric FK at random configurations.
fn assert_numeric(fk: &SymbolicFk, m: &Model, params: &Params, seed: u64) {
    let frame = m.frame_id(&fk.frame).unwrap();
    for q in random_q(m, seed, 20) {
        let got = fk.eval(&q, params).unwrap();
        let want = m.frame_pose(&q, frame).unwrap().to_matrix();
        let d = max_diff(&got, &want);
        assert!(d < 1e-12, "{} at {q:?}: differs by {d:e}", m.name());
    }
}

#[test]
fn planar_2r_is_the_textbook_form() {
    let m = planar(2, &[]);
    let fk = symbolic(&m);
    assert_eq!(fk.entry_text(0, 3), "a1c1 + a2c12");
    assert_eq!(fk.entry_text(1, 3), "a1s1 + a2s12");
    assert_matrix(
        &fk,
        [
            ["c12", "−s12", "0", "a1c1 + a2c12"],
            ["s12", "c12", "0", "a1s1 + a2s12"],
            ["0", "0", "1", "0"],
        ],
    );
    let values: Params = [("a1".to_string(), 0.7), ("a2".to_string(), 0.4)].into();
    assert_numeric(&fk, &planar(2, &[0.7, 0.4]), &values, 1);
}

#[test]
fn planar_2r_with_the_lecture_tool_frame() {
    // T_be = [[0, s12, c12, a1c1 + a2c12], [0, −c12, s12, a1s1 + a2s12], [1, 0, 0, 0]]:
    // the tool frame Ry(pi/2)·Rz(pi) of symbolic right angles, folded exactly.
    use fwdkin::elementary::{ConstTransform, Elementary};
    use fwdkin::expr::Expr;
    let half_pi = Expr::Div(Box::new(Expr::Pi), Box::new(Expr::Num(2.0)));
    let mut t = fwdkin::frontend::dh::DhTable::new(
        "2r",
        fwdkin::frontend::dh::Convention::Standard,
        vec![
            fwdkin::frontend::dh::DhRow::revolute(0.0, 0.0, 0.0),
            fwdkin::frontend::dh::DhRow::revolute(0.0, 0.0, 0.0),
        ],
    );
    t.rows[0].a = Expr::param("a1");
    t.rows[1].a = Expr::param("a2");
    t.tool = ConstTransform::from_sequence(
        vec![Elementary::ry(half_pi), Elementary::rz(Expr::Pi)],
        &Params::new(),
    )
    .0;
    let fk = symbolic(&t.to_model().unwrap());
    assert_matrix(
        &fk,
        [
            ["0", "s12", "c12", "a1c1 + a2c12"],
            ["0", "−c12", "s12", "a1s1 + a2s12"],
            ["1", "0", "0", "0"],
        ],
    );
    assert_eq!(fk.entry_text(0, 0), "0", "cos(π/2) is 0, not 6e-17");
    let planar = fk.planar().expect("a planar chain");
    assert_eq!(fk.expr_text(&planar.position[0]), "a1c1 + a2c12");
}

#[test]
fn planar_3r_is_the_textbook_form() {
    let m = planar(3, &[]);
    let fk = symbolic(&m);
    assert_eq!(fk.entry_text(0, 3), "a1c1 + a2c12 + a3c123");
    assert_eq!(fk.entry_text(1, 3), "a1s1 + a2s12 + a3s123");
    let p = fk.planar().expect("a planar chain");
    assert_eq!(p.normal, 2);
    assert_eq!(fk.expr_text(&p.position[0]), "a1c1 + a2c12 + a3c123");
    assert_eq!(fk.expr_text(&p.position[1]), "a1s1 + a2s12 + a3s123");
    let text = fk.to_text();
    assert!(text.contains("φ  = θ1 + θ2 + θ3"), "{text}");
    assert!(text.contains("c123 = cos(θ1 + θ2 + θ3)"), "{text}");
    let values: Params = [("a1", 0.5), ("a2", 0.4), ("a3", 0.3)]
        .map(|(n, v)| (n.to_string(), v))
        .into();
    assert_numeric(&fk, &planar(3, &[0.5, 0.4, 0.3]), &values, 2);
}

#[test]
fn scara_p04_and_t04_are_the_textbook_form() {
    let fk = symbolic(&scara(None));
    assert_eq!(fk.entry_text(0, 3), "−l1s1 − l2s12");
    assert_eq!(fk.entry_text(1, 3), "l1c1 + l2c12");
    assert_eq!(fk.entry_text(2, 3), "d0 + d1 − θ3 − d3");
    assert_matrix(
        &fk,
        [
            ["c124", "−s124", "0", "−l1s1 − l2s12"],
            ["s124", "c124", "0", "l1c1 + l2c12"],
            ["0", "0", "1", "d0 + d1 − θ3 − d3"],
        ],
    );
    // Numerically, for several parameter sets, and against the independent
    // POE reference (its prismatic joint moves along +z: θ3 negated).
    for (k, v) in [[1.0, 1.0, 0.2, 1.0, 0.2], [0.4, 0.35, 0.05, 0.25, 0.1]]
        .into_iter()
        .enumerate()
    {
        let values: Params = ["d0", "l1", "d1", "l2", "d3"]
            .iter()
            .zip(v)
            .map(|(n, x)| (n.to_string(), x))
            .collect();
        assert_numeric(&fk, &scara(Some(v)), &values, 3 + k as u64);
    }
    let poe = &poe_references()[0];
    let values: Params = [
        ("d0", 1.0),
        ("l1", 1.0),
        ("d1", 0.2),
        ("l2", 1.0),
        ("d3", 0.2),
    ]
    .map(|(n, v)| (n.to_string(), v))
    .into();
    for (q, t) in &poe.cases {
        let got = fk.eval(&[q[0], q[1], -q[2], q[3]], &values).unwrap();
        assert!(max_diff(&got, t) < 1e-12, "scara vs POE reference at {q:?}");
    }
}

#[test]
fn stanford_arm_is_the_textbook_form() {
    // Spong, Hutchinson & Vidyasagar, the Stanford manipulator (d3 = θ3 here).
    let fk = symbolic(&stanford_spong(None));
    assert_matrix(
        &fk,
        [
            [
                "c1(c2(c4c5c6 − s4s6) − s2s5c6) − s1(s4c5c6 + c4s6)",
                "c1(−c2(c4c5s6 + s4c6) + s2s5s6) − s1(−s4c5s6 + c4c6)",
                "c1(c2c4s5 + s2c5) − s1s4s5",
                "c1s2θ3 − s1d2 + d6(c1c2c4s5 + c1c5s2 − s1s4s5)",
            ],
            [
                "s1(c2(c4c5c6 − s4s6) − s2s5c6) + c1(s4c5c6 + c4s6)",
                "−s1(c2(c4c5s6 + s4c6) − s2s5s6) + c1(−s4c5s6 + c4c6)",
                "s1(c2c4s5 + s2c5) + c1s4s5",
                "s1s2θ3 + c1d2 + d6(c1s4s5 + c2c4s1s5 + c5s1s2)",
            ],
            [
                "−s2(c4c5c6 − s4s6) − c2s5c6",
                "s2(c4c5s6 + s4c6) + c2s5s6",
                "−s2c4s5 + c2c5",
                "c2θ3 + d6(c2c5 − c4s2s5)",
            ],
        ],
    );
    let values: Params = [("d2".to_string(), 0.154), ("d6".to_string(), 0.263)].into();
    assert_numeric(&fk, &stanford_spong(Some([0.154, 0.263])), &values, 5);
}

#[test]
fn rhino_is_the_closed_form() {
    // PRRRRR: Trans(y(1 + θ1)) Rz(θ2) Tz(1) Rx(−θ3) Ty(1) Rx(−θ4) Ty(1) Rx(−θ5) Ry(θ6),
    // multiplied out by hand.
    let r = &poe_references()[1];
    let fk = symbolic(&r.model);
    assert_matrix(
        &fk,
        [
            [
                "c2c6 + s2s345s6",
                "−s2c345",
                "c2s6 − s2s345c6",
                "−s2c3 − s2c34",
            ],
            [
                "s2c6 − c2s345s6",
                "c2c345",
                "s2s6 + c2s345c6",
                "1 + θ1 + c2c3 + c2c34",
            ],
            ["−c345s6", "−s345", "c345c6", "1 − s3 − s34"],
        ],
    );
    for (q, t) in &r.cases {
        let got = fk.eval(q, &Params::new()).unwrap();
        assert!(max_diff(&got, t) < 1e-12, "RHINO vs reference at {q:?}");
    }
}

#[test]
fn every_frame_of_every_model_evaluates_to_the_numeric_fk() {
    let mut checked = 0;
    for (name, m, _) in all_models() {
        for frame in m.frames() {
            let fk = forward_kinematics(&m, &frame.name, &Options::default()).unwrap();
            let f = m.frame_id(&frame.name).unwrap();
            for q in random_q(&m, 7, 5) {
                let got = fk.eval(&q, &Params::new()).unwrap();
                let want = m.frame_pose(&q, f).unwrap().to_matrix();
                let d = max_diff(&got, &want);
                assert!(
                    d < 1e-12,
                    "{name} frame {}: differs by {d:e} at {q:?}",
                    frame.name
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 50, "only {checked} frames");
}

#[test]
fn references_agree_with_the_stored_poses() {
    let mut refs: Vec<Reference> = dh_references()
        .into_iter()
        .chain(poe_references())
        .chain(screw_references())
        .collect();
    for (name, r) in urdf_references() {
        match r {
            Ok(r) => refs.extend(r),
            Err(e) => eprintln!("note: URDF {name} skipped: {e}"),
        }
    }
    for r in &refs {
        for subs in [false, true] {
            let options = Options {
                substitute_params: subs,
                ..Options::default()
            };
            let fk = forward_kinematics(&r.model, &r.frame, &options).unwrap();
            for (q, t) in &r.cases {
                let d = max_diff(&fk.eval(q, &Params::new()).unwrap(), t);
                assert!(
                    d < 1e-9,
                    "{}: differs from the reference by {d:e} at {q:?}",
                    r.name
                );
            }
        }
    }
}

#[test]
fn parameters_stay_symbols_unless_substituted() {
    let m = scara(Some([1.0, 1.0, 0.2, 1.0, 0.2]));
    let fk = symbolic(&m);
    assert_eq!(fk.entry_text(2, 3), "d0 + d1 − θ3 − d3");
    let subs = forward_kinematics(
        &m,
        "tool",
        &Options {
            substitute_params: true,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(subs.entry_text(0, 3), "−s1 − s12");
    assert_eq!(subs.entry_text(2, 3), "1 − θ3");
    // Other values at evaluation time.
    let v: Params = [("l1".to_string(), 2.0)].into();
    let t = fk.eval(&[0.0; 4], &v).unwrap();
    assert_eq!(t[1][3], 3.0);
    // Unbound parameters are an error when evaluating, naming them.
    let e = symbolic(&scara(None))
        .eval(&[0.0; 4], &Params::new())
        .unwrap_err();
    assert!(e.to_string().contains("d0, l1, d1, l2, d3"), "{e}");
}

#[test]
fn unknown_frame_and_wrong_q_are_errors() {
    let m = planar(2, &[1.0, 1.0]);
    let e = forward_kinematics(&m, "flange", &Options::default()).unwrap_err();
    assert!(e.to_string().contains("unknown frame 'flange'"), "{e}");
    let e = symbolic(&m).eval(&[0.0], &Params::new()).unwrap_err();
    assert!(e.to_string().contains("expected 2 joint values"), "{e}");
}

#[test]
fn derivative_is_the_jacobian_column() {
    // ∂p/∂θ1 of the planar 3R is [−py, px].
    let fk = symbolic(&planar(3, &[]));
    let d = fk.diff(0);
    assert_eq!(d.entry_text(0, 3), "−a1s1 − a2s12 − a3s123");
    assert_eq!(d.entry_text(1, 3), "a1c1 + a2c12 + a3c123");
    assert_eq!(d.entry_text(3, 3), "0");
    // Numerically against central differences on the Stanford arm.
    let m = stanford_spong(Some([0.154, 0.263]));
    let fk = symbolic(&m);
    let q = random_q(&m, 11, 1).remove(0);
    for v in 0..6 {
        let d = fk.diff(v).eval(&q, &Params::new()).unwrap();
        let h = 1e-6;
        let (mut qp, mut qm) = (q.clone(), q.clone());
        qp[v] += h;
        qm[v] -= h;
        let (tp, tm) = (
            fk.eval(&qp, &Params::new()).unwrap(),
            fk.eval(&qm, &Params::new()).unwrap(),
        );
        for i in 0..4 {
            for j in 0..4 {
                let fd = (tp[i][j] - tm[i][j]) / (2.0 * h);
                assert!(
                    (d[i][j] - fd).abs() < 1e-8,
                    "∂T{i}{j}/∂q{v}: {} vs {fd}",
                    d[i][j]
                );
            }
        }
    }
}

#[test]
fn latex_is_a_document_with_a_bmatrix() {
    let fk = symbolic(&scara(None));
    let tex = fk.to_latex();
    assert!(tex.starts_with("\\documentclass{article}"));
    assert!(tex.contains("\\begin{bmatrix}"));
    assert!(
        tex.contains("c_{124} & -s_{124} & 0 & -l_{1} s_{1} - l_{2} s_{12} \\\\"),
        "{tex}"
    );
    assert!(tex.contains("d_{0} + d_{1} - \\theta_{3} - d_{3}"), "{tex}");
    assert!(tex.trim_end().ends_with("\\end{document}"));
    // Compiles, where pdflatex is installed.
    let dir = std::env::temp_dir().join(format!("fwdkin-symbolic-tex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, m) in [("scara", scara(None)), ("stanford", stanford_spong(None))] {
        let tex = symbolic(&m).to_latex();
        std::fs::write(dir.join(format!("{name}.tex")), tex).unwrap();
        match std::process::Command::new("pdflatex")
            .args([
                "-interaction=nonstopmode",
                "-halt-on-error",
                &format!("{name}.tex"),
            ])
            .current_dir(&dir)
            .output()
        {
            Ok(out) => assert!(
                out.status.success(),
                "pdflatex failed on {name}: {}",
                String::from_utf8_lossy(&out.stdout)
            ),
            Err(_) => {
                eprintln!("note: pdflatex not found; the LaTeX was not compiled");
                break;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generation_for_a_seven_joint_arm_is_fast_enough_to_be_interactive() {
    // Not a timing test (the bench measures it): the 7R Panda's result is
    // compact, which is what keeps generation fast.
    let panda = dh_references()
        .into_iter()
        .find(|r| r.name == "dh/panda")
        .unwrap();
    let fk = symbolic(&panda.model);
    let terms: usize = fk.matrix.iter().flatten().map(|e| e.len()).sum();
    assert!(terms < 400, "{terms} terms");
}

#[test]
fn every_joint_kind_flip_offset_mimic_and_general_axes() {
    use fwdkin::elementary::{ConstTransform, Elementary};
    use fwdkin::expr::Expr;
    use fwdkin::model::{JointSpec, ModelBuilder};
    use fwdkin::JointType;
    let mut params = Params::new();
    params.insert("l".into(), 0.3);
    params.insert("alpha".into(), 0.25);
    let seq = |s: Vec<Elementary>| ConstTransform::from_sequence(s, &params).0;
    let mut b = ModelBuilder::new("kinds");
    for l in ["base", "body", "slider", "arm", "twin", "screw", "tip"] {
        b.add_named_link(l);
    }
    let mut j = |spec: JointSpec| {
        b.add_joint(spec);
    };
    j(JointSpec::of_type("float", JointType::Floating)
        .between("base", "body")
        .origin(seq(vec![]))
        .axis([0.0; 3]));
    j(JointSpec::of_type("plane", JointType::Planar)
        .between("body", "slider")
        .origin(seq(vec![Elementary::rx(Expr::param("alpha"))]))
        .axis([0.0, 0.6, 0.8]));
    let mut arm = JointSpec::revolute("arm")
        .between("slider", "arm")
        .origin(seq(vec![
            Elementary::tx(Expr::param("l")),
            Elementary::Pose(fwdkin::Pose::rot_y(0.4)),
        ]))
        .axis([1.0, 2.0, 2.0]); // a general axis: numeric Rodrigues coefficients
    arm.flip = true;
    arm.offset = 0.3;
    j(arm);
    let mut twin = JointSpec::of_type("twin", JointType::Revolute)
        .between("arm", "twin")
        .origin(seq(vec![Elementary::ty(0.2)]))
        .axis([0.0, -1.0, 0.0]);
    twin.mimic = Some(("arm".into(), -2.0, 0.1));
    j(twin);
    j(
        JointSpec::of_type("screw", JointType::Helical { pitch: 0.05 })
            .between("twin", "screw")
            .origin(seq(vec![Elementary::tz(0.1)]))
            .axis([0.0, 0.0, 1.0]),
    );
    let mut slide = JointSpec::of_type("slide", JointType::Prismatic)
        .between("screw", "tip")
        .origin(seq(vec![Elementary::rz(Expr::Pi)]))
        .axis([1.0, 0.0, 0.0]);
    slide.offset = -0.2;
    j(slide);
    b.add_frame("tool", "tip", seq(vec![Elementary::tz(Expr::param("l"))]));
    b.set_params(params.clone(), vec![]);
    let m = b.build().unwrap();
    assert_eq!(m.dof(), 6 + 3 + 1 + 1 + 1);
    for subs in [false, true] {
        let fk = forward_kinematics(
            &m,
            "tool",
            &Options {
                substitute_params: subs,
                ..Options::default()
            },
        )
        .unwrap();
        assert_numeric(&fk, &m, &Params::new(), 9);
        let tool = m.frame_id("tool").unwrap();
        for q in random_q(&m, 10, 5) {
            let got = fk.eval_jacobian(&q, &Params::new()).unwrap();
            let want = m
                .jacobian(&q, tool, fwdkin::jacobian::Reference::WorldAligned)
                .unwrap();
            for (k, col) in got.iter().enumerate() {
                for (r, g) in col.iter().enumerate() {
                    let d = (g - want.get(r, k)).abs();
                    assert!(
                        d < 1e-12,
                        "J[{r}][{k}] off by {d:e} ({g} vs {})",
                        want.get(r, k)
                    );
                }
            }
        }
    }
}

#[test]
fn nonlinear_angles_and_symbolic_divisors_are_errors() {
    use fwdkin::elementary::{ConstTransform, Elementary};
    use fwdkin::expr::Expr;
    let square = Expr::Mul(Box::new(Expr::param("a")), Box::new(Expr::param("a")));
    let a_plus_1 = Expr::Add(Box::new(Expr::param("a")), Box::new(Expr::Num(1.0)));
    let over = Expr::Div(Box::new(Expr::Num(1.0)), Box::new(a_plus_1));
    for (e, message) in [
        (Elementary::rz(square), "is not linear in its parameters"),
        (Elementary::tx(over), "cannot divide by 'a + 1.0'"),
    ] {
        let base = ConstTransform::from_sequence(vec![e], &Params::new()).0;
        let m = serial(
            "bad",
            base,
            vec![],
            ConstTransform::identity(),
            Params::new(),
            vec!["a".into()],
        );
        let err = forward_kinematics(&m, "tool", &Options::default()).unwrap_err();
        assert!(err.to_string().contains(message), "{err}");
    }
}

#[test]
fn builtin_scara_planar2r_and_rhino_are_the_textbook_forms() {
    let load = |n: &str| fwdkin::builtin::load(n).unwrap();
    // The scara built-in keeps d0, l1, d1, l2, d3 as named parameters.
    let fk = symbolic(&load("scara"));
    assert_matrix(
        &fk,
        [
            ["c124", "−s124", "0", "−l1s1 − l2s12"],
            ["s124", "c124", "0", "l1c1 + l2c12"],
            ["0", "0", "1", "d0 + d1 − θ3 − d3"],
        ],
    );
    assert_eq!(fk.entry_text(2, 3), "d0 + d1 − θ3 − d3");
    // planar2r: a1 = a2 = 1 and Siciliano's tool frame.
    let fk = symbolic(&load("planar2r"));
    assert_matrix(
        &fk,
        [
            ["0", "s12", "c12", "c1 + c12"],
            ["0", "−c12", "s12", "s1 + s12"],
            ["1", "0", "0", "0"],
        ],
    );
    let fk = symbolic(&load("rhino"));
    assert_entry(&fk, 0, 3, "−s2c3 − s2c34");
    assert_entry(&fk, 1, 3, "1 + θ1 + c2c3 + c2c34");
    assert_entry(&fk, 2, 1, "−s345");
}

#[test]
fn puma560_and_ur5_fold_to_c23_and_c234() {
    let fk = symbolic(&fwdkin::builtin::load("puma560").unwrap());
    assert_entry(&fk, 2, 2, "c23c5 − s23c4s5");
    let fk = symbolic(&fwdkin::builtin::load("ur5").unwrap());
    assert_entry(&fk, 2, 2, "−s234s5");
    assert_entry(&fk, 2, 0, "c234s6 + s234c5c6");
}

#[test]
fn closed_form_jacobian_equals_the_numeric_one() {
    use fwdkin::jacobian::Reference;
    // Planar 3R: the first column is [−py, px, 0, 0, 0, 1].
    let fk = symbolic(&planar(3, &[]));
    let j = fk.jacobian();
    assert_eq!(fk.expr_text(&j[0][0]), "−a1s1 − a2s12 − a3s123");
    assert_eq!(fk.expr_text(&j[0][1]), "a1c1 + a2c12 + a3c123");
    assert_eq!(fk.expr_text(&j[2][0]), "−a3s123");
    assert_eq!(
        j[1][3..]
            .iter()
            .map(|e| fk.expr_text(e))
            .collect::<Vec<_>>(),
        ["0", "0", "1"]
    );
    // Every frame of every model, against the library's numeric Jacobian.
    for (name, m, _) in all_models() {
        for frame in m.frames() {
            let fk = forward_kinematics(&m, &frame.name, &Options::default()).unwrap();
            for q in random_q(&m, 13, 3) {
                let got = fk.eval_jacobian(&q, &Params::new()).unwrap();
                let want = m
                    .jacobian(&q, &frame.name, Reference::WorldAligned)
                    .unwrap();
                for (k, col) in got.iter().enumerate() {
                    for (r, g) in col.iter().enumerate() {
                        let d = (g - want.get(r, k)).abs();
                        assert!(d < 1e-12, "{name} {}: J[{r}][{k}] off by {d:e}", frame.name);
                    }
                }
            }
        }
    }
}

#[test]
fn a_looser_right_angle_tolerance_gives_the_textbook_form_of_a_urdf() {
    // The UR5 URDF writes π/2 as 1.570796325: with the default tolerance the
    // 1.8e-9 error stays (as coefficients of 1e-11), with 1e-6 it folds.
    let m = support::robot("ur5");
    let exact = forward_kinematics(&m, "tool0", &Options::default()).unwrap();
    assert!(
        exact.entry_text(2, 2).contains("e-12"),
        "{}",
        exact.entry_text(2, 2)
    );
    let snapped = forward_kinematics(
        &m,
        "tool0",
        &Options {
            right_angle_tolerance: 1e-6,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(snapped.entry_text(2, 2), "−s234s5");
    assert_eq!(snapped.entry_text(2, 0), "c234s6 + s234c5c6");
    let f = m.frame_id("tool0").unwrap();
    for q in random_q(&m, 21, 10) {
        let want = m.frame_pose(&q, f).unwrap().to_matrix();
        assert!(max_diff(&exact.eval(&q, &Params::new()).unwrap(), &want) < 1e-12);
        let d = max_diff(&snapped.eval(&q, &Params::new()).unwrap(), &want);
        assert!(d < 1e-8, "snapping moved the result by {d:e}");
    }
}

/// The planar 2R's symbolic FK, whose symbols are θ1 and θ2 (no parameters).
fn planar2r_symbols() -> SymbolicFk {
    let m = fwdkin::builtin::load("planar2r").unwrap();
    symbolic(&m)
}

#[test]
fn parse_of_an_8kb_product_of_sums_is_refused_at_once_not_expanded() {
    // The fuzzer's 13.6 s input: `cos(q1)` times 880 factors `(q1 + q2)`
    // (about 8 KB), with a typo near the end. The names are checked before
    // anything is multiplied out, so the typo is the error, at its column.
    let fk = planar2r_symbols();
    let product = format!("cos(q1){}", "(q1 + q2)".repeat(880));
    let typo = format!("{product} + zz");
    let e = fk.parse(&typo).unwrap_err().to_string();
    assert_eq!(
        e,
        format!("1:{}: unknown name 'zz', found 'z'", product.len() + 4)
    );
    // Without the typo the product is valid, but it expands to more than
    // its text's budget allows: refused at the factor that crossed it.
    let e = fk.parse(&product).unwrap_err().to_string();
    assert!(e.contains("expands to too many terms"), "{e}");
    let column: usize = e.split(':').nth(1).unwrap().parse().unwrap();
    assert!(column > 8 && column < product.len(), "{e}");
    assert_eq!(&product[column - 1..column], "(", "{e}");
    // A short product of the same sums still expands, to the binomial sum.
    let e = fk
        .parse(&format!("cos(q1){}", "(q1 + q2)".repeat(5)))
        .unwrap();
    let (a, b) = (0.3f64, -0.7f64);
    let want = a.cos() * (a + b).powi(5);
    assert!((e.eval(&[a, b]) - want).abs() < 1e-12);
    assert_eq!(e.len(), 6);
}

#[test]
fn parse_of_an_8kb_sum_and_an_8kb_product_of_single_factors_is_exact() {
    // What users paste: long sums of short products. Each term is added in
    // place, so the work is linear in the text (it was quadratic: the sum
    // so far was copied at every `+`).
    let fk = planar2r_symbols();
    let (a, b) = (0.3f64, -0.7f64);
    let mut text = String::new();
    let mut want = 0.0;
    for i in 0..700usize {
        let (pa, pb) = (i % 25, i / 25);
        text += &format!(" + {}θ1^{pa}θ2^{pb}c1", i + 1);
        want += (i + 1) as f64 * a.powi(pa as i32) * b.powi(pb as i32) * a.cos();
    }
    assert!(text.len() > 8000, "{}", text.len());
    let e = fk.parse(&text).unwrap();
    assert_eq!(e.len(), 700);
    assert!(
        (e.eval(&[a, b]) - want).abs() < 1e-12 * want.abs(),
        "{want}"
    );
    // A product of 2000 single factors: cos θ1¹⁰⁰⁰ · sin θ2¹⁰⁰⁰.
    let text = ["c1", "s2"].repeat(1000).join("*");
    let e = fk.parse(&text).unwrap();
    assert_eq!(e.len(), 1);
    let want = 0.99f64.cos().powi(1000) * 0.01f64.sin().powi(1000);
    let got = e.eval(&[0.99, 0.01]);
    assert!((got - want).abs() <= 1e-12 * want.abs(), "{got} vs {want}");
    // Folding tries every pair of a term's sines and cosines: a product of
    // 400 distinct ones (cos kθ1, sin kθ1 for k = 1…200, 8 KB) is refused,
    // not simplified in t³ steps; 20 of them fold as they should.
    let distinct = |n: usize| -> String {
        (1..=n)
            .flat_map(|k| [format!("cos({k}q1)"), format!("sin({k}q1)")])
            .collect::<Vec<_>>()
            .join("*")
    };
    let text = distinct(200);
    assert!(text.len() > 4000, "{}", text.len());
    let e = fk.parse(&text).unwrap_err().to_string();
    assert!(
        e.starts_with("1:1: the expression has too many sines and cosines in one product"),
        "{e}"
    );
    let e = fk.parse(&distinct(10)).unwrap();
    let want: f64 = (1..=10)
        .map(|k| (k as f64 * 0.4).cos() * (k as f64 * 0.4).sin())
        .product();
    let got = e.eval(&[0.4, 0.0]);
    assert!(
        (got - want).abs() < 1e-12 * want.abs(),
        "{got} vs {want}: {}",
        fk.expr_text(&e)
    );
}

#[test]
fn parse_reads_the_ten_joint_notation_back() {
    // With ten joints or more, `c10` is joint 10 and `s(1,2,10)` a sum, as
    // the result prints them (`c10` was read as joints 1 and 0: an error).
    let lengths: Vec<f64> = (1..=12).map(|i| 0.1 * i as f64).collect();
    let m = planar(12, &lengths);
    let fk = symbolic(&m);
    let px = fk.entry_text(0, 3);
    assert!(px.contains("a10·c(1,2,3,4,5,6,7,8,9,10)"), "{px}");
    assert_eq!(fk.parse(&px).unwrap(), fk.matrix[0][3]);
    let q: Vec<f64> = (0..12).map(|i| 0.1 * i as f64 - 0.5).collect();
    let values = fk.symbol_values(&q, &Params::new()).unwrap();
    let e = fk.parse("c10 + s(1, 2,10)").unwrap();
    let want = q[9].cos() + (q[0] + q[1] + q[9]).sin();
    assert!((e.eval(&values) - want).abs() < 1e-15);
    let err = fk.parse("s(1,2").unwrap_err().to_string();
    assert_eq!(err, "1:6: expected ',' or ')', found the end");
}

#[test]
fn a_sine_times_a_cosine_of_one_angle_does_not_fold_into_the_double_angle() {
    // c1·s1 is one term, not the two terms of s(A)c(B) + c(A)s(B) = s(A+B):
    // it was folded to s(2θ1), twice its value.
    let fk = planar2r_symbols();
    let (a, b) = (0.4f64, -0.3f64);
    for (text, want) in [
        ("c1s1", a.cos() * a.sin()),
        (
            "3c12s12 + c1",
            3.0 * (a + b).cos() * (a + b).sin() + a.cos(),
        ),
        ("c1s1c2s2", a.cos() * a.sin() * b.cos() * b.sin()),
    ] {
        let e = fk.parse(text).unwrap();
        let got = e.eval(&[a, b]);
        assert!((got - want).abs() < 1e-15, "{text}: {got} vs {want}");
    }
}
