//! `fwdkin explain` in Lynch & Park's screw form and the DH table, against
//! independent numbers: each `e^{[S_i]θ_i}` against the closed form written
//! out here from the published axes, the product against the reference poses
//! (modern_robotics' FKinSpace / FKinBody), the DH table against Corke's
//! Puma 560 table.
#![allow(clippy::needless_range_loop)] // matrices indexed (row, column) as written

use fwdkin::explain::math::Math;
use fwdkin::explain::{explain, Explanation, Item, Notation, Options};
use fwdkin::frontend::screw::{ScrewChain, ScrewFrame};
use fwdkin::{Model, Pose};
use serde_json::Value;

fn reference(path: &str) -> Value {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/reference/");
    serde_json::from_str(&std::fs::read_to_string(format!("{dir}{path}")).unwrap()).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

fn axes(r: &Value) -> Vec<[f64; 6]> {
    r["axes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| {
            let f = floats(a);
            [f[0], f[1], f[2], f[3], f[4], f[5]]
        })
        .collect()
}

fn screw_model(file: &str) -> (Model, Value) {
    let r = reference(&format!("screw/{file}.json"));
    let frame = match r["frame"].as_str().unwrap() {
        "space" => ScrewFrame::Space,
        _ => ScrewFrame::Body,
    };
    let m = rows(&r["home"]);
    let home = Pose::new(
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[i][j])),
        [m[0][3], m[1][3], m[2][3]],
    );
    let model = ScrewChain::new(file, frame, axes(&r), home)
        .to_model()
        .unwrap();
    (model, r)
}

/// `e^{[S]θ}` written out as Lynch & Park do: `R = I + sin θ [ω] + (1 − cos θ)[ω]²`,
/// `p = (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v`; prismatic `[I, vθ; 0 1]`.
fn closed_form(s: &[f64; 6], t: f64) -> [[f64; 4]; 4] {
    let (w, v) = ([s[0], s[1], s[2]], [s[3], s[4], s[5]]);
    let hat = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let mut hat2 = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            hat2[i][j] = (0..3).map(|k| hat[i][k] * hat[k][j]).sum();
        }
    }
    let mut out = [[0.0; 4]; 4];
    out[3][3] = 1.0;
    let id = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = id(i, j) + t.sin() * hat[i][j] + (1.0 - t.cos()) * hat2[i][j];
            let g = id(i, j) * t + (1.0 - t.cos()) * hat[i][j] + (t - t.sin()) * hat2[i][j];
            out[i][3] += g * v[j];
        }
    }
    out
}

/// Step `label`'s matrix at `q`; a pose too long for a grid is read from its
/// entries `r11 … pz` listed below it.
fn eval(ex: &Explanation, label: &str, q: &[f64]) -> Vec<Vec<f64>> {
    let m = ex.matrix(label).unwrap_or_else(|| {
        let entry = |i: usize, j: usize| {
            let name = match j {
                3 => ["p_x", "p_y", "p_z"][i].to_string(),
                _ => format!("r_{}{}", i + 1, j + 1),
            };
            ex.matrix(&name)
                .unwrap_or_else(|| panic!("no step {label} nor {name}"))[0][0]
                .clone()
        };
        (0..3)
            .map(|i| (0..4).map(|j| entry(i, j)).collect())
            .collect()
    });
    let v = ex.fk.symbol_values(q, &Default::default()).unwrap();
    m.iter()
        .map(|r| r.iter().map(|e| e.eval(&v)).collect())
        .collect()
}

fn assert_close(got: &[Vec<f64>], want: &[Vec<f64>], what: &str) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        for (j, (a, b)) in g.iter().zip(w).enumerate() {
            assert!(
                (a - b).abs() < 1e-9,
                "{what} ({}, {}): {a} vs {b}",
                i + 1,
                j + 1
            );
        }
    }
}

fn check_screw_reference(file: &str, notation: Option<Notation>) {
    let (model, r) = screw_model(file);
    let body = r["frame"] == "body";
    let letter = if body { "B" } else { "S" };
    let options = Options {
        notation,
        ..Default::default()
    };
    let ex = explain(&model, "tool", &options).unwrap();
    assert_eq!(
        ex.notation,
        if body {
            Notation::ScrewBody
        } else {
            Notation::Screw
        },
        "{file}"
    );
    let published = axes(&r);
    // S_i (or B_i) as listed: the published axes.
    for (k, s) in published.iter().enumerate() {
        let listed = eval(&ex, &format!("{letter}_{}", k + 1), &vec![0.0; model.dof()]);
        let listed: Vec<f64> = listed.iter().map(|r| r[0]).collect();
        assert_close(
            &[listed],
            &[s.to_vec()],
            &format!("{file} {letter}_{}", k + 1),
        );
    }
    for case in r["cases"].as_array().unwrap().iter().take(8) {
        let q = floats(&case["q"]);
        for (k, s) in published.iter().enumerate() {
            let label = format!("e^([{letter}_{}]θ_{})", k + 1, k + 1);
            let want: Vec<Vec<f64>> = closed_form(s, q[k]).iter().map(|r| r.to_vec()).collect();
            assert_close(
                &eval(&ex, &label, &q),
                &want,
                &format!("{file} {label} at {q:?}"),
            );
        }
        assert_close(
            &eval(&ex, "T(θ)", &q),
            &rows(&case["T"]),
            &format!("{file} T at {q:?}"),
        );
    }
}

#[test]
fn ur5_space_exponentials_are_lynch_and_parks_closed_form() {
    check_screw_reference("ur5_space", Some(Notation::Screw));
}

#[test]
fn ur5_body_form_is_recognised_and_matches_fkinbody() {
    check_screw_reference("ur5_body", None);
}

#[test]
fn rrprrr_prismatic_exponential_is_v_theta() {
    check_screw_reference("rrprrr_space", Some(Notation::Screw));
}

#[test]
fn screw_form_of_a_dh_arm_on_request_matches_its_dh_poses() {
    let model = fwdkin::builtin::load("puma560").unwrap();
    let options = Options {
        notation: Some(Notation::Screw),
        ..Default::default()
    };
    let ex = explain(&model, "tool", &options).unwrap();
    let r = reference("dh/puma560.json");
    for case in r["cases"].as_array().unwrap().iter().take(4) {
        let q = floats(&case["q"]);
        let want = case.get("T").or(case.get("fkine")).unwrap();
        assert_close(
            &eval(&ex, "T(θ)", &q)[..3],
            &rows(want)[..3],
            "puma560 T(θ)",
        );
    }
}

#[test]
fn a_dh_notation_forced_on_a_screw_model_is_an_error() {
    let (model, _) = screw_model("ur5_space");
    let options = Options {
        notation: Some(Notation::StandardDh),
        ..Default::default()
    };
    let err = explain(&model, "tool", &options).unwrap_err().to_string();
    assert!(err.contains("not a standard DH table"), "{err}");
}

fn cell_value(m: &Math) -> f64 {
    let s = m.plain().replace('−', "-");
    match s.as_str() {
        "π/2" => std::f64::consts::FRAC_PI_2,
        "-π/2" => -std::f64::consts::FRAC_PI_2,
        "π_" | "π" => std::f64::consts::PI,
        s if s.starts_with("θ") => 0.0, // the joint variable itself
        s => s.parse().unwrap_or_else(|_| panic!("cell {s}")),
    }
}

#[test]
fn puma560_dh_table_rows_are_the_textbook_table() {
    let model = fwdkin::builtin::load("puma560").unwrap();
    let ex = explain(&model, "tool", &Options::default()).unwrap();
    let (header, table) = ex
        .sections
        .iter()
        .flat_map(|s| &s.items)
        .find_map(|i| match i {
            Item::Table { header, rows } => Some((header, rows)),
            _ => None,
        })
        .expect("a DH table");
    let heads: Vec<String> = header.iter().map(Math::plain).collect();
    assert_eq!(heads, ["i", "θ_i", "d_i", "a_i", "α_i", "type", "offset"]);
    let r = reference("dh/puma560.json");
    let links = r["links"].as_array().unwrap();
    assert_eq!(table.len(), links.len());
    for (k, (row, link)) in table.iter().zip(links).enumerate() {
        assert_eq!(row[1].plain(), format!("θ_{}", k + 1), "row {}", k + 1);
        for (c, key) in [(2, "d"), (3, "a"), (4, "alpha"), (6, "offset")] {
            let want = link[key].as_f64().unwrap();
            let got = cell_value(&row[c]);
            assert!(
                (got - want).abs() < 1e-9,
                "row {} {key}: {got} vs {want}",
                k + 1
            );
        }
        assert_eq!(row[5].plain(), "R");
    }
}

/// Regression: the Puma 560's T_05 ran 112 pt past the right margin.
#[test]
fn puma560_latex_has_no_overfull_lines() {
    let model = fwdkin::builtin::load("puma560").unwrap();
    let ex = explain(&model, "tool", &Options::default()).unwrap();
    let tex = ex.render(fwdkin::explain::Format::Latex);
    // The wide T_05 keeps its grid, with its long entries named and listed.
    assert!(tex.contains("\\text{where}"), "{tex}");
    assert!(
        tex.contains("p_{x} &= 0.15005 s_{1} + 0.4318 c_{1} c_{2}"),
        "{tex}"
    );
    let dir = std::env::temp_dir().join(format!("fwdkin-explain-tex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("puma.tex"), tex).unwrap();
    match std::process::Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "puma.tex"])
        .current_dir(&dir)
        .output()
    {
        Ok(out) => {
            let log = String::from_utf8_lossy(&out.stdout);
            assert!(out.status.success(), "pdflatex failed: {log}");
            assert!(!log.contains("Overfull \\hbox"), "{log}");
        }
        Err(_) => eprintln!("note: pdflatex not found; the LaTeX was not compiled"),
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A screw joint of pitch h = ω·v: its exponential has the hθω term of
/// (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v.
#[test]
fn screw_joint_with_pitch_exponential_is_the_closed_form() {
    let axes = vec![
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.6, 0.0, 0.8, 0.1, 0.5, -0.2], // pitch 0.6·0.1 − 0.8·0.2 = −0.1
        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    ];
    let home = Pose::trans(0.4, -0.1, 1.0) * Pose::rot_y(0.3);
    for (frame, notation) in [
        (ScrewFrame::Space, Notation::Screw),
        (ScrewFrame::Body, Notation::ScrewBody),
    ] {
        let model = ScrewChain::new("helix", frame, axes.clone(), home)
            .to_model()
            .unwrap();
        let options = Options {
            notation: Some(notation),
            ..Default::default()
        };
        let ex = explain(&model, "tool", &options).unwrap();
        let letter = if frame == ScrewFrame::Body { "B" } else { "S" };
        for q in [[0.3, -0.7, 0.2], [1.9, 2.4, -0.5]] {
            for (k, s) in axes.iter().enumerate() {
                let label = format!("e^([{letter}_{}]θ_{})", k + 1, k + 1);
                let want: Vec<Vec<f64>> = closed_form(s, q[k]).iter().map(|r| r.to_vec()).collect();
                assert_close(&eval(&ex, &label, &q), &want, &label);
            }
            // T = e^[S1]θ1 ⋯ M (space) or M e^[B1]θ1 ⋯ (body), from the closed forms.
            let mut product = [[0.0; 4]; 4];
            for i in 0..4 {
                product[i][i] = 1.0;
            }
            let mul = |a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]| {
                let mut c = [[0.0; 4]; 4];
                for i in 0..4 {
                    for j in 0..4 {
                        c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
                    }
                }
                c
            };
            let m = home.to_matrix();
            if frame == ScrewFrame::Body {
                product = m;
            }
            for (k, s) in axes.iter().enumerate() {
                product = mul(&product, &closed_form(s, q[k]));
            }
            if frame == ScrewFrame::Space {
                product = mul(&product, &m);
            }
            let want: Vec<Vec<f64>> = product.iter().map(|r| r.to_vec()).collect();
            assert_close(&eval(&ex, "T(θ)", &q), &want, "T(θ)");
        }
    }
}

/// Craig's table of the same arm: row i has α_{i−1}, a_{i−1} of Spong's row
/// i − 1 (zero for the first) and the same d_i.
#[test]
fn puma560_modified_dh_table_is_craigs_shift_of_the_textbook_table() {
    let model = fwdkin::builtin::load("puma560-mdh").unwrap();
    let ex = explain(&model, "tool", &Options::default()).unwrap();
    let (header, table) = ex
        .sections
        .iter()
        .flat_map(|s| &s.items)
        .find_map(|i| match i {
            Item::Table { header, rows } => Some((header, rows)),
            _ => None,
        })
        .expect("a DH table");
    let heads: Vec<String> = header.iter().map(Math::plain).collect();
    assert_eq!(
        heads,
        ["i", "α_i−1", "a_i−1", "θ_i", "d_i", "type", "offset"]
    );
    let r = reference("dh/puma560.json");
    let links = r["links"].as_array().unwrap();
    for (k, row) in table.iter().enumerate() {
        let prev = |key: &str| match k {
            0 => 0.0,
            _ => links[k - 1][key].as_f64().unwrap(),
        };
        assert!(
            (cell_value(&row[1]) - prev("alpha")).abs() < 1e-9,
            "row {}",
            k + 1
        );
        assert!(
            (cell_value(&row[2]) - prev("a")).abs() < 1e-9,
            "row {}",
            k + 1
        );
        assert_eq!(row[3].plain(), format!("θ_{}", k + 1));
        let d = links[k]["d"].as_f64().unwrap();
        assert!((cell_value(&row[4]) - d).abs() < 1e-9, "row {} d", k + 1);
    }
}
