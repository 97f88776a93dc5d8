//! Numbers in URDF attributes: the shared XML helpers ([`crate::frontend::xml`]).

pub(super) use crate::frontend::xml::{parse_number, tokens};
