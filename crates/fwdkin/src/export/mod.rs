//! Back ends that write a model in another format (they read only the [`crate::Model`]).

pub mod urdf;
