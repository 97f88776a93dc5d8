//! Warnings as typed diagnostics (issue #11): a front end's warning is a
//! `Diagnostic` with its severity, the element's line and column, and what
//! it is about, carried by the loaded model (`Model::diagnostics`).

use fwdkin::{Diagnostic, Location, Severity};

/// A `<visual>` without `<geometry>` (skipped with a warning) on line 3,
/// column 5 (counted by hand: four spaces of indent).
const URDF: &str = r#"<robot name="r">
  <link name="base">
    <visual name="v"><origin xyz="0 0 0"/></visual>
  </link>
  <link name="arm"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"#;

fn visual_warning(file: Option<&str>) -> Diagnostic {
    Diagnostic {
        severity: Severity::Warning,
        location: Some(Location {
            file: file.map(str::to_string),
            line: 3,
            column: 5,
        }),
        subject: r#"<visual name="v">"#.into(),
        message: "link 'base' <visual> has no <geometry>; skipped".into(),
    }
}

#[test]
fn a_skipped_urdf_element_is_a_warning_at_its_line_and_column() {
    let model = fwdkin::frontend::urdf::load_str(URDF, Some("r.urdf")).unwrap();
    assert_eq!(model.diagnostics(), [visual_warning(Some("r.urdf"))]);
    // Printed as the CLI prints it (pinned by the README).
    assert_eq!(
        model.diagnostics()[0].to_string(),
        "r.urdf:3:5: warning: link 'base' <visual> has no <geometry>; skipped"
    );
}

#[test]
fn fwdkin_load_returns_the_model_with_its_load_diagnostics() {
    let dir = std::env::temp_dir().join(format!("fwdkin-diagnostics-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("r.urdf");
    std::fs::write(&path, URDF).unwrap();
    let spec = path.to_str().unwrap();
    let model = fwdkin::load(spec).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(model.diagnostics(), [visual_warning(Some(spec))]);
    assert_eq!(model.dof(), 1);
}

#[test]
fn diagnostics_survive_model_edits_and_do_not_change_equality() {
    let model = fwdkin::frontend::urdf::load_str(URDF, None).unwrap();
    let renamed = model.clone().with_name("other").with_name("r");
    assert_eq!(renamed.diagnostics(), model.diagnostics());
    // The same robot loaded without the warning is the same model.
    let clean = URDF.replace(r#"<visual name="v"><origin xyz="0 0 0"/></visual>"#, "");
    let clean = fwdkin::frontend::urdf::load_str(&clean, None).unwrap();
    assert!(clean.diagnostics().is_empty());
    assert_eq!(clean, model);
    // A model built in code has none.
    assert!(fwdkin::load("builtin:planar2r")
        .unwrap()
        .diagnostics()
        .is_empty());
}

#[test]
fn a_toml_model_file_passes_on_its_wrapped_urdfs_diagnostics() {
    let dir = std::env::temp_dir().join(format!("fwdkin-diagnostics-toml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("r.urdf"), URDF).unwrap();
    let toml = dir.join("r.toml");
    std::fs::write(&toml, "urdf = \"r.urdf\"\n").unwrap();
    let model = fwdkin::load(toml.to_str().unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let [d] = model.diagnostics() else {
        panic!("{:?}", model.diagnostics())
    };
    assert_eq!(d.severity, Severity::Warning);
    assert_eq!(d.subject, r#"<visual name="v">"#);
    let at = d.location.as_ref().unwrap();
    assert!(at.file.as_deref().unwrap().ends_with("r.urdf"), "{at}");
    assert_eq!((at.line, at.column), (3, 5));
}

#[test]
fn an_mjcf_equality_kept_but_not_applied_is_a_warning_at_its_element() {
    let mjcf = r#"<mujoco model="m">
  <worldbody>
    <body name="a"><joint name="j1" type="hinge"/><geom size="0.1"/>
      <body name="b"><joint name="j2" type="hinge"/><geom size="0.1"/></body>
    </body>
  </worldbody>
  <equality>
      <joint joint1="j1" joint2="j2"/>
  </equality>
</mujoco>"#;
    let model = fwdkin::frontend::mjcf::load_str(mjcf, Some("m.xml")).unwrap();
    let [d] = model.diagnostics() else {
        panic!("{:?}", model.diagnostics())
    };
    assert_eq!(d.severity, Severity::Warning);
    assert_eq!(d.subject, "<joint>");
    let at = d.location.as_ref().unwrap();
    assert_eq!(
        (at.file.as_deref(), at.line, at.column),
        (Some("m.xml"), 8, 7)
    );
    assert!(d.message.contains("not applied"), "{d}");
}
