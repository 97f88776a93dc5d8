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
