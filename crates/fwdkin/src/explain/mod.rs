//! Forward kinematics derived step by step, as a textbook writes it
//! (`fwdkin explain`), and a checker for a student's own answer.
//!
//! A back end: it reads the [`Model`] and the symbolic back end's factors
//! ([`SymbolicFk::chain_factors`]), never a front end. The steps are the
//! lecture's: rotational kinematics (`R_{i-1,i}`, `R_0i = R_0,i-1 R_{i-1,i}`),
//! translational kinematics (`(p_0n)_0 = (p_01)_0 + R_01 (p_12)_1 + ⋯`),
//! homogeneous transforms (`T_{i-1,i}` or a DH table's `A_i`, the cumulative
//! `T_0i`, base and tool `T_be = T_b0 T_0n T_ne`), and the operational vector
//! `x = [p; φ]` of a planar chain. The notation follows what the model's
//! constant transforms record ([`Notation`]).
//!
//! ```
//! use fwdkin::explain::{explain, Format, Options};
//! let model = fwdkin::builtin::load("scara").unwrap();
//! let ex = explain(&model, "tool", &Options::default()).unwrap();
//! let text = ex.render(Format::Text);
//! assert!(text.contains("−l1s1 − l2s12"));
//! ```

mod check;
mod escape;
mod html;
mod latex;
mod markdown;
pub mod math;
mod notation;
pub mod screw;
mod steps;
mod text;

pub use check::{check, Check, Comparison, Difference, Verdict};
pub use escape::{html_escape, latex_text, markdown_text};
pub use notation::Notation;
pub use screw::looks_like_body_form;
pub use steps::{Equation, Inline, Item, Section};

use crate::error::Result;
use crate::model::Model;
use crate::symbolic::SymbolicFk;

/// Output formats of a derivation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Terminal text: Unicode subscripts, aligned matrices.
    Text,
    /// A LaTeX document (`align*`, `bmatrix`) that compiles with pdflatex.
    Latex,
    /// Markdown with `$…$` and `$$…$$` math.
    Markdown,
    /// A self-contained HTML page with MathML (no scripts, opens offline).
    Html,
}

/// Options of a derivation.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The symbolic back end's options (`--subs`, right-angle tolerance).
    pub symbolic: crate::symbolic::Options,
    /// A configuration (SI units) at which every step also shows its value.
    pub q: Option<Vec<f64>>,
    /// An entry with more terms than this is too long for a matrix grid: the
    /// cumulative product is shown through named intermediate transforms
    /// (`T_06 = T_03 T_36`) and the final pose entry by entry.
    pub max_terms: usize,
    /// The notation to derive in (`None`: the one the model's transforms
    /// record; [`Notation::Screw`] shows any simple chain in Lynch & Park's
    /// screw form).
    pub notation: Option<Notation>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            symbolic: Default::default(),
            q: None,
            max_terms: 4,
            notation: None,
        }
    }
}

/// A derivation, ready to render.
#[derive(Clone, Debug)]
pub struct Explanation {
    /// The model's name.
    pub model: String,
    /// The frame derived.
    pub frame: String,
    /// The notation the steps use.
    pub notation: Notation,
    /// The steps, section by section.
    pub sections: Vec<Section>,
    /// The final closed form `world_T_frame` (the symbol table of every step).
    pub fk: SymbolicFk,
}

/// The derivation of `world_T_frame` of `model`, step by step.
///
/// Errors as [`crate::symbolic::forward_kinematics`], and for a `q` of the
/// wrong length or parameters without a value when `q` is given.
pub fn explain(model: &Model, frame: &str, options: &Options) -> Result<Explanation> {
    steps::derive(model, frame, options)
}

impl Explanation {
    /// The first equation whose left side reads `label` ([`math::Math::plain`]:
    /// `R_01`, `(p_12)_1`, `A_3`, `T_03`, `x`).
    pub fn equation(&self, label: &str) -> Option<&Equation> {
        self.sections
            .iter()
            .flat_map(|s| &s.items)
            .find_map(|i| match i {
                Item::Eq(e) if e.lhs.plain().split('=').any(|p| p == label) => Some(e),
                _ => None,
            })
    }

    /// The symbolic matrix (or vector) an equation ends with: the last of
    /// its forms that is one.
    pub fn matrix(&self, label: &str) -> Option<Vec<Vec<crate::symbolic::SymExpr>>> {
        self.equation(label)?
            .rhs
            .iter()
            .rev()
            .find_map(math::Math::expressions)
    }

    /// The derivation in `format`.
    pub fn render(&self, format: Format) -> String {
        match format {
            Format::Text => text::document(self),
            Format::Latex => latex::document(self),
            Format::Markdown => markdown::document(self),
            Format::Html => html::document(self),
        }
    }
}
