//! Back ends that write a model in another format (they read only the [`crate::Model`]).
//!
//! - [`urdf`]: any model as a URDF document;
//! - [`dh`]: derived standard or modified DH tables as TOML model files (`[dh]`,
//!   `[mdh]`) or as the aligned text table;
//! - [`poe`]: the product-of-exponentials form (`[poe]`);
//! - [`ets`]: an elementary-transform string (`ets = "..."`);
//! - [`convert`]: the one entry point of `fwdkin convert` for the serial-chain targets;
//! - `numbers` (internal): the number, angle and pose formatting they share.

pub mod convert;
pub mod dh;
pub mod ets;
pub mod mjcf;
pub(crate) mod numbers;
pub mod poe;
pub mod urdf;

use crate::diagnostic::Diagnostic;

/// A model written in another format, with what the format could not hold
/// (a URDF cannot hold an MJCF `<connect>` equality): the diagnostics are
/// beside the text, not in it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// The file's text.
    pub text: String,
    /// What was left out or changed, one warning each (no location: they
    /// are about the model, named in each [`Diagnostic::subject`]).
    pub diagnostics: Vec<Diagnostic>,
}
