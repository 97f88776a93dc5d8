//! # fwdkin — forward kinematics of robot manipulators
//!
//! Given a robot and its joint variables θ, fwdkin computes the pose of every
//! link frame and of the end effector, `T_be(θ) = T_b0 · T_01(θ1) ⋯ T_{n-1,n}(θn) · T_ne`.
//!
//! It works like a compiler: every front end ([`frontend::dh`], modified DH,
//! [`frontend::poe`], [`frontend::screw`], [`frontend::ets`] strings,
//! [`frontend::urdf`], [`frontend::xacro`], [`frontend::mjcf`], TOML
//! [`frontend::model_file`]s) compiles a description into one [`Model`], a
//! tree of links and joints with named frames; every back end (numeric FK,
//! [`batch`], [`jacobian`], [`workspace`], [`symbolic`], [`explain`],
//! [`derive`](mod@derive), [`export`]) reads only that model.
//!
//! ## First steps: a model, its data, a pose
//!
//! [`load`] takes what the `fwdkin` command takes: `builtin:NAME` (see
//! [`builtin`]), or a URDF, xacro, MJCF or TOML model file. A [`Model`] is
//! immutable and `Send + Sync`; the scratch space of an evaluation is a
//! [`Data`], made once per thread and reused, so FK allocates nothing per call
//! (Pinocchio's model/data split).
//!
//! ```
//! let model = fwdkin::load("builtin:planar2r").unwrap();
//! let mut data = model.data();
//! model.forward_kinematics(&[0.3, -0.5], &mut data).unwrap();
//! let tool = model.frame_id("tool").unwrap();
//! let o_m_tool = data.frame(tool).unwrap(); // world_T_tool
//! assert!(o_m_tool.translation[2].abs() < 1e-15);
//! ```
//!
//! ## Frames, links and joint variables by name
//!
//! Frames, links, joints and variables are looked up once by name into typed
//! ids ([`Model::frame_id`], [`Model::link_id`], [`Model::joint_id`],
//! [`Model::variable_id`]; see [`ids`]); where a frame is asked for, its id
//! and its name are accepted alike. The joint variables are in `q` order
//! ([`Model::variable_names`]). [`Model::frame_pose`] is the one-call form
//! for a single frame, [`Model::relative_pose`] for `a_T_b`. The planar 2R of unit links:
//! `px = c1 + c12`, `py = s1 + s12`.
//!
//! ```
//! let m = fwdkin::load("builtin:planar2r").unwrap();
//! assert_eq!(m.variable_names(), ["q1", "q2"]);
//! let tool = m.frame_id("tool").unwrap();
//! let (q1, q2) = (0.3_f64, 0.4_f64);
//! let world_t_tool = m.frame_pose(&[q1, q2], tool).unwrap();
//! let p = world_t_tool.translation;
//! assert!((p[0] - (q1.cos() + (q1 + q2).cos())).abs() < 1e-12);
//! assert!((p[1] - (q1.sin() + (q1 + q2).sin())).abs() < 1e-12);
//! ```
//!
//! Poses are fwdkin's own [`Pose`] (`a_T_b`: maps coordinates in frame b to
//! frame a; rotation and translation in f64).
//!
//! ## Errors
//!
//! One error type, [`Error`], for every front and back end; each prints as one
//! line that names the file, line and column ([`Location`]) or the offending
//! joint, frame or token. Nothing a user writes panics.
//!
//! ```
//! let m = fwdkin::load("builtin:planar2r").unwrap();
//! let e = m.frame_pose(&[0.3], "tool").unwrap_err();
//! assert!(matches!(e, fwdkin::Error::JointCount { expected: 2, got: 1, .. }));
//! let e = fwdkin::frontend::urdf::load_str("<robot name='r'><link name='a'/>", None).unwrap_err();
//! assert!(e.to_string().starts_with("1:33: not well-formed XML"), "{e}"); // line:column
//! assert!(fwdkin::load("builtin:kuka").unwrap_err().to_string().contains("kuka"));
//! ```
//!
//! ## Many configurations
//!
//! [`batch`] evaluates configurations in a structure-of-arrays layout
//! ([`batch::to_soa`]), in SIMD lanes, on all cores with the `parallel`
//! feature ([`batch::par_positions`]); results equal the one-configuration path.
//!
//! ```
//! let m = fwdkin::load("builtin:planar2r").unwrap();
//! let tool = m.frame_id("tool").unwrap();
//! let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0], vec![0.5, 1.0]]).unwrap();
//! let mut out = vec![[0.0; 3]; 2];
//! fwdkin::batch::positions(&m, tool, &qs, &mut out).unwrap();
//! assert!((out[0][0] - 2.0).abs() < 1e-12); // stretched out along x
//! ```
//!
//! ## Cargo features
//!
//! | feature | default | what it enables |
//! |---|---|---|
//! | `parallel` | yes | [`batch::par_positions`], [`batch::BatchFk`]'s `par_*` methods and the workspace sampler on all cores (rayon) |
//! | `nalgebra` | no | [`interop`]: `Pose` to and from `nalgebra::Isometry3<f64>`, to `Matrix4<f64>` |
//! | `glam` | no | [`interop`]: `Pose` to and from `glam::DAffine3` |
//! | `serde` | no | `serialize`: `serde::Serialize` for `Pose`, `Jacobian`, the workspace and analysis results and a model summary, in the shapes `--format json` prints |
//!
//! On docs.rs every feature is documented, each item marked with the feature
//! it needs.
//!
//! ## More
//!
//! The repository's README is the front page of the command and the library;
//! `docs/guide/` holds a user guide per audience (the student, the engineer,
//! the converter, the library user), whose examples are run by the tests.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![deny(missing_docs)]
// The one `unsafe` call of the instruction-set dispatch lives in fwdkin-isa.
#![forbid(unsafe_code)]

pub mod analysis;
pub mod batch;
pub mod builtin;
pub mod derive;
pub mod description;
pub mod diagnostic;
pub mod dispatch;
pub mod elementary;
pub mod error;
pub mod escape;
pub mod explain;
pub mod export;
pub mod expr;
pub mod fk;
pub mod frontend;
pub mod ids;
mod input;
pub mod interop;
pub mod jacobian;
pub mod joint_placement;
pub mod model;
pub mod opspace;
pub mod orientation;
pub mod package;
// The compiled FK plan is an implementation detail of `Data` and the
// batches; its type is re-exported for `Data::plan`'s statistics.
mod plan;
pub mod pose;
pub mod random;
#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
pub mod serialize;
pub mod sincos;
pub mod symbolic;
pub mod workspace;

pub use batch::{BatchFk, BatchJacobian};
pub use diagnostic::{Diagnostic, Severity};
pub use dispatch::isa;
pub use error::{Error, Location, Result};
pub use fk::Data;
pub use ids::{FrameId, IntoFrameId, JointId, LinkId, VarId};
pub(crate) use input::read_text;
pub use jacobian::{Jacobian, Reference};
pub use joint_placement::JointPlacement;
pub use model::{Frame, Joint, JointType, Limits, Link, Model, ModelBuilder, Variable};
pub use plan::Plan;
pub use pose::Pose;

// A model is shared by threads and a Data moves to one: checked at compile time.
const _: () = {
    const fn send_sync<T: Send + Sync>() {}
    send_sync::<Model>();
    send_sync::<Data>();
    send_sync::<batch::BatchFk<'static>>();
};

/// Loads a model from a specification: `builtin:NAME`, or a file — a URDF,
/// a xacro file (`*.xacro`), an MJCF file or a TOML model file. What the
/// front end tolerated (a URDF revolute joint without `<limit>`) is in the
/// model's [`Model::diagnostics`].
pub fn load(spec: &str) -> Result<Model> {
    load_with_options(spec, &LoadOptions::default())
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
    // Only a regular file is sniffed: opening a FIFO would block, and reading
    // from it would take the bytes the loader needs.
    if !std::fs::metadata(path).ok()?.is_file() {
        return None;
    }
    let file = std::fs::File::open(path).ok()?;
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

/// As [`load`], with xacro arguments and package folders.
pub fn load_with_options(spec: &str, options: &LoadOptions) -> Result<Model> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        return builtin::load(name);
    }
    match detect_format(spec) {
        FileFormat::Urdf => frontend::urdf::load_file(spec),
        FileFormat::Xacro => frontend::xacro::load_file_with_options(spec, options),
        FileFormat::Mjcf => frontend::mjcf::load_file(spec),
        FileFormat::Toml => frontend::model_file::load_file(spec),
    }
}

/// The README's Rust examples, compiled and run as doc tests
/// (`cargo test -p fwdkin --doc`), so the front page cannot drift from the
/// library.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

/// The Rust examples of the user guide's library and engineer pages, as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/guide/library.md")]
#[doc = include_str!("../../../docs/guide/engineer.md")]
pub struct GuideDoctests;
