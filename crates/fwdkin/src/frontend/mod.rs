//! Front ends: each way of describing a robot, compiled into a [`crate::Model`].

pub mod dh;
pub mod ets;
pub mod model_file;
pub mod poe;
pub mod screw;
pub mod urdf;
