//! Run-time instruction-set dispatch for the batch FK hot paths.
//!
//! A plain `cargo build --release` targets baseline x86-64 (SSE2). The batch
//! paths ([`crate::batch`], with the sine/cosine lanes and the pose algebra
//! inlined into them) are therefore compiled a second and third time from the
//! same source, for x86-64-v3 (AVX2, FMA, BMI) and for AVX-512, and the best
//! one the CPU supports is chosen once, at the first call, with
//! `is_x86_feature_detected!`. Other architectures (aarch64: NEON is its
//! baseline) run their baseline build.
//!
//! The single-configuration plan ([`crate::Model::forward_kinematics`], and
//! the link poses under [`crate::Model::jacobian_into`]) is not dispatched:
//! it is one dependency chain of 3×4 products, and measured here (criterion,
//! Panda and UR5, same session) its v3 copy was no faster while the dispatch
//! wrapper made it 5–15 % slower (the body no longer inlined into its caller).
//! Without fused multiply-adds (below) wider registers do not shorten a chain.
//!
//! How: each entry point is a small wrapper (`isa_dispatch!`) that hands an
//! `#[inline(always)]` closure over its `#[inline(always)]` body to
//! [`fwdkin_isa::dispatch`]. That crate holds the detection, the chosen path
//! (one relaxed atomic load and one branch per call, nothing per joint) and
//! one generic `#[target_feature]` wrapper per path; the body is inlined into
//! each wrapper, so it is compiled with the wrapper's features. Calling a
//! `#[target_feature]` function is the one `unsafe` operation this needs, and
//! it lives in `fwdkin-isa`, beside the detection that makes it sound (its
//! crate docs give the argument), so this library is `unsafe`-free and can
//! `#![forbid(unsafe_code)]`. Hand-written rather than the `multiversion`
//! crate: its macros expand their `unsafe` into the calling crate, and the
//! environment override below and [`force`] for tests stay plain code.
//!
//! Only code inlined into a wrapper gets its features: a function of the
//! hot loop marked plain `#[inline]` may stay out of line and then runs its
//! baseline build on every path (correct, slower). To check a release
//! build: `objdump -dC target/release/fwdkin | grep 'call.*<fwdkin::'`
//! inside the `<fwdkin_isa::v3>` bodies lists what was not inlined, and
//! those bodies should be full of `ymm` registers.
//!
//! The arithmetic is the same on every path: the formulas are written with
//! separate multiplies and adds (Rust never contracts them), so the dispatched
//! copies gain wider vectors and VEX encoding, and their results equal the
//! baseline's bit for bit. Only a build with `-C target-cpu=native` (or
//! `target-feature=+fma`) on an FMA machine fuses multiply-adds
//! ([`crate::sincos`]'s `fmadd`): that changes last digits (≲ 1e-15 relative),
//! always within the 1e-12 of the reference tree walk that the tests require.
//!
//! `FWDKIN_ISA=baseline|v3|avx512` (read once, at the first call) picks a
//! path for testing and benchmarking; a path the CPU lacks, or an unknown
//! name, is ignored (the best supported path runs, and [`isa`] says which).
//!
//! ```
//! let name = fwdkin::isa();
//! assert!(["baseline", "x86-64-v3", "avx512"].contains(&name));
//! ```

pub use fwdkin_isa::Isa;

/// The path the hot loops run (chosen at the first call: `FWDKIN_ISA` if set
/// to a supported path, else [`Isa::best`]).
#[inline]
pub fn current() -> Isa {
    Isa::current()
}

/// The name of the path the hot loops run: `baseline`, `x86-64-v3` or `avx512`.
pub fn isa() -> &'static str {
    current().name()
}

/// Switches every later call to `isa` (for tests and benchmarks; the
/// results agree with every other path, see the module docs). Errors with
/// a one-line message when this CPU cannot run it.
pub fn force(isa: Isa) -> crate::Result<()> {
    fwdkin_isa::force(isa).map_err(|_| {
        crate::Error::unsupported(
            format!("instruction-set path '{}'", isa.name()),
            format!(
                "not supported by this CPU (supported: {})",
                Isa::supported()
                    .iter()
                    .map(|i| i.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })
}

/// Defines `fn NAME(args) -> R` that runs the `#[inline(always)]` function
/// `BODY(args)` compiled for the chosen [`Isa`] (see the module docs).
macro_rules! isa_dispatch {
    ($(#[$m:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:path;) => {
        $(#[$m])*
        #[inline]
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            // `inline(always)` on the closure too: it is what the wrapper
            // calls, and the body is inlined through it.
            ::fwdkin_isa::dispatch(
                #[inline(always)]
                move || $body($($arg),*),
            )
        }
    };
}
pub(crate) use isa_dispatch;

#[cfg(test)]
mod tests {
    use super::*;

    // Isa's names and detection are fwdkin-isa's, tested there; this is the
    // library's wrapper.
    #[test]
    fn forcing_an_unsupported_path_is_a_one_line_error() {
        for i in Isa::ALL.into_iter().filter(|i| !i.is_supported()) {
            let e = force(i).unwrap_err().to_string();
            assert!(e.contains(i.name()) && !e.contains('\n'), "{e}");
        }
    }
}
