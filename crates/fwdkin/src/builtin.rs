//! Built-in models, loaded as `builtin:NAME`.

use crate::error::{Error, Result};
use crate::frontend::dh::{Convention, DhRow, DhTable};
use crate::Model;

/// Names and one-line descriptions of the built-in models.
pub const BUILTINS: &[(&str, &str)] = &[(
    "planar2r",
    "planar 2R arm, a1 = a2 = 1 m (Siciliano's tool frame)",
)];

/// Names of the built-in models.
pub fn names() -> Vec<String> {
    BUILTINS.iter().map(|(n, _)| n.to_string()).collect()
}

/// Loads the built-in model `name`.
pub fn load(name: &str) -> Result<Model> {
    match name {
        "planar2r" => DhTable::new(
            "planar2r",
            Convention::Standard,
            vec![
                DhRow::revolute(0.0, 1.0, 0.0),
                DhRow::revolute(0.0, 1.0, 0.0),
            ],
        )
        .to_model(),
        _ => Err(Error::UnknownBuiltin {
            name: name.to_string(),
            available: names(),
        }),
    }
}
