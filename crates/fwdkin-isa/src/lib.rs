//! Run-time instruction-set dispatch, with the only `unsafe` of fwdkin.
//!
//! [`dispatch`] runs a body compiled for the best instruction set this CPU
//! has (baseline x86-64, x86-64-v3 with AVX2 and FMA, or AVX-512), chosen
//! once: `FWDKIN_ISA` if it names a supported path, else [`Isa::best`].
//! The caller marks the body `#[inline(always)]`; each `#[target_feature]`
//! wrapper here inlines it, so the body, and every `#[inline(always)]`
//! function it calls, is compiled again with the wrapper's features. The
//! library crate `fwdkin` can then `#![forbid(unsafe_code)]`.
//!
//! ```
//! use fwdkin_isa::{dispatch, Isa};
//!
//! #[inline(always)]
//! fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
//!     a.iter().zip(b).map(|(x, y)| x * y).sum()
//! }
//!
//! let (a, b) = ([1.0, 2.0, 3.0, 4.0], [4.0, 3.0, 2.0, 1.0]);
//! // The closure is the body: mark it `#[inline(always)]` too.
//! let d = dispatch(#[inline(always)] || dot(&a, &b));
//! assert_eq!(d, 20.0);
//! assert!(Isa::current().is_supported());
//! ```
//!
//! # Why the `unsafe` is sound
//!
//! Calling a `#[target_feature]` function is undefined behaviour on a CPU
//! that lacks one of its features, so the call is `unsafe`. Here the only
//! calls are in [`dispatch`], on the value of [`Isa::current`], and that
//! value comes from a private atomic that only two places write: the first
//! call's choice, which keeps an `FWDKIN_ISA` request only if
//! [`Isa::is_supported`] says yes, and [`force`], which refuses an
//! unsupported path. [`Isa::is_supported`] checks, with
//! `is_x86_feature_detected!`, every feature that the path's wrapper enables
//! (both read one string literal, so the lists cannot drift apart; a name
//! the detector does not know counts as missing).
//! CPU features do not disappear while a process runs, so a check made once
//! holds for every later call. No safe code outside this crate can name a
//! wrapper or write the atomic.
//!
//! # Results do not depend on the path
//!
//! The wrappers change how the body is encoded (VEX, wider registers), not
//! what it computes: Rust never contracts `a * b + c` into a fused
//! multiply-add unless the source asks for one (`f64::mul_add`), so a body
//! written with separate multiplies and adds gives the same bits on every
//! path.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(missing_docs)]

use std::sync::atomic::{AtomicU8, Ordering};

/// Defines a wrapper `unsafe fn $name(body) -> R` that runs `body` with
/// `$features` enabled, and `$list`, the same features as text for
/// [`Isa::is_supported`] to detect: one literal for both, so the check
/// cannot miss a feature the wrapper enables.
#[cfg(target_arch = "x86_64")]
macro_rules! wrapper {
    ($(#[$doc:meta])* $name:ident, $list:ident = $features:literal) => {
        const $list: &str = $features;

        $(#[$doc])*
        ///
        /// # Safety
        /// The CPU has every feature of
        #[doc = concat!("`", $features, "`.")]
        #[target_feature(enable = $features)]
        unsafe fn $name<R, F: FnOnce() -> R>(body: F) -> R {
            body()
        }
    };
}

// x86-64-v3 is AVX2, FMA, BMI1/2, LZCNT, MOVBE on top of x86-64-v2's POPCNT
// and SSE4.2; F16C and XSAVE are left out (no body uses them).
#[cfg(target_arch = "x86_64")]
wrapper! {
    /// `body` with x86-64-v3's features.
    v3, V3_FEATURES = "avx2,fma,bmi1,bmi2,lzcnt,movbe,popcnt"
}

#[cfg(target_arch = "x86_64")]
wrapper! {
    /// `body` with x86-64-v3's and AVX-512 F/DQ/CD/BW/VL's features.
    avx512,
    AVX512_FEATURES = "avx2,fma,bmi1,bmi2,lzcnt,movbe,popcnt,avx512f,avx512dq,avx512cd,avx512bw,avx512vl"
}

/// Whether this CPU has feature `f` (a name as `#[target_feature]` takes
/// it); `None` for a name this function does not know.
#[cfg(target_arch = "x86_64")]
fn detected(f: &str) -> Option<bool> {
    use std::arch::is_x86_feature_detected as has;
    Some(match f {
        "avx2" => has!("avx2"),
        "fma" => has!("fma"),
        "bmi1" => has!("bmi1"),
        "bmi2" => has!("bmi2"),
        "lzcnt" => has!("lzcnt"),
        "movbe" => has!("movbe"),
        "popcnt" => has!("popcnt"),
        "avx512f" => has!("avx512f"),
        "avx512dq" => has!("avx512dq"),
        "avx512cd" => has!("avx512cd"),
        "avx512bw" => has!("avx512bw"),
        "avx512vl" => has!("avx512vl"),
        _ => return None,
    })
}

/// Whether this CPU has every feature of a comma-separated list; an
/// unknown name counts as missing (the path is then never chosen, and
/// `each_wrapper_feature_is_detected` fails).
#[cfg(target_arch = "x86_64")]
fn has_all(features: &str) -> bool {
    features.split(',').all(|f| detected(f) == Some(true))
}

/// An instruction-set path of the hot loops.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Isa {
    /// The build's own target (x86-64 SSE2 on a default build; aarch64 NEON).
    Baseline,
    /// x86-64-v3: AVX2, FMA, BMI1/2, LZCNT, MOVBE (Haswell, Zen and later).
    X86_64V3,
    /// x86-64-v3 plus AVX-512 F/DQ/CD/BW/VL (Skylake-SP, Ice Lake, Zen 4 and later).
    Avx512,
}

impl Isa {
    /// Every path, from the most portable.
    pub const ALL: [Isa; 3] = [Isa::Baseline, Isa::X86_64V3, Isa::Avx512];

    /// Its name, as [`Isa::current`] reports it: `baseline`, `x86-64-v3`, `avx512`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Isa::Baseline => "baseline",
            Isa::X86_64V3 => "x86-64-v3",
            Isa::Avx512 => "avx512",
        }
    }

    /// The path named `s` (as `FWDKIN_ISA` takes it: `baseline`, `v3` or
    /// `x86-64-v3`, `avx512` or `x86-64-v4`; case-insensitive).
    #[must_use]
    pub fn parse(s: &str) -> Option<Isa> {
        match s.trim().to_ascii_lowercase().as_str() {
            "baseline" | "x86-64" | "scalar" => Some(Isa::Baseline),
            "v3" | "x86-64-v3" | "avx2" => Some(Isa::X86_64V3),
            "avx512" | "v4" | "x86-64-v4" => Some(Isa::Avx512),
            _ => None,
        }
    }

    /// Whether this CPU can run the path: it has every feature that the
    /// path's wrapper enables.
    #[must_use]
    pub fn is_supported(self) -> bool {
        match self {
            Isa::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Isa::X86_64V3 => has_all(V3_FEATURES),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => has_all(AVX512_FEATURES),
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The paths this CPU can run, from the most portable.
    #[must_use]
    pub fn supported() -> Vec<Isa> {
        Isa::ALL.into_iter().filter(|i| i.is_supported()).collect()
    }

    /// The fastest path this CPU can run.
    #[must_use]
    pub fn best() -> Isa {
        Isa::supported().pop().unwrap_or(Isa::Baseline)
    }

    /// The path [`dispatch`] runs (chosen at the first call: `FWDKIN_ISA`
    /// if set to a supported path, else [`Isa::best`]; or the last
    /// [`force`]).
    #[inline]
    #[must_use]
    pub fn current() -> Isa {
        match CHOSEN.load(Ordering::Relaxed) {
            1 => Isa::Baseline,
            2 => Isa::X86_64V3,
            3 => Isa::Avx512,
            _ => choose(),
        }
    }

    fn code(self) -> u8 {
        self as u8 + 1
    }
}

/// 0: not chosen yet; else `Isa as u8 + 1`, written only with a supported
/// path (by [`choose`] and [`force`]): what makes [`dispatch`] sound.
static CHOSEN: AtomicU8 = AtomicU8::new(0);

#[cold]
fn choose() -> Isa {
    let wanted = std::env::var("FWDKIN_ISA")
        .ok()
        .and_then(|s| Isa::parse(&s))
        .filter(|i| i.is_supported());
    let isa = wanted.unwrap_or_else(Isa::best);
    CHOSEN.store(isa.code(), Ordering::Relaxed);
    isa
}

/// A path this CPU cannot run, refused by [`force`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unsupported(pub Isa);

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let supported: Vec<&str> = Isa::supported().iter().map(|i| i.name()).collect();
        write!(
            f,
            "instruction-set path '{}' is not supported by this CPU (supported: {})",
            self.0.name(),
            supported.join(", ")
        )
    }
}

impl std::error::Error for Unsupported {}

/// Switches every later [`dispatch`] to `isa` (for tests and benchmarks),
/// process-wide; refuses a path this CPU cannot run.
pub fn force(isa: Isa) -> Result<(), Unsupported> {
    if !isa.is_supported() {
        return Err(Unsupported(isa));
    }
    CHOSEN.store(isa.code(), Ordering::Relaxed);
    Ok(())
}

/// Runs `body` compiled for [`Isa::current`]: one relaxed atomic load and
/// one branch, then a call of the path's wrapper.
///
/// Mark `body` (a closure: `#[inline(always)] || ...`) and every function
/// of the hot loop it calls `#[inline(always)]`: only what is inlined into
/// the wrapper gets its features; a call that is not inlined runs baseline
/// code (correct, only slower).
#[inline]
pub fn dispatch<R, F: FnOnce() -> R>(body: F) -> R {
    #[cfg(target_arch = "x86_64")]
    match Isa::current() {
        // SAFETY: `current()` returns X86_64V3 only after `is_supported`
        // detected every feature of `V3_FEATURES` (see the crate docs).
        Isa::X86_64V3 => return unsafe { v3(body) },
        // SAFETY: as above, with `AVX512_FEATURES`.
        Isa::Avx512 => return unsafe { avx512(body) },
        Isa::Baseline => {}
    }
    body()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_baseline_is_always_supported() {
        for i in Isa::ALL {
            assert_eq!(Isa::parse(i.name()), Some(i));
        }
        assert_eq!(Isa::parse(" V3 "), Some(Isa::X86_64V3));
        assert_eq!(Isa::parse("sse9"), None);
        assert!(Isa::Baseline.is_supported());
        assert!(Isa::supported().contains(&Isa::best()));
    }

    #[test]
    fn forcing_an_unsupported_path_is_a_one_line_error() {
        for i in Isa::ALL.into_iter().filter(|i| !i.is_supported()) {
            let e = force(i).unwrap_err().to_string();
            assert!(e.contains(i.name()) && !e.contains('\n'), "{e}");
        }
    }

    /// Every feature a wrapper enables is one `detected` knows, and
    /// AVX-512's path includes v3's.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn each_wrapper_feature_is_detected() {
        for f in V3_FEATURES.split(',').chain(AVX512_FEATURES.split(',')) {
            assert!(detected(f).is_some(), "{f} is enabled but never detected");
        }
        assert!(V3_FEATURES
            .split(',')
            .all(|f| AVX512_FEATURES.split(',').any(|g| g == f)));
        assert!(!Isa::Avx512.is_supported() || Isa::X86_64V3.is_supported());
        assert_eq!(detected("sse9"), None);
        assert!(!has_all("avx2,sse9"));
    }

    /// Every supported path runs the body and gives the same bits (the
    /// body's multiplies and adds are not fused on any path).
    #[test]
    fn every_supported_path_gives_the_baseline_bits() {
        #[inline(always)]
        fn body(xs: &[f64]) -> f64 {
            xs.iter().fold(0.1, |acc, x| acc * 1.000_000_1 + x * x)
        }
        let xs: Vec<f64> = (0..1000).map(|i| (i as f64 * 0.37).sin()).collect();
        force(Isa::Baseline).unwrap();
        let want = dispatch(
            #[inline(always)]
            || body(&xs),
        );
        for isa in Isa::supported() {
            force(isa).unwrap();
            assert_eq!(Isa::current(), isa);
            let got = dispatch(
                #[inline(always)]
                || body(&xs),
            );
            assert_eq!(got.to_bits(), want.to_bits(), "{}", isa.name());
        }
        force(Isa::best()).unwrap();
    }
}
