//! xacro expansion against Python xacro's output (made once with `xacro` from
//! PyPI, stored in tests/data/xacro/expected/), compared after
//! canonicalisation, and FK of both.

use fwdkin::frontend::xacro::expand_file;
use fwdkin::LoadOptions;
use std::path::PathBuf;

fn data(p: &str) -> String {
    format!("{}/tests/data/xacro/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn options() -> LoadOptions {
    LoadOptions {
        xacro_args: Vec::new(),
        package_paths: vec![PathBuf::from(data(""))],
    }
}

/// Two attribute values agree: the same text, or the same numbers token by token.
fn same_value(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    let ta: Vec<&str> = a.split_whitespace().collect();
    let tb: Vec<&str> = b.split_whitespace().collect();
    ta.len() == tb.len()
        && ta
            .iter()
            .zip(&tb)
            .all(|(x, y)| match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(p), Ok(q)) => p == q,
                _ => x == y,
            })
}

fn canonical_diff(a: roxmltree::Node, b: roxmltree::Node, path: &str, out: &mut Vec<String>) {
    let here = format!("{path}/{}", a.tag_name().name());
    if a.tag_name().name() != b.tag_name().name() {
        out.push(format!(
            "{here}: <{}> vs <{}>",
            a.tag_name().name(),
            b.tag_name().name()
        ));
        return;
    }
    let mut aa: Vec<(&str, &str)> = a.attributes().map(|x| (x.name(), x.value())).collect();
    let mut ba: Vec<(&str, &str)> = b.attributes().map(|x| (x.name(), x.value())).collect();
    aa.sort();
    ba.sort();
    if aa.len() != ba.len()
        || aa
            .iter()
            .zip(&ba)
            .any(|((n1, v1), (n2, v2))| n1 != n2 || !same_value(v1, v2))
    {
        out.push(format!("{here}: attributes {aa:?} vs {ba:?}"));
    }
    let text = |n: roxmltree::Node| -> String {
        n.children()
            .filter(|c| c.is_text())
            .filter_map(|c| c.text())
            .collect::<String>()
            .trim()
            .to_string()
    };
    if !same_value(&text(a), &text(b)) {
        out.push(format!("{here}: text '{}' vs '{}'", text(a), text(b)));
    }
    let ca: Vec<_> = a.children().filter(|c| c.is_element()).collect();
    let cb: Vec<_> = b.children().filter(|c| c.is_element()).collect();
    if ca.len() != cb.len() {
        out.push(format!("{here}: {} children vs {}", ca.len(), cb.len()));
    }
    for (x, y) in ca.into_iter().zip(cb) {
        canonical_diff(x, y, &here, out);
    }
}

fn assert_same_as_python_xacro(entry: &str, expected: &str) {
    let mine = expand_file(&data(entry), &options()).unwrap();
    let theirs = std::fs::read_to_string(data(expected)).unwrap();
    let a = roxmltree::Document::parse(&mine.urdf).unwrap();
    let b = roxmltree::Document::parse(&theirs).unwrap();
    let mut diffs = Vec::new();
    canonical_diff(a.root_element(), b.root_element(), "", &mut diffs);
    assert!(
        diffs.is_empty(),
        "{entry} differs from Python xacro:\n{}",
        diffs.join("\n")
    );

    // FK of fwdkin's expansion equals FK of Python xacro's output.
    let m1 = fwdkin::frontend::xacro::load_expansion(&mine, entry).unwrap();
    // A literal `${` (written `$${`) would read as an unexpanded xacro file
    // to the plain URDF reader; it sits in no kinematic element.
    let plain = theirs.replace("${", "{");
    let m2 = fwdkin::frontend::urdf::load_str(&plain, Some(expected)).unwrap();
    assert_eq!(m1.dof(), m2.dof());
    let q: Vec<f64> = (0..m1.dof()).map(|i| 0.3 - 0.17 * i as f64).collect();
    assert_eq!(m1.frames().len(), m2.frames().len());
    for frame in m2.frames().iter().map(|f| f.name.clone()) {
        let p1 = m1.frame_pose(&q, &frame).unwrap();
        let p2 = m2.frame_pose(&q, &frame).unwrap();
        assert!(p1.max_abs_diff(&p2) < 1e-12, "{frame}");
    }
}

#[test]
fn demo_package_expands_as_python_xacro_does() {
    assert_same_as_python_xacro(
        "demo_description/urdf/demo.urdf.xacro",
        "expected/demo.urdf",
    );
}

#[test]
fn every_feature_expands_as_python_xacro_does() {
    // Number and bool formatting, lazy and scoped properties, defaults,
    // remove, blocks, xacro:call, if/unless, string methods, math.
    assert_same_as_python_xacro("features/features.urdf.xacro", "expected/features.urdf");
}

#[test]
fn abb_irb2400_expands_as_python_xacro_does() {
    // ROS-Industrial's package: $(find) of itself and of a sibling package
    // (abb_resources), macros without parameters, properties in a third file.
    assert_same_as_python_xacro(
        "abb/abb_irb2400_support/urdf/irb2400_12_155.xacro",
        "expected/abb_irb2400_12_155.urdf",
    );
}

#[test]
fn abb_irb2400_finds_its_sibling_package_without_a_package_path() {
    // The search up from the file finds abb_resources beside abb_irb2400_support.
    let path = data("abb/abb_irb2400_support/urdf/irb2400_12_155.xacro");
    let model = fwdkin::load_with_options(&path, &LoadOptions::default()).unwrap();
    assert!(model.diagnostics().is_empty(), "{:?}", model.diagnostics());
    assert_eq!(model.dof(), 6);
    // tool0 at q = 0: x = 0.1 + 0.755 + 0.085, z = 0.615 + 0.705 + 0.135.
    let t = model.frame_pose(&[0.0; 6], "tool0").unwrap();
    let want = [0.94, 0.0, 1.455];
    for (got, want) in t.translation.iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{:?}", t.translation);
    }
}

#[test]
fn demo_package_loads_through_fwdkin_load_with_args() {
    let mut o = options();
    o.xacro_args.push(("prefix".into(), "right_".into()));
    o.xacro_args.push(("with_gripper".into(), "false".into()));
    let model =
        fwdkin::load_with_options(&data("demo_description/urdf/demo.urdf.xacro"), &o).unwrap();
    assert!(model.frame_id("right_tool0").is_ok());
    assert!(model.frame_id("right_finger_1").is_err());
    // The prefix is not 'left_', so the arm stands at y = +0.25.
    let base = model
        .frame_pose(&vec![0.0; model.dof()], "right_base_link")
        .unwrap();
    assert!((base.translation[1] - 0.25).abs() < 1e-15);
}

#[test]
fn ur5e_description_reads_its_yaml_and_expands_as_python_xacro_does() {
    // Universal Robots' ur_common.xacro reads the four YAML files of
    // config/ur5e with xacro.load_yaml (`!degrees` tags, nested dicts,
    // properties with scope="parent", `name:=^` defaults, meshes by macro).
    assert_same_as_python_xacro("ur_description/urdf/ur5e.urdf.xacro", "expected/ur5e.urdf");
}

/// The standard-DH transform of one joint (textbook form:
/// Rz(θ)·Tz(d)·Tx(a)·Rx(α)), as a row-major 4×4 matrix.
fn dh(theta: f64, d: f64, a: f64, alpha: f64) -> [[f64; 4]; 4] {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    [
        [ct, -st * ca, st * sa, a * ct],
        [st, ct * ca, -ct * sa, a * st],
        [0.0, sa, ca, d],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn mul(x: &[[f64; 4]; 4], y: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut out = [[0.0; 4]; 4];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..4).map(|k| x[i][k] * y[k][j]).sum();
        }
    }
    out
}

#[test]
fn ur5e_tool0_matches_the_published_dh_table() {
    // Universal Robots' published UR5e DH table (the values of
    // config/ur5e/default_kinematics.yaml; physical_parameters.yaml holds
    // rounded ones, d1 = 0.163, that the chain does not use).
    let d = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996];
    let a = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0];
    let half_pi = std::f64::consts::FRAC_PI_2;
    let alpha = [half_pi, 0.0, 0.0, half_pi, -half_pi, 0.0];
    let model = fwdkin::load_with_options(&data("ur_description/urdf/ur5e.urdf.xacro"), &options())
        .unwrap();
    assert_eq!(model.dof(), 6);
    for q in [[0.0; 6], [0.4, -1.2, 0.9, -0.6, 1.3, -2.1]] {
        // DH frame 0 is the controller's Base, which the description calls
        // `base`: base_link (the world here) turned by π about z.
        let mut want = [
            [-1.0, 0.0, 0.0, 0.0],
            [0.0, -1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        for i in 0..6 {
            want = mul(&want, &dh(q[i], d[i], a[i], alpha[i]));
        }
        let got = model.frame_pose(&q, "tool0").unwrap().to_matrix();
        for i in 0..4 {
            for j in 0..4 {
                // The YAML's angles are 1.570796327 (2e-10 off π/2) and its
                // offsets 2e-11: agreement to 1e-8 m and rad.
                assert!(
                    (got[i][j] - want[i][j]).abs() < 1e-8,
                    "q = {q:?}: tool0 {got:?} vs DH {want:?}"
                );
            }
        }
    }
    // At q = 0 the arm is stretched out along the base's -x (x of base_link):
    // x = 0.425 + 0.3922, y = 0.1333 + 0.0996, z = 0.1625 - 0.0997.
    let t = model.frame_pose(&[0.0; 6], "tool0").unwrap().translation;
    let want = [0.8172, 0.2329, 0.0628];
    for (g, w) in t.iter().zip(want) {
        assert!((g - w).abs() < 1e-8, "{t:?}");
    }
}
