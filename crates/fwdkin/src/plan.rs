//! The compiled FK plan: the model's tree flattened, when a [`crate::Data`]
//! is made ([`Model::data`]), into a flat array of steps that FK runs with no
//! allocation, lock, hash or tree walk. The model does not own it (it imports
//! no back end): the `Data` does, and batch evaluators compile their own.
//!
//! - Fixed joints are folded away: every link is fixed to a *body* (the root,
//!   or the child of a moving joint) by a constant `body_T_link`, and frames
//!   get the composed placement `body_T_frame = body_T_link · link_T_frame`.
//! - Each moving joint is one step, in topological order. The constant
//!   `M = body_T_parent · origin` in front of it is pre-multiplied into its
//!   motion. For a rotation about the unit axis `a`, Rodrigues' formula
//!   `R = c(I − aaᵀ) + sK + aaᵀ` makes the local transform linear in `(c, s)`:
//!   `L = M·R = c·U + s·V + W`, with `U = M(I − aaᵀ)`, `V = M·K`, `W = M·aaᵀ`
//!   (plus `M`'s translation) computed here. The axis specialisation happens in
//!   this compilation: about ±x/±y/±z, `U`, `V` and `W` are `M`'s columns,
//!   permuted and negated, so a joint costs two multiply-adds per entry of `L`
//!   whatever its axis. Prismatic: `L = W + d·H`; helical: `c·U + s·V + W + t·H`.
//!   Floating, planar, ball and free joints call [`crate::Joint::motion`]
//!   (rare, general: a ball joint normalises its quaternion there), so
//!   revolute and prismatic steps pay no branch for them.
//! - Flip, offset and mimic chains are resolved into one `v = scale·q[var] + offset`.
//!
//! Poses are evaluated as 3×4 row blocks `[R_i0, R_i1, R_i2, t_i]`, so a
//! composition is three broadcast multiply-adds per row (SIMD within a pose).
//! The batch path ([`crate::batch`]) runs the same steps with the same
//! per-entry formulas across lanes of configurations.

// Index loops over fixed-size arrays read like the matrix algebra and vectorise.
#![allow(clippy::needless_range_loop)]

use crate::dispatch::isa_dispatch;
use crate::model::{JointType, Model};
use crate::pose::{mat_mul, mat_vec, Pose, Rotation, Vec3};
use crate::sincos::{fmadd, sin_cos, sin_cos_lanes};

/// Steps whose sines and cosines are computed before their chain runs.
const BLOCK: usize = 32;

/// A pose as three rows `[R_i0, R_i1, R_i2, t_i]`.
pub(crate) type Rows = [[f64; 4]; 3];

/// What a step's local transform depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum StepKind {
    /// `L = c·U + s·V + W`, `(s, c) = sin_cos(v)`.
    Revolute,
    /// `L = W + d·H`, `d = v`.
    Prismatic,
    /// `L = c·U + s·V + W + t·H`, `t = v`.
    Helical,
    /// `L = W · joint.motion(q[var..var + dof])` (floating, planar).
    General {
        /// The joint (index in [`Model::joints`]).
        joint: usize,
        /// Its number of variables.
        dof: usize,
    },
}

/// One moving joint.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Step {
    /// The parent body (a link index).
    pub parent: usize,
    /// The child link, a body.
    pub child: usize,
    /// How `L` is formed.
    pub kind: StepKind,
    /// Index in `q` of the (followed) variable.
    pub var: usize,
    /// `v = scale · q[var] + offset` (flip, offset and mimics resolved).
    pub scale: f64,
    /// See `scale`.
    pub offset: f64,
    /// Coefficient of `cos v`.
    pub u: Rows,
    /// Coefficient of `sin v`.
    pub v: Rows,
    /// Constant part (for `General`: `M` itself).
    pub w: Rows,
    /// Coefficient of `v` (translation only).
    pub h: Rows,
}

/// A constant `body_T_frame`, by how much work placing a frame with it takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Placement {
    /// The body's own pose (a copy).
    Identity,
    /// A pure translation (the rotation is copied: most sensor and marker frames).
    Translation([f64; 3]),
    /// Anything else.
    General(Rows),
}

impl Placement {
    pub(crate) fn of(x: &Pose) -> Placement {
        if *x == Pose::IDENTITY {
            Placement::Identity
        } else if x.rotation == crate::pose::IDENTITY_ROTATION {
            Placement::Translation(x.translation)
        } else {
            Placement::General(rows_of(x))
        }
    }

    /// `world_T_body · x`; the same numbers as the general product (whose
    /// terms with the identity's zeros and ones are exact).
    #[inline(always)]
    pub(crate) fn place(&self, o_m_body: &Pose) -> Pose {
        match self {
            Placement::Identity => *o_m_body,
            Placement::Translation(t) => {
                let p = rows_of(o_m_body);
                let mut out = *o_m_body;
                for i in 0..3 {
                    out.translation[i] = compose_entry(p[i], t[0], t[1], t[2], true);
                }
                out
            }
            Placement::General(x) => pose_of(&compose_rows(&rows_of(o_m_body), x)),
        }
    }
}

/// A link on a fixed joint: `world_T_link = world_T_body · x`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Folded {
    pub link: usize,
    pub body: usize,
    pub x: Placement,
}

/// A named frame: `world_T_frame = world_T_body · x`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FrameSource {
    pub body: usize,
    pub x: Placement,
}

/// The compiled FK plan of a [`Model`], made with each [`crate::Data`] and
/// [`crate::BatchFk`]: the tree flattened into one step per moving joint,
/// fixed joints folded away, mimics, flips and offsets resolved.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Plan {
    /// The lineage of the model compiled (to check frame ids against).
    pub(crate) lineage: crate::ids::Lineage,
    pub(crate) base: Pose,
    pub(crate) steps: Vec<Step>,
    pub(crate) folded: Vec<Folded>,
    pub(crate) frames: Vec<FrameSource>,
    /// For every link: its body and `body_T_link`.
    pub(crate) link_body: Vec<(usize, Pose)>,
    /// `folded` and `frames` sorted by kind into compact lists, so that
    /// placing a humanoid's hundred frames is a tight loop of copies.
    links_placed: Placements,
    frames_placed: Placements,
    /// Every output is finite when every `|q|` is at most this (see
    /// [`finite_q_bound`]): the checked entry points then skip the output check.
    pub(crate) finite_q: f64,
    /// For every step, the step that moves its parent body ([`NO_STEP`]:
    /// the root): the chain of a frame is a walk up this list.
    pub(crate) step_parent: Vec<u32>,
    /// For every link, the step whose child it is ([`NO_STEP`]: the root
    /// or a folded link).
    pub(crate) body_step: Vec<u32>,
    /// For every step, its Jacobian column.
    pub(crate) columns: Vec<StepColumn>,
}

/// No step: the root body (or a folded link) in [`Plan::body_step`].
pub(crate) const NO_STEP: u32 = u32::MAX;

/// The longest chain the single Jacobian's chain path takes (its step list
/// lives on the stack); a deeper frame takes the all-links path.
pub(crate) const MAX_CHAIN: usize = 64;

/// A step's column of the geometric Jacobian, resolved at compile time
/// instead of per call: what `jacobian::one_dof_column` needs besides the
/// poses, and where it goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StepColumn {
    /// The joint's type (a general step's chain takes the all-links path).
    pub kind: JointType,
    /// The joint's unit axis, in its child link's axes.
    pub axis: Vec3,
    /// The velocity column its (followed) variable's rate fills; `None`
    /// for a mimic of a joint without a variable.
    pub vel: Option<usize>,
    /// dv/dq: −1 for a flipped joint, times the mimic multipliers down to
    /// the followed variable (in the order the tree walk multiplies them).
    pub factor: f64,
}

impl StepColumn {
    fn of(model: &Model, j: usize) -> StepColumn {
        let joint = &model.joints[j];
        let mut factor = if joint.flip { -1.0 } else { 1.0 };
        let mut root = j;
        while let Some(m) = model.joints[root].mimic {
            factor *= m.multiplier;
            root = m.joint;
        }
        let r = &model.joints[root];
        StepColumn {
            kind: joint.joint_type,
            axis: joint.axis,
            vel: r.variable.and(r.velocity),
            factor,
        }
    }
}

/// A bound `Q` such that `max |q| ≤ Q` guarantees finite poses: with every
/// joint value `|a·q + b + offset| ≤ |a|·Q + |b| + |offset|`, rotations stay
/// finite while angles are finite, and the translations stay below
/// `|base| + Σ |origin| + max |placement| + Σ travel < 1e300` (far from the
/// f64 limit, so rotated sums of components cannot overflow either). 0 when
/// the constants alone come near the limit: every call is then checked exactly.
fn finite_q_bound(model: &Model, affine: &[Option<(usize, f64, f64)>]) -> f64 {
    const LIMIT: f64 = 1e300;
    let norm = |t: [f64; 3]| t[0].abs() + t[1].abs() + t[2].abs();
    let mut reach = norm(model.base.value.translation);
    let (mut k, mut b_sum, mut a_max, mut b_max) = (0.0f64, 0.0f64, 1.0f64, 0.0f64);
    for (joint, aff) in model.joints.iter().zip(affine) {
        reach += norm(joint.origin.value.translation);
        let (a, b) = aff.map_or((0.0, 0.0), |(_, a, b)| {
            (a.abs(), b.abs() + joint.offset.abs())
        });
        match joint.joint_type {
            JointType::Fixed => {}
            JointType::Revolute | JointType::Continuous => {
                a_max = a_max.max(a);
                b_max = b_max.max(b);
            }
            JointType::Prismatic => {
                k += a;
                b_sum += b;
            }
            JointType::Helical { pitch } => {
                a_max = a_max.max(a);
                b_max = b_max.max(b);
                k += a * pitch.abs();
                b_sum += b * pitch.abs();
            }
            JointType::Floating | JointType::Free => k += 3.0,
            JointType::Planar => k += 2.0,
            JointType::Ball => {}
        }
    }
    let placement = model
        .frames
        .iter()
        .map(|f| norm(f.placement.value.translation))
        .fold(0.0, f64::max);
    let fixed = reach + placement + b_sum;
    if !(fixed < LIMIT && b_max < LIMIT && k.is_finite() && a_max.is_finite()) {
        return 0.0;
    }
    let by_reach = if k > 0.0 {
        (LIMIT - fixed) / k
    } else {
        f64::INFINITY
    };
    by_reach.min((LIMIT - b_max) / a_max)
}

/// Outputs placed on bodies, by kind: `(output, body[, offset])`.
#[derive(Clone, Debug, PartialEq, Default)]
struct Placements {
    copies: Vec<(u32, u32)>,
    translations: Vec<(u32, u32, [f64; 3])>,
    generals: Vec<(u32, u32, Rows)>,
}

impl Placements {
    fn new(items: impl Iterator<Item = (usize, usize, Placement)>) -> Placements {
        let mut p = Placements::default();
        for (out, body, x) in items {
            let (out, body) = (out as u32, body as u32);
            match x {
                Placement::Identity => p.copies.push((out, body)),
                Placement::Translation(t) => p.translations.push((out, body, t)),
                Placement::General(r) => p.generals.push((out, body, r)),
            }
        }
        p
    }

    /// `out[o] = o_m_body[b] · x` for every entry.
    #[inline(always)]
    fn run(&self, o_m_body: &[Pose], out: &mut [Pose]) {
        for &(o, b) in &self.copies {
            out[o as usize] = o_m_body[b as usize];
        }
        for (o, b, t) in &self.translations {
            out[*o as usize] = Placement::Translation(*t).place(&o_m_body[*b as usize]);
        }
        for (o, b, x) in &self.generals {
            out[*o as usize] = Placement::General(*x).place(&o_m_body[*b as usize]);
        }
    }
}

/// `[R | t]` as rows.
#[inline(always)]
pub(crate) fn rows_of(p: &Pose) -> Rows {
    let r = &p.rotation;
    let t = &p.translation;
    [
        [r[0][0], r[0][1], r[0][2], t[0]],
        [r[1][0], r[1][1], r[1][2], t[1]],
        [r[2][0], r[2][1], r[2][2], t[2]],
    ]
}

/// Rows back to a [`Pose`].
#[inline(always)]
pub(crate) fn pose_of(m: &Rows) -> Pose {
    Pose {
        rotation: [
            [m[0][0], m[0][1], m[0][2]],
            [m[1][0], m[1][1], m[1][2]],
            [m[2][0], m[2][1], m[2][2]],
        ],
        translation: [m[0][3], m[1][3], m[2][3]],
    }
}

fn rows_from(r: &Rotation, t: Vec3) -> Rows {
    rows_of(&Pose::new(*r, t))
}

/// Entry `(i, j)` of `P · L` (rows `p = P[i]`, column `j` of `L`): the one
/// formula both the scalar and the batch path use, so they agree bit for bit.
#[inline(always)]
pub(crate) fn compose_entry(p: [f64; 4], l0: f64, l1: f64, l2: f64, translation: bool) -> f64 {
    let last = if translation {
        fmadd(p[2], l2, p[3])
    } else {
        p[2] * l2
    };
    fmadd(p[0], l0, fmadd(p[1], l1, last))
}

/// An entry of `L = c·U + s·V + W` (revolute).
#[inline(always)]
pub(crate) fn revolute_entry(c: f64, s: f64, u: f64, v: f64, w: f64) -> f64 {
    fmadd(c, u, fmadd(s, v, w))
}

/// An entry of `L = c·U + s·V + W + t·H` (helical).
#[inline(always)]
pub(crate) fn helical_entry(c: f64, s: f64, t: f64, u: f64, v: f64, w: f64, h: f64) -> f64 {
    fmadd(c, u, fmadd(s, v, fmadd(t, h, w)))
}

/// `P · L` for rows.
#[inline(always)]
pub(crate) fn compose_rows(p: &Rows, l: &Rows) -> Rows {
    let mut out = [[0.0; 4]; 3];
    for i in 0..3 {
        for j in 0..4 {
            out[i][j] = compose_entry(p[i], l[0][j], l[1][j], l[2][j], j == 3);
        }
    }
    out
}

fn skew(a: Vec3) -> Rotation {
    [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]]
}

impl Plan {
    /// Compiles the plan of a built model.
    #[must_use]
    pub(crate) fn compile(model: &Model) -> Plan {
        let n = model.links.len();
        // Body of every link and body_T_link; links are topologically ordered.
        let mut link_body: Vec<(usize, Pose)> = vec![(0, Pose::IDENTITY); n];
        let mut steps = Vec::new();
        let mut folded = Vec::new();
        let mut body_step = vec![NO_STEP; n];
        let mut step_parent = Vec::new();
        let mut columns = Vec::new();
        // Each joint's value as `a · q[var] + b` before flip and offset.
        let affine: Vec<Option<(usize, f64, f64)>> = crate::model::mimic_affine(model);
        let finite_q = finite_q_bound(model, &affine);
        for (j, joint) in model.joints.iter().enumerate() {
            let (body, b_t_p) = link_body[joint.parent];
            let m = b_t_p * joint.origin.value;
            let c = joint.child;
            if joint.joint_type == JointType::Fixed {
                link_body[c] = (body, m);
                folded.push(Folded {
                    link: c,
                    body,
                    x: Placement::of(&m),
                });
                continue;
            }
            link_body[c] = (c, Pose::IDENTITY);
            step_parent.push(body_step[body]);
            body_step[c] = steps.len() as u32;
            columns.push(StepColumn::of(model, j));
            let a = joint.axis;
            let (var, scale, offset) = match joint.joint_type {
                JointType::Floating | JointType::Planar | JointType::Ball | JointType::Free => {
                    (joint.variable.unwrap_or(0), 1.0, 0.0)
                }
                _ => {
                    let (var, ma, mb) = affine[j].unwrap_or((0, 0.0, 0.0));
                    let sign = if joint.flip { -1.0 } else { 1.0 };
                    (var, sign * ma, sign * mb + joint.offset)
                }
            };
            let zero = [[0.0; 4]; 3];
            let aat = [
                [a[0] * a[0], a[0] * a[1], a[0] * a[2]],
                [a[1] * a[0], a[1] * a[1], a[1] * a[2]],
                [a[2] * a[0], a[2] * a[1], a[2] * a[2]],
            ];
            let mut i_aat = aat;
            for (r, row) in i_aat.iter_mut().enumerate() {
                for (k, x) in row.iter_mut().enumerate() {
                    *x = if r == k { 1.0 - *x } else { -*x };
                }
            }
            let mr = &m.rotation;
            let rotary = |h: Rows| Step {
                parent: body,
                child: c,
                kind: StepKind::Revolute,
                var,
                scale,
                offset,
                u: rows_from(&mat_mul(mr, &i_aat), [0.0; 3]),
                v: rows_from(&mat_mul(mr, &skew(a)), [0.0; 3]),
                w: rows_from(&mat_mul(mr, &aat), m.translation),
                h,
            };
            let dir = mat_vec(mr, a);
            let along = |k: f64| rows_from(&[[0.0; 3]; 3], [k * dir[0], k * dir[1], k * dir[2]]);
            let step = match joint.joint_type {
                JointType::Revolute | JointType::Continuous => rotary(zero),
                JointType::Helical { pitch } => Step {
                    kind: StepKind::Helical,
                    ..rotary(along(pitch))
                },
                JointType::Prismatic => Step {
                    parent: body,
                    child: c,
                    kind: StepKind::Prismatic,
                    var,
                    scale,
                    offset,
                    u: zero,
                    v: zero,
                    w: rows_of(&m),
                    h: along(1.0),
                },
                JointType::Floating | JointType::Planar | JointType::Ball | JointType::Free => {
                    Step {
                        parent: body,
                        child: c,
                        kind: StepKind::General {
                            joint: j,
                            dof: joint.joint_type.dof(),
                        },
                        var,
                        scale,
                        offset,
                        u: zero,
                        v: zero,
                        w: rows_of(&m),
                        h: zero,
                    }
                }
                JointType::Fixed => unreachable!("fixed joints are folded above"),
            };
            steps.push(step);
        }
        let frames: Vec<FrameSource> = model
            .frames
            .iter()
            .map(|f| {
                let (body, b_t_l) = link_body[f.link];
                let x = b_t_l * f.placement.value;
                FrameSource {
                    body,
                    x: Placement::of(&x),
                }
            })
            .collect();
        let links_placed = Placements::new(folded.iter().map(|f| (f.link, f.body, f.x)));
        let frames_placed = Placements::new(
            frames
                .iter()
                .enumerate()
                .map(|(i, f): (usize, &FrameSource)| (i, f.body, f.x)),
        );
        Plan {
            lineage: model.lineage.clone(),
            base: model.base.value,
            steps,
            folded,
            frames,
            link_body,
            links_placed,
            frames_placed,
            finite_q,
            step_parent,
            body_step,
            columns,
        }
    }

    /// The moving steps between frame `f` and the root, root first, into
    /// `chain`; `None` when it has a floating, planar, ball or free joint
    /// (whose column needs the joint frame) or more than [`MAX_CHAIN`]
    /// steps: the caller then takes the all-links path.
    #[inline]
    pub(crate) fn one_dof_chain<'c>(
        &self,
        f: usize,
        chain: &'c mut [u32; MAX_CHAIN],
    ) -> Option<&'c [u32]> {
        let mut s = self.body_step[self.frames[f].body];
        let mut n = 0;
        while s != NO_STEP {
            if n == MAX_CHAIN || matches!(self.steps[s as usize].kind, StepKind::General { .. }) {
                return None;
            }
            chain[n] = s;
            n += 1;
            s = self.step_parent[s as usize];
        }
        chain[..n].reverse();
        Some(&chain[..n])
    }

    /// `world_T_body` of the children of `chain` (steps of one chain, root
    /// first, as [`Plan::one_dof_chain`] gives them) into `o_m_link`, and
    /// the base: the arithmetic of [`Plan::link_poses`] on those steps only
    /// (so the same bits), for a frame's Jacobian.
    #[inline(always)]
    pub(crate) fn chain_poses_body(
        &self,
        model: &Model,
        q: &[f64],
        chain: &[u32],
        o_m_link: &mut [Pose],
    ) {
        o_m_link[0] = self.base;
        let mut prev = rows_of(&self.base);
        let mut sines = [0.0; MAX_CHAIN];
        let mut cosines = [0.0; MAX_CHAIN];
        for ((group, sn), cs) in chain
            .chunks(8)
            .zip(sines.chunks_exact_mut(8))
            .zip(cosines.chunks_exact_mut(8))
        {
            let mut angles = [0.0; 8];
            for (a, &s) in angles.iter_mut().zip(group) {
                *a = self.steps[s as usize].value(q);
            }
            let (s8, c8) = sin_cos_lanes(&angles);
            sn.copy_from_slice(&s8);
            cs.copy_from_slice(&c8);
        }
        // Each step's parent is the step before it (the first's, the base).
        for ((&si, &sn), &cs) in chain.iter().zip(&sines).zip(&cosines) {
            let s = &self.steps[si as usize];
            let child = compose_rows(&prev, &s.local_with(model, q, sn, cs));
            o_m_link[s.child] = pose_of(&child);
            prev = child;
        }
    }

    /// Whether FK at `q` (finite, checked) surely gives finite poses, by
    /// [`finite_q_bound`]: O(dof), so the checked paths check outputs only
    /// for joint values near the range of f64.
    #[inline]
    pub(crate) fn surely_finite(&self, q: &[f64]) -> bool {
        let mut m = 0.0f64;
        for &x in q {
            let a = x.abs();
            m = if a > m { a } else { m };
        }
        m <= self.finite_q
    }

    /// Number of moving-joint steps.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.steps.len()
    }

    /// Number of links folded onto a body (links on fixed joints).
    #[must_use]
    pub fn folded_links(&self) -> usize {
        self.folded.len()
    }

    /// `world_T_link` for every link, into `o_m_link` (checked `q`), on the
    /// dispatched instruction-set path ([`crate::dispatch`]).
    #[inline]
    pub(crate) fn link_poses(&self, model: &Model, q: &[f64], o_m_link: &mut [Pose]) {
        run_link_poses(self, model, q, o_m_link);
    }

    /// [`Plan::link_poses`], then every frame from them into `o_m_frame`:
    /// one dispatched call for both.
    #[inline]
    pub(crate) fn forward_kinematics(
        &self,
        model: &Model,
        q: &[f64],
        o_m_link: &mut [Pose],
        o_m_frame: &mut [Pose],
    ) {
        run_forward_kinematics(self, model, q, o_m_link, o_m_frame);
    }

    /// The body of [`Plan::link_poses`].
    #[inline(always)]
    fn link_poses_body(&self, model: &Model, q: &[f64], o_m_link: &mut [Pose]) {
        o_m_link[0] = self.base;
        let mut prev_link = 0;
        let mut prev = rows_of(&self.base);
        // Sines and cosines eight steps at a time, in SIMD lanes (a third of
        // the cost of one-by-one calls; results are the same bit for bit),
        // all of a block before its chain so that they overlap one another
        // instead of stalling the chain at every eighth step.
        for block in self.steps.chunks(BLOCK) {
            let mut sines = [0.0; BLOCK];
            let mut cosines = [0.0; BLOCK];
            for ((group, sn), cs) in block
                .chunks(8)
                .zip(sines.chunks_exact_mut(8))
                .zip(cosines.chunks_exact_mut(8))
            {
                let mut angles = [0.0; 8];
                for (a, s) in angles.iter_mut().zip(group) {
                    *a = s.value(q);
                }
                let (s8, c8) = sin_cos_lanes(&angles);
                sn.copy_from_slice(&s8);
                cs.copy_from_slice(&c8);
            }
            for ((s, &sn), &cs) in block.iter().zip(&sines).zip(&cosines) {
                // A chain's parent is the step before: keep it in registers.
                let p = if s.parent == prev_link {
                    prev
                } else {
                    rows_of(&o_m_link[s.parent])
                };
                let l = s.local_with(model, q, sn, cs);
                let child = compose_rows(&p, &l);
                o_m_link[s.child] = pose_of(&child);
                prev = child;
                prev_link = s.child;
            }
        }
        self.place_links(o_m_link);
    }

    /// Links on fixed joints, from their bodies (never from another folded
    /// link): [`Placements::run`] in place.
    #[inline(always)]
    fn place_links(&self, o_m_link: &mut [Pose]) {
        let p = &self.links_placed;
        for &(o, b) in &p.copies {
            o_m_link[o as usize] = o_m_link[b as usize];
        }
        for (o, b, t) in &p.translations {
            o_m_link[*o as usize] = Placement::Translation(*t).place(&o_m_link[*b as usize]);
        }
        for (o, b, x) in &p.generals {
            o_m_link[*o as usize] = Placement::General(*x).place(&o_m_link[*b as usize]);
        }
    }

    /// `world_T_frame` for every frame, from the body poses in `o_m_link`.
    #[inline(always)]
    pub(crate) fn frame_poses(&self, o_m_link: &[Pose], o_m_frame: &mut [Pose]) {
        self.frames_placed.run(o_m_link, o_m_frame);
    }
}

#[inline(always)]
fn link_poses_body(plan: &Plan, model: &Model, q: &[f64], o_m_link: &mut [Pose]) {
    plan.link_poses_body(model, q, o_m_link);
}

#[inline(always)]
fn forward_kinematics_body(
    plan: &Plan,
    model: &Model,
    q: &[f64],
    o_m_link: &mut [Pose],
    o_m_frame: &mut [Pose],
) {
    plan.link_poses_body(model, q, o_m_link);
    plan.frame_poses(o_m_link, o_m_frame);
}

isa_dispatch! {
    fn run_link_poses(plan: &Plan, model: &Model, q: &[f64], o_m_link: &mut [Pose]) = link_poses_body;
}

isa_dispatch! {
    fn run_forward_kinematics(plan: &Plan, model: &Model, q: &[f64], o_m_link: &mut [Pose], o_m_frame: &mut [Pose]) = forward_kinematics_body;
}

impl Step {
    /// The value `v` of the step's (first) variable.
    #[inline(always)]
    pub(crate) fn value(&self, q: &[f64]) -> f64 {
        fmadd(self.scale, q[self.var], self.offset)
    }

    /// The local transform `L = M · motion(v)`.
    #[inline(always)]
    pub(crate) fn local(&self, model: &Model, q: &[f64]) -> Rows {
        let (s, c) = sin_cos(self.value(q));
        self.local_with(model, q, s, c)
    }

    /// [`Step::local`] with `(s, c) = sin_cos(self.value(q))` given.
    #[inline(always)]
    pub(crate) fn local_with(&self, model: &Model, q: &[f64], s: f64, c: f64) -> Rows {
        let mut l = [[0.0; 4]; 3];
        match self.kind {
            StepKind::Revolute => {
                for k in 0..3 {
                    for j in 0..3 {
                        l[k][j] = revolute_entry(c, s, self.u[k][j], self.v[k][j], self.w[k][j]);
                    }
                    // U and V have no translation: the general formula gives W's exactly.
                    l[k][3] = self.w[k][3];
                }
            }
            StepKind::Prismatic => {
                let d = self.value(q);
                for k in 0..3 {
                    for j in 0..4 {
                        l[k][j] = fmadd(d, self.h[k][j], self.w[k][j]);
                    }
                }
            }
            StepKind::Helical => {
                let t = self.value(q);
                for k in 0..3 {
                    for j in 0..4 {
                        l[k][j] = helical_entry(
                            c,
                            s,
                            t,
                            self.u[k][j],
                            self.v[k][j],
                            self.w[k][j],
                            self.h[k][j],
                        );
                    }
                }
            }
            StepKind::General { joint, dof } => {
                let motion = model.joints[joint].motion(&q[self.var..self.var + dof]);
                l = rows_of(&(pose_of(&self.w) * motion));
            }
        }
        l
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use crate::elementary::ConstTransform;
    use crate::model::{JointSpec, JointType, ModelBuilder};
    use crate::pose::Pose;
    use std::f64::consts::FRAC_PI_2;

    /// A tree with every joint type, flips, offsets, a mimic chain, general
    /// and axis-aligned axes, fixed joints in the middle and frames on folded links.
    pub(crate) fn zoo() -> crate::Model {
        let mut b = ModelBuilder::new("zoo");
        for l in ["base", "a", "b", "c", "d", "e", "f", "g", "h", "i", "k"] {
            b.add_named_link(l);
        }
        let o = |x: f64, y: f64, z: f64, r: f64, p: f64, w: f64| {
            let mut t = Pose::from_rpy(r, p, w);
            t.translation = [x, y, z];
            ConstTransform::from_pose(t)
        };
        let j = |name: &str, t: JointType, p: &str, c: &str, org, axis| {
            JointSpec::of_type(name, t)
                .between(p, c)
                .origin(org)
                .axis(axis)
        };
        let mut r1 = j(
            "r1",
            JointType::Revolute,
            "base",
            "a",
            o(0.1, 0.0, 0.3, 0.0, 0.0, 0.0),
            [0.0, 0.0, 1.0],
        );
        r1.offset = 0.25;
        let mut r2 = j(
            "r2",
            JointType::Continuous,
            "a",
            "b",
            o(0.0, 0.2, 0.0, -FRAC_PI_2, 0.0, 0.0),
            [0.0, -1.0, 0.0],
        );
        r2.flip = true;
        let fx = j(
            "fx",
            JointType::Fixed,
            "b",
            "c",
            o(0.05, 0.0, 0.1, 0.3, 0.2, 0.1),
            [0.0; 3],
        );
        let mut p1 = j(
            "p1",
            JointType::Prismatic,
            "c",
            "d",
            o(0.0, 0.0, 0.2, 0.0, 0.0, 0.7),
            [0.3, 0.4, 0.5],
        );
        p1.offset = -0.1;
        let mut m1 = j(
            "m1",
            JointType::Revolute,
            "d",
            "e",
            o(0.3, 0.0, 0.0, 0.0, FRAC_PI_2, 0.0),
            [1.0, 1.0, 0.0],
        );
        m1.mimic = Some(("r1".into(), -2.0, 0.5));
        let mut m2 = j(
            "m2",
            JointType::Revolute,
            "e",
            "f",
            o(0.0, 0.1, 0.0, 0.0, 0.0, 0.0),
            [1.0, 0.0, 0.0],
        );
        m2.mimic = Some(("m1".into(), 0.5, -0.2));
        m2.flip = true;
        let h = j(
            "h",
            JointType::Helical { pitch: 0.05 },
            "f",
            "g",
            o(0.0, 0.0, 0.1, 0.2, 0.0, 0.0),
            [0.0, 1.0, 0.0],
        );
        let fl = j(
            "fl",
            JointType::Floating,
            "base",
            "h",
            o(1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            [0.0; 3],
        );
        let pl = j(
            "pl",
            JointType::Planar,
            "h",
            "i",
            o(0.0, 0.5, 0.0, 0.1, 0.2, 0.3),
            [0.0, 0.6, 0.8],
        );
        let fx2 = j(
            "fx2",
            JointType::Fixed,
            "i",
            "k",
            o(0.0, 0.0, 0.4, 0.0, 0.0, 3.0),
            [0.0; 3],
        );
        for s in [r1, r2, fx, p1, m1, m2, h, fl, pl, fx2] {
            b.add_joint(s);
        }
        b.add_frame(
            "tcp",
            "c",
            ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.05)),
        );
        b.add_frame("cam", "k", ConstTransform::from_pose(Pose::rot_x(0.3)));
        b.set_base(ConstTransform::from_pose(
            Pose::trans(0.0, 0.0, 1.0) * Pose::rot_z(0.4),
        ));
        b.build().unwrap()
    }

    fn assert_matches_reference(m: &crate::Model, q: &[f64]) {
        let mut fast = m.data();
        let mut reference = m.data();
        m.forward_kinematics(q, &mut fast).unwrap();
        m.forward_kinematics_reference(q, &mut reference).unwrap();
        for (l, (a, b)) in fast.o_m_link.iter().zip(&reference.o_m_link).enumerate() {
            let d = a.max_abs_diff(b);
            assert!(
                d < 1e-12,
                "link {} differs by {d:e} at q = {q:?}",
                m.links()[l].name
            );
        }
        for (f, (a, b)) in fast.o_m_frame.iter().zip(&reference.o_m_frame).enumerate() {
            let d = a.max_abs_diff(b);
            assert!(
                d < 1e-12,
                "frame {} differs by {d:e} at q = {q:?}",
                m.frames()[f].name
            );
        }
    }

    #[test]
    fn plan_folds_fixed_joints_and_has_one_step_per_moving_joint() {
        let m = zoo();
        assert_eq!(m.data().plan().steps(), 8);
        assert_eq!(m.data().plan().folded_links(), 2);
    }

    #[test]
    fn plan_equals_reference_on_every_joint_type_including_1000_rad() {
        let m = zoo();
        let n = m.dof();
        assert_eq!(n, 13);
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for scale in [0.0, 1.0, 3.2, 1000.0] {
            for _ in 0..50 {
                let q: Vec<f64> = (0..n).map(|_| scale * rnd()).collect();
                assert_matches_reference(&m, &q);
            }
        }
        assert_matches_reference(&m, &vec![1000.0; n]);
        assert_matches_reference(&m, &vec![-1000.0; n]);
    }

    #[test]
    fn plan_gives_closed_form_planar2r() {
        // x = cos q1 + cos(q1 + q2), y = sin q1 + sin(q1 + q2) for a1 = a2 = 1.
        let m = crate::builtin::load("planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let mut d = m.data();
        for (q1, q2) in [(0.3, -0.5), (1000.0, -1000.0), (2.0, 2.5)] {
            m.forward_kinematics(&[q1, q2], &mut d).unwrap();
            let t = d.o_m_frame[tool.index()].translation;
            let (x, y) = (q1.cos() + (q1 + q2).cos(), q1.sin() + (q1 + q2).sin());
            assert!(
                (t[0] - x).abs() < 1e-12 && (t[1] - y).abs() < 1e-12,
                "{t:?}"
            );
        }
    }

    #[test]
    fn ball_and_free_joints_are_general_steps_and_arms_have_none() {
        use super::StepKind;
        // Revolute and prismatic steps keep their specialised kinds (no branch
        // for quaternions on the hot path); only ball and free joints take
        // the general step, with their 4 and 7 variables.
        let arm = crate::builtin::load("puma560").unwrap();
        assert!(arm
            .data()
            .plan()
            .steps
            .iter()
            .all(|s| s.kind == StepKind::Revolute));
        let xml = r#"<mujoco><worldbody><body name="a"><freejoint name="f"/>
            <body name="b"><joint name="s" type="ball"/><body name="c"><joint name="h"/>
            </body></body></body></worldbody></mujoco>"#;
        let m = crate::frontend::mjcf::load_str(xml, None).unwrap();
        let kinds: Vec<StepKind> = m.data().plan().steps.iter().map(|s| s.kind).collect();
        assert_eq!(
            kinds,
            [
                StepKind::General { joint: 0, dof: 7 },
                StepKind::General { joint: 1, dof: 4 },
                StepKind::Revolute
            ]
        );
        assert_eq!(m.data().plan().steps[2].var, 11);
    }
}
