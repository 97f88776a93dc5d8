//! Every kinematic call into the fwdkin library, on plain slices: the rest
//! of the package converts Python objects and calls these. Configurations
//! come row-major (`q[i * dof + v]`), results go into caller-owned buffers;
//! batches are cut into chunks and spread over the current rayon pool, each
//! configuration computed the same way whatever the number of threads.

use fwdkin::batch::{BatchFk, BatchJacobian};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::opspace::{self, Coordinates};
use fwdkin::{Data, Error, FrameId, Model, Pose, Result};
use rayon::prelude::*;

/// Configurations per parallel work item (a multiple of the batch module's lanes).
const CHUNK: usize = 256;

/// Runs `f(scratch, rows, out_rows, count)` on chunks of `count` configurations
/// (rows of `q`, `dof` values each; `per` outputs each), in parallel.
fn par_rows<S, F>(
    q: &[f64],
    dof: usize,
    out: &mut [f64],
    per: usize,
    init: impl Fn() -> S + Sync + Send,
    f: F,
) -> Result<()>
where
    F: Fn(&mut S, &[f64], &mut [f64], usize) -> Result<()> + Sync + Send,
{
    let count = out.len().checked_div(per).unwrap_or(0);
    if count <= CHUNK || dof == 0 || per == 0 {
        return f(&mut init(), q, out, count);
    }
    out.par_chunks_mut(CHUNK * per)
        .zip(q.par_chunks(CHUNK * dof))
        .try_for_each_init(init, |s, (out, q)| f(s, q, out, out.len() / per))
}

/// Writes `pose` as a row-major 4×4 homogeneous matrix.
fn write_matrix(pose: &Pose, out: &mut [f64]) {
    for (dst, row) in out.chunks_exact_mut(4).zip(pose.to_matrix()) {
        dst.copy_from_slice(&row);
    }
}

/// Scratch for one chunk of batched FK: the chunk's joint values in the
/// batch module's structure-of-arrays layout, and its poses.
struct PoseScratch {
    soa: Vec<f64>,
    poses: Vec<Pose>,
}

/// `world_T_frame` of `frames` for the `count` configurations of `q`, into `poses`.
fn chunk_poses(
    batch: &BatchFk,
    dof: usize,
    q: &[f64],
    count: usize,
    s: &mut PoseScratch,
) -> Result<()> {
    s.soa.resize(count * dof, 0.0);
    for (i, row) in q.chunks_exact(dof.max(1)).take(count).enumerate() {
        for (v, &x) in row.iter().enumerate() {
            s.soa[v * count + i] = x;
        }
    }
    s.poses.resize(count * batch.frames().len(), Pose::IDENTITY);
    batch.poses(&s.soa, &mut s.poses)
}

/// The first `count` rows of `q` (`dof` values each) in the library's
/// structure-of-arrays layout ([`fwdkin::batch::to_soa`]), into `soa`.
fn rows_to_soa(q: &[f64], dof: usize, count: usize, soa: &mut Vec<f64>) {
    soa.resize(count * dof, 0.0);
    for (i, row) in q.chunks_exact(dof.max(1)).take(count).enumerate() {
        for (v, &x) in row.iter().enumerate() {
            soa[v * count + i] = x;
        }
    }
}

fn pose_scratch() -> PoseScratch {
    PoseScratch {
        soa: Vec::new(),
        poses: Vec::new(),
    }
}

/// Runs `write(pose, out)` for every frame of every configuration: `per`
/// outputs per frame, laid out `[config][frame][per]`.
fn for_each_pose(
    model: &Model,
    frames: &[FrameId],
    q: &[f64],
    out: &mut [f64],
    per: usize,
    write: impl Fn(&Pose, &mut [f64]) + Sync + Send,
) -> Result<()> {
    let batch = BatchFk::new(model, frames)?;
    let dof = model.dof();
    par_rows(
        q,
        dof,
        out,
        per * frames.len(),
        pose_scratch,
        |s, q, out, count| {
            chunk_poses(&batch, dof, q, count, s)?;
            for (pose, dst) in s.poses.iter().zip(out.chunks_exact_mut(per)) {
                write(pose, dst);
            }
            Ok(())
        },
    )
}

/// `world_T_frame` (row-major 4×4) of `frames` for every configuration: `out[i][k]`.
pub fn poses(model: &Model, frames: &[FrameId], q: &[f64], out: &mut [f64]) -> Result<()> {
    for_each_pose(model, frames, q, out, 16, write_matrix)
}

/// The world position of `frames` for every configuration: `out[i][k][3]`.
pub fn positions(model: &Model, frames: &[FrameId], q: &[f64], out: &mut [f64]) -> Result<()> {
    for_each_pose(model, frames, q, out, 3, |p, dst| {
        dst.copy_from_slice(&p.translation)
    })
}

/// The operational-space vector `x = [p; φ]` of `frames`: `out[i][k][len]`.
pub fn pose_vectors(
    model: &Model,
    frames: &[FrameId],
    coords: Coordinates,
    q: &[f64],
    out: &mut [f64],
) -> Result<()> {
    if coords == Coordinates::Planar {
        for &f in frames {
            fwdkin::analysis::check_planar(model, Some(f)).map_err(|e| {
                Error::unsupported(
                    format!("repr='planar': frame '{}'", model.frames()[f.index()].name),
                    e.to_string(),
                )
            })?;
        }
    }
    for_each_pose(model, frames, q, out, coords.len(), |p, dst| {
        coords.write(p, dst);
    })
}

/// `a_T_b` (row-major 4×4) for every configuration.
pub fn relative(model: &Model, a: FrameId, b: FrameId, q: &[f64], out: &mut [f64]) -> Result<()> {
    let batch = BatchFk::new(model, &[a, b])?;
    let dof = model.dof();
    par_rows(q, dof, out, 16, pose_scratch, |s, q, out, count| {
        chunk_poses(&batch, dof, q, count, s)?;
        for (pair, dst) in s.poses.chunks_exact(2).zip(out.chunks_exact_mut(16)) {
            write_matrix(&opspace::relative(&pair[0], &pair[1]), dst);
        }
        Ok(())
    })
}

/// The scalar path for one configuration: every frame's pose in `data`.
pub fn forward_kinematics(model: &Model, q: &[f64], data: &mut Data) -> Result<()> {
    model.forward_kinematics(q, data)
}

/// Writes `world_T_frame` of `frames` from `data` (after [`forward_kinematics`]).
pub fn write_frames(data: &Data, frames: &[FrameId], out: &mut [f64]) {
    for (&f, dst) in frames.iter().zip(out.chunks_exact_mut(16)) {
        write_matrix(&data.o_m_frame[f.index()], dst);
    }
}

/// The geometric Jacobian of `frame` (6 × nv, row-major, linear rows first)
/// for every configuration.
pub fn jacobians(
    model: &Model,
    frame: FrameId,
    reference: Reference,
    q: &[f64],
    out: &mut [f64],
) -> Result<()> {
    // q rows have nq entries, the Jacobian nv columns (they differ with a
    // ball or free joint's quaternion).
    let (nq, nv) = (model.dof(), model.nv());
    if reference == Reference::WorldAligned {
        // The library's batch Jacobian: SIMD across configurations.
        let batch = BatchJacobian::new(model, frame)?;
        return par_rows(q, nq, out, 6 * nv, Vec::new, |soa, q, out, count| {
            rows_to_soa(q, nq, count, soa);
            batch.jacobians(soa, &mut out[..count * 6 * nv])
        });
    }
    let init = || (model.data(), Jacobian::zeros(nv));
    par_rows(q, nq, out, 6 * nv, init, |(data, jac), q, out, count| {
        for (row, dst) in q
            .chunks_exact(nq.max(1))
            .zip(out.chunks_exact_mut((6 * nv).max(1)))
            .take(count)
        {
            model.jacobian_into(row, frame, reference, data, jac)?;
            for r in 0..6 {
                for c in 0..nv {
                    dst[r * nv + c] = jac.get(r, c);
                }
            }
        }
        Ok(())
    })
}

/// The geometric Jacobian of `frame` at one configuration, with reused
/// scratch (no allocation), into `out` (6 × nv, row-major).
pub fn jacobian_one(
    model: &Model,
    frame: FrameId,
    reference: Reference,
    q: &[f64],
    data: &mut Data,
    jac: &mut Jacobian,
    out: &mut [f64],
) -> Result<()> {
    let nv = model.nv();
    model.jacobian_into(q, frame, reference, data, jac)?;
    for r in 0..6 {
        for c in 0..nv {
            out[r * nv + c] = jac.get(r, c);
        }
    }
    Ok(())
}

/// Yoshikawa's manipulability `√det(J Jᵀ)` of the Jacobian rows `rows`
/// (world axes) for every configuration.
pub fn manipulability(
    model: &Model,
    frame: FrameId,
    rows: &[usize],
    q: &[f64],
    out: &mut [f64],
) -> Result<()> {
    // The library's batch Jacobian (SIMD across configurations), then each
    // configuration's manipulability.
    let (dof, nv) = (model.dof(), model.nv());
    let batch = BatchJacobian::new(model, frame)?;
    let init = || (Vec::new(), Vec::new(), Jacobian::zeros(nv));
    par_rows(q, dof, out, 1, init, |(soa, js, jac), q, out, count| {
        rows_to_soa(q, dof, count, soa);
        js.resize(count * 6 * nv, 0.0);
        batch.jacobians(soa, js)?;
        for (m, dst) in js.chunks_exact((6 * nv).max(1)).zip(out.iter_mut()) {
            jac.copy_from_row_major(m);
            *dst = jac.manipulability(rows);
        }
        Ok(())
    })
}

/// The task rows of `task` (`None`: as `fwdkin jacobian`, `planar-position`
/// for a planar chain, else `pose`).
pub fn task_rows(model: &Model, frame: FrameId, task: Option<&str>) -> Result<Vec<usize>> {
    Ok(match task {
        Some(t) => fwdkin::analysis::Task::parse(t)?.rows,
        None => fwdkin::analysis::default_task(model, frame).rows,
    })
}

/// What checking the rows of `q` found: the first non-finite joint value
/// (its row and the library's error), and joint values outside their limits.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RowCheck {
    /// The first row with a NaN or infinite value.
    pub non_finite: Option<(usize, Error)>,
    /// `(variable, rows outside, first row, its value)`, in variable order.
    pub limit_hits: Vec<(usize, usize, usize, f64)>,
}

impl RowCheck {
    /// Combines these checks with those of the rows after them.
    fn then(mut self, b: RowCheck) -> RowCheck {
        if self.non_finite.is_none() {
            self.non_finite = b.non_finite;
        }
        for h in b.limit_hits {
            match self.limit_hits.iter_mut().find(|x| x.0 == h.0) {
                Some(x) => x.1 += h.1,
                None => self.limit_hits.push(h),
            }
        }
        self
    }
}

/// Checks rows `first..` of a batch (`rows`, `dof` values each): finite
/// values ([`Model::check_q`]) and limits ([`fwdkin::Limits::contains`]).
fn check_block(model: &Model, first: usize, rows: &[f64]) -> RowCheck {
    let dof = model.dof();
    let mut c = RowCheck::default();
    for (i, row) in rows.chunks_exact(dof).enumerate() {
        if !row.iter().all(|x| x.is_finite()) {
            if let Err(e) = model.check_q(row) {
                c.non_finite = Some((first + i, e));
                return c;
            }
        }
        for (v, (&x, var)) in row.iter().zip(model.variables()).enumerate() {
            match var.limits {
                Some(l) if !l.contains(x) => match c.limit_hits.iter_mut().find(|h| h.0 == v) {
                    Some(h) => h.1 += 1,
                    None => c.limit_hits.push((v, 1, first + i, x)),
                },
                _ => {}
            }
        }
    }
    c
}

/// Checks every row of `q` (in parallel for large batches; one pass over
/// the values).
pub fn check_rows(model: &Model, q: &[f64]) -> RowCheck {
    let dof = model.dof();
    if dof == 0 {
        return RowCheck::default();
    }
    let per = CHUNK * 16;
    let mut c = if q.len() <= per * dof {
        check_block(model, 0, q)
    } else {
        let blocks: Vec<RowCheck> = q
            .par_chunks(per * dof)
            .enumerate()
            .map(|(k, rows)| check_block(model, k * per, rows))
            .collect();
        blocks.into_iter().fold(RowCheck::default(), RowCheck::then)
    };
    c.limit_hits.sort_by_key(|h| h.0);
    c
}
