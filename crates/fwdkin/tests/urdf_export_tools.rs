//! Every URDF fwdkin writes is accepted by URDF tools: it loads back in
//! fwdkin without a warning, and urdfdom's `check_urdf` (Debian
//! `liburdfdom-tools`) accepts it. The `check_urdf` test is `#[ignore]`d
//! because it needs that program; CI's `.ci/steps/10-urdfdom.sh` installs it
//! and runs `cargo test -p fwdkin --test urdf_export_tools -- --ignored`.

mod support;

use fwdkin::export::urdf::to_urdf;
use fwdkin::Model;

/// Every built-in, every reference robot (DH, POE, screw, URDF) and the joint-type zoo.
fn every_model() -> Vec<Model> {
    let mut models: Vec<Model> = fwdkin::builtin::BUILTINS
        .iter()
        .map(|(name, _)| fwdkin::load(&format!("builtin:{name}")).unwrap())
        .collect();
    for r in support::models::dh_references()
        .into_iter()
        .chain(support::models::poe_references())
        .chain(support::models::screw_references())
    {
        models.push(r.model);
    }
    for f in support::urdf_files(&[
        "urdf/joint_types.urdf",
        "urdf/mimic_chain.urdf",
        "urdf/axes.urdf",
    ]) {
        models.push(support::load(&f));
    }
    models
}

#[test]
fn every_export_loads_back_without_warnings() {
    for model in every_model() {
        let text = to_urdf(&model).unwrap().text;
        let back = fwdkin::frontend::urdf::load_str(&text, Some("out.urdf"))
            .unwrap_or_else(|e| panic!("{}: {e}", model.name()));
        let warnings = back.diagnostics();
        assert!(warnings.is_empty(), "{}: {warnings:?}", model.name());
    }
}

#[test]
#[ignore = "needs urdfdom's check_urdf (CI step 10-urdfdom.sh installs it)"]
fn check_urdf_accepts_every_export() {
    let dir = std::env::temp_dir().join(format!("fwdkin-check-urdf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    let models = every_model();
    for (i, model) in models.iter().enumerate() {
        let path = dir.join(format!("{i:02}.urdf"));
        std::fs::write(&path, to_urdf(model).unwrap().text).unwrap();
        let out = std::process::Command::new("check_urdf")
            .arg(&path)
            .output()
            .expect("check_urdf not found: apt-get install liburdfdom-tools");
        if !out.status.success() {
            failures.push(format!(
                "{} ({}): {}{}",
                model.name(),
                path.display(),
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "check_urdf refused:\n{}",
        failures.join("\n")
    );
    assert!(models.len() > 15, "only {} models checked", models.len());
    let _ = std::fs::remove_dir_all(&dir);
}
