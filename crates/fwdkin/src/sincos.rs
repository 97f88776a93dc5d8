//! Fast, accurate `sin`/`cos` for the FK hot paths, scalar and across lanes.
//!
//! std's `sin_cos` is a library call that LLVM cannot vectorise and that
//! dominates a 7-joint chain. This one is branch-free on the joint range:
//! Cody–Waite reduction by π/2 (three 33-bit pieces of π/2, so `k·P1` and
//! `k·P2` are exact), then fdlibm's minimax polynomials on [−π/4, π/4] and a
//! quadrant fix-up with bit operations. The same kernel serves one angle
//! ([`sin_cos`]) and `N` angles ([`sin_cos_lanes`]), so a batch lane gives the
//! bit-identical result of the scalar call. Error: ≤ 1e-15 absolute against
//! std for |x| ≤ [`REDUCTION_LIMIT`] (tested on a dense grid); larger or
//! non-finite arguments go to std (Payne–Hanek reduction there).

/// Largest |x| reduced here; beyond it std's `sin_cos` is used.
pub const REDUCTION_LIMIT: f64 = 1.0e5;

// π/2 = P1 + P2 + P3 (+ 8.5e-32), each piece with 33 significant bits (fdlibm's
// __rem_pio2 constants), so for |k| < 2^20 the products k·P1 and k·P2 are exact.
const P1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const P2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const P3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
// Adding 1.5·2^52 rounds to the nearest integer (ties to even) and leaves
// k mod 2^51 in the low mantissa bits: no `round()` library call.
const SHIFTER: f64 = 6_755_399_441_055_744.0;

// fdlibm __kernel_sin / __kernel_cos coefficients on [−π/4, π/4], as fdlibm writes them.
#[allow(clippy::excessive_precision)]
mod coefficients {
    pub const S1: f64 = -1.666_666_666_666_663_243_48e-01;
    pub const S2: f64 = 8.333_333_333_322_489_461_24e-03;
    pub const S3: f64 = -1.984_126_982_985_794_931_34e-04;
    pub const S4: f64 = 2.755_731_370_707_006_767_89e-06;
    pub const S5: f64 = -2.505_076_025_340_686_341_95e-08;
    pub const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    pub const C1: f64 = 4.166_666_666_666_660_190_37e-02;
    pub const C2: f64 = -1.388_888_888_887_410_957_49e-03;
    pub const C3: f64 = 2.480_158_728_947_672_941_78e-05;
    pub const C4: f64 = -2.755_731_435_139_066_330_35e-07;
    pub const C5: f64 = 2.087_572_321_298_174_827_90e-09;
    pub const C6: f64 = -1.135_964_755_778_819_482_65e-11;
}
use coefficients::*;

/// `a · b + c`: one fused instruction when the build targets FMA
/// (`-C target-cpu=native` on x86-64-v3 and later), else a multiply and an add
/// (`f64::mul_add` without FMA hardware is a slow library call).
#[inline(always)]
pub(crate) fn fmadd(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        a * b + c
    }
}

/// The branch-free kernel, valid for |x| ≤ [`REDUCTION_LIMIT`].
#[inline(always)]
fn kernel(x: f64) -> (f64, f64) {
    let t = fmadd(x, std::f64::consts::FRAC_2_PI, SHIFTER);
    let quadrant = t.to_bits();
    let k = t - SHIFTER;
    let r = fmadd(-k, P3, fmadd(-k, P2, fmadd(-k, P1, x)));
    let z = r * r;
    let sp = fmadd(
        z,
        fmadd(z, fmadd(z, fmadd(z, fmadd(z, S6, S5), S4), S3), S2),
        S1,
    );
    let sin_r = fmadd(r * z, sp, r);
    let cp = fmadd(
        z,
        fmadd(z, fmadd(z, fmadd(z, fmadd(z, C6, C5), C4), C3), C2),
        C1,
    );
    let cos_r = fmadd(z * z, cp, fmadd(-0.5, z, 1.0));
    // Quadrant q = k mod 4: sin x = (s, c, −s, −c)[q], cos x = (c, −s, −c, s)[q].
    let swap = quadrant & 1 != 0;
    let (s, c) = if swap { (cos_r, sin_r) } else { (sin_r, cos_r) };
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = (quadrant.wrapping_add(1) & 2) << 62;
    (
        f64::from_bits(s.to_bits() ^ sin_sign),
        f64::from_bits(c.to_bits() ^ cos_sign),
    )
}

/// `(sin x, cos x)`, within 1e-15 of std (std itself beyond [`REDUCTION_LIMIT`]).
///
/// ```
/// let (s, c) = fwdkin::sincos::sin_cos(1000.0);
/// assert!((s - 1000f64.sin()).abs() < 1e-15 && (c - 1000f64.cos()).abs() < 1e-15);
/// ```
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= REDUCTION_LIMIT {
        kernel(x)
    } else {
        x.sin_cos()
    }
}

/// `(sin, cos)` of `N` angles at once: the lanes vectorise (one AVX-512
/// register holds 8), and lane `l` equals [`sin_cos`]`(x[l])` bit for bit.
/// `inline(always)`: a plain `#[inline]` left it out of line in the
/// dispatched x86-64-v3/AVX-512 copies of the batch paths, so their sines and
/// cosines ran the baseline SSE2 build (measured: Panda batch 77 → 54 ns).
#[inline(always)]
pub fn sin_cos_lanes<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    for l in 0..N {
        (s[l], c[l]) = kernel(x[l]);
    }
    // Rare: a huge or non-finite angle (NaN fails the test too).
    if !x.iter().all(|v| v.abs() <= REDUCTION_LIMIT) {
        for l in 0..N {
            if x[l].is_nan() || x[l].abs() > REDUCTION_LIMIT {
                (s[l], c[l]) = x[l].sin_cos();
            }
        }
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (es, ec) = x.sin_cos();
        assert!(
            (s - es).abs() <= 1e-15 && (c - ec).abs() <= 1e-15,
            "x = {x:e}: sin {s:e} vs {es:e}, cos {c:e} vs {ec:e}"
        );
    }

    #[test]
    fn within_1e_15_of_std_on_a_dense_grid() {
        // [−4π, 4π] in 1e-5 rad steps (2.5 million angles), quadrant edges included.
        let n = 1_256_637;
        for i in -n..=n {
            check(i as f64 * 1e-5);
        }
        for k in -16..=16 {
            let q = k as f64 * std::f64::consts::FRAC_PI_4;
            for d in [-1e-15, -1e-300, 0.0, 1e-300, 1e-15] {
                check(q + d);
            }
        }
    }

    #[test]
    fn within_1e_15_of_std_for_large_arguments() {
        // ±1000 rad (the FK acceptance range), up to the reduction limit and past it.
        let mut x = 0.123_456_789f64;
        while x < 1e7 {
            for v in [x, -x, x + 0.5, -(x + 0.25)] {
                check(v);
            }
            x *= 1.001;
        }
        for i in 0..100_000 {
            check(-1000.0 + i as f64 * 0.02);
        }
        check(REDUCTION_LIMIT);
        check(-REDUCTION_LIMIT);
        check(1e300);
    }

    #[test]
    fn lanes_equal_scalar_bit_for_bit_and_keep_nan() {
        let x = [0.0, -0.0, 1.0, -2.5, 1000.0, -1000.0, 3e6, f64::NAN];
        let (s, c) = sin_cos_lanes(&x);
        for l in 0..7 {
            let (es, ec) = sin_cos(x[l]);
            assert_eq!(
                (s[l].to_bits(), c[l].to_bits()),
                (es.to_bits(), ec.to_bits())
            );
        }
        assert!(s[7].is_nan() && c[7].is_nan());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(f64::INFINITY).0.is_nan());
    }
}
