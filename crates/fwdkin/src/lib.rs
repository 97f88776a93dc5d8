//! # fwdkin — forward kinematics of robot manipulators
//!
//! Given a robot and its joint variables θ, fwdkin computes the pose of every
//! link frame and of the end effector, `T_be(θ) = T_b0 · T_01(θ1) ⋯ T_{n-1,n}(θn) · T_ne`.
//!
//! It works like a compiler: every front end ([`frontend::dh`], modified DH,
//! POE, screw axes, ETS strings, URDF) compiles a description into one
//! [`Model`], a tree of links and joints with named frames; every back end
//! (numeric FK, batches, Jacobians, workspaces, symbolic FK, export) reads only
//! that model.
//!
//! ```
//! let model = fwdkin::load("builtin:planar2r").unwrap();
//! let mut data = model.data();
//! model.forward_kinematics(&[0.3, -0.5], &mut data).unwrap();
//! let tool = model.frame_index("tool").unwrap();
//! let o_m_tool = data.o_m_frame[tool]; // world_T_tool
//! assert!(o_m_tool.translation[2].abs() < 1e-15);
//! ```
//!
//! Poses are fwdkin's own [`Pose`] (`a_T_b`: maps coordinates in frame b to
//! frame a); conversions to `nalgebra` and `glam` types sit behind the cargo
//! features of the same names.
#![warn(missing_docs)]

pub mod analysis;
pub mod batch;
pub mod builtin;
pub mod derive;
pub mod elementary;
pub mod error;
pub mod escape;
pub mod explain;
pub mod export;
pub mod expr;
pub mod fk;
pub mod frontend;
mod input;
pub mod interop;
pub mod jacobian;
pub mod joint_placement;
pub mod model;
pub mod opspace;
pub mod orientation;
pub mod package;
pub mod plan;
pub mod pose;
pub mod sincos;
pub mod symbolic;
pub mod workspace;

pub use error::{Error, Location, Result};
pub use fk::Data;
pub(crate) use input::read_text;
pub use model::{Frame, Joint, JointType, Limits, Link, Model, ModelBuilder, Variable};
pub use pose::Pose;

/// Loads a model from a specification: `builtin:NAME`, or a file — a URDF,
/// a xacro file (`*.xacro`), an MJCF file or a TOML model file.
pub fn load(spec: &str) -> Result<Model> {
    load_with_warnings(spec).map(|(model, _)| model)
}

/// The description formats a model file can be in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    /// A URDF file (`<robot>` root).
    Urdf,
    /// A xacro file to expand into URDF (`*.xacro`).
    Xacro,
    /// A MuJoCo MJCF file (`<mujoco>` root).
    Mjcf,
    /// A fwdkin TOML model file.
    Toml,
}

/// The format of the model file at `path`: `*.xacro` is xacro, `*.toml` is
/// TOML, and otherwise the content decides — an XML file whose root element is
/// `<robot>` is URDF, `<mujoco>` is MJCF — so a URDF named `robot.xml` or
/// `robot` loads as URDF. A file that cannot be read is reported by the loader.
pub fn detect_format(path: &str) -> FileFormat {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".xacro") {
        return FileFormat::Xacro;
    }
    if lower.ends_with(".toml") {
        return FileFormat::Toml;
    }
    match sniff_root_element(path).as_deref() {
        Some("mujoco") => FileFormat::Mjcf,
        Some(_) => FileFormat::Urdf,
        None if lower.ends_with(".urdf") || lower.ends_with(".xml") => FileFormat::Urdf,
        None => FileFormat::Toml,
    }
}

/// The name of the first element of an XML file (after the declaration,
/// comments and a doctype), read from its first 64 KiB; `None` when the file
/// does not start like XML.
fn sniff_root_element(path: &str) -> Option<String> {
    use std::io::Read;
    let file = std::fs::File::open(path).ok()?;
    if !file.metadata().ok()?.is_file() {
        return None;
    }
    let mut head = Vec::new();
    file.take(64 * 1024).read_to_end(&mut head).ok()?;
    let text = String::from_utf8_lossy(&head);
    let mut rest = text.trim_start_matches('\u{feff}').trim_start();
    loop {
        if let Some(after) = rest.strip_prefix("<?") {
            rest = after.split_once("?>")?.1.trim_start();
        } else if let Some(after) = rest.strip_prefix("<!--") {
            rest = after.split_once("-->")?.1.trim_start();
        } else if let Some(after) = rest.strip_prefix("<!") {
            rest = after.split_once('>')?.1.trim_start();
        } else {
            break;
        }
    }
    let name = rest.strip_prefix('<')?;
    let end = name
        .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
        .unwrap_or(name.len());
    let name = &name[..end];
    let local = name.rsplit(':').next().unwrap_or(name);
    (!local.is_empty()).then(|| local.to_string())
}

/// As [`load`], with the warnings the front end gave (one line each, e.g. a
/// URDF revolute joint without `<limit>`, `file:line:column: warning: ...`).
pub fn load_with_warnings(spec: &str) -> Result<(Model, Vec<String>)> {
    load_with_options(spec, &LoadOptions::default())
}

/// How model files are read: the arguments of a xacro file and where ROS
/// packages are (see [`package`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LoadOptions {
    /// xacro arguments, `NAME:=VALUE` as `(NAME, VALUE)`, overriding `<xacro:arg>` defaults.
    pub xacro_args: Vec<(String, String)>,
    /// Folders to search for ROS packages (`package://`, `$(find PKG)`),
    /// before `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH`.
    pub package_paths: Vec<std::path::PathBuf>,
}

/// As [`load_with_warnings`], with xacro arguments and package folders.
pub fn load_with_options(spec: &str, options: &LoadOptions) -> Result<(Model, Vec<String>)> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        return builtin::load(name).map(|m| (m, Vec::new()));
    }
    match detect_format(spec) {
        FileFormat::Urdf => frontend::urdf::load_file_with_warnings(spec),
        FileFormat::Xacro => frontend::xacro::load_file_with_options(spec, options),
        FileFormat::Mjcf => frontend::mjcf::load_file_with_warnings(spec),
        FileFormat::Toml => frontend::model_file::load_file_with_warnings(spec),
    }
}
