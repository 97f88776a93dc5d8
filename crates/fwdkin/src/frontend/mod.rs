//! Front ends: each way of describing a robot, compiled into a [`crate::Model`].

pub mod dh;
pub mod model_file;
pub mod urdf;
