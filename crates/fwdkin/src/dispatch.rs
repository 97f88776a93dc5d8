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
//! How: each entry point is a small wrapper (`isa_dispatch!`) around an
//! `#[inline(always)]` body; the wrapper holds two `#[target_feature]` copies
//! of the body and one `match` on the chosen path (one relaxed atomic load
//! per call, nothing per joint). Hand-written rather than the `multiversion`
//! crate so that the environment override below and [`force`] for tests are
//! plain code, with no dependency and one `unsafe` call per copy.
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

use std::sync::atomic::{AtomicU8, Ordering};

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

    /// Its name, as [`isa`] reports it: `baseline`, `x86-64-v3`, `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Baseline => "baseline",
            Isa::X86_64V3 => "x86-64-v3",
            Isa::Avx512 => "avx512",
        }
    }

    /// The path named `s` (as `FWDKIN_ISA` takes it: `baseline`, `v3` or
    /// `x86-64-v3`, `avx512` or `x86-64-v4`; case-insensitive).
    pub fn parse(s: &str) -> Option<Isa> {
        match s.trim().to_ascii_lowercase().as_str() {
            "baseline" | "x86-64" | "scalar" => Some(Isa::Baseline),
            "v3" | "x86-64-v3" | "avx2" => Some(Isa::X86_64V3),
            "avx512" | "v4" | "x86-64-v4" => Some(Isa::Avx512),
            _ => None,
        }
    }

    /// Whether this CPU can run the path.
    pub fn is_supported(self) -> bool {
        match self {
            Isa::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Isa::X86_64V3 => {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
                    && std::arch::is_x86_feature_detected!("bmi1")
                    && std::arch::is_x86_feature_detected!("bmi2")
                    && std::arch::is_x86_feature_detected!("lzcnt")
                    && std::arch::is_x86_feature_detected!("movbe")
                    && std::arch::is_x86_feature_detected!("popcnt")
            }
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                Isa::X86_64V3.is_supported()
                    && std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512dq")
                    && std::arch::is_x86_feature_detected!("avx512cd")
                    && std::arch::is_x86_feature_detected!("avx512bw")
                    && std::arch::is_x86_feature_detected!("avx512vl")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The paths this CPU can run, from the most portable.
    pub fn supported() -> Vec<Isa> {
        Isa::ALL.into_iter().filter(|i| i.is_supported()).collect()
    }

    /// The fastest path this CPU can run.
    pub fn best() -> Isa {
        Isa::supported().pop().unwrap_or(Isa::Baseline)
    }

    fn code(self) -> u8 {
        self as u8 + 1
    }
}

/// 0: not chosen yet; else `Isa as u8 + 1`.
static CHOSEN: AtomicU8 = AtomicU8::new(0);

/// The path the hot loops run (chosen at the first call: `FWDKIN_ISA` if set
/// to a supported path, else [`Isa::best`]).
#[inline]
pub fn current() -> Isa {
    match CHOSEN.load(Ordering::Relaxed) {
        1 => Isa::Baseline,
        2 => Isa::X86_64V3,
        3 => Isa::Avx512,
        _ => choose(),
    }
}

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

/// The name of the path the hot loops run: `baseline`, `x86-64-v3` or `avx512`.
pub fn isa() -> &'static str {
    current().name()
}

/// Switches every later call to `isa` (for tests and benchmarks; the
/// results agree with every other path, see the module docs). Errors with
/// a one-line message when this CPU cannot run it.
pub fn force(isa: Isa) -> crate::Result<()> {
    if !isa.is_supported() {
        return Err(crate::Error::unsupported(
            format!("instruction-set path '{}'", isa.name()),
            format!(
                "not supported by this CPU (supported: {})",
                Isa::supported()
                    .iter()
                    .map(|i| i.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    CHOSEN.store(isa.code(), Ordering::Relaxed);
    Ok(())
}

/// Defines `fn NAME(args) -> R` that runs the `#[inline(always)]` function
/// `BODY(args)` compiled for the chosen [`Isa`] (see the module docs).
macro_rules! isa_dispatch {
    ($(#[$m:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:path;) => {
        $(#[$m])*
        #[inline]
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2,fma,bmi1,bmi2,lzcnt,movbe,popcnt")]
                fn v3($($arg: $ty),*) $(-> $ret)? {
                    $body($($arg),*)
                }
                #[target_feature(
                    enable = "avx2,fma,bmi1,bmi2,lzcnt,movbe,popcnt,avx512f,avx512dq,avx512cd,avx512bw,avx512vl"
                )]
                fn avx512($($arg: $ty),*) $(-> $ret)? {
                    $body($($arg),*)
                }
                match $crate::dispatch::current() {
                    // SAFETY: `current()` returns X86_64V3 only after
                    // `Isa::is_supported` detected every feature enabled on `v3`.
                    $crate::dispatch::Isa::X86_64V3 => return unsafe { v3($($arg),*) },
                    // SAFETY: `current()` returns Avx512 only after
                    // `Isa::is_supported` detected every feature enabled on `avx512`.
                    $crate::dispatch::Isa::Avx512 => return unsafe { avx512($($arg),*) },
                    $crate::dispatch::Isa::Baseline => {}
                }
            }
            $body($($arg),*)
        }
    };
}
pub(crate) use isa_dispatch;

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
}
