//! Operational-space analysis: tasks, kinematic redundancy, the generic rank
//! of the task Jacobian, singular configurations, and planar chains.
//!
//! A [`Task`] selects components of the end-effector motion, i.e. rows of
//! the geometric Jacobian (in world axes): `x, y, z` (linear velocity) and
//! `roll, pitch, yaw` (angular velocity about the world x, y, z axes; `wx,
//! wy, wz` are aliases). Named tasks: `position` (x, y, z), `orientation`
//! (roll, pitch, yaw), `pose` (all six), `planar` (x, y, yaw) and
//! `planar-position` (x, y).
//!
//! Following Siciliano et al. (§3.1.1, §3.3): with n the degrees of mobility
//! (the joint variables that move the frame) and m the task's degrees of
//! freedom, the manipulator is kinematically redundant for the task when
//! m < n, with degree of redundancy n − m. Beside that count, [`analyze`]
//! reports the generic rank of the task Jacobian: its largest rank over
//! sampled configurations; a chain whose joints cannot produce m independent
//! motions shows a rank below m.

use crate::error::{Error, Result};
use crate::ids::{FrameId, IntoFrameId};
use crate::jacobian::{det, pivot_minor, Jacobian, Reference};
use crate::joint_placement::JointPlacement;
use crate::model::{JointType, Model};
use crate::pose::{cross, mat_vec, norm, Pose};

/// Names of the six task components, in Jacobian row order.
pub const COMPONENTS: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

/// A task: which components of the frame's motion are specified.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Task {
    /// The name it was given (`pose`, `planar`, `x,y,z,yaw`, ...).
    pub name: String,
    /// Jacobian rows (0..6: x, y, z, roll, pitch, yaw), in the order given.
    pub rows: Vec<usize>,
}

impl Task {
    /// A named task, or a comma-separated list of components.
    pub fn parse(s: &str) -> Result<Task> {
        let rows: Vec<usize> = match s {
            "position" => vec![0, 1, 2],
            "orientation" => vec![3, 4, 5],
            "pose" => vec![0, 1, 2, 3, 4, 5],
            "planar" => vec![0, 1, 5],
            "planar-position" => vec![0, 1],
            list => {
                let mut rows = Vec::new();
                for tok in list.split(',').map(str::trim) {
                    let r = match tok {
                        "wx" => 3,
                        "wy" => 4,
                        "wz" => 5,
                        t => COMPONENTS.iter().position(|c| *c == t).ok_or_else(|| {
                            Error::InvalidArgument {
                                argument: format!("task '{s}'"),
                                reason: format!(
                                    "component '{tok}' is none of {} \
                                     (or a task position, orientation, pose, planar, planar-position)",
                                    COMPONENTS.join(", ")
                                ),
                            }
                        })?,
                    };
                    if rows.contains(&r) {
                        return Err(Error::InvalidArgument {
                            argument: format!("task '{s}'"),
                            reason: format!("component '{tok}' is given twice"),
                        });
                    }
                    rows.push(r);
                }
                rows
            }
        };
        Ok(Task {
            name: s.to_string(),
            rows,
        })
    }

    /// The task's degrees of freedom m.
    pub fn m(&self) -> usize {
        self.rows.len()
    }

    /// Names of the components, in order.
    pub fn component_names(&self) -> Vec<&'static str> {
        self.rows.iter().map(|&r| COMPONENTS[r]).collect()
    }
}

impl std::str::FromStr for Task {
    type Err = Error;
    fn from_str(s: &str) -> Result<Task> {
        Task::parse(s)
    }
}

/// The joints between the root and `frame`, root first.
fn chain_of(model: &Model, frame: usize) -> Vec<usize> {
    model.chain_slots(model.frames()[frame].link)
}

/// The task a frame is analysed for when none is named, the one default of
/// `fwdkin jacobian`, `fwdkin analyze` and the Python package: the position
/// in the plane (`planar-position`, m = 2) for a frame that moves in a plane
/// (so a planar 2R arm is not redundant and a planar 3R arm is, by one, for
/// positioning, as Siciliano et al. count it), else the full pose (m = 6).
///
/// ```
/// use fwdkin::analysis::default_task;
/// let m = fwdkin::load("builtin:planar3r").unwrap();
/// let tool = m.frame_id("tool").unwrap();
/// assert_eq!(default_task(&m, tool).m(), 2);
/// ```
pub fn default_task(model: &Model, frame: FrameId) -> Task {
    let name = if check_planar(model, Some(frame)).is_ok() {
        "planar-position"
    } else {
        "pose"
    };
    Task::parse(name).expect("the built-in task names parse")
}

/// Checks that the chain from the root to `frame` (every joint, if `None`)
/// moves in the world x-y plane: every revolute, continuous and zero-pitch
/// helical axis parallel to the world z axis, every prismatic axis
/// perpendicular to it, planar joints with normal z, no floating joints, all
/// judged in world coordinates at q = 0.
///
/// That q = 0 suffices: if every rotation axis is parallel to z at q = 0,
/// each joint's motion turns everything after it about a z-parallel axis,
/// which keeps z-parallel axes parallel to z and maps directions
/// perpendicular to z to directions perpendicular to z; so by induction
/// along the chain the conditions hold at every q.
///
/// The error names the first offending joint and why.
pub fn check_planar(model: &Model, frame: Option<FrameId>) -> Result<()> {
    model.require_numeric()?;
    let joints: Vec<usize> = match frame {
        Some(f) => chain_of(model, f.into_frame_id(model)?.index()),
        None => (0..model.joints().len()).collect(),
    };
    let mut data = model.data();
    model.link_poses_unchecked(&model.neutral_q(), &mut data);
    const TOL: f64 = 1e-9;
    for j in joints {
        let joint = &model.joints()[j];
        let o_m_joint = JointPlacement::of(joint, &data.o_m_link).world_T_joint;
        let a = mat_vec(&o_m_joint.rotation, joint.axis);
        let parallel = norm(cross(a, [0.0, 0.0, 1.0])) < TOL;
        let fmt = |v: [f64; 3]| format!("[{:.6}, {:.6}, {:.6}]", v[0], v[1], v[2]);
        let why = match joint.joint_type {
            JointType::Fixed => None,
            JointType::Helical { pitch: 0.0 } => (!parallel).then(|| {
                format!(
                    "its axis {} (world, q = 0) is not parallel to the base z axis",
                    fmt(a)
                )
            }),
            JointType::Revolute | JointType::Continuous => (!parallel).then(|| {
                format!(
                    "its axis {} (world, q = 0) is not parallel to the base z axis",
                    fmt(a)
                )
            }),
            JointType::Helical { .. } => Some(if parallel {
                "a helical joint about z also translates along z, out of the plane".to_string()
            } else {
                format!("its axis {} is not parallel to the base z axis", fmt(a))
            }),
            JointType::Prismatic => (a[2].abs() > TOL).then(|| {
                format!(
                    "its axis {} (world, q = 0) is not perpendicular to the base z axis",
                    fmt(a)
                )
            }),
            JointType::Planar => (!parallel).then(|| {
                format!(
                    "its plane normal {} is not parallel to the base z axis",
                    fmt(a)
                )
            }),
            JointType::Floating => Some("a floating joint moves in 3-D".to_string()),
            JointType::Ball => Some("a ball joint rotates in 3-D".to_string()),
            JointType::Free => Some("a free joint moves in 3-D".to_string()),
        };
        if let Some(why) = why {
            return Err(Error::NotPlanar {
                joint: joint.name.clone(),
                joint_type: joint.joint_type,
                reason: why,
            });
        }
    }
    Ok(())
}

/// The planar coordinates `[px, py, φ]` of a pose, `φ = atan2(r10, r00)`:
/// the rotation about z of the frame's x axis. Meaningful for frames of a
/// planar chain (see [`check_planar`]), whose rotation is `Rz(φ + c) · R0`.
///
/// A frame whose x axis is normal to the plane (Siciliano's tool frame of the
/// planar arm: `n = z0`, approach `a` along the last link) has no such
/// angle; φ is then that of its approach (z) axis, `atan2(r12, r02)`, which
/// lies in the plane.
pub fn planar_coordinates(pose: &Pose) -> [f64; 3] {
    let r = &pose.rotation;
    let phi = if r[0][0].hypot(r[1][0]) > 1e-9 {
        r[1][0].atan2(r[0][0])
    } else {
        // x = ±z, so z (orthogonal to it) lies in the plane.
        r[1][2].atan2(r[0][2])
    };
    let phi = if phi <= -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        phi + 0.0
    };
    [pose.translation[0], pose.translation[1], phi]
}

/// What [`analyze`] is asked to do.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// The task; `None`: `planar` for a planar chain, else `pose`.
    pub task: Option<Task>,
    /// The frame; `None`: the first end-effector frame.
    pub frame: Option<FrameId>,
    /// Random configurations for the generic rank.
    pub samples: usize,
    /// Seed of the sampler (the same seed gives the same samples).
    pub seed: u64,
    /// Search for singular configurations.
    pub singularities: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            task: None,
            frame: None,
            samples: 64,
            seed: 0x5EED_C0DE,
            singularities: false,
        }
    }
}

/// A configuration where the task Jacobian loses rank.
#[derive(Clone, Debug, PartialEq)]
pub struct Singularity {
    /// The configuration.
    pub q: Vec<f64>,
    /// The task Jacobian's rank there.
    pub rank: usize,
    /// The variable (index in `q`) whose sweep met it (`None` for the all-zero
    /// configuration). Quaternion entries are never swept.
    pub swept: Option<usize>,
    /// That variable's name (`None` for the all-zero configuration).
    pub swept_variable: Option<String>,
}

/// The result of [`analyze`].
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The frame analysed.
    pub frame: String,
    /// The task.
    pub task: Task,
    /// Whether the frame's chain is planar (see [`check_planar`]).
    pub planar: bool,
    /// Degrees of mobility: velocity DOF (Jacobian columns) that move the
    /// frame (3 for a ball joint, 6 for a free one).
    pub n: usize,
    /// The names of those DOF ([`Model::velocity_names`]).
    pub variables: Vec<String>,
    /// Task degrees of freedom.
    pub m: usize,
    /// `m < n`.
    pub redundant: bool,
    /// Degree of redundancy `n − m` (0 when not redundant).
    pub degree: usize,
    /// Largest rank of the task Jacobian over the samples.
    pub jacobian_rank: usize,
    /// Configurations sampled.
    pub samples: usize,
    /// The seed they were drawn with ([`crate::random::Rng::new`]).
    pub seed: u64,
    /// Whether the singularity search ran ([`AnalysisOptions::singularities`]).
    pub searched: bool,
    /// Singular configurations found (empty unless asked for).
    pub singularities: Vec<Singularity>,
    /// False when the singularity search stopped at its work budget
    /// ([`MAX_WORK`]) before sweeping every variable from every start.
    pub search_complete: bool,
}

/// The most configurations [`analyze`] samples (each costs a Jacobian and a
/// rank; the singularity search sweeps at most 12 of them): a bound on its
/// time, whatever number is asked for.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The work [`analyze`] does at most, in joint-steps (a Jacobian of a model
/// with J joints and nv velocity DOF, and its rank, count `J + 36·nv`):
/// about ten seconds. The sampling phase refuses more (the error says how
/// many samples the model allows); the singularity search stops there and
/// says so ([`Analysis::search_complete`]).
pub const MAX_WORK: u64 = 2_000_000_000;

/// Determinant of the minor `rows × cols` of a Jacobian.
fn minor_det(j: &Jacobian, rows: &[usize], cols: &[usize]) -> f64 {
    det(rows
        .iter()
        .map(|&r| cols.iter().map(|&c| j.get(r, c)).collect())
        .collect())
}

/// Counts n and m, and finds the generic rank of the task Jacobian and,
/// when asked, singular configurations.
///
/// Singularities are searched along lines: from sampled configurations,
/// each variable of the chain is swept over its range while the
/// determinant of a square minor of the task Jacobian (of the generic rank,
/// chosen by complete pivoting at the start) is watched; where it changes
/// sign, bisection finds the zero, and a configuration is kept if the task
/// Jacobian's rank really drops there. The all-zero configuration (clamped
/// into the limits) is tested as well. This finds the singular surfaces that
/// a line crosses (wrist, elbow, shoulder singularities of an arm); it is a
/// search, not a proof that no other singularity exists; for a redundant
/// task (m < n) the singular set has codimension ≥ 2 and is rarely met.
///
/// ```
/// use fwdkin::analysis::{analyze, AnalysisOptions, Task};
/// let m = fwdkin::load("builtin:planar2r").unwrap();
/// let opts = AnalysisOptions { task: Some(Task::parse("planar-position").unwrap()),
///     singularities: true, ..Default::default() };
/// let a = analyze(&m, &opts).unwrap();
/// assert_eq!((a.n, a.m, a.redundant, a.jacobian_rank), (2, 2, false, 2));
/// // Outstretched and folded arm: sin θ2 = 0.
/// assert!(a.singularities.iter().all(|s| s.q[1].sin().abs() < 1e-9));
/// ```
pub fn analyze(model: &Model, opts: &AnalysisOptions) -> Result<Analysis> {
    analyze_within(model, opts, MAX_WORK)
}

/// [`analyze`] with a work budget other than [`MAX_WORK`] (joint-steps).
pub fn analyze_within(model: &Model, opts: &AnalysisOptions, max_work: u64) -> Result<Analysis> {
    model.require_numeric()?;
    if opts.samples > MAX_SAMPLES {
        return Err(Error::TooLarge {
            what: "samples for the analysis".into(),
            got: opts.samples as u64,
            max: MAX_SAMPLES as u64,
            hint: "the generic rank needs far fewer, e.g. the default 64".into(),
        });
    }
    let cost = (model.joints().len() + 36 * model.nv()).max(1) as u64;
    if (opts.samples as u64).saturating_mul(cost) > max_work {
        return Err(Error::TooLarge {
            what: format!(
                "samples of this model ({} joints, {} velocity DOF) for the analysis",
                model.joints().len(),
                model.nv()
            ),
            got: opts.samples as u64,
            max: max_work / cost,
            hint: String::new(),
        });
    }
    let frame = match opts.frame {
        Some(f) => f.into_frame_id(model)?,
        None => *model
            .end_effector_frames()
            .first()
            .ok_or(Error::NoEndEffector)?,
    };
    let planar = check_planar(model, Some(frame)).is_ok();
    let task = match &opts.task {
        Some(t) => t.clone(),
        None => default_task(model, frame),
    };
    // Velocity DOF (Jacobian columns) that move the frame: those of its
    // chain's joints (mimics resolved to the variable they follow); and the
    // scalar variables (q entries, no quaternion) the singularity search sweeps.
    let mut moving = vec![false; model.nv()];
    let mut sweep_of_col: Vec<Option<usize>> = vec![None; model.nv()];
    for j in chain_of(model, frame.index()) {
        let mut root = j;
        while let Some(m) = model.joints()[root].mimic {
            root = m.joint;
        }
        let joint = &model.joints()[root];
        if let (Some(v), Some(c)) = (joint.variable, joint.velocity) {
            for k in 0..joint.joint_type.nv() {
                moving[c + k] = true;
                if !joint.joint_type.has_quaternion() {
                    sweep_of_col[c + k] = Some(v + k);
                }
            }
        }
    }
    let cols: Vec<usize> = (0..model.nv()).filter(|&v| moving[v]).collect();
    let velocity_names = model.velocity_names();
    let n = cols.len();
    let m = task.m();
    let ranges = crate::random::configuration_ranges(model);
    let mut rng = crate::random::Rng::new(opts.seed);
    let mut data = model.data();
    let mut jac = Jacobian::zeros(model.nv());
    // Only the starts the singularity search sweeps are kept (at most 12 of
    // full rank): memory does not grow with the number of samples.
    const STARTS: usize = 12;
    let mut starts: Vec<(Vec<f64>, usize)> = Vec::new();
    let mut jacobian_rank = 0;
    let samples = opts.samples.max(1);
    for _ in 0..samples {
        let q = crate::random::random_configuration_in(model, &ranges, &mut rng);
        model.jacobian_into(&q, frame, Reference::WorldAligned, &mut data, &mut jac)?;
        let r = jac.rank(&task.rows);
        if r > jacobian_rank {
            starts.clear();
            jacobian_rank = r;
        }
        if r == jacobian_rank && starts.len() < STARTS && opts.singularities {
            starts.push((q, r));
        }
    }
    let mut singularities = Vec::new();
    // Jacobians evaluated by the search, against MAX_WORK / cost.
    let mut evals: u64 = 0;
    let mut search_complete = true;
    if opts.singularities && jacobian_rank > 0 {
        let found =
            |q: Vec<f64>, rank: usize, swept: Option<usize>, list: &mut Vec<Singularity>| {
                let dup = list
                    .iter()
                    .any(|s: &Singularity| s.q.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6));
                if !dup && list.len() < 20 {
                    let swept_variable = swept.map(|k| model.variables()[k].name.clone());
                    list.push(Singularity {
                        q,
                        rank,
                        swept,
                        swept_variable,
                    });
                }
            };
        // The neutral configuration (quaternions 1 0 0 0), clamped into the limits.
        let mut home = model.neutral_q();
        for (x, (v, &(lo, hi))) in home.iter_mut().zip(model.variables().iter().zip(&ranges)) {
            if v.limits.is_some() || !model.joints()[v.joint].joint_type.has_quaternion() {
                *x = x.clamp(lo, hi);
            }
        }
        model.jacobian_into(&home, frame, Reference::WorldAligned, &mut data, &mut jac)?;
        let r = jac.rank(&task.rows);
        if r < jacobian_rank {
            found(home, r, None, &mut singularities);
        }
        const STEPS: usize = 48;
        let mut seen: Vec<(usize, f64)> = Vec::new();
        for (q0, r0) in starts
            .iter()
            .filter(|(_, r)| *r == jacobian_rank)
            .take(STARTS)
        {
            debug_assert_eq!(*r0, jacobian_rank);
            if !search_complete {
                break;
            }
            model.jacobian_into(q0, frame, Reference::WorldAligned, &mut data, &mut jac)?;
            let sub: Vec<Vec<f64>> = task
                .rows
                .iter()
                .map(|&row| cols.iter().map(|&c| jac.get(row, c)).collect())
                .collect();
            let (pr, pc) = pivot_minor(&sub, 1e-9);
            debug_assert_eq!(pr.len(), jacobian_rank);
            let pc: Vec<usize> = pc.iter().map(|&k| cols[k]).collect();
            let pr: Vec<usize> = pr.iter().map(|&k| task.rows[k]).collect();
            for k in cols.iter().filter_map(|&c| sweep_of_col[c]) {
                // One sweep costs at most STEPS + 1 + 60 per crossing Jacobians.
                if evals.saturating_add(4 * STEPS as u64).saturating_mul(cost) > max_work {
                    search_complete = false;
                    break;
                }
                let (lo, hi) = ranges[k];
                let mut q = q0.clone();
                // The watched minor along the line, and the task rank there.
                let mut g = |t: f64, q: &mut Vec<f64>, with_rank: bool| -> Result<(f64, usize)> {
                    evals += 1;
                    q[k] = t;
                    model.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut jac)?;
                    let rank = if with_rank { jac.rank(&task.rows) } else { 0 };
                    Ok((minor_det(&jac, &pr, &pc), rank))
                };
                let mut t_prev = lo;
                let mut g_prev = g(lo, &mut q, false)?.0;
                for s in 1..=STEPS {
                    let t = lo + (hi - lo) * s as f64 / STEPS as f64;
                    let gt = g(t, &mut q, false)?.0;
                    if g_prev == 0.0 || g_prev.signum() != gt.signum() {
                        let (mut a, mut b, mut ga) = (t_prev, t, g_prev);
                        for _ in 0..60 {
                            let c = 0.5 * (a + b);
                            let gc = g(c, &mut q, false)?.0;
                            if gc == 0.0 {
                                (a, b) = (c, c);
                                break;
                            }
                            if gc.signum() == ga.signum() {
                                (a, ga) = (c, gc);
                            } else {
                                b = c;
                            }
                        }
                        let t_star = if g(a, &mut q, false)?.0.abs() < g(b, &mut q, false)?.0.abs()
                        {
                            a
                        } else {
                            b
                        };
                        // The same surface q_k = t* met again from another start.
                        let seen_before = seen
                            .iter()
                            .any(|&(kk, tt)| kk == k && (tt - t_star).abs() < 1e-6);
                        if !seen_before {
                            seen.push((k, t_star));
                            let (_, mut r) = g(t_star, &mut q, true)?;
                            // A right angle found to rounding is that right angle.
                            let quarter = std::f64::consts::FRAC_PI_2;
                            let snapped = (t_star / quarter).round() * quarter;
                            if (snapped - t_star).abs() < 1e-9 && snapped >= lo && snapped <= hi {
                                let (_, rs) = g(snapped, &mut q, true)?;
                                if rs < jacobian_rank {
                                    r = rs;
                                } else {
                                    g(t_star, &mut q, false)?;
                                }
                            }
                            if r < jacobian_rank {
                                found(q.clone(), r, Some(k), &mut singularities);
                            }
                        }
                    }
                    (t_prev, g_prev) = (t, gt);
                }
            }
        }
    }
    Ok(Analysis {
        frame: model.frames()[frame.index()].name.clone(),
        task,
        planar,
        n,
        variables: cols.iter().map(|&v| velocity_names[v].clone()).collect(),
        m,
        redundant: m < n,
        degree: n.saturating_sub(m),
        jacobian_rank,
        samples,
        seed: opts.seed,
        searched: opts.singularities,
        singularities,
        search_complete,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tasks_parse_by_name_and_components() {
        assert_eq!(Task::parse("pose").unwrap().m(), 6);
        assert_eq!("position".parse::<Task>().unwrap().rows, [0, 1, 2]);
        assert_eq!(Task::parse("planar").unwrap().rows, [0, 1, 5]);
        let t = Task::parse("x,y,z,yaw").unwrap();
        assert_eq!(
            (t.m(), t.component_names()),
            (4, vec!["x", "y", "z", "yaw"])
        );
        let e = Task::parse("x,q").unwrap_err().to_string();
        assert!(e.contains("component 'q'"), "{e}");
        assert!(Task::parse("x,x")
            .unwrap_err()
            .to_string()
            .contains("twice"));
    }

    #[test]
    fn planar_coordinates_of_a_turned_frame() {
        let p = Pose::trans(1.0, 2.0, 0.5) * Pose::rot_z(0.25);
        let c = planar_coordinates(&p);
        assert!((c[0] - 1.0).abs() < 1e-15 && (c[1] - 2.0).abs() < 1e-15);
        assert!((c[2] - 0.25).abs() < 1e-15);
        // x along z: the approach axis gives the angle (Siciliano's tool frame).
        let p = Pose::rot_z(0.7) * Pose::rot_y(std::f64::consts::FRAC_PI_2);
        assert!((planar_coordinates(&p)[2] - 0.7).abs() < 1e-15);
    }

    /// A serial chain of `n` revolute joints about alternating z and y.
    fn long_chain(n: usize) -> Model {
        use crate::elementary::ConstTransform;
        use crate::model::{JointSpec, ModelBuilder};
        let mut b = ModelBuilder::new("long");
        b.add_named_link("l0");
        for i in 1..=n {
            b.add_named_link(format!("l{i}"));
            b.add_joint(
                JointSpec::of_type(format!("j{i}"), JointType::Revolute)
                    .between(format!("l{}", i - 1), format!("l{i}"))
                    .origin(ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.01)))
                    .axis(if i % 2 == 0 {
                        [0.0, 1.0, 0.0]
                    } else {
                        [0.0, 0.0, 1.0]
                    })
                    .with_limits(-1.0, 1.0),
            );
        }
        b.build().unwrap()
    }

    #[test]
    fn analyze_samples_1000000000_is_refused_saying_the_limit() {
        // Issue #17: `fwdkin analyze MODEL --samples 1000000000` aborted at 3 GB.
        let m = crate::builtin::load("puma560").unwrap();
        let opts = AnalysisOptions {
            samples: 1_000_000_000,
            ..Default::default()
        };
        let e = analyze(&m, &opts).unwrap_err().to_string();
        assert!(
            e.contains("1000000000 samples") && e.contains("at most 1000000"),
            "{e}"
        );
        // The limit itself is accepted (memory does not grow with it: only
        // the search's starts are kept); the work bound scales with the model.
        let big = long_chain(20_000);
        let opts = AnalysisOptions {
            samples: MAX_SAMPLES,
            ..Default::default()
        };
        let e = analyze(&big, &opts).unwrap_err().to_string();
        assert!(e.contains("for the analysis: at most 2702"), "{e}");
    }

    #[test]
    fn analyze_singularities_on_10000_joints_stops_at_its_work_budget_scaled_to_2000() {
        // Issue #17: `analyze --singularities` on 10⁴ joints gave no answer in 60 s.
        let m = long_chain(2_000);
        let opts = AnalysisOptions {
            samples: 2,
            singularities: true,
            ..Default::default()
        };
        // The default budget's stop, scaled down (as the suite must stay fast):
        // 4·10⁷ joint-steps instead of 2·10⁹.
        let t = std::time::Instant::now();
        let a = analyze_within(&m, &opts, 40_000_000).unwrap();
        assert!(!a.search_complete);
        assert_eq!((a.n, a.jacobian_rank), (2_000, 6));
        assert!(t.elapsed().as_secs() < 60, "{:?}", t.elapsed());
        // A small arm's search is complete.
        let m = crate::builtin::load("puma560").unwrap();
        let a = analyze(
            &m,
            &AnalysisOptions {
                singularities: true,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(a.search_complete && !a.singularities.is_empty());
    }
}
