//! Back ends that write a model out in another description.
//!
//! - [`dh`]: derived standard or modified DH tables as TOML model files (`[dh]`,
//!   `[mdh]`) or as the aligned text table;
//! - [`poe`]: the product-of-exponentials form (`[poe]`);
//! - [`ets`]: an elementary-transform string (`ets = "..."`);
//! - [`convert`]: the one entry point of `fwdkin convert` for these targets;
//! - [`numbers`]: the number, angle and pose formatting they share.

pub mod convert;
pub mod dh;
pub mod ets;
pub mod numbers;
pub mod poe;
