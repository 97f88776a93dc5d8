//! Joint-space sampling within limits: the ranges of the joint variables
//! and the sample points of each method, generated chunk by chunk so that a
//! sample depends only on its index and the seed, never on the thread that
//! computes it.

use super::sobol::{Sobol, MAX_DIMS};
use crate::error::{Error, Location, Result};
use crate::model::{JointType, Model};
use crate::random::{derive_seed, lerp, uniform_quaternion, Rng};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// How joint space is sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Independent uniform samples (xoshiro256**, per-chunk streams from the seed).
    Random,
    /// Sobol low-discrepancy points (Joe–Kuo directions, digitally shifted by the seed).
    Sobol,
    /// A regular grid with `k` values per joint, `k^dof ≤ N`, limits included
    /// (a ball joint's rotation: a `k × k × k` grid of Shoemake's coordinates,
    /// its quaternion's fourth coordinate repeating each).
    Grid,
}

impl Method {
    /// `random`, `sobol` or `grid`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Random => "random",
            Method::Sobol => "sobol",
            Method::Grid => "grid",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Method> {
        match s {
            "random" => Ok(Method::Random),
            "sobol" => Ok(Method::Sobol),
            "grid" => Ok(Method::Grid),
            _ => Err(Error::UnknownName {
                kind: "sampling method",
                name: s.to_string(),
                expected: ["random", "sobol", "grid"].map(String::from).to_vec(),
            }),
        }
    }
}

/// A user-given range for one joint variable, `JOINT=LO:HI`.
#[derive(Clone, Debug, PartialEq)]
pub struct RangeOverride {
    /// The joint variable's name.
    pub joint: String,
    /// Lower end (rad or m).
    pub lower: f64,
    /// Upper end (rad or m).
    pub upper: f64,
}

impl RangeOverride {
    /// Parses `JOINT=LO:HI`; `LO` and `HI` are numbers or constant
    /// expressions (`-pi/2`), in rad or m, or in degrees with a `deg` suffix
    /// (`q1=-90deg:90deg`). Errors name the token and its column.
    ///
    /// ```
    /// use fwdkin::workspace::RangeOverride;
    /// let r = RangeOverride::parse("q1=-1.5:2").unwrap();
    /// assert_eq!((r.joint.as_str(), r.lower, r.upper), ("q1", -1.5, 2.0));
    /// let e = RangeOverride::parse("q1=0:x").unwrap_err().to_string();
    /// assert!(e.contains("'x'"), "{e}");
    /// ```
    pub fn parse(spec: &str) -> Result<RangeOverride> {
        let err = |offset: usize, message: String| Error::Parse {
            location: Location {
                file: None,
                line: 1,
                column: spec[..offset].chars().count() + 1,
            },
            message: format!("{message} in '{spec}' (expected JOINT=LO:HI)"),
        };
        let Some(eq) = spec.find('=') else {
            return Err(err(0, "missing '='".into()));
        };
        let joint = spec[..eq].trim();
        if joint.is_empty() {
            return Err(err(0, "missing joint name".into()));
        }
        let rest = &spec[eq + 1..];
        let Some(colon) = rest.find(':') else {
            return Err(err(eq + 1, format!("missing ':' in range '{rest}'")));
        };
        let number = |text: &str, offset: usize| -> Result<f64> {
            let t = text.trim();
            let (num, scale) = match t.strip_suffix("deg") {
                Some(n) => (n, PI / 180.0),
                None => (t, 1.0),
            };
            // A number or a constant expression such as `-pi/2`.
            let value = crate::expr::Expr::parse(num.trim())
                .ok()
                .and_then(|e| e.eval(&crate::expr::Params::new()).ok());
            match value {
                Some(v) if v.is_finite() => Ok(v * scale),
                _ => Err(err(offset, format!("bad number '{t}'"))),
            }
        };
        let lo_at = eq + 1;
        let hi_at = eq + 1 + colon + 1;
        let lower = number(&rest[..colon], lo_at)?;
        let upper = number(&rest[colon + 1..], hi_at)?;
        if lower > upper {
            return Err(err(
                lo_at,
                format!("lower end {lower} above upper end {upper}"),
            ));
        }
        Ok(RangeOverride {
            joint: joint.to_string(),
            lower,
            upper,
        })
    }
}

impl FromStr for RangeOverride {
    type Err = Error;
    fn from_str(s: &str) -> Result<RangeOverride> {
        RangeOverride::parse(s)
    }
}

/// The sampled range of one joint variable.
#[derive(Clone, Debug, PartialEq)]
pub struct JointRange {
    /// The variable's name.
    pub name: String,
    /// Lower end.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// A continuous joint's full turn, whose ends are the same configuration
    /// (a grid then leaves out the upper end).
    pub full_turn: bool,
    /// Which component (0..4: w, x, y, z) of a ball or free joint's
    /// quaternion this variable is: the four are drawn together as a uniform
    /// random rotation ([`crate::random::uniform_quaternion`] of the sample's
    /// first three coordinates in the group), the range `[−1, 1]` is only shown.
    pub quaternion: Option<u8>,
}

/// The range of every joint variable of `model`, in `q` order: an override
/// if given, else the limits; a continuous joint without either turns fully
/// (`[−π, π]`). A revolute or prismatic variable with neither is an error,
/// as is an override naming a joint the model does not have.
pub fn joint_ranges(model: &Model, overrides: &[RangeOverride]) -> Result<Vec<JointRange>> {
    let mut given: Vec<Option<&RangeOverride>> = vec![None; model.dof()];
    for o in overrides {
        let v = model.variable_id(&o.joint)?.index();
        if let Some(first) = given[v] {
            return Err(Error::InvalidArgument {
                argument: format!(
                    "joint '{}' has two ranges ({}:{} and {}:{})",
                    model.variables()[v].name,
                    crate::error::number(first.lower),
                    crate::error::number(first.upper),
                    crate::error::number(o.lower),
                    crate::error::number(o.upper)
                ),
                reason: "give one".into(),
            });
        }
        given[v] = Some(o);
    }
    model
        .variables()
        .iter()
        .zip(given)
        .map(|(v, o)| {
            let joint = &model.joints()[v.joint];
            let continuous = joint.joint_type == JointType::Continuous;
            let quat_start = match joint.joint_type {
                JointType::Ball => Some(0),
                JointType::Free => Some(3),
                _ => None,
            };
            if let Some(c) = quat_start.and_then(|k| v.component.checked_sub(k)) {
                if o.is_some() {
                    return Err(Error::InvalidArgument {
                        argument: format!(
                            "'{}' is a component of {} joint '{}''s quaternion",
                            v.name,
                            joint.joint_type.name(),
                            joint.name
                        ),
                        reason: "it takes no range (its rotations are sampled uniformly)".into(),
                    });
                }
                return Ok(JointRange {
                    name: v.name.clone(),
                    lower: -1.0,
                    upper: 1.0,
                    full_turn: false,
                    quaternion: Some(c as u8),
                });
            }
            if let Some(o) = o {
                return Ok(JointRange {
                    name: v.name.clone(),
                    lower: o.lower,
                    upper: o.upper,
                    full_turn: false,
                    quaternion: None,
                });
            }
            match v.limits {
                Some(l) => Ok(JointRange {
                    name: v.name.clone(),
                    lower: l.lower,
                    upper: l.upper,
                    full_turn: false,
                    quaternion: None,
                }),
                None if continuous => Ok(JointRange {
                    name: v.name.clone(),
                    lower: -PI,
                    upper: PI,
                    full_turn: true,
                    quaternion: None,
                }),
                None => Err(Error::unsupported(
                    format!(
                        "joint '{}' ({}) has no limits",
                        v.name,
                        model.joints()[v.joint].joint_type.name()
                    ),
                    "give it a range",
                )),
            }
        })
        .map(|r: Result<JointRange>| {
            let r = r?;
            // Samples are finite for any finite range (`lerp`), but a range
            // wider than f64 has no measurable extent: refused, naming it.
            if !(r.upper - r.lower).is_finite() {
                return Err(Error::not_finite(
                    crate::error::Quantity::SamplingRange,
                    r.name.clone(),
                    format!(
                        "[{}, {}]; narrow it",
                        crate::error::number(r.lower),
                        crate::error::number(r.upper),
                    ),
                ));
            }
            Ok(r)
        })
        .collect()
}

/// The first joint variable of `model` that [`joint_ranges`] refuses for
/// want of a usable range (no limits and no override, or a range wider than
/// f64), by name: what a caller names when it tells the user how to give one.
pub fn range_needed(model: &Model, overrides: &[RangeOverride]) -> Option<String> {
    model.variables().iter().enumerate().find_map(|(v, var)| {
        let joint = &model.joints()[var.joint];
        if joint
            .quaternion_slot()
            .is_some_and(|at| (at..at + 4).contains(&v))
        {
            return None;
        }
        let range = overrides
            .iter()
            .find(|o| model.variable_id(&o.joint).ok().map(|id| id.index()) == Some(v))
            .map(|o| (o.lower, o.upper))
            .or(var.limits.map(|l| (l.lower, l.upper)));
        let usable = match range {
            Some((lo, hi)) => (hi - lo).is_finite(),
            None => joint.joint_type == JointType::Continuous,
        };
        (!usable).then(|| var.name.clone())
    })
}

/// Generates the joint values of samples by index.
#[derive(Clone, Debug)]
pub(crate) struct Sampler {
    method: Method,
    seed: u64,
    ranges: Vec<JointRange>,
    /// Grid: values per joint.
    per_joint: u64,
    /// How many samples there are.
    pub count: u64,
    sobol_shift: Vec<u32>,
}

impl Sampler {
    /// A sampler of (about) `samples` points; a grid rounds down to `k^dof`.
    pub fn new(
        method: Method,
        samples: u64,
        seed: u64,
        ranges: Vec<JointRange>,
    ) -> Result<Sampler> {
        let dof = ranges.len();
        if dof > MAX_ROW {
            return Err(Error::TooLarge {
                what: "joint variables for workspace sampling".into(),
                got: dof as u64,
                max: MAX_ROW as u64,
                hint: String::new(),
            });
        }
        let mut per_joint = 0;
        let count = match method {
            Method::Random => samples,
            Method::Sobol => {
                if dof > MAX_DIMS {
                    return Err(Error::TooLarge {
                        what: "joint variables for Sobol sampling".into(),
                        got: dof as u64,
                        max: MAX_DIMS as u64,
                        hint: String::new(),
                    });
                }
                if samples > 1 << 32 {
                    return Err(Error::TooLarge {
                        what: "samples for Sobol sampling".into(),
                        got: samples,
                        max: 1 << 32,
                        hint: String::new(),
                    });
                }
                samples
            }
            Method::Grid => {
                if dof == 0 {
                    samples.min(1)
                } else {
                    let mut k = (samples as f64).powf(1.0 / dof as f64).floor() as u64;
                    // Correct the floating-point root at exact powers.
                    while (k + 1)
                        .checked_pow(dof as u32)
                        .is_some_and(|n| n <= samples)
                    {
                        k += 1;
                    }
                    while k > 1 && k.checked_pow(dof as u32).is_none_or(|n| n > samples) {
                        k -= 1;
                    }
                    // One value per joint is no grid: it would measure
                    // a single configuration and call it the workspace.
                    if k < 2 {
                        return Err(Error::InvalidArgument {
                            argument: format!("a grid over {dof} joints"),
                            reason: format!(
                                "it needs at least 2^{dof} = {} samples \
                                 (2 values per joint), got {samples}; raise --samples or use \
                                 random or sobol sampling",
                                2u64.checked_pow(dof as u32).map_or_else(
                                    || "more than 2^64".to_string(),
                                    |n| n.to_string()
                                )
                            ),
                        });
                    }
                    per_joint = k;
                    k.pow(dof as u32)
                }
            }
        };
        let mut s = derive_seed(seed, u64::MAX);
        let sobol_shift = (0..dof)
            .map(|_| (crate::random::splitmix64(&mut s) >> 32) as u32)
            .collect();
        Ok(Sampler {
            method,
            seed,
            ranges,
            per_joint,
            count,
            sobol_shift,
        })
    }

    /// Number of joint variables.
    pub fn dof(&self) -> usize {
        self.ranges.len()
    }

    /// Writes samples `first .. first + n` into `q` in structure-of-arrays
    /// layout (variable `v` of sample `i` at `q[v * n + i]`, as
    /// [`crate::batch`] takes them); `chunk` is the chunk's index (it seeds
    /// random sampling).
    pub fn fill(&self, chunk: u64, first: u64, n: usize, q: &mut [f64]) {
        let dof = self.dof();
        if dof == 0 {
            return;
        }
        let mut row = [0.0f64; MAX_ROW];
        let row = &mut row[..dof];
        let mut put = |i: usize, row: &mut [f64]| {
            for (v, (x, r)) in row.iter().zip(&self.ranges).enumerate() {
                match r.quaternion {
                    None => q[v * n + i] = lerp(r.lower, r.upper, *x),
                    Some(0) => {
                        let u = [row[v], row[v + 1], row[v + 2]];
                        let quat = uniform_quaternion(u);
                        for (c, value) in quat.iter().enumerate() {
                            q[(v + c) * n + i] = *value;
                        }
                    }
                    Some(_) => {}
                }
            }
        };
        match self.method {
            Method::Random => {
                let mut rng = Rng::stream(self.seed, chunk);
                for i in 0..n {
                    for x in row.iter_mut() {
                        *x = rng.next_f64();
                    }
                    put(i, row);
                }
            }
            Method::Sobol => {
                let mut s = Sobol::new(dof).with_shift(self.sobol_shift.clone());
                s.seek(first);
                for i in 0..n {
                    s.next_point(row);
                    put(i, row);
                }
            }
            Method::Grid => {
                let k = self.per_joint;
                for i in 0..n {
                    // Mixed-radix digits of the index, the last joint fastest.
                    let mut idx = first + i as u64;
                    for (x, r) in row.iter_mut().zip(&self.ranges).rev() {
                        let d = idx % k;
                        idx /= k;
                        *x = if k == 1 {
                            0.5
                        } else if r.full_turn {
                            d as f64 / k as f64
                        } else {
                            d as f64 / (k - 1) as f64
                        };
                    }
                    put(i, row);
                }
            }
        }
    }
}

/// The most joint variables a sample may have.
pub const MAX_ROW: usize = 256;

/// Random samples for the pilot pass (geometry of the occupancy grid).
pub(crate) fn pilot_sampler(ranges: &[JointRange], samples: u64, seed: u64) -> Result<Sampler> {
    Sampler::new(
        Method::Random,
        samples,
        derive_seed(seed, u64::MAX - 1),
        ranges.to_vec(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frontend::dh::{Convention, DhRow, DhTable};

    fn ranges(n: usize) -> Vec<JointRange> {
        (0..n)
            .map(|i| JointRange {
                name: format!("q{i}"),
                lower: -1.0,
                upper: 3.0,
                full_turn: false,
                quaternion: None,
            })
            .collect()
    }

    #[test]
    fn range_override_takes_pi_expressions() {
        let r = RangeOverride::parse("q2=-pi/2:3*pi/4").unwrap();
        assert_eq!((r.lower, r.upper), (-PI / 2.0, 3.0 * PI / 4.0));
        assert!(
            RangeOverride::parse("q2=-pi/2:l1").is_err(),
            "no parameters here"
        );
    }

    #[test]
    fn range_override_parses_numbers_and_degrees() {
        let r = RangeOverride::parse("elbow=-90deg:45deg").unwrap();
        assert_eq!(r.joint, "elbow");
        assert!((r.lower + PI / 2.0).abs() < 1e-15 && (r.upper - PI / 4.0).abs() < 1e-15);
    }

    #[test]
    fn bad_range_syntax_names_the_token() {
        let cases = [
            ("q1", "missing '='"),
            ("q1=1", "missing ':'"),
            ("q1=a:2", "bad number 'a'"),
            ("q1=0:2..", "bad number '2..'"),
            ("=0:1", "missing joint name"),
            ("q1=2:1", "lower end 2 above upper end 1"),
        ];
        for (spec, want) in cases {
            let e = RangeOverride::parse(spec).unwrap_err().to_string();
            assert!(e.contains(want) && e.contains(spec), "{spec}: {e}");
        }
        let e = RangeOverride::parse("q1=0:zz").unwrap_err().to_string();
        // No flag named: the caller (the CLI's `--range`) adds its own.
        assert!(e.starts_with("1:6: bad number 'zz'"), "{e}");
    }

    #[test]
    fn unlimited_revolute_joint_is_an_error_unless_given_a_range() {
        let m = DhTable::new(
            "2r",
            Convention::Standard,
            vec![
                DhRow::revolute(0.0, 1.0, 0.0).with_limits(-1.0, 1.0),
                DhRow::revolute(0.0, 1.0, 0.0),
            ],
        )
        .to_model()
        .unwrap();
        let e = joint_ranges(&m, &[]).unwrap_err().to_string();
        assert!(e.contains("joint 'q2'") && e.contains("no limits"), "{e}");
        let r = joint_ranges(&m, &[RangeOverride::parse("q2=0:2").unwrap()]).unwrap();
        assert_eq!(
            (r[0].lower, r[0].upper, r[1].lower, r[1].upper),
            (-1.0, 1.0, 0.0, 2.0)
        );
        let e = joint_ranges(&m, &[RangeOverride::parse("q9=0:2").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("unknown joint 'q9'"), "{e}");
    }

    #[test]
    fn range_needed_names_the_joint_without_a_usable_range() {
        let m = DhTable::new(
            "2r",
            Convention::Standard,
            vec![
                DhRow::revolute(0.0, 1.0, 0.0),
                DhRow::revolute(0.0, 1.0, 0.0),
            ],
        )
        .to_model()
        .unwrap();
        // Neither has limits (a width that overflows f64 is refused when the
        // model is built): q1 comes first.
        assert_eq!(range_needed(&m, &[]).as_deref(), Some("q1"));
        let q1 = RangeOverride::parse("q1=-1:1").unwrap();
        assert_eq!(
            range_needed(&m, std::slice::from_ref(&q1)).as_deref(),
            Some("q2")
        );
        let q2 = RangeOverride::parse("q2=0:2").unwrap();
        assert_eq!(range_needed(&m, &[q1.clone(), q2.clone()]), None);
        assert!(joint_ranges(&m, &[q1, q2]).is_ok());
        // The library's message names no command-line flag.
        let e = joint_ranges(&m, &[]).unwrap_err().to_string();
        assert!(e.contains("joint 'q1'") && !e.contains("--"), "{e}");
    }

    #[test]
    fn continuous_joint_turns_fully() {
        use crate::elementary::ConstTransform;
        use crate::model::{JointSpec, ModelBuilder};
        let mut b = ModelBuilder::new("wheel");
        b.add_named_link("base").add_named_link("wheel");
        b.add_joint(
            JointSpec::of_type("spin", JointType::Continuous)
                .between("base", "wheel")
                .origin(ConstTransform::identity())
                .axis([0.0, 0.0, 1.0]),
        );
        let m = b.build().unwrap();
        let r = joint_ranges(&m, &[]).unwrap();
        assert_eq!((r[0].lower, r[0].upper, r[0].full_turn), (-PI, PI, true));
        // An override replaces the full turn.
        let r = joint_ranges(&m, &[RangeOverride::parse("spin=0:1").unwrap()]).unwrap();
        assert_eq!((r[0].lower, r[0].upper, r[0].full_turn), (0.0, 1.0, false));
    }

    #[test]
    fn samples_lie_within_the_ranges() {
        for method in [Method::Random, Method::Sobol, Method::Grid] {
            let s = Sampler::new(method, 1000, 3, ranges(3)).unwrap();
            let mut q = vec![0.0; 3 * s.count as usize];
            s.fill(0, 0, s.count as usize, &mut q);
            assert!(q.iter().all(|&x| (-1.0..=3.0).contains(&x)), "{method}");
        }
    }

    #[test]
    fn grid_has_k_values_per_joint_including_the_limits() {
        let s = Sampler::new(Method::Grid, 1000, 0, ranges(3)).unwrap();
        assert_eq!(s.count, 1000);
        let mut q = vec![0.0; 3000];
        s.fill(0, 0, 1000, &mut q);
        // Sample 1 is (lo, lo, lo + step); the last is (hi, hi, hi).
        let sample = |i: usize| [q[i], q[1000 + i], q[2000 + i]];
        assert_eq!(sample(0), [-1.0, -1.0, -1.0]);
        assert_eq!(sample(1), [-1.0, -1.0, -1.0 + 4.0 / 9.0]);
        assert_eq!(sample(999), [3.0, 3.0, 3.0]);
        let s = Sampler::new(Method::Grid, 999, 0, ranges(3)).unwrap();
        assert_eq!(s.count, 729);
    }

    #[test]
    fn full_turn_grid_leaves_out_the_repeated_end() {
        let r = vec![JointRange {
            name: "q".into(),
            lower: -PI,
            upper: PI,
            full_turn: true,
            quaternion: None,
        }];
        let s = Sampler::new(Method::Grid, 4, 0, r).unwrap();
        let mut q = vec![0.0; 4];
        s.fill(0, 0, 4, &mut q);
        assert_eq!(q, [-PI, -PI / 2.0, 0.0, PI / 2.0]);
    }

    #[test]
    fn sobol_chunks_continue_the_sequence() {
        let s = Sampler::new(Method::Sobol, 100, 1, ranges(2)).unwrap();
        let mut all = vec![0.0; 200];
        s.fill(0, 0, 100, &mut all);
        let mut tail = vec![0.0; 100];
        s.fill(1, 50, 50, &mut tail);
        assert_eq!(&all[50..100], &tail[..50]);
        assert_eq!(&all[150..], &tail[50..]);
    }

    fn ball_model() -> Model {
        use crate::elementary::ConstTransform;
        use crate::model::{JointSpec, ModelBuilder};
        let mut b = ModelBuilder::new("ball");
        b.add_named_link("base").add_named_link("arm");
        b.add_joint(
            JointSpec::of_type("shoulder", JointType::Ball)
                .between("base", "arm")
                .origin(ConstTransform::identity())
                .axis([0.0, 0.0, 1.0]),
        );
        b.build().unwrap()
    }

    #[test]
    fn ball_joint_rotations_are_uniform_on_so3() {
        // For a Haar-uniform rotation R: R·e_z is uniform on the sphere, so its
        // z component is uniform on [−1, 1] (Archimedes), and the rotation
        // angle θ has P(θ ≤ π/2) = (π/2 − sin(π/2))/π = 0.18169.
        let model = ball_model();
        let ranges = joint_ranges(&model, &[]).unwrap();
        assert_eq!(
            ranges.iter().map(|r| r.quaternion).collect::<Vec<_>>(),
            [Some(0), Some(1), Some(2), Some(3)]
        );
        const N: usize = 20_000;
        let s = Sampler::new(Method::Random, N as u64, 11, ranges).unwrap();
        let mut q = vec![0.0; 4 * N];
        s.fill(0, 0, N, &mut q);
        let mut bins = [0usize; 10];
        let mut small = 0usize;
        for i in 0..N {
            let quat = [q[i], q[N + i], q[2 * N + i], q[3 * N + i]];
            let n2: f64 = quat.iter().map(|c| c * c).sum();
            assert!((n2 - 1.0).abs() < 1e-12, "not a unit quaternion: {quat:?}");
            let r = crate::model::quaternion_rotation(&quat);
            let z = r[2][2]; // (R e_z)_z
            bins[(((z + 1.0) / 2.0 * 10.0) as usize).min(9)] += 1;
            let angle = 2.0 * quat[0].abs().min(1.0).acos();
            if angle <= PI / 2.0 {
                small += 1;
            }
        }
        // χ² with 9 degrees of freedom: 27.9 is its 99.9 % quantile (the seed
        // is fixed, so this is a fixed check that a biased sampler fails:
        // normalised uniform-cube quaternions give χ² ≈ 2200 and P ≈ 0.133 here).
        let e = N as f64 / 10.0;
        let chi2: f64 = bins.iter().map(|&b| (b as f64 - e).powi(2) / e).sum();
        assert!(chi2 < 27.9, "χ² = {chi2}, bins {bins:?}");
        // Binomial standard deviation √(p(1−p)/N) = 0.0027; 5σ.
        let p = small as f64 / N as f64;
        assert!((p - (PI / 2.0 - 1.0) / PI).abs() < 5.0 * 0.00273, "{p}");
    }

    #[test]
    fn a_quaternion_component_takes_no_range() {
        let model = ball_model();
        let o = RangeOverride {
            joint: "shoulder/qx".into(),
            lower: 0.0,
            upper: 1.0,
        };
        let e = joint_ranges(&model, &[o]).unwrap_err().to_string();
        assert!(
            e.contains("'shoulder/qx'") && e.contains("ball joint 'shoulder'"),
            "{e}"
        );
    }
}
