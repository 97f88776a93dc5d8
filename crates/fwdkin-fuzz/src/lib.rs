//! The parts of `fwdkin-fuzz` that more than one driver uses: the parsers
//! under test and their contract ([`targets`]), the seed inputs read from the
//! repository ([`seeds`]) and the mutations ([`mutate`]).
//!
//! Two drivers call them: the seeded mutation fuzzer (this crate's binary,
//! `fwdkin-fuzz`) and the coverage-guided cargo-fuzz targets of the
//! repository's `fuzz/` folder, which hand libFuzzer's inputs to
//! [`targets::run`]. See docs/fuzzing.md.
//!
//! ```
//! use fwdkin_fuzz::targets::{run, Outcome, Target};
//! assert_eq!(run(Target::Ets, "Rz(q1) Tx(0.5)", ""), Outcome::Loaded);
//! assert_eq!(run(Target::Ets, "Rz(q1", ""), Outcome::Rejected);
//! ```

pub mod mutate;
pub mod seeds;
pub mod targets;
