//! fwdkin's one random generator, and random configurations within limits.
//!
//! Everything random in fwdkin (workspace sampling, `analyze`'s sampled
//! Jacobians, `explain --check`, `fwdkin bench`, the benches and tests) draws
//! from [`Rng`]: xoshiro256** (Blackman & Vigna) with its state filled by
//! splitmix64 from a 64-bit seed. The stream depends only on the seed, never
//! on a crate version, the platform or the thread: [`Rng::new`]`(seed)` gives
//! the same numbers everywhere, and [`Rng::stream`]`(seed, i)` an independent
//! stream per chunk of work.
//!
//! [`random_configuration`] is the one "random configuration within limits":
//! each variable uniform in [`variable_range`] (its limits; else [−π, π] for
//! an angle, [`DEFAULT_LENGTH_RANGE`] for a length — never ±π metres), each
//! ball or free joint's rotation uniform on SO(3) ([`uniform_quaternion`]).
//!
//! ```
//! use fwdkin::random::{random_configuration, Rng};
//! let model = fwdkin::load("builtin:cylindrical").unwrap();
//! let mut rng = Rng::new(7);
//! let q = random_configuration(&model, &mut rng);
//! assert_eq!(q.len(), model.dof());
//! assert!(model.limit_violations(&q).is_empty());
//! assert_eq!(q, random_configuration(&model, &mut Rng::new(7))); // seeded
//! ```

use crate::error::Result;
use crate::ids::VarId;
use crate::model::Model;
use std::f64::consts::PI;

/// One step of splitmix64, the generator Vigna recommends for seeding: it
/// turns any 64-bit seed (0 included) into well-mixed state words.
pub(crate) fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of stream `index` derived from a global `seed`: independent
/// streams for chunks of work, a pilot pass, a Sobol shift.
pub fn derive_seed(seed: u64, index: u64) -> u64 {
    let mut s = seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03);
    splitmix64(&mut s);
    splitmix64(&mut s)
}

/// fwdkin's random generator: xoshiro256** (256 bits of state, period
/// 2^256 − 1), seeded by splitmix64. Not for cryptography.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// A generator whose state is the first four splitmix64 outputs from `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Rng {
        let mut sm = seed;
        Rng {
            s: [
                splitmix64(&mut sm),
                splitmix64(&mut sm),
                splitmix64(&mut sm),
                splitmix64(&mut sm),
            ],
        }
    }

    /// The generator of stream `index` of `seed` ([`derive_seed`]): streams
    /// of one seed are independent, so chunks of work computed on any thread
    /// give the same numbers.
    #[must_use]
    pub fn stream(seed: u64, index: u64) -> Rng {
        Rng::new(derive_seed(seed, index))
    }

    /// A generator with this exact state (the reference implementation's
    /// test vectors start from one); an all-zero state is replaced by
    /// [`Rng::new`]`(0)`, since xoshiro would then only ever return 0.
    #[must_use]
    pub fn from_state(s: [u64; 4]) -> Rng {
        if s == [0; 4] {
            Rng::new(0)
        } else {
            Rng { s }
        }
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

    /// A uniform number between `lo` and `hi` ([`lerp`] of [`Rng::next_f64`]):
    /// finite for any finite ends, however far apart.
    #[inline]
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lerp(lo, hi, self.next_f64())
    }

    /// A uniform integer in `0..n` (0 when `n` is 0), by Lemire's
    /// multiply-shift (bias below 2^-64·n).
    #[inline]
    pub fn below(&mut self, n: u64) -> u64 {
        ((self.next_u64() as u128 * n as u128) >> 64) as u64
    }

    /// A uniformly distributed random rotation as a unit quaternion
    /// `[w, x, y, z]` ([`uniform_quaternion`] of three draws).
    pub fn rotation(&mut self) -> [f64; 4] {
        uniform_quaternion([self.next_f64(), self.next_f64(), self.next_f64()])
    }
}

/// `lo + u·(hi − lo)` for `u` in [0, 1]: the point a fraction `u` of the way
/// from `lo` to `hi`. When the width `hi − lo` overflows (ends near ±f64::MAX)
/// it is computed as `lo·(1 − u) + hi·u`, which stays finite, so a sample of a
/// finite range is always finite.
#[inline]
pub fn lerp(lo: f64, hi: f64, u: f64) -> f64 {
    let width = hi - lo;
    if width.is_finite() {
        lo + u * width
    } else {
        lo * (1.0 - u) + hi * u
    }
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

/// The range a length variable without limits is drawn from, in metres
/// (a prismatic joint, a free or planar joint's translation).
pub const DEFAULT_LENGTH_RANGE: (f64, f64) = (-1.0, 1.0);

/// The range an angle variable without limits (continuous joints, revolute
/// joints without limits, planar joints' rotation) is drawn from: one turn.
pub const DEFAULT_ANGLE_RANGE: (f64, f64) = (-PI, PI);

/// The range `(lower, upper)` [`random_configuration`] draws variable `v` of
/// `model` from: its limits, else [`DEFAULT_ANGLE_RANGE`] for an angle and
/// [`DEFAULT_LENGTH_RANGE`] for a length. (A quaternion component's range is
/// [−1, 1], though quaternions are drawn as uniform rotations.) A variable
/// of another model is an [`crate::Error::ForeignId`].
///
/// ```
/// let m = fwdkin::load("builtin:planar2r").unwrap();
/// let q1 = m.variable_id("q1").unwrap();
/// let (lo, hi) = fwdkin::random::variable_range(&m, q1).unwrap();
/// assert!(lo < hi);
/// ```
pub fn variable_range(model: &Model, v: VarId) -> Result<(f64, f64)> {
    model.variable(v)?;
    Ok(range_of(model, v.index()))
}

/// [`variable_range`] of the variable at index `v`.
fn range_of(model: &Model, v: usize) -> (f64, f64) {
    let var = &model.variables()[v];
    let joint = &model.joints()[var.joint];
    if joint
        .quaternion_slot()
        .is_some_and(|at| (at..at + 4).contains(&v))
    {
        return (-1.0, 1.0);
    }
    match var.limits {
        Some(l) => (l.lower, l.upper),
        None if var.angular => DEFAULT_ANGLE_RANGE,
        None => DEFAULT_LENGTH_RANGE,
    }
}

/// [`variable_range`] of every variable of `model`, in `q` order.
pub fn configuration_ranges(model: &Model) -> Vec<(f64, f64)> {
    (0..model.dof()).map(|v| range_of(model, v)).collect()
}

/// A random configuration of `model` within its limits: each variable
/// uniform in its [`variable_range`] (drawn in `q` order), then each ball or
/// free joint's quaternion a uniform random rotation ([`Rng::rotation`]).
/// Always finite, so FK of it fails only if the model itself overflows.
pub fn random_configuration(model: &Model, rng: &mut Rng) -> Vec<f64> {
    let ranges = configuration_ranges(model);
    random_configuration_in(model, &ranges, rng)
}

/// [`random_configuration`] with the ranges given (one `(lower, upper)` per
/// variable, e.g. [`configuration_ranges`] computed once for many draws).
///
/// # Panics
/// If `ranges` does not have one entry per variable of `model`.
pub fn random_configuration_in(model: &Model, ranges: &[(f64, f64)], rng: &mut Rng) -> Vec<f64> {
    assert_eq!(ranges.len(), model.dof(), "one range per variable");
    let mut q: Vec<f64> = ranges.iter().map(|&(lo, hi)| rng.uniform(lo, hi)).collect();
    for joint in model.joints() {
        if let Some(at) = joint.quaternion_slot() {
            q[at..at + 4].copy_from_slice(&rng.rotation());
        }
    }
    q
}

/// `n` random configurations ([`random_configuration`]) in the
/// structure-of-arrays layout [`crate::batch`] takes: variable `v` of
/// configuration `i` at `qs[v * n + i]`.
pub fn random_configurations_soa(model: &Model, n: usize, rng: &mut Rng) -> Vec<f64> {
    let dof = model.dof();
    let ranges = configuration_ranges(model);
    let mut qs = vec![0.0; dof * n];
    for i in 0..n {
        let q = random_configuration_in(model, &ranges, rng);
        for (v, x) in q.into_iter().enumerate() {
            qs[v * n + i] = x;
        }
    }
    qs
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
        let mut r = Rng::from_state([1, 2, 3, 4]);
        assert_eq!(r.next_u64(), 11520);
        assert_eq!(r.next_u64(), 0);
        assert_eq!(r.next_u64(), 1509978240);
        assert_eq!(r.next_u64(), 1215971899390074240);
    }

    #[test]
    fn uniform_numbers_have_mean_one_half() {
        let mut r = Rng::new(7);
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
        assert_ne!(Rng::stream(1, 0), Rng::stream(1, 1));
    }

    #[test]
    fn below_is_uniform_over_its_range() {
        let mut r = Rng::new(3);
        let mut counts = [0u32; 6];
        for _ in 0..60_000 {
            counts[r.below(6) as usize] += 1;
        }
        // Each ≈ 10000 ± 91 (binomial σ); 5σ bounds.
        assert!(
            counts.iter().all(|&c| (9_545..=10_455).contains(&c)),
            "{counts:?}"
        );
        assert_eq!(r.below(0), 0);
    }

    #[test]
    fn a_range_wider_than_f64_samples_finite_values() {
        let mut r = Rng::new(1);
        for _ in 0..1000 {
            let x = r.uniform(-1e308, 1e308);
            assert!(x.is_finite() && (-1e308..=1e308).contains(&x), "{x}");
        }
        let x = r.uniform(-f64::MAX, f64::MAX);
        assert!(x.is_finite());
        assert_eq!(lerp(-1.0, 3.0, 0.25), 0.0);
        assert_eq!(lerp(-f64::MAX, f64::MAX, 0.5), 0.0);
    }

    #[test]
    fn all_zero_state_does_not_stick_at_zero() {
        let mut r = Rng::from_state([0; 4]);
        assert!((0..4).any(|_| r.next_u64() != 0));
    }

    #[test]
    fn uniform_quaternions_are_unit_and_cover_both_hemispheres() {
        let mut r = Rng::new(11);
        let mut w_positive = 0;
        for _ in 0..4000 {
            let q = r.rotation();
            let n: f64 = q.iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-14);
            w_positive += (q[0] > 0.0) as u32;
        }
        // Haar: E[w²] = 1/4 and w symmetric about 0.
        assert!((1800..2200).contains(&w_positive), "{w_positive}");
    }

    /// A prismatic joint without limits, a revolute one with limits, a
    /// continuous one and a ball joint.
    fn mixed() -> Model {
        use crate::elementary::ConstTransform;
        use crate::model::{JointSpec, JointType, ModelBuilder};
        let mut b = ModelBuilder::new("mixed");
        for link in ["base", "a", "b", "c", "d"] {
            b.add_named_link(link);
        }
        let joint = |name: &str, t: JointType, parent: &str, child: &str| {
            JointSpec::of_type(name, t)
                .between(parent, child)
                .origin(ConstTransform::identity())
                .axis([0.0, 0.0, 1.0])
        };
        b.add_joint(joint("slide", JointType::Prismatic, "base", "a"));
        b.add_joint(joint("elbow", JointType::Revolute, "a", "b").with_limits(-0.5, 0.25));
        b.add_joint(joint("spin", JointType::Continuous, "b", "c"));
        b.add_joint(joint("wrist", JointType::Ball, "c", "d"));
        b.build().unwrap()
    }

    #[test]
    fn random_configurations_respect_limits_and_the_default_ranges() {
        let m = mixed();
        let slide = m.variable_id("slide").unwrap();
        let elbow = m.variable_id("elbow").unwrap();
        let spin = m.variable_id("spin").unwrap();
        let wrist = m.joints()[m.joint_id("wrist").unwrap().index()]
            .quaternion_slot()
            .unwrap();
        assert_eq!(variable_range(&m, slide).unwrap(), DEFAULT_LENGTH_RANGE);
        assert_eq!(variable_range(&m, elbow).unwrap(), (-0.5, 0.25));
        assert_eq!(variable_range(&m, spin).unwrap(), (-PI, PI));
        let other = mixed();
        assert!(matches!(
            variable_range(&other, spin),
            Err(crate::Error::ForeignId {
                kind: "variable",
                ..
            })
        ));
        let mut rng = Rng::new(5);
        let mut slide_max: f64 = 0.0;
        for _ in 0..2000 {
            let q = random_configuration(&m, &mut rng);
            assert!(m.limit_violations(&q).is_empty());
            // A prismatic joint without limits stays in ±1 m, never ±π m.
            assert!(q[slide.index()].abs() <= 1.0, "{}", q[slide.index()]);
            slide_max = slide_max.max(q[slide.index()].abs());
            assert!((-PI..=PI).contains(&q[spin.index()]));
            let n: f64 = q[wrist..wrist + 4].iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-14);
        }
        // It fills the range, not a corner of it.
        assert!(slide_max > 0.99, "{slide_max}");
    }

    #[test]
    fn soa_layout_matches_single_draws() {
        let m = mixed();
        let qs = random_configurations_soa(&m, 3, &mut Rng::new(9));
        let mut rng = Rng::new(9);
        for i in 0..3 {
            let q = random_configuration(&m, &mut rng);
            for (v, x) in q.iter().enumerate() {
                assert_eq!(qs[v * 3 + i], *x);
            }
        }
    }
}
