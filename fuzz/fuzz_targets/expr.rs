//! Coverage-guided fuzzing of fwdkin-fuzz's `expr` target (see docs/fuzzing.md).
#![no_main]
use fwdkin_fuzz::targets::{fuzz_one, Target};
libfuzzer_sys::fuzz_target!(|bytes: &[u8]| fuzz_one(Target::Expr, bytes));
