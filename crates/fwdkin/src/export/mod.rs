//! Back ends that write a model in another format (they read only the [`crate::Model`]).
//!
//! - [`urdf`]: any model as a URDF document;
//! - [`dh`]: derived standard or modified DH tables as TOML model files (`[dh]`,
//!   `[mdh]`) or as the aligned text table;
//! - [`poe`]: the product-of-exponentials form (`[poe]`);
//! - [`ets`]: an elementary-transform string (`ets = "..."`);
//! - [`convert`]: the one entry point of `fwdkin convert` for the serial-chain targets;
//! - [`numbers`]: the number, angle and pose formatting they share.

pub mod convert;
pub mod dh;
pub mod ets;
pub mod mjcf;
pub(crate) mod numbers;
pub mod poe;
pub mod urdf;
