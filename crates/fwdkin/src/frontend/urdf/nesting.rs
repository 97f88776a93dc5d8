//! A guard against deeply nested XML: the shared scan
//! ([`crate::frontend::xml::too_deep`]) with URDF's limit.

pub(super) use crate::frontend::xml::too_deep;

/// The deepest element nesting accepted. URDF needs about 6; this leaves
/// room for tools' extensions. roxmltree takes about 1 KiB of stack per level
/// in an optimised build and up to 8 KiB in a debug build, so 64 levels fit
/// a 2 MiB thread stack with room to spare.
pub(super) const MAX_DEPTH: usize = 64;
