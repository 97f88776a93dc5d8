//! Model conversion: a serial chain's DH tables derived from its joint geometry.
//!
//! [`SerialChain::extract`] takes the chain from the root to one frame out of
//! any [`crate::Model`] (whatever front end built it), with every joint axis
//! as a line in space at q = 0; [`SerialChain::dh`] derives the standard or
//! modified DH table from the common normals between consecutive axes
//! (the internal `line::dh_step` documents the cases and choices), with the base and tool
//! transforms that make the table's tool pose equal the chain's end pose.

pub mod chain;
pub mod conditioning;
pub mod dh;
mod line;

pub use chain::{default_end, ChainJoint, SerialChain};
pub use dh::{DeriveOptions, DhDerivation};
pub use line::{AxisRelation, Line};
