//! Run-time instruction-set dispatch for the FK and Jacobian hot paths.
//!
//! A plain `cargo build --release` targets baseline x86-64 (SSE2). The hot
//! paths are therefore compiled a second and third time from the same
//! source, for x86-64-v3 (AVX2, FMA, BMI) and for AVX-512, and the best one
//! the CPU supports is chosen once, at the first call, with
//! `is_x86_feature_detected!`. Other architectures (aarch64: NEON is its
//! baseline) run their baseline build. Dispatched (each one call of a
//! wrapper, nothing per joint):
//!
//! - the single-configuration plan: [`crate::Model::forward_kinematics`]
//!   (links and frames in one dispatched call), [`crate::Model::link_poses`]
//!   and the link poses under [`crate::Model::jacobian_into`];
//! - the single Jacobian's columns ([`crate::Model::jacobian_into`],
//!   [`crate::Model::forward_kinematics_jacobian`]);
//! - the batches ([`crate::batch`], with the sine/cosine lanes and the pose
//!   algebra inlined into them) and the batched Jacobian.
//!
//! The single plan was once left undispatched: measured then, its v3 copy
//! was no faster and the wrapper cost 5–15 %. Measured again with the plan
//! as it is now (links and frames in one body, sines and cosines of a block
//! of steps before its chain), default build, `fwdkin bench` on the Panda,
//! minimum of 15 runs, a loaded 2-core AMD EPYC (load ≈ 14), 2026-12-24:
//! all-frames FK 219 ns with `FWDKIN_ISA=baseline`, 169 ns on x86-64-v3,
//! 179 ns on AVX-512; the Jacobian 268 / 245 / 256 ns. The v3 copy wins
//! (VEX three-operand forms and 256-bit moves of the 3×4 rows), so it is
//! dispatched; the README's "Performance" section has the quiet-machine
//! figures.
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
//! baseline's bit for bit (tested, single and batch paths). Only a build with
//! `-C target-cpu=native` (or `target-feature=+fma`) on an FMA machine fuses
//! multiply-adds ([`crate::sincos`]'s `fmadd`): that changes last digits
//! (≲ 1e-15 relative), always within the 1e-12 of the reference tree walk
//! that the tests require. Fused multiply-adds on the v3/AVX-512 paths of a
//! default build (a shorter dependency chain: the native build's single
//! path is faster still) are not done: `fmadd` would have to be chosen per
//! path, a type parameter threaded through every formula that the single
//! path, the batches, [`crate::Data::frame`] and the Jacobians share, so
//! that they keep agreeing bit for bit on each path as they do now.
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
