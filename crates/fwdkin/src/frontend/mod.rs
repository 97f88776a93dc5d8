//! Front ends: each way of describing a robot, compiled into a [`crate::Model`].

pub mod dh;
pub mod ets;
pub mod mjcf;
pub mod model_file;
pub mod poe;
pub mod screw;
pub mod urdf;
pub mod xacro;
pub(crate) mod xml;
