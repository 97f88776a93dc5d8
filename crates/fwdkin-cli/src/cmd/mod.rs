//! One module per subcommand.

pub mod analyze;
pub mod bench;
pub mod check;
pub mod convert;
pub mod explain;
pub mod fk;
pub mod info;
pub mod jacobian;
pub mod list;
pub mod plot;
pub mod symbolic;
pub mod view;
pub mod workspace;
pub mod xacro;
