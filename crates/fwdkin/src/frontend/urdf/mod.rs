//! URDF, the Unified Robot Description Format of ROS.
//!
//! The XML is parsed with `roxmltree`, which keeps the position of every
//! element and attribute; the URDF semantics and checks are fwdkin's own.
//! roxmltree 0.20 parses nested elements recursively and has no depth limit
//! of its own, so a linear pre-scan refuses elements nested more than 64 deep
//! before it runs (a deeply nested file cannot overflow the stack). Loading is
//! linear in the file's size, in time and memory: the file is parsed about
//! 64 KiB of whole `<robot>` children at a time (a tree of the whole file
//! would take about 1.5 KB per link), each piece inside a copy of the root's
//! start tag; when anything goes wrong the whole file is parsed again, so that
//! errors are said as of the whole document. The links and joints read move
//! into the model without copies (docs/limits.md has the figures).
//!
//! # What is read
//! - `<robot name>`, its `<link>`s and `<joint>`s (direct children of `<robot>`).
//! - Joint types `revolute`, `continuous`, `prismatic`, `fixed`, `floating`
//!   (six variables `J/x J/y J/z J/roll J/pitch J/yaw`: a translation, then
//!   `Rz(yaw)·Ry(pitch)·Rx(roll)`) and `planar` (three variables `J/x J/y
//!   J/theta`: a translation in the plane normal to the axis, in the basis of
//!   [`crate::model::planar_basis`], then a rotation about the axis).
//! - `<origin xyz rpy>` (defaults zero), `parent_T_joint = Trans(xyz) ·
//!   Rz(yaw)·Ry(pitch)·Rx(roll)`, kept as the elementary sequence
//!   `Tx Ty Tz Rz Ry Rx` (zeros left out) beside its value. As for every
//!   constant rotation in fwdkin ([`crate::pose::exact_sin_cos`]), an angle
//!   within 1e-12 of a multiple of π/2 is taken as that right angle, so the
//!   `3.14159265359` that real files write is π (a change below 1e-12).
//! - `<axis xyz>` (default `1 0 0`) in any direction, normalised; a zero axis
//!   on a moving joint is an error, on a fixed or floating joint it is ignored.
//! - `<limit lower upper effort velocity>`: an absent `lower`/`upper` is 0,
//!   as in urdfdom; an absent `effort`/`velocity` stays absent (urdfdom
//!   refuses the file; kinematics has no use for them); the position limits
//!   apply to revolute and prismatic joints
//!   (a continuous joint has none). A revolute or prismatic joint without
//!   `<limit>` loads with a warning (none for a mimic joint, whose limits
//!   bound no variable) and no limits.
//! - `<mimic joint multiplier offset>` (defaults 1 and 0): the joint follows
//!   `multiplier · q + offset` and is no variable; chains of mimics resolve.
//!   A `<mimic>` on a fixed joint is ignored with a warning.
//! - `<dynamics>`, `<calibration>`, `<safety_controller>` into
//!   [`crate::model::JointExtras`]; `<inertial>` (origin, mass, inertia) into
//!   [`crate::Link::inertial`]; `<visual>`/`<collision>` with `box`,
//!   `cylinder`, `sphere` or `mesh` geometry (mesh file names kept exactly as
//!   written, never resolved).
//! - Numbers as real files write them (`1e-08`, `.649`, `+0.5`, any
//!   whitespace between them); `nan`, `inf` and anything that is not a whole
//!   decimal number are errors.
//!
//! The joint variables are the moving, non-mimic joints in file order. Every
//! link is a frame of the model named after it; a link's frame is its parent
//! joint's child frame. The root is the one link that is no joint's child.
//!
//! # What is checked (each error names the element and its line:column)
//! Syntax and schema errors are [`Error::Parse`]; problems of the robot
//! (a zero axis, limits in the wrong order, names that do not exist,
//! duplicates, the tree, mimics) are the [`crate::model::ModelBuilder`]'s
//! typed [`crate::error::ModelError`] in [`Error::Model`], at the element
//! (or its `<parent>`, `<child>`, `<axis>`, `<limit>`, `<mimic>`), with
//! what the file adds in a [`crate::error::ModelError::Noted`] (the line of
//! the first of two duplicates, the closest existing name).
//!
//! Not UTF-8 or not well-formed XML; elements nested more than 64 deep; a root element other than `<robot>`; a
//! xacro file (`<xacro:...>` elements or `${...}`/`$(...)` substitutions: expand
//! it with `xacro` first); a missing required attribute or element (`name`,
//! `type`, `<parent link>`, `<child link>`, `<mimic joint>`, a mesh's
//! `filename`, ...); an unknown joint type; a malformed or non-finite number,
//! or the wrong count of them (`xyz needs 3 numbers, got 2`); `lower > upper`;
//! a zero axis on a moving joint; duplicate link or joint names; a joint whose
//! parent or child link does not exist; a link that is the child of two
//! joints; a cycle of joints; two or more root links; a mimic of a missing
//! joint, of a fixed/floating/planar joint, or a mimic cycle.
//!
//! # What is ignored
//! `<material>` (top level and inside `<visual>`), `<gazebo>`,
//! `<transmission>`, every other unknown element and attribute, comments and
//! processing instructions; the second and later `<origin>`, `<axis>`,
//! `<limit>`, ... of an element (the first counts, as in urdfdom); a
//! `<visual>`/`<collision>` without geometry or with a geometry other than
//! box, cylinder, sphere and mesh (skipped with a warning). Missing mass or
//! inertia values inside an `<inertial>` are taken as 0 with a warning.
//! Documents with a DTD (`<!DOCTYPE ...>`) are refused (entity expansion is a
//! denial-of-service risk and URDF has no use for it).
//!
//! ```
//! let urdf = r#"<robot name="r">
//!   <link name="base"/> <link name="arm"/>
//!   <joint name="j" type="revolute">
//!     <parent link="base"/> <child link="arm"/>
//!     <origin xyz="0 0 .5"/> <axis xyz="0 0 1"/>
//!     <limit lower="-1" upper="1" effort="1" velocity="1"/>
//!   </joint>
//! </robot>"#;
//! let model = fwdkin::frontend::urdf::load_str(urdf, None).unwrap();
//! let p = model.frame_pose(&[0.3], "arm").unwrap();
//! assert_eq!(p.translation, [0.0, 0.0, 0.5]);
//! ```

pub mod check;
mod nesting;
mod number;
mod read;
mod tree;

use crate::error::{Error, Location, Result};
use crate::Model;

/// Loads a URDF file; what loading tolerated (a revolute joint without
/// `<limit>`, a mesh file that does not exist) is in the model's
/// [`Model::diagnostics`], each at its element's line and column.
pub fn load_file(path: &str) -> Result<Model> {
    let bytes = crate::input::read_bytes(path)?;
    let text = match std::str::from_utf8(&bytes) {
        Ok(t) => t,
        Err(e) => {
            let at = e.valid_up_to();
            let valid = std::str::from_utf8(&bytes[..at]).unwrap_or("");
            return Err(Error::Parse {
                location: Location::from_offset(Some(path), valid, at),
                message: format!("not UTF-8: invalid byte 0x{:02x}", bytes[at]),
            });
        }
    };
    load_str(text, Some(path))
}

/// Loads a URDF from a string; `file_name` (if any) is named in errors and
/// in the model's [`Model::diagnostics`]. Loading stops at the first error;
/// the message says how many more [`check::check_str`] (`fwdkin check`)
/// would list.
pub fn load_str(text: &str, file_name: Option<&str>) -> Result<Model> {
    load_source(read::Source::new(text, file_name))
}

/// As [`load_str`] for xacro's output, where a `${` or `$(`
/// in an attribute is literal text (written `$${` in the xacro file).
pub(crate) fn load_expanded_str(text: &str, file_name: Option<&str>) -> Result<Model> {
    let mut src = read::Source::new(text, file_name);
    src.expanded = true;
    load_source(src)
}

fn load_source(mut src: read::Source) -> Result<Model> {
    let (text, file_name, expanded) = (src.text, src.file, src.expanded);
    let loaded = read::read_robot(&mut src).and_then(|robot| tree::build(&src, robot));
    let e = match loaded {
        Ok(model) => return Ok(model.with_diagnostics(src.warnings)),
        Err(e @ (Error::Parse { .. } | Error::Model { .. })) => e,
        Err(other) => return Err(other),
    };
    // The file stays borrowed; everything read from it is dropped by now.
    drop(src);
    let problems = if expanded {
        check::check_expanded_str(text, file_name)
    } else {
        check::check_str(text, file_name)
    };
    let errors = problems
        .iter()
        .filter(|p| p.severity == check::Severity::Error)
        .count();
    if errors <= 1 {
        return Err(e);
    }
    let more = errors - 1;
    let note = format!(
        " (and {more} more error{}: `fwdkin check` lists them all)",
        if more == 1 { "" } else { "s" }
    );
    Err(match e {
        Error::Parse { location, message } => Error::Parse {
            location,
            message: message + &note,
        },
        Error::Model { location, error } => Error::Model {
            location,
            error: Box::new(error.noted(note)),
        },
        other => other,
    })
}
