//! A small deterministic pseudo-random generator: xoshiro256** seeded by
//! splitmix64 (Blackman & Vigna), so results depend only on the seed, never
//! on a crate version or the platform.

/// splitmix64: one step of the generator Vigna recommends for seeding.
pub fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of stream `index` derived from a global `seed` (independent
/// streams for chunks, the pilot, a Sobol shift).
pub fn derive_seed(seed: u64, index: u64) -> u64 {
    let mut s = seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03);
    splitmix64(&mut s);
    splitmix64(&mut s)
}

/// A uniformly distributed random rotation as a unit quaternion `[w, x, y, z]`
/// from three numbers uniform in [0, 1) (Shoemake, "Uniform random rotations",
/// Graphics Gems III, 1992): with `r1 = √(1 − u1)`, `r2 = √u1`, `θ1 = 2π u2`,
/// `θ2 = 2π u3`, `q = (r2 cos θ2, r1 sin θ1, r1 cos θ1, r2 sin θ2)` is uniform
/// on the unit 3-sphere, hence its rotation uniform (Haar) on SO(3).
pub fn uniform_quaternion(u: [f64; 3]) -> [f64; 4] {
    let tau = std::f64::consts::TAU;
    let (r1, r2) = ((1.0 - u[0]).sqrt(), u[0].sqrt());
    let (s1, c1) = (tau * u[1]).sin_cos();
    let (s2, c2) = (tau * u[2]).sin_cos();
    [r2 * c2, r1 * s1, r1 * c1, r2 * s2]
}

/// xoshiro256**: fast, 256 bits of state, period 2^256 − 1.
#[derive(Clone, Debug)]
pub struct Xoshiro256 {
    s: [u64; 4],
}

impl Xoshiro256 {
    /// A generator with its state filled by splitmix64 from `seed`.
    pub fn seed_from(seed: u64) -> Xoshiro256 {
        let mut sm = seed;
        Xoshiro256 {
            s: [
                splitmix64(&mut sm),
                splitmix64(&mut sm),
                splitmix64(&mut sm),
                splitmix64(&mut sm),
            ],
        }
    }

    /// A generator with this exact state (must not be all zero).
    pub fn from_state(s: [u64; 4]) -> Xoshiro256 {
        Xoshiro256 { s }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// A uniform number in `[0, 1)` with 53 random bits.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_output() {
        // Vigna's splitmix64.c from state 0: first outputs.
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(&mut s), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn xoshiro256starstar_matches_the_reference_output() {
        // xoshiro256starstar.c with state {1, 2, 3, 4}.
        let mut r = Xoshiro256::from_state([1, 2, 3, 4]);
        assert_eq!(r.next_u64(), 11520);
        assert_eq!(r.next_u64(), 0);
        assert_eq!(r.next_u64(), 1509978240);
        assert_eq!(r.next_u64(), 1215971899390074240);
    }

    #[test]
    fn uniform_numbers_have_mean_one_half() {
        let mut r = Xoshiro256::seed_from(7);
        let n = 100_000;
        let mean: f64 = (0..n).map(|_| r.next_f64()).sum::<f64>() / n as f64;
        // Standard error 1/sqrt(12 n) ≈ 0.0009.
        assert!((mean - 0.5).abs() < 0.004, "{mean}");
    }

    #[test]
    fn derived_seeds_differ_per_stream() {
        assert_ne!(derive_seed(1, 0), derive_seed(1, 1));
        assert_ne!(derive_seed(1, 0), derive_seed(2, 0));
        assert_eq!(derive_seed(5, 9), derive_seed(5, 9));
    }
}
