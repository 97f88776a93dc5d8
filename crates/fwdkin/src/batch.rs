//! Batched FK: many configurations at once, SIMD across configurations.
//!
//! Joint values come in structure-of-arrays layout: for `n` configurations,
//! variable `v` of configuration `i` is `qs[v * n + i]` (see [`to_soa`]). The
//! [`Plan`], compiled by [`BatchFk::new`], runs on blocks of [`LANES`] configurations
//! held in fixed arrays, so every arithmetic line is a loop over lanes that
//! LLVM turns into vector instructions (four AVX2 / two AVX-512 registers per line with
//! `-C target-cpu=native`; SSE2 pairs in a portable build), sine and cosine
//! included ([`crate::sincos::sin_cos_lanes`]). Each lane runs the scalar
//! path's formulas, so a batch result equals [`Model::forward_kinematics`]'s
//! up to the sign of zero (skipped terms are exact zeros; tested to 1e-12).
//!
//! Only the steps the requested frames depend on are run, and only their
//! poses or positions are written: a batch's working set stays in L1.
//! With the `parallel` feature, `par_*` spread blocks over rayon's threads;
//! the result does not depend on the number of threads.
//!
//! ```
//! let model = fwdkin::builtin::load("planar2r").unwrap();
//! let tool = model.frame_id("tool").unwrap();
//! let configs = [vec![0.0, 0.0], vec![std::f64::consts::FRAC_PI_2, 0.0]];
//! let qs = fwdkin::batch::to_soa(&model, &configs).unwrap();
//! let mut out = vec![[0.0; 3]; 2];
//! fwdkin::batch::positions(&model, tool, &qs, &mut out).unwrap();
//! assert!((out[0][0] - 2.0).abs() < 1e-15 && (out[1][1] - 2.0).abs() < 1e-15);
//! ```

// Index loops over fixed-size arrays read like the matrix algebra and vectorise.
#![allow(clippy::needless_range_loop)]

use crate::dispatch::isa_dispatch;
use crate::error::{Error, Result};
use crate::ids::{FrameId, IntoFrameId};
use crate::jacobian::{one_dof_column, Reference};
use crate::model::{JointType, Model};
use crate::plan::{
    compose_entry, helical_entry, revolute_entry, rows_of, Placement, Plan, Step, StepKind,
};
use crate::pose::Pose;
use crate::sincos::{fmadd, sin_cos_lanes};
use std::sync::Arc;

/// Configurations per block (the SIMD width across configurations; 16
/// measured faster than 8 or 32 here: more independent work per instruction
/// stream, still a small working set).
pub const LANES: usize = 16;

/// A dispatched batch run: `(fk, qs, n, start, out, scratch)`, see [`BatchFk::run`].
#[cfg(feature = "parallel")]
type Runner<T> = fn(&BatchFk, &[f64], usize, usize, &mut [T], &mut [BlockPose]);

/// [`BatchFk::run`] writing poses.
#[inline(always)]
fn run_poses_body(
    fk: &BatchFk,
    qs: &[f64],
    n: usize,
    start: usize,
    out: &mut [Pose],
    scratch: &mut [BlockPose],
) {
    fk.run(qs, n, start, out, scratch, write_poses)
}

/// [`BatchFk::run`] writing positions.
#[inline(always)]
fn run_positions_body(
    fk: &BatchFk,
    qs: &[f64],
    n: usize,
    start: usize,
    out: &mut [[f64; 3]],
    scratch: &mut [BlockPose],
) {
    fk.run(qs, n, start, out, scratch, write_positions)
}

isa_dispatch! {
    fn run_poses(fk: &BatchFk, qs: &[f64], n: usize, start: usize, out: &mut [Pose], scratch: &mut [BlockPose]) = run_poses_body;
}
isa_dispatch! {
    fn run_positions(fk: &BatchFk, qs: &[f64], n: usize, start: usize, out: &mut [[f64; 3]], scratch: &mut [BlockPose]) = run_positions_body;
}

/// Geometric Jacobians of one frame, world axes ([`Reference::WorldAligned`]), for
/// many configurations: the batch FK of the frame's chain in SIMD lanes (the
/// dispatched batch path, [`crate::dispatch`]), then each configuration's
/// columns `[z × (p_e − p); z]` (revolute; `[z; 0]` prismatic, helical adds
/// `pitch · z`) with [`Model::jacobian_into`]'s own formula, so the result
/// equals it bit for bit (tested). A chain with a floating, planar, ball or
/// free joint runs [`Model::jacobian_into`] per configuration.
///
/// ```
/// use fwdkin::jacobian::Reference;
/// let m = fwdkin::builtin::load("planar2r").unwrap();
/// let tool = m.frame_id("tool").unwrap();
/// let bj = fwdkin::batch::BatchJacobian::new(&m, tool).unwrap();
/// let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0], vec![0.3, 0.4]]).unwrap();
/// let mut out = vec![0.0; 2 * 6 * m.nv()];
/// bj.jacobians(&qs, &mut out).unwrap();
/// // Stretched out along x: ∂py/∂q1 = a1 + a2 = 2 (row vy, column q1).
/// assert!((out[m.nv()] - 2.0).abs() < 1e-12);
/// let single = m.jacobian(&[0.3, 0.4], tool, Reference::WorldAligned).unwrap();
/// assert!((out[6 * 2 + 1] - single.get(0, 1)).abs() < 1e-12);
/// ```
#[derive(Clone, Debug)]
pub struct BatchJacobian<'m> {
    fk: BatchFk<'m>,
    frame: FrameId,
    target: FrameOnBody,
    /// One entry per moving joint of the chain; `None`: the per-configuration path.
    columns: Option<Vec<Column>>,
}

/// A joint's contribution to velocity column `vel`.
#[derive(Clone, Copy, Debug)]
struct Column {
    /// Slot of the joint's child (a body) in the batch scratch.
    slot: usize,
    /// The joint's type and axis.
    kind: JointType,
    axis: [f64; 3],
    vel: usize,
    /// dv/dq (flip and mimic multipliers).
    factor: f64,
}

/// The frame: its body's slot, `body_T_link` and `link_T_frame`.
#[derive(Clone, Copy, Debug)]
struct FrameOnBody {
    slot: usize,
    link: Placement,
    placement: Pose,
}

impl<'m> BatchJacobian<'m> {
    /// The batch Jacobian of frame `frame` (an id or a name).
    ///
    /// Errors: a symbolic model with unbound parameters, an unknown frame.
    pub fn new(model: &'m Model, frame: impl IntoFrameId) -> Result<BatchJacobian<'m>> {
        let frame = frame.into_frame_id(model)?;
        let fk = BatchFk::new(model, &[frame])?;
        let plan = Arc::clone(&fk.plan);
        let mut columns = Some(Vec::new());
        // From the frame to the root, as `jacobian_into` adds them.
        for &(si, _, cs) in fk.steps.iter().rev() {
            let step = &plan.steps[si];
            let Some(j) = model.links()[step.child].parent_joint else {
                continue;
            };
            let joint = &model.joints()[j];
            if !matches!(
                joint.joint_type,
                JointType::Revolute
                    | JointType::Continuous
                    | JointType::Prismatic
                    | JointType::Helical { .. }
            ) {
                columns = None;
                break;
            }
            // As `jacobian_into`: the variable the value derives from, dv/dq.
            let mut factor = if joint.flip { -1.0 } else { 1.0 };
            let mut root = j;
            while let Some(m) = model.joints()[root].mimic {
                factor *= m.multiplier;
                root = m.joint;
            }
            let Some(vel) = model.joints()[root].velocity else {
                continue;
            };
            if let Some(c) = columns.as_mut() {
                c.push(Column {
                    slot: cs,
                    kind: joint.joint_type,
                    axis: joint.axis,
                    vel,
                    factor,
                });
            }
        }
        let f = &model.frames()[frame.index()];
        let target = FrameOnBody {
            slot: fk.targets[0].slot,
            link: Placement::of(&plan.link_body[f.link].1),
            placement: f.placement.value,
        };
        Ok(BatchJacobian {
            fk,
            frame,
            target,
            columns,
        })
    }

    /// The Jacobian of every configuration of `qs` (structure of arrays, see
    /// [`to_soa`]) into `out`: `6 × nv` row-major per configuration (linear
    /// rows first, as [`crate::jacobian::Jacobian::get`]), configuration `i` at
    /// `out[i * 6 * nv ..]`; the number of configurations is `out.len() / (6 · nv)`.
    pub fn jacobians(&self, qs: &[f64], out: &mut [f64]) -> Result<()> {
        let model = self.fk.model;
        let nv = model.nv();
        let size = 6 * nv;
        if size == 0 {
            return Ok(());
        }
        if out.len() % size != 0 {
            return Err(Error::BufferSize {
                buffer: "Jacobian output",
                expected: format!("not a multiple of 6 × {nv}"),
                got: out.len(),
            });
        }
        let n = self.fk.count(qs, out.len() / size)?;
        match &self.columns {
            Some(columns) => {
                let mut scratch = vec![ZERO_POSE; self.fk.slots];
                run_jacobians(self, columns, qs, n, out, &mut scratch);
                if !self.fk.plan.surely_finite(qs) && !out.iter().all(|x| x.is_finite()) {
                    let bad = out.iter().position(|x| !x.is_finite()).unwrap_or(0) / size;
                    return Err(Error::not_finite(
                        crate::error::Quantity::Jacobian,
                        model.frames()[self.frame.index()].name.clone(),
                        "",
                    )
                    .in_configuration(bad + 1));
                }
                Ok(())
            }
            None => {
                let mut data = model.data();
                let mut jac = crate::jacobian::Jacobian::zeros(nv);
                let mut q = vec![0.0; model.dof()];
                for (i, dst) in out.chunks_exact_mut(size).enumerate() {
                    for (v, x) in q.iter_mut().enumerate() {
                        *x = qs[v * n + i];
                    }
                    model.jacobian_into(
                        &q,
                        self.frame,
                        Reference::WorldAligned,
                        &mut data,
                        &mut jac,
                    )?;
                    for r in 0..6 {
                        for c in 0..nv {
                            dst[r * nv + c] = jac.get(r, c);
                        }
                    }
                }
                Ok(())
            }
        }
    }
}

/// [`BatchJacobian::jacobians`]' loop, block by block.
#[inline(always)]
fn run_jacobians_body(
    bj: &BatchJacobian,
    columns: &[Column],
    qs: &[f64],
    n: usize,
    out: &mut [f64],
    scratch: &mut [BlockPose],
) {
    let fk = &bj.fk;
    let nv = fk.model.nv();
    let size = 6 * nv;
    let base = rows_of(&fk.plan.base);
    for k in 0..3 {
        for j in 0..4 {
            scratch[0][k][j] = [base[k][j]; LANES];
        }
    }
    let t = &bj.target;
    for (b, block) in out.chunks_mut(LANES * size).enumerate() {
        let i0 = b * LANES;
        let valid = block.len() / size;
        fk.block(qs, n, i0, valid, scratch);
        block.iter_mut().for_each(|v| *v = 0.0);
        // Per configuration, the scalar path's own formulas on the batch's
        // body poses (equal to the plan's): results equal `jacobian_into`'s.
        for (i, dst) in block.chunks_exact_mut(size).enumerate() {
            let o_m_link = t.link.place(&lane_pose(&scratch[t.slot], i));
            let pe = (o_m_link * t.placement).translation;
            for c in columns {
                let o_m_child = lane_pose(&scratch[c.slot], i);
                let (lin, ang) = one_dof_column(c.kind, c.axis, &o_m_child, pe);
                for r in 0..3 {
                    dst[r * nv + c.vel] += c.factor * lin[r];
                    dst[(r + 3) * nv + c.vel] += c.factor * ang[r];
                }
            }
        }
    }
}

/// Lane `i` of a block pose.
#[inline(always)]
fn lane_pose(p: &BlockPose, i: usize) -> Pose {
    let mut rows = [[0.0; 4]; 3];
    for r in 0..3 {
        for c in 0..4 {
            rows[r][c] = p[r][c][i];
        }
    }
    crate::plan::pose_of(&rows)
}

isa_dispatch! {
    fn run_jacobians(bj: &BatchJacobian, columns: &[Column], qs: &[f64], n: usize, out: &mut [f64], scratch: &mut [BlockPose]) = run_jacobians_body;
}

/// Configurations per parallel work item (a multiple of [`LANES`]).
#[cfg(feature = "parallel")]
const CHUNK: usize = 512;

type Lane = [f64; LANES];
/// A pose for a block of configurations: `m[row][col][lane]`.
type BlockPose = [[Lane; 4]; 3];

const ZERO_POSE: BlockPose = [[[0.0; LANES]; 4]; 3];

/// One requested frame: its body's slot and `body_T_frame`.
#[derive(Clone, Debug)]
struct Target {
    slot: usize,
    x: Placement,
}

/// A compiled batch evaluation for chosen frames of one model.
#[derive(Clone, Debug)]
pub struct BatchFk<'m> {
    model: &'m Model,
    /// The model's FK, compiled for this batch.
    plan: Arc<Plan>,
    frames: Vec<FrameId>,
    /// `(step index, parent slot, child slot)`, in plan order.
    steps: Vec<(usize, usize, usize)>,
    /// Per step, the work its local transform `L` needs (see [`Program`]).
    programs: Vec<Program>,
    slots: usize,
    targets: Vec<Target>,
}

impl<'m> BatchFk<'m> {
    /// A batch evaluation of the frames `frames`, with the model's FK
    /// compiled for it (make it once, run it on many batches).
    ///
    /// Errors: a symbolic model with unbound parameters, a frame id of another model.
    pub fn new(model: &'m Model, frames: &[FrameId]) -> Result<BatchFk<'m>> {
        model.require_numeric()?;
        for &f in frames {
            model.frame_slot(f)?;
        }
        let frames: Vec<usize> = frames.iter().map(|f| f.index()).collect();
        let frames = &frames[..];
        let plan = Arc::new(Plan::compile(model));
        // Bodies the frames hang from, and all their ancestors.
        let nlinks = model.links().len();
        let mut needed = vec![false; nlinks];
        let mut step_of_body = vec![usize::MAX; nlinks];
        for (i, s) in plan.steps.iter().enumerate() {
            step_of_body[s.child] = i;
        }
        for &f in frames {
            let mut b = plan.frames[f].body;
            while !needed[b] {
                needed[b] = true;
                if b == 0 {
                    break;
                }
                b = plan.steps[step_of_body[b]].parent;
            }
        }
        needed[0] = true;
        let mut slot = vec![usize::MAX; nlinks];
        slot[0] = 0;
        let mut slots = 1;
        let mut steps = Vec::new();
        let mut programs = Vec::new();
        for (i, s) in plan.steps.iter().enumerate() {
            if needed[s.child] {
                slot[s.child] = slots;
                steps.push((i, slot[s.parent], slots));
                programs.push(Program::compile(s));
                slots += 1;
            }
        }
        let targets = frames
            .iter()
            .map(|&f| Target {
                slot: slot[plan.frames[f].body],
                x: plan.frames[f].x,
            })
            .collect();
        let frames = frames
            .iter()
            .map(|&f| FrameId::new(f, model.revision()))
            .collect();
        Ok(BatchFk {
            model,
            plan,
            frames,
            steps,
            programs,
            slots,
            targets,
        })
    }

    /// A batch evaluation of the model's end-effector frames
    /// ([`Model::end_effector_frames`]).
    pub fn end_effectors(model: &'m Model) -> Result<BatchFk<'m>> {
        BatchFk::new(model, &model.end_effector_frames())
    }

    /// The frames evaluated, in output order.
    #[must_use]
    pub fn frames(&self) -> &[FrameId] {
        &self.frames
    }

    /// `world_T_frame` of every chosen frame for every configuration:
    /// `out[i * frames.len() + k]` is frame `frames[k]` at configuration `i`;
    /// the number of configurations is `out.len() / frames.len()`.
    pub fn poses(&self, qs: &[f64], out: &mut [Pose]) -> Result<()> {
        let n = self.count(qs, out.len())?;
        let mut scratch = vec![ZERO_POSE; self.slots];
        run_poses(self, qs, n, 0, out, &mut scratch);
        self.check_finite(qs, n, out)
    }

    /// The world position of every chosen frame for every configuration,
    /// laid out as in [`BatchFk::poses`].
    pub fn positions(&self, qs: &[f64], out: &mut [[f64; 3]]) -> Result<()> {
        let n = self.count(qs, out.len())?;
        let mut scratch = vec![ZERO_POSE; self.slots];
        run_positions(self, qs, n, 0, out, &mut scratch);
        self.check_finite(qs, n, out)
    }

    /// [`BatchFk::poses`] on all of rayon's threads (same result for any
    /// number of threads).
    #[cfg(feature = "parallel")]
    pub fn par_poses(&self, qs: &[f64], out: &mut [Pose]) -> Result<()> {
        let n = self.count(qs, out.len())?;
        self.par_run(qs, n, out, run_poses);
        self.check_finite(qs, n, out)
    }

    /// [`BatchFk::positions`] on all of rayon's threads.
    #[cfg(feature = "parallel")]
    pub fn par_positions(&self, qs: &[f64], out: &mut [[f64; 3]]) -> Result<()> {
        let n = self.count(qs, out.len())?;
        self.par_run(qs, n, out, run_positions);
        self.check_finite(qs, n, out)
    }

    #[cfg(feature = "parallel")]
    fn par_run<T: Send>(&self, qs: &[f64], n: usize, out: &mut [T], run: Runner<T>) {
        use rayon::prelude::*;
        let nf = self.frames.len().max(1);
        out.par_chunks_mut(CHUNK * nf).enumerate().for_each_init(
            || vec![ZERO_POSE; self.slots],
            |scratch, (c, chunk)| run(self, qs, n, c * CHUNK, chunk, scratch),
        );
    }

    /// Checks the layout and values; returns the number of configurations.
    /// An error for the first configuration with a result that is not
    /// finite, naming the configuration and (by the checked single FK) the
    /// joint where it overflowed. One branch-free pass over the output.
    fn check_finite<T: Finite>(&self, qs: &[f64], n: usize, out: &[T]) -> Result<()> {
        // Joint values far from the range of f64 give finite poses (see
        // the plan's bound): one pass over q, often shorter than the output.
        if self.plan.surely_finite(qs) {
            return Ok(());
        }
        let mut ok = true;
        for x in out {
            ok &= x.finite();
        }
        if ok {
            return Ok(());
        }
        let nf = self.frames.len().max(1);
        let Some(bad) = out.iter().position(|x| !x.finite()) else {
            return Ok(());
        };
        let (i, k) = (bad / nf, bad % nf);
        let q: Vec<f64> = (0..self.model.dof()).map(|v| qs[v * n + i]).collect();
        let mut data = self.model.data();
        let why = match self.model.forward_kinematics(&q, &mut data) {
            Err(e) => e.to_string(),
            Ok(()) => "it overflowed".to_string(),
        };
        Err(Error::not_finite(
            crate::error::Quantity::FramePose,
            self.model.frames()[self.frames[k].index()].name.clone(),
            why,
        )
        .in_configuration(i + 1))
    }

    fn count(&self, qs: &[f64], out_len: usize) -> Result<usize> {
        let nf = self.frames.len();
        if nf == 0 {
            return Ok(0);
        }
        if out_len % nf != 0 {
            return Err(Error::BufferSize {
                buffer: "batch output",
                expected: format!("not a multiple of the {nf} frames"),
                got: out_len,
            });
        }
        let n = out_len / nf;
        let dof = self.model.dof();
        if qs.len() != dof * n {
            return Err(Error::BufferSize {
                buffer: "batch input",
                expected: format!(
                    "a batch of {n} configurations of {dof} joint variables needs {} values \
                     (structure of arrays)",
                    dof * n
                ),
                got: qs.len(),
            });
        }
        // Branch-free per chunk (it vectorises); find the culprit only on failure.
        let finite = qs
            .chunks(256)
            .all(|c| c.iter().fold(true, |ok, v| ok & v.is_finite()));
        if let Some(k) = (!finite)
            .then(|| qs.iter().position(|v| !v.is_finite()))
            .flatten()
        {
            return Err(Error::NonFinite {
                joint: self.model.variables()[k / n].name.clone(),
                value: qs[k],
            });
        }
        // A zero quaternion of a ball or free joint: the single FK's error,
        // with the configuration named.
        if self.model.has_quaternions() {
            let mut q = vec![0.0; dof];
            for i in 0..n {
                let zero = self.model.joints().iter().any(|j| {
                    let Some(at) = j.quaternion_slot() else {
                        return false;
                    };
                    (at..at + 4).all(|c| qs[c * n + i] == 0.0)
                });
                if zero {
                    for (v, x) in q.iter_mut().enumerate() {
                        *x = qs[v * n + i];
                    }
                    if let Err(e) = self.model.check_q(&q) {
                        return Err(e.in_configuration(i + 1));
                    }
                }
            }
        }
        Ok(n)
    }

    /// Configurations `start..` (as many as `out` holds) into `out`
    /// (inlined into [`run_poses`] and [`run_positions`], one copy per
    /// instruction-set path).
    #[inline(always)]
    fn run<T>(
        &self,
        qs: &[f64],
        n: usize,
        start: usize,
        out: &mut [T],
        scratch: &mut [BlockPose],
        write: fn(&BatchFk, &[BlockPose], usize, &mut [T]),
    ) {
        let nf = self.frames.len();
        if nf == 0 {
            return;
        }
        let base = rows_of(&self.plan.base);
        for k in 0..3 {
            for j in 0..4 {
                scratch[0][k][j] = [base[k][j]; LANES];
            }
        }
        for (b, block) in out.chunks_mut(LANES * nf).enumerate() {
            let i0 = start + b * LANES;
            let valid = block.len() / nf;
            self.block(qs, n, i0, valid, scratch);
            write(self, scratch, valid, block);
        }
    }

    /// Runs the steps for configurations `i0 .. i0 + valid` (`valid ≤ LANES`;
    /// the other lanes repeat the first configuration).
    #[inline(always)]
    fn block(&self, qs: &[f64], n: usize, i0: usize, valid: usize, scratch: &mut [BlockPose]) {
        let plan = &*self.plan;
        let load = |var: usize| -> Lane {
            let at = var * n + i0;
            if valid == LANES {
                qs[at..at + LANES].try_into().expect("a full block")
            } else {
                let mut q = [qs[at]; LANES];
                for (i, x) in q.iter_mut().enumerate().take(valid) {
                    *x = qs[at + i];
                }
                q
            }
        };
        // Entries of `L` that are zero for a step are never read (see
        // `Program`), so one buffer serves every step without clearing.
        let mut l = ZERO_POSE;
        for (&(si, ps, child), prog) in self.steps.iter().zip(&self.programs) {
            let s = &plan.steps[si];
            if s.kind == StepKind::Revolute {
                let q = load(s.var);
                let mut v = [0.0; LANES];
                for i in 0..LANES {
                    v[i] = fmadd(s.scale, q[i], s.offset);
                }
                let (sn, cs) = sin_cos_lanes(&v);
                let (lo, hi) = scratch.split_at_mut(child);
                revolute_fused(s, prog.masks, &sn, &cs, &lo[ps], &mut hi[0]);
                continue;
            }
            if let StepKind::General { dof, .. } = s.kind {
                let mut full = vec![0.0; self.model.dof()];
                for i in 0..LANES {
                    for c in 0..dof {
                        full[s.var + c] = load(s.var + c)[i];
                    }
                    let li = s.local(self.model, &full);
                    for k in 0..3 {
                        for j in 0..4 {
                            l[k][j][i] = li[k][j];
                        }
                    }
                }
            } else {
                let q = load(s.var);
                let mut v = [0.0; LANES];
                for i in 0..LANES {
                    v[i] = fmadd(s.scale, q[i], s.offset);
                }
                let (sn, cs) = if s.kind == StepKind::Prismatic {
                    ([0.0; LANES], [0.0; LANES])
                } else {
                    sin_cos_lanes(&v)
                };
                for e in &prog.entries {
                    let out = &mut l[e.k][e.j];
                    let (u, vv, w, h) = (e.u, e.v, e.w, e.h);
                    match e.form {
                        Form::Helical => {
                            lanes(out, |i| helical_entry(cs[i], sn[i], v[i], u, vv, w, h))
                        }
                        Form::Prismatic => lanes(out, |i| fmadd(v[i], h, w)),
                    }
                }
                for &(k, j, w) in &prog.consts {
                    l[k][j] = [w; LANES];
                }
            }
            let (lo, hi) = scratch.split_at_mut(child);
            prog.compose(&lo[ps], &l, &mut hi[0]);
        }
    }
}

/// A revolute step lane by lane, `L` and `P · L` kept in registers: per
/// column of `L`, one loop over the lanes (LLVM vectorises it) specialised
/// for which rows of that column are non-zero (`masks[j]`, bit `k`), with
/// the scalar path's formulas and order of operations.
#[inline(always)]
fn revolute_fused(
    s: &Step,
    masks: [u8; 4],
    sn: &Lane,
    cs: &Lane,
    p: &BlockPose,
    c: &mut BlockPose,
) {
    macro_rules! column {
        ($j:expr, $t:literal) => {
            match masks[$j] {
                0 => revolute_column::<0, $t>(s, $j, sn, cs, p, c),
                1 => revolute_column::<1, $t>(s, $j, sn, cs, p, c),
                2 => revolute_column::<2, $t>(s, $j, sn, cs, p, c),
                3 => revolute_column::<3, $t>(s, $j, sn, cs, p, c),
                4 => revolute_column::<4, $t>(s, $j, sn, cs, p, c),
                5 => revolute_column::<5, $t>(s, $j, sn, cs, p, c),
                6 => revolute_column::<6, $t>(s, $j, sn, cs, p, c),
                _ => revolute_column::<7, $t>(s, $j, sn, cs, p, c),
            }
        };
    }
    column!(0, false);
    column!(1, false);
    column!(2, false);
    column!(3, true);
}

/// Column `j` of `P · L` for a revolute step whose column `j` of `L` is
/// non-zero in the rows of `MASK` (bit `k`); `TRANSLATION` for `j = 3`.
#[inline(always)]
fn revolute_column<const MASK: u8, const TRANSLATION: bool>(
    s: &Step,
    j: usize,
    sn: &Lane,
    cs: &Lane,
    p: &BlockPose,
    c: &mut BlockPose,
) {
    let (u, v, w) = (&s.u, &s.v, &s.w);
    let (u, v, w) = (
        [u[0][j], u[1][j], u[2][j]],
        [v[0][j], v[1][j], v[2][j]],
        [w[0][j], w[1][j], w[2][j]],
    );
    for i in 0..LANES {
        let mut l = [0.0; 3];
        for k in 0..3 {
            if MASK & (1 << k) != 0 {
                l[k] = revolute_entry(cs[i], sn[i], u[k], v[k], w[k]);
            }
        }
        for r in 0..3 {
            // compose_entry's order: k = 2 innermost, then 1, then 0.
            let mut acc = if TRANSLATION { p[r][3][i] } else { 0.0 };
            let mut empty = !TRANSLATION;
            for k in [2, 1, 0] {
                if MASK & (1 << k) != 0 {
                    acc = if empty {
                        p[r][k][i] * l[k]
                    } else {
                        fmadd(p[r][k][i], l[k], acc)
                    };
                    empty = false;
                }
            }
            c[r][j][i] = acc;
        }
    }
}

#[inline(always)]
fn lanes(out: &mut Lane, f: impl Fn(usize) -> f64) {
    for i in 0..LANES {
        out[i] = f(i);
    }
}

/// How a varying entry of `L` is formed (helical and prismatic steps;
/// revolute steps run [`revolute_fused`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Form {
    Helical,
    Prismatic,
}

/// One varying entry `L[k][j]`.
#[derive(Clone, Copy, Debug)]
struct Entry {
    k: usize,
    j: usize,
    form: Form,
    u: f64,
    v: f64,
    w: f64,
    h: f64,
}

/// A helical, prismatic or general step's work, compiled for the batch
/// path: which entries of `L` vary and how, which are constant, and for
/// `P · L` only the non-zero terms. (Revolute steps, the common case, run
/// [`revolute_fused`], which keeps `L` in registers: faster than skipping
/// zeros through memory.)
#[derive(Clone, Debug)]
struct Program {
    entries: Vec<Entry>,
    consts: Vec<(usize, usize, f64)>,
    /// Column `j` of `L`: its non-zero rows, in `compose_entry`'s order (2, 1, 0).
    cols: [([usize; 3], usize); 4],
    /// The same as bit masks (bit `k`: row `k` non-zero), for [`revolute_fused`].
    masks: [u8; 4],
}

impl Program {
    fn compile(s: &Step) -> Program {
        let general = matches!(s.kind, StepKind::General { .. });
        let mut entries = Vec::new();
        let mut consts = Vec::new();
        let mut cols = [([0; 3], 0); 4];
        for j in 0..4 {
            for k in (0..3).rev() {
                let (u, v, w, h) = (s.u[k][j], s.v[k][j], s.w[k][j], s.h[k][j]);
                let nonzero = general || u != 0.0 || v != 0.0 || w != 0.0 || h != 0.0;
                if !nonzero {
                    continue;
                }
                let (ks, n) = &mut cols[j];
                ks[*n] = k;
                *n += 1;
                if general {
                    continue;
                }
                let form = match s.kind {
                    StepKind::Helical => Some(Form::Helical),
                    StepKind::Prismatic => (h != 0.0).then_some(Form::Prismatic),
                    _ => None,
                };
                match form {
                    Some(form) => entries.push(Entry {
                        k,
                        j,
                        form,
                        u,
                        v,
                        w,
                        h,
                    }),
                    None => consts.push((k, j, w)),
                }
            }
        }
        let masks = cols.map(|(ks, n)| ks[..n].iter().fold(0u8, |m, &k| m | 1 << k));
        Program {
            entries,
            consts,
            cols,
            masks,
        }
    }

    /// `c = p · l` over the non-zero terms, in [`compose_entry`]'s order.
    #[inline(always)]
    fn compose(&self, p: &BlockPose, l: &BlockPose, c: &mut BlockPose) {
        for j in 0..4 {
            let (ks, n) = self.cols[j];
            let ks = &ks[..n];
            for r in 0..3 {
                let pr = &p[r];
                let mut acc = [0.0; LANES];
                let rest = if j == 3 {
                    acc = pr[3];
                    ks
                } else if let Some((&k0, rest)) = ks.split_first() {
                    lanes(&mut acc, |i| pr[k0][i] * l[k0][j][i]);
                    rest
                } else {
                    ks
                };
                for &k in rest {
                    let prev = acc;
                    lanes(&mut acc, |i| fmadd(pr[k][i], l[k][j][i], prev[i]));
                }
                c[r][j] = acc;
            }
        }
    }
}

/// `c = p · l` lane by lane, with the scalar path's per-entry formula.
#[inline(always)]
fn compose_block(p: &BlockPose, l: &BlockPose, c: &mut BlockPose) {
    for r in 0..3 {
        for j in 0..4 {
            for i in 0..LANES {
                c[r][j][i] = compose_entry(
                    [p[r][0][i], p[r][1][i], p[r][2][i], p[r][3][i]],
                    l[0][j][i],
                    l[1][j][i],
                    l[2][j][i],
                    j == 3,
                );
            }
        }
    }
}

#[inline(always)]
fn write_poses(fk: &BatchFk, scratch: &[BlockPose], valid: usize, out: &mut [Pose]) {
    let nf = fk.frames.len();
    let mut placed = ZERO_POSE;
    for (k, t) in fk.targets.iter().enumerate() {
        let p = match &t.x {
            Placement::Identity => &scratch[t.slot],
            Placement::Translation(x) => {
                placed = scratch[t.slot];
                translate(&scratch[t.slot], x, &mut placed);
                &placed
            }
            Placement::General(x) => {
                let mut xb = ZERO_POSE;
                for r in 0..3 {
                    for j in 0..4 {
                        xb[r][j] = [x[r][j]; LANES];
                    }
                }
                compose_block(&scratch[t.slot], &xb, &mut placed);
                &placed
            }
        };
        for i in 0..valid {
            out[i * nf + k] = Pose {
                rotation: [
                    [p[0][0][i], p[0][1][i], p[0][2][i]],
                    [p[1][0][i], p[1][1][i], p[1][2][i]],
                    [p[2][0][i], p[2][1][i], p[2][2][i]],
                ],
                translation: [p[0][3][i], p[1][3][i], p[2][3][i]],
            };
        }
    }
}

/// The translation column of `p · x` for a frame offset `x` (as the scalar path).
#[inline(always)]
fn translate(p: &BlockPose, x: &[f64; 3], out: &mut BlockPose) {
    for r in 0..3 {
        for i in 0..LANES {
            let pr = [p[r][0][i], p[r][1][i], p[r][2][i], p[r][3][i]];
            out[r][3][i] = compose_entry(pr, x[0], x[1], x[2], true);
        }
    }
}

#[inline(always)]
fn write_positions(fk: &BatchFk, scratch: &[BlockPose], valid: usize, out: &mut [[f64; 3]]) {
    let nf = fk.frames.len();
    let mut placed = ZERO_POSE;
    for (k, t) in fk.targets.iter().enumerate() {
        let p = &scratch[t.slot];
        let offset = match &t.x {
            Placement::Identity => None,
            Placement::Translation(x) => Some(*x),
            Placement::General(x) => Some([x[0][3], x[1][3], x[2][3]]),
        };
        let p = match offset {
            None => p,
            Some(x) => {
                translate(p, &x, &mut placed);
                &placed
            }
        };
        for i in 0..valid {
            out[i * nf + k] = [p[0][3][i], p[1][3][i], p[2][3][i]];
        }
    }
}

/// `world_T_frame` of the frames `frames` for every configuration in `qs`
/// (structure of arrays), into `out[i * frames.len() + k]`.
pub fn fk_batch(model: &Model, frames: &[FrameId], qs: &[f64], out: &mut [Pose]) -> Result<()> {
    BatchFk::new(model, frames)?.poses(qs, out)
}

/// The world position of one frame for `out.len()` configurations (`qs` in
/// structure of arrays: `qs[v * out.len() + i]`), on the calling thread.
pub fn positions(
    model: &Model,
    frame: impl IntoFrameId,
    qs: &[f64],
    out: &mut [[f64; 3]],
) -> Result<()> {
    BatchFk::new(model, &[frame.into_frame_id(model)?])?.positions(qs, out)
}

/// [`positions`] on all of rayon's threads (same result for any number of threads).
#[cfg(feature = "parallel")]
pub fn par_positions(
    model: &Model,
    frame: impl IntoFrameId,
    qs: &[f64],
    out: &mut [[f64; 3]],
) -> Result<()> {
    BatchFk::new(model, &[frame.into_frame_id(model)?])?.par_positions(qs, out)
}

/// Batch outputs checked for finiteness without a branch per value.
trait Finite {
    /// Whether every entry is finite (`&` of `is_finite`, no early exit).
    fn finite(&self) -> bool;
}

impl Finite for [f64; 3] {
    #[inline]
    fn finite(&self) -> bool {
        self[0].is_finite() & self[1].is_finite() & self[2].is_finite()
    }
}

impl Finite for Pose {
    #[inline]
    fn finite(&self) -> bool {
        let r = &self.rotation;
        r[0].finite() & r[1].finite() & r[2].finite() & self.translation.finite()
    }
}

/// Configurations (one joint vector each) in the structure-of-arrays layout
/// the batch functions read; checks each vector's length.
pub fn to_soa(model: &Model, configs: &[Vec<f64>]) -> Result<Vec<f64>> {
    let n = configs.len();
    let dof = model.dof();
    let mut qs = vec![0.0; dof * n];
    for (i, q) in configs.iter().enumerate() {
        if q.len() != dof {
            return Err(Error::JointCount {
                expected: dof,
                got: q.len(),
                names: model.variable_names(),
            });
        }
        for (v, &x) in q.iter().enumerate() {
            qs[v * n + i] = x;
        }
    }
    Ok(qs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random_configs(model: &Model, n: usize, scale: f64, seed: u64) -> Vec<Vec<f64>> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                (0..model.dof())
                    .map(|_| {
                        s = s
                            .wrapping_mul(6364136223846793005)
                            .wrapping_add(1442695040888963407);
                        scale * ((s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0)
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn batch_equals_single_on_every_joint_type() {
        let m = crate::plan::tests::zoo();
        let frames: Vec<FrameId> = m.frame_ids().collect();
        let fk = BatchFk::new(&m, &frames).unwrap();
        let mut data = m.data();
        for scale in [1.0, 1000.0] {
            // 21 configurations: two full blocks and a partial one.
            let configs = random_configs(&m, 21, scale, 3);
            let qs = to_soa(&m, &configs).unwrap();
            let mut poses = vec![Pose::IDENTITY; 21 * frames.len()];
            let mut pos = vec![[0.0; 3]; 21 * frames.len()];
            fk.poses(&qs, &mut poses).unwrap();
            fk.positions(&qs, &mut pos).unwrap();
            for (i, q) in configs.iter().enumerate() {
                m.forward_kinematics_reference(q, &mut data).unwrap();
                for (k, &f) in frames.iter().enumerate() {
                    let want = data.o_m_frame[f.index()];
                    let got = poses[i * frames.len() + k];
                    assert!(got.max_abs_diff(&want) < 1e-12, "config {i} frame {f}");
                    for r in 0..3 {
                        assert!((pos[i * frames.len() + k][r] - want.translation[r]).abs() < 1e-12);
                    }
                }
            }
        }
    }

    #[test]
    fn batch_prunes_steps_the_frames_do_not_need() {
        let m = crate::plan::tests::zoo();
        let tcp = m.frame_id("tcp").unwrap();
        assert_eq!(BatchFk::new(&m, &[tcp]).unwrap().steps.len(), 2);
    }

    #[test]
    fn batch_rejects_bad_layout_and_non_finite_values() {
        let m = crate::builtin::load("planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let mut out = vec![[0.0; 3]; 2];
        let e = positions(&m, tool, &[0.0; 3], &mut out)
            .unwrap_err()
            .to_string();
        assert!(e.contains("needs 4 values"), "{e}");
        let e = positions(&m, tool, &[0.0, 0.0, f64::NAN, 0.0], &mut out).unwrap_err();
        assert!(
            matches!(e, Error::NonFinite { ref joint, .. } if joint == "q2"),
            "{e}"
        );
        let other = crate::builtin::load("planar2r").unwrap();
        let foreign = other.frame_id("tool").unwrap();
        assert!(matches!(
            positions(&m, foreign, &[0.0; 4], &mut out),
            Err(Error::ForeignId { .. })
        ));
    }

    #[test]
    fn batch_with_no_frames_or_no_configurations_does_not_panic() {
        let m = crate::builtin::load("planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let none = BatchFk::new(&m, &[]).unwrap();
        none.poses(&[], &mut []).unwrap();
        none.positions(&[], &mut []).unwrap();
        positions(&m, tool, &[], &mut []).unwrap();
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn parallel_result_is_independent_of_thread_count() {
        let m = crate::plan::tests::zoo();
        let f = m.frame_id("cam").unwrap();
        let configs = random_configs(&m, 2 * CHUNK + 37, 3.0, 11);
        let qs = to_soa(&m, &configs).unwrap();
        let mut serial = vec![[0.0; 3]; configs.len()];
        positions(&m, f, &qs, &mut serial).unwrap();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut par = vec![[0.0; 3]; configs.len()];
            pool.install(|| par_positions(&m, f, &qs, &mut par))
                .unwrap();
            assert_eq!(par, serial, "{threads} threads");
        }
    }
}
