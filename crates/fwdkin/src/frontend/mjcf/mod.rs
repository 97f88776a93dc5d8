//! MJCF, MuJoCo's XML model format: the subset that decides kinematics, read
//! exactly as MuJoCo's compiler reads it (checked against `mujoco`'s own
//! `mj_kinematics` to 1e-9 on real models, see `tests/mjcf_reference.rs`).
//!
//! # What is read
//! - `<compiler angle eulerseq autolimits meshdir assetdir>`; angles are in
//!   degrees unless `angle="radian"` (MuJoCo's default).
//! - `<default>` classes, nested, for `<joint>`, `<geom>`, `<site>` and
//!   `<camera>`: the top-level `<default>` is class `main`, a nested class
//!   starts from its parent's values; an element uses its own `class`, else
//!   the nearest enclosing `childclass` (body or frame), else `main`; its own
//!   attributes override the class's.
//! - `<worldbody>`, nested `<body pos ...>` with every orientation form
//!   (`quat` w x y z, `axisangle`, `euler` with `eulerseq`, `xyaxes`,
//!   `zaxis`), `<frame>` (its placement composed into its children).
//! - `<joint>` hinge and slide with `pos` (the anchor, in the body frame),
//!   `axis` (default `0 0 1`), `range`, `limited` (`auto` follows
//!   `autolimits`), `ref`; several joints in one body in MuJoCo's order.
//!   `ball`, `free` and `<freejoint>` are read and refused by name (the model
//!   has no such joints yet).
//! - `<site>` and `<camera>` as named frames on their body; geoms as visuals
//!   (mesh files resolved against `meshdir`); `<include file>` relative to the main
//!   file's directory (as MuJoCo, also inside included files), cycles refused; `<equality>` kept (listed as warnings and
//!   in [`Mjcf::equalities`], not applied); `<keyframe>` qpos as
//!   [`Mjcf::keyframes`].
//!
//! # Names
//! Each body is a link whose frame carries the body's name (`world` is the
//! root). A name used by one body, site or camera only is the frame's name;
//! a name shared across kinds gets the kind as prefix (`body:NAME`,
//! `site:NAME`, `camera:NAME`). Unnamed elements get `body_ID`, `joint_ID`,
//! `site_ID`, `camera_ID` with MuJoCo's id, made unique if a real name has
//! taken them. `q` is MuJoCo's `qpos`, in MuJoCo's order.
//!
//! # What is ignored
//! `<option>`, `<size>`, `<visual>`, `<statistic>`, `<actuator>`, `<sensor>`,
//! `<contact>`, `<tendon>`, `<extension>`, `<custom>`, `<deformable>`,
//! `<light>`, `<inertial>`, every dynamics attribute, plane/hfield/sdf geoms.
//!
//! ```
//! let xml = r#"<mujoco><worldbody>
//!   <body name="arm" pos="0 0 1"><joint name="j" axis="0 0 1"/>
//!     <site name="tip" pos="1 0 0"/></body>
//! </worldbody></mujoco>"#;
//! let model = fwdkin::frontend::mjcf::load_str(xml, None).unwrap();
//! let p = model.frame_pose(&[std::f64::consts::FRAC_PI_2], "tip").unwrap();
//! assert!((p.translation[1] - 1.0).abs() < 1e-12 && (p.translation[2] - 1.0).abs() < 1e-12);
//! ```

mod assets;
mod bodies;
mod build;
mod compiler;
mod defaults;
mod extras;
mod numbers;
mod orientation;
mod source;

pub use extras::{Equality, Keyframe};

use crate::error::{Error, Result};
use crate::Model;

/// A loaded MJCF model with what the model itself does not hold.
#[derive(Clone, Debug)]
pub struct Mjcf {
    /// The kinematic model, with the warnings of loading it in
    /// [`Model::diagnostics`].
    pub model: Model,
    /// MuJoCo's `qpos0` (each joint's `ref`).
    pub qpos0: Vec<f64>,
    /// The `<keyframe>` configurations.
    pub keyframes: Vec<Keyframe>,
    /// The `<equality>` constraints, not applied.
    pub equalities: Vec<Equality>,
}

/// Loads an MJCF file; its warnings (an equality kept but not applied) are
/// in the model's [`Model::diagnostics`].
pub fn load_file(path: &str) -> Result<Model> {
    read_file(path).map(|m| m.model)
}

/// Loads an MJCF model from a string; `file_name` is named in errors and
/// includes are resolved relative to it.
pub fn load_str(text: &str, file_name: Option<&str>) -> Result<Model> {
    read_str(text, file_name).map(|m| m.model)
}

/// Reads an MJCF file with its keyframes and equalities.
pub fn read_file(path: &str) -> Result<Mjcf> {
    let bytes = crate::input::read_bytes(path)?;
    let text = String::from_utf8(bytes).map_err(|e| Error::Parse {
        location: crate::error::Location::from_offset(Some(path), "", 0),
        message: format!(
            "not UTF-8: invalid byte at offset {}",
            e.utf8_error().valid_up_to()
        ),
    })?;
    read_str(&text, Some(path))
}

/// Reads an MJCF model from a string with its keyframes and equalities.
pub fn read_str(text: &str, file_name: Option<&str>) -> Result<Mjcf> {
    let mut warnings = Vec::new();
    read_inner(text, file_name, None, &mut warnings).map_err(|e| {
        // Stopped at the first error: say how many more `check` finds.
        crate::frontend::model_file::with_more_errors(e, &check_str(text, file_name))
    })
}

/// Every problem of an MJCF model, as `fwdkin check` lists them: an element
/// with an error (a joint, a site, a body) is reported and left out, and
/// reading goes on; the model builder reports every problem it finds. Each
/// at its element (`file:line:column`), errors first in file order, then
/// warnings.
///
/// ```
/// let xml = r#"<mujoco><worldbody>
///   <body name="a"><joint name="j" axis="0 0 0"/></body>
///   <body name="b"><joint name="k" type="twist"/></body>
/// </worldbody></mujoco>"#;
/// let problems = fwdkin::frontend::mjcf::check_str(xml, Some("arm.xml"));
/// assert_eq!(problems.len(), 2);
/// assert_eq!(problems[1].location.as_ref().unwrap().line, 3);
/// ```
pub fn check_str(
    text: &str,
    file_name: Option<&str>,
) -> Vec<crate::frontend::urdf::check::Problem> {
    let mut errors = Vec::new();
    let mut warnings = Vec::new();
    let collected = std::cell::RefCell::new(Vec::new());
    let result = read_inner(text, file_name, Some(&collected), &mut warnings);
    errors.extend(collected.into_inner());
    if let Err(e) = result {
        if !errors.contains(&e) {
            errors.push(e);
        }
    }
    let mut problems: Vec<_> = errors
        .into_iter()
        .map(crate::frontend::model_file::problem_of)
        .collect();
    problems.sort_by_key(|p| {
        p.location
            .as_ref()
            .map(|l| (l.file.clone(), l.line, l.column))
    });
    problems.extend(
        warnings
            .iter()
            .map(crate::frontend::urdf::check::Problem::from_diagnostic),
    );
    problems
}

/// [`check_str`] of a file; one that cannot be read is one problem.
pub fn check_file(path: &str) -> Vec<crate::frontend::urdf::check::Problem> {
    match crate::input::read_bytes(path).map(String::from_utf8) {
        Ok(Ok(text)) => check_str(&text, Some(path)),
        // The loader names the offending byte.
        Ok(Err(_)) | Err(_) => match read_file(path) {
            Ok(m) => m
                .model
                .diagnostics()
                .iter()
                .map(crate::frontend::urdf::check::Problem::from_diagnostic)
                .collect(),
            Err(e) => vec![crate::frontend::model_file::problem_of(e)],
        },
    }
}

/// Reads the model; with `checking`, errors go there and reading goes on
/// where it can; the warnings go to `warnings` too.
fn read_inner(
    text: &str,
    file_name: Option<&str>,
    checking: Option<&std::cell::RefCell<Vec<Error>>>,
    warnings_out: &mut Vec<crate::Diagnostic>,
) -> Result<Mjcf> {
    let (mut files, root) = source::read(text, file_name.unwrap_or(""))?;
    if checking.is_some() {
        files.checking = Some(Default::default());
    }
    let result = read_files(&mut files, &root);
    if let (Some(out), Some(c)) = (checking, files.checking.take()) {
        out.borrow_mut().extend(c.into_inner());
    }
    warnings_out.extend(files.warnings.iter().cloned());
    result
}

fn read_files(files: &mut source::Files, root: &source::El) -> Result<Mjcf> {
    let compiler = compiler::read(files, root)?;
    let classes = defaults::read(files, root)?;
    let (meshes, materials) = assets::read(files, root, &compiler)?;
    let cx = bodies::Context {
        files,
        classes: &classes,
        compiler: &compiler,
        meshes: &meshes,
        materials: &materials,
    };
    let world = bodies::read_world(&cx, root)?;
    let name = root
        .attr("model")
        .map(|a| a.value.clone())
        .unwrap_or_else(|| "MuJoCo Model".into());
    let (model, qpos0) = build::build(files, &name, &world)?;
    let keyframes = extras::keyframes(files, root, &qpos0)?;
    let equalities = extras::equalities(root);
    for (e, el) in equalities.iter().zip(
        root.children_named("equality")
            .flat_map(|e| e.children.iter()),
    ) {
        files.warn(
            el.at,
            format!(
                "{} is kept but not applied (as in MuJoCo's mj_kinematics)",
                e.describe()
            ),
        );
    }
    for (k, el) in keyframes.iter().zip(
        root.children_named("keyframe")
            .flat_map(|e| e.children_named("key")),
    ) {
        if let Err(e) = model.check_q(&k.qpos) {
            let at = el.attr("qpos").map_or(el.at, |a| a.at);
            files.report(files.error(at, format!("<key '{}'>: qpos: {e}", k.name)))?;
        }
    }
    // The model keeps the keyframes as named configurations and the
    // equalities (listed by `fwdkin info`, written back by the exporters).
    let configurations = keyframes
        .iter()
        .map(|k| crate::model::NamedConfiguration {
            name: k.name.clone(),
            q: k.qpos.clone(),
        })
        .collect();
    let model = model
        .with_configurations(configurations)?
        .with_equalities(equalities.clone())
        .with_diagnostics(files.warnings.clone());
    Ok(Mjcf {
        model,
        qpos0,
        keyframes,
        equalities,
    })
}
