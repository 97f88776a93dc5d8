//! `serde::Serialize` for the symbolic results (cargo feature `serde`), in
//! the shapes `fwdkin symbolic --format json` prints:
//!
//! - a symbol: `{"name", "kind": "joint", "variable", "angular"}` or
//!   `{"name", "kind": "param", "value"}` (`value` null when the model has none);
//! - [`SymbolicFk`]: `{"model", "frame", "form": "expanded", "variables",
//!   "symbols", "matrix": 4×4 entries as text, "latex": the same in LaTeX}`;
//! - [`NestedFk`]: `{"model", "frame", "form": "nested", "variables",
//!   "symbols", "product": the factor names in order (`["B", "A1", …, "F"]`),
//!   "factors": [{"name", "joint" (null for the base and the placement),
//!   "matrix", "latex"}]}`: `world_T_frame` is the product of the factors in
//!   that order, all over the one table `symbols`.

use super::{NestedFk, Symbol, SymbolKind, SymbolicFk};
use serde::ser::{Serialize, SerializeMap, Serializer};

impl Serialize for Symbol {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("name", &self.name)?;
        match self.kind {
            SymbolKind::Joint { variable, angular } => {
                m.serialize_entry("kind", "joint")?;
                m.serialize_entry("variable", &variable)?;
                m.serialize_entry("angular", &angular)?;
            }
            SymbolKind::Param => {
                m.serialize_entry("kind", "param")?;
                m.serialize_entry("value", &self.value)?;
            }
        }
        m.end()
    }
}

/// The 4×4 entries of `fk`, as text or as LaTeX.
fn entries(fk: &SymbolicFk, latex: bool) -> [[String; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if latex {
                fk.entry_latex(i, j)
            } else {
                fk.entry_text(i, j)
            }
        })
    })
}

impl Serialize for SymbolicFk {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("model", &self.model)?;
        m.serialize_entry("frame", &self.frame)?;
        m.serialize_entry("form", "expanded")?;
        m.serialize_entry("variables", &self.variables)?;
        m.serialize_entry("symbols", self.symbols.list())?;
        m.serialize_entry("matrix", &entries(self, false))?;
        m.serialize_entry("latex", &entries(self, true))?;
        m.end()
    }
}

/// One factor of a [`NestedFk`].
struct Factor<'a>(&'a NestedFk, usize);

impl Serialize for Factor<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let Factor(n, k) = *self;
        let f = &n.factors[k];
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("name", &n.factor_name(k))?;
        m.serialize_entry("joint", &n.joints[k])?;
        m.serialize_entry("matrix", &entries(f, false))?;
        m.serialize_entry("latex", &entries(f, true))?;
        m.end()
    }
}

impl Serialize for NestedFk {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("model", &self.model)?;
        m.serialize_entry("frame", &self.frame)?;
        m.serialize_entry("form", "nested")?;
        m.serialize_entry("variables", &self.variables)?;
        let symbols = self.factors.first().map_or(&[][..], |f| f.symbols.list());
        m.serialize_entry("symbols", symbols)?;
        let names: Vec<String> = (0..self.factors.len())
            .map(|k| self.factor_name(k))
            .collect();
        m.serialize_entry("product", &names)?;
        let factors: Vec<Factor> = (0..self.factors.len()).map(|k| Factor(self, k)).collect();
        m.serialize_entry("factors", &factors)?;
        m.end()
    }
}
