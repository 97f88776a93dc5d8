//! Workspaces: sample joint space within the limits, compute a frame's
//! position for every sample, and measure the reachable set
//! `W = {p(θ) : θ_min ≤ θ ≤ θ_max}`: bounding box, maximum reach, and volume
//! (or, for a planar arm, area) with an error estimate.
//!
//! - Sampling ([`Method`]): uniform random (xoshiro256**), Sobol (Joe–Kuo) or
//!   a regular grid; see [`joint_ranges`] for the ranges.
//! - Positions are computed in fixed chunks of [`CHUNK`] samples on all cores
//!   (feature `parallel`); a sample depends only on its index and the seed,
//!   so the results are byte-identical however many threads run.
//! - Positions stream into an occupancy grid chunk by chunk; nothing is
//!   stored unless an observer keeps it. The measure's method and error are
//!   described in the internal `occupancy` module.
//!
//! ```
//! use fwdkin::workspace::{self, Options};
//! let model = fwdkin::builtin::load("planar2r").unwrap();
//! let options = Options { samples: 20_000, ..Options::default() };
//! let ranges = [workspace::RangeOverride::parse("q1=-3.1416:3.1416").unwrap(),
//!               workspace::RangeOverride::parse("q2=-3.1416:3.1416").unwrap()];
//! let w = workspace::sample(&model, &Options { ranges: ranges.to_vec(), ..options }, None).unwrap();
//! // A full-turn 2R arm with a1 = a2 = 1 reaches the disc of radius 2.
//! assert!((w.max_reach - 2.0).abs() < 1e-3);
//! let area = w.size.area().unwrap();
//! assert!((area - 4.0 * std::f64::consts::PI).abs() < 0.05 * 4.0 * std::f64::consts::PI);
//! ```

pub(crate) mod occupancy;
pub use occupancy::MAX_CELLS;
pub mod plane;
mod sampling;
pub(crate) mod sobol;

pub use sampling::{joint_ranges, range_needed, JointRange, Method, RangeOverride};

use crate::batch::BatchFk;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::pose::Vec3;
use occupancy::{Lattice, SharedGrid};
use sampling::Sampler;
use std::sync::atomic::{AtomicBool, Ordering};

/// Samples per chunk: the unit of parallel work and of random streams.
pub const CHUNK: usize = 4096;
/// Random samples of the pilot pass, which sizes the occupancy grid.
pub const PILOT_SAMPLES: u64 = 32_768;

/// What to sample and how.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The frame whose positions make the workspace (`None`: the first end effector).
    pub frame: Option<String>,
    /// Sampling method.
    pub method: Method,
    /// Number of samples (a grid rounds down to `k^dof`).
    pub samples: u64,
    /// Seed of random and Sobol sampling.
    pub seed: u64,
    /// Ranges that replace or supply joint limits.
    pub ranges: Vec<RangeOverride>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            frame: None,
            method: Method::Random,
            samples: 100_000,
            seed: 0,
            ranges: Vec::new(),
        }
    }
}

/// The size of the workspace: a volume, or an area when all positions lie
/// in one plane.
#[derive(Clone, Debug, PartialEq)]
pub enum Size {
    /// A spatial workspace.
    Volume {
        /// Volume (m³).
        m3: f64,
        /// Error estimate (m³).
        error: f64,
    },
    /// A planar workspace.
    Area {
        /// Area (m²).
        m2: f64,
        /// Error estimate (m²).
        error: f64,
        /// Unit normal of the plane.
        normal: Vec3,
    },
}

impl Size {
    /// The volume, if spatial.
    pub fn volume(&self) -> Option<f64> {
        match self {
            Size::Volume { m3, .. } => Some(*m3),
            Size::Area { .. } => None,
        }
    }
    /// The area, if planar.
    pub fn area(&self) -> Option<f64> {
        match self {
            Size::Area { m2, .. } => Some(*m2),
            Size::Volume { .. } => None,
        }
    }
    /// The error estimate, in m³ or m².
    pub fn error(&self) -> f64 {
        match self {
            Size::Volume { error, .. } | Size::Area { error, .. } => *error,
        }
    }
}

/// The measured workspace.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// The frame measured.
    pub frame: String,
    /// How joint space was sampled.
    pub method: Method,
    /// The seed.
    pub seed: u64,
    /// Samples computed.
    pub samples: u64,
    /// The joint ranges sampled, in `q` order.
    pub ranges: Vec<JointRange>,
    /// Lower corner of the positions' bounding box (world, m).
    pub bbox_min: Vec3,
    /// Upper corner.
    pub bbox_max: Vec3,
    /// Largest distance of a position from the base origin (m).
    pub max_reach: f64,
    /// Volume or area, with its error estimate.
    pub size: Size,
    /// The occupancy grid's cell size per axis (m; the grid's own axes).
    pub cell: Vec3,
    /// Occupied cells.
    pub occupied_cells: u64,
    /// Faces between occupied and empty cells (the voxelized surface).
    pub boundary_faces: u64,
}

/// One chunk of computed samples, as an observer sees it.
#[derive(Clone, Copy, Debug)]
pub struct Chunk<'a> {
    /// Index of the chunk's first sample.
    pub first: u64,
    /// Joint values in structure-of-arrays layout: variable `v` of the
    /// chunk's sample `i` is `q[v * positions.len() + i]`.
    pub q: &'a [f64],
    /// Number of joint variables.
    pub dof: usize,
    /// The frame's position (world) for each sample.
    pub positions: &'a [Vec3],
}

/// Called for each chunk, on whichever thread computed it, in no set order.
pub type Observer<'a> = &'a (dyn Fn(&Chunk<'_>) + Sync);

/// Per-thread scratch: the chunk's buffers.
struct Scratch {
    q: Vec<f64>,
    positions: Vec<Vec3>,
}

/// Positions of one frame for many configurations: the batched FK of
/// [`crate::batch`] (SIMD across configurations), chunk by chunk.
struct PositionKernel<'m> {
    batch: BatchFk<'m>,
}

impl PositionKernel<'_> {
    fn scratch(&self, dof: usize) -> Scratch {
        Scratch {
            q: vec![0.0; CHUNK * dof.max(1)],
            positions: vec![[0.0; 3]; CHUNK],
        }
    }

    /// Computes samples `chunk·CHUNK ..` of `sampler` into the scratch
    /// (`q` in structure-of-arrays layout); returns the first index and count.
    /// A position that is not finite is an error naming the sample.
    fn run(&self, sampler: &Sampler, chunk: u64, s: &mut Scratch) -> Result<(u64, usize)> {
        let first = chunk * CHUNK as u64;
        let n = (sampler.count - first).min(CHUNK as u64) as usize;
        let dof = sampler.dof();
        sampler.fill(chunk, first, n, &mut s.q);
        self.batch
            .positions(&s.q[..n * dof], &mut s.positions[..n])
            .map_err(|e| match e {
                // The batch counts within the chunk; the sample's number is global.
                Error::NotFinite {
                    configuration: Some(c),
                    ..
                } => e.in_configuration(first as usize + c),
                other => other,
            })?;
        Ok((first, n))
    }
}

/// Maps `f` over chunk indices `range` (on all cores with feature
/// `parallel`), results in chunk order.
fn map_chunks<S, T: Send>(
    range: std::ops::Range<u64>,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, u64) -> T + Sync + Send,
) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        range.into_par_iter().map_init(init, f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        let mut s = init();
        range.map(|c| f(&mut s, c)).collect()
    }
}

/// Chunks computed together before their statistics are merged: memory is
/// bounded by one wave (not by the number of samples), and an observer that
/// writes chunks in order needs to hold at most one wave of them.
pub const WAVE_CHUNKS: u64 = 256;

/// What a chunk of the main pass reports.
struct ChunkStats {
    min: Vec3,
    max: Vec3,
    reach2: f64,
    plane_distance: f64,
    outside: Vec<Vec3>,
    coarse_outside: Vec<Vec3>,
}

impl ChunkStats {
    /// Adds a later chunk's statistics to these.
    fn merge(&mut self, s: ChunkStats) {
        for a in 0..3 {
            self.min[a] = self.min[a].min(s.min[a]);
            self.max[a] = self.max[a].max(s.max[a]);
        }
        self.reach2 = self.reach2.max(s.reach2);
        self.plane_distance = self.plane_distance.max(s.plane_distance);
        self.outside.extend(s.outside);
        self.coarse_outside.extend(s.coarse_outside);
    }
}

/// The number of samples [`sample`] computes for `options`: `options.samples`,
/// or for a grid the `k^dof` it rounds down to; errors as [`sample`]'s for
/// the ranges and the method.
pub fn planned_samples(model: &Model, options: &Options) -> Result<u64> {
    let ranges = joint_ranges(model, &options.ranges)?;
    Ok(Sampler::new(options.method, options.samples, options.seed, ranges)?.count)
}

/// Samples the workspace of `model` and measures it; `observer`, if any,
/// sees every chunk of samples (to keep positions, draw a progress bar).
///
/// Memory does not follow `options.samples`: chunks are computed in waves of
/// [`WAVE_CHUNKS`] and merged as they finish, and the occupancy grid has at
/// most [`MAX_CELLS`] cells.
///
/// Errors: unbound parameters, an unknown frame or joint in the options, a
/// joint without limits or range, zero samples, too many joints for Sobol.
pub fn sample(
    model: &Model,
    options: &Options,
    observer: Option<Observer<'_>>,
) -> Result<Workspace> {
    sample_until(model, options, observer, &AtomicBool::new(false))
}

/// [`sample`] that stops between waves once `stop` is set (by a Ctrl-C
/// handler, a deadline), with [`Error::Unsupported`] `"interrupted after N
/// of M samples"`: the observer has then seen exactly the first N samples.
pub fn sample_until(
    model: &Model,
    options: &Options,
    observer: Option<Observer<'_>>,
    stop: &AtomicBool,
) -> Result<Workspace> {
    model.require_numeric()?;
    let frame_index = match &options.frame {
        Some(name) => model.frame_id(name)?,
        None => *model
            .end_effector_frames()
            .first()
            .ok_or(Error::NoEndEffector)?,
    };
    let frame = &model.frames()[frame_index.index()];
    let ranges = joint_ranges(model, &options.ranges)?;
    let sampler = Sampler::new(
        options.method,
        options.samples,
        options.seed,
        ranges.clone(),
    )?;
    if sampler.count == 0 {
        return Err(Error::InvalidArgument {
            argument: "the number of samples".into(),
            reason: "it must be at least 1".into(),
        });
    }
    let kernel = PositionKernel {
        batch: BatchFk::new(model, &[frame_index])?,
    };
    let base = model.base().value.translation;

    // Pilot pass: a few random samples fix the grid's frame, extent and cell size.
    let pilot = sampling::pilot_sampler(&ranges, PILOT_SAMPLES, options.seed)?;
    let dof = sampler.dof();
    let pilot_points: Vec<Vec3> = map_chunks(
        0..pilot.count.div_ceil(CHUNK as u64),
        || kernel.scratch(dof),
        |s, c| {
            let (_, n) = kernel.run(&pilot, c, s)?;
            Ok(s.positions[..n].to_vec())
        },
    )
    .into_iter()
    .collect::<Result<Vec<_>>>()?
    .concat();
    let plane = plane::fit(&pilot_points);
    let (lo, hi) = bbox(&pilot_points);
    let diag = dist(lo, hi);
    if !diag.is_finite() {
        return Err(too_large(&frame.name, lo, hi));
    }
    let tolerance = 1e-9 * diag + 1e-12;
    let mut planar = plane.max_distance <= tolerance;

    loop {
        let lattice = plan_lattice(&pilot_points, &plane, planar, sampler.count);
        let dims = lattice.dims as u32;
        let grid = SharedGrid::new(lattice);
        // The Richardson grid: the first N / 2^d samples on cells twice as large.
        let subset = match options.method {
            Method::Grid => 0,
            _ => sampler.count >> dims,
        };
        let coarse = (subset >= 64)
            .then(|| SharedGrid::new(plan_lattice(&pilot_points, &plane, planar, subset)));
        let wave_stats = |range| {
            map_chunks(
                range,
                || kernel.scratch(dof),
                |s, c| {
                    let (first, n) = kernel.run(&sampler, c, s)?;
                    let positions = &s.positions[..n];
                    if let Some(obs) = observer {
                        obs(&Chunk {
                            first,
                            q: &s.q[..n * dof],
                            dof,
                            positions,
                        });
                    }
                    let (min, max) = bbox(positions);
                    let mut st = ChunkStats {
                        min,
                        max,
                        reach2: 0.0,
                        plane_distance: 0.0,
                        outside: Vec::new(),
                        coarse_outside: Vec::new(),
                    };
                    if let Some(cg) = &coarse {
                        let k = subset.saturating_sub(first).min(n as u64) as usize;
                        for &p in &positions[..k] {
                            if !cg.insert(p) {
                                st.coarse_outside.push(p);
                            }
                        }
                    }
                    for &p in positions {
                        let d = [p[0] - base[0], p[1] - base[1], p[2] - base[2]];
                        st.reach2 = st.reach2.max(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                        if planar {
                            let l = grid.lattice.local(p);
                            st.plane_distance = st.plane_distance.max(l[2].abs());
                        }
                        if !grid.insert(p) {
                            st.outside.push(p);
                        }
                    }
                    Ok::<_, Error>(st)
                },
            )
        };
        let total_chunks = sampler.count.div_ceil(CHUNK as u64);
        let mut merged = ChunkStats {
            min: [f64::INFINITY; 3],
            max: [f64::NEG_INFINITY; 3],
            reach2: 0.0,
            plane_distance: 0.0,
            outside: Vec::new(),
            coarse_outside: Vec::new(),
        };
        let mut wave = 0;
        while wave < total_chunks {
            if stop.load(Ordering::Relaxed) {
                return Err(Error::Interrupted {
                    done: (wave * CHUNK as u64).min(sampler.count),
                    total: sampler.count,
                });
            }
            let end = (wave + WAVE_CHUNKS).min(total_chunks);
            for st in wave_stats(wave..end) {
                merged.merge(st?);
            }
            wave = end;
        }
        if planar && merged.plane_distance > 10.0 * tolerance {
            // The pilot looked planar, the samples are not: measure a volume.
            planar = false;
            continue;
        }
        let ChunkStats {
            min: bbox_min,
            max: bbox_max,
            reach2,
            outside,
            coarse_outside,
            ..
        } = merged;
        let (lattice, bits) = grid.finish(&outside);
        let m = match coarse {
            Some(cg) => {
                let (cl, cb) = cg.finish(&coarse_outside);
                occupancy::measure_extrapolated((&lattice, &bits), (&cl, &cb))
            }
            None => occupancy::measure(&lattice, &bits),
        };
        // A workspace of one point (no moving joint) has no extent at all.
        let degenerate = dist(bbox_min, bbox_max) <= 1e-12;
        let (value, error) = if degenerate {
            (0.0, 0.0)
        } else {
            (m.value, m.error)
        };
        let max_reach = reach2.sqrt();
        if !(dist(bbox_min, bbox_max).is_finite()
            && max_reach.is_finite()
            && value.is_finite()
            && error.is_finite())
        {
            return Err(too_large(&frame.name, bbox_min, bbox_max));
        }
        let size = if planar {
            Size::Area {
                m2: value,
                error,
                normal: plane.normal,
            }
        } else {
            Size::Volume { m3: value, error }
        };
        return Ok(Workspace {
            frame: frame.name.clone(),
            method: options.method,
            seed: options.seed,
            samples: sampler.count,
            ranges,
            bbox_min,
            bbox_max,
            max_reach,
            size,
            cell: lattice.h,
            occupied_cells: m.occupied,
            boundary_faces: m.faces,
        });
    }
}

/// The error for a workspace whose extent, reach or measure does not fit in an f64.
fn too_large(frame: &str, lo: Vec3, hi: Vec3) -> Error {
    let n = crate::error::number;
    Error::not_finite(
        crate::error::Quantity::Workspace,
        frame,
        format!(
            "from [{}, {}, {}] to [{}, {}, {}] m; narrow the joint ranges",
            n(lo[0]),
            n(lo[1]),
            n(lo[2]),
            n(hi[0]),
            n(hi[1]),
            n(hi[2])
        ),
    )
}

/// The grid for `samples` samples: in the pilot's plane if planar, with
/// cells sized from the pilot's own (coarse) occupancy.
fn plan_lattice(pilot: &[Vec3], plane: &plane::Plane, planar: bool, samples: u64) -> Lattice {
    let (origin, axes, dims) = if planar {
        (plane.centroid, [plane.u, plane.w, plane.normal], 2)
    } else {
        (
            [0.0; 3],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            3,
        )
    };
    let probe = Lattice::around(origin, axes, dims, [0.0; 3], [0.0; 3], 1.0);
    let local: Vec<Vec3> = pilot.iter().map(|&p| probe.local(p)).collect();
    let (lo, hi) = bbox(&local);
    let extent = (0..dims)
        .map(|a| hi[a] - lo[a])
        .fold(0.0, f64::max)
        .max(1e-12);
    // Cells of the pilot grid: about 4 pilot samples each if the box were full.
    let box_measure: f64 = (0..dims)
        .map(|a| (hi[a] - lo[a]).max(extent * 1e-3))
        .product();
    let h0 = (box_measure / (pilot.len() as f64 / 4.0)).powf(1.0 / dims as f64);
    let coarse = Lattice::around(origin, axes, dims, lo, hi, h0);
    let occupied = occupancy::grid_from_points(&coarse, pilot).count();
    let estimate = occupied as f64 * coarse.cell_measure();
    let mut h = (estimate * occupancy::SAMPLES_PER_CELL / samples as f64).powf(1.0 / dims as f64);
    // Never finer than a millionth of the extent, never more than MAX_CELLS.
    h = h.max(extent * 1e-6);
    loop {
        let l = Lattice::around(origin, axes, dims, lo, hi, h);
        if l.cells() <= occupancy::MAX_CELLS {
            return l;
        }
        h *= 1.1;
    }
}

fn bbox(points: &[Vec3]) -> (Vec3, Vec3) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    (lo, hi)
}

fn dist(a: Vec3, b: Vec3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
