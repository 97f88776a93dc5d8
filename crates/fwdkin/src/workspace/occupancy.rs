//! Occupancy grids: the volume (or area) of a point cloud's support.
//!
//! Method. The samples are dropped into a grid of cells (voxels, or pixels
//! for a planar workspace) of size `h`, chosen so that each occupied cell
//! expects about [`SAMPLES_PER_CELL`] samples: `h ∝ (V/N)^(1/d)`, so the grid
//! refines as `N` grows and scales with the arm. Then
//! 1. an empty cell whose 2·d face neighbours are all occupied is a sampling
//!    hole, not a hole of the workspace, and counts as occupied;
//! 2. the boundary of the region crosses the cells that have an empty face
//!    neighbour: per unit of boundary with unit normal `n` it crosses
//!    `Σ|n_a|/h^(d-1)` cells, half of each inside on average, and the
//!    voxelized region has exactly as many faces between an occupied and an
//!    empty cell, so `measure = (occupied − faces / 2) · h^d` (unbiased for a
//!    smooth boundary of any orientation, up to `O(h²)` at edges and corners);
//! 3. cells the boundary barely clips are often missed by the samples, which
//!    biases step 2 low by an amount proportional to `h` (at a fixed number
//!    of samples per cell): a second grid with cells about twice as large,
//!    fed the first `N / 2^d` samples, has twice the bias, and Richardson
//!    extrapolation `(r·V_h − V_2h) / (r − 1)` removes it (see
//!    [`measure_extrapolated`]); the error estimate is the size of that
//!    correction. For `--method grid`, whose subsets are not uniform, the
//!    second grid merges the first's cells instead and no extrapolation is made.
//!
//! The grid is aligned with the pilot's bounding box so that its faces fall
//! in the middle of cells (the faces of a Cartesian arm's box are then
//! counted exactly); cells may differ in size per axis. The error of step 2
//! is `O(h)` per unit of surface at worst, and averages out on curved
//! surfaces; it goes to zero as `N → ∞`. Measured on arms with closed-form
//! workspaces (tests/workspace.rs): within 3 % at 2·10^5 samples.

use crate::pose::Vec3;
use std::sync::atomic::{AtomicU64, Ordering};

/// The number of samples each occupied cell expects.
pub const SAMPLES_PER_CELL: f64 = 16.0;
/// Empty cells kept around the pilot's box on each side.
const MARGIN: usize = 2;
/// The largest grid, in cells (16 MiB of bits).
pub const MAX_CELLS: usize = 1 << 27;

/// A regular grid of cells in a local frame: `local = rows of `axes` · (p − origin)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Lattice {
    /// A point of the local frame (its origin) in world coordinates.
    pub origin: Vec3,
    /// Local axes (rows) in world coordinates; for a planar grid the third is the normal.
    pub axes: [Vec3; 3],
    /// Dimension: 3 (voxels) or 2 (pixels in the plane of the first two axes).
    pub dims: usize,
    /// Local coordinate of the lower corner of cell 0 on each axis.
    pub start: Vec3,
    /// Cell size per axis.
    pub h: Vec3,
    /// Cells per axis.
    pub n: [usize; 3],
}

impl Lattice {
    /// A lattice whose cells of about `h` put `lo` and `hi` (local) in the
    /// middle of cells, with a margin.
    pub fn around(
        origin: Vec3,
        axes: [Vec3; 3],
        dims: usize,
        lo: Vec3,
        hi: Vec3,
        h: f64,
    ) -> Lattice {
        let mut start = [0.0; 3];
        let mut hs = [h; 3];
        let mut n = [1; 3];
        for a in 0..dims {
            let extent = hi[a] - lo[a];
            let cells = (extent / h).round().max(0.0) as usize;
            hs[a] = if cells == 0 { h } else { extent / cells as f64 };
            start[a] = lo[a] - (MARGIN as f64 + 0.5) * hs[a];
            n[a] = cells + 1 + 2 * MARGIN;
        }
        Lattice {
            origin,
            axes,
            dims,
            start,
            h: hs,
            n,
        }
    }

    /// Total cells.
    pub fn cells(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }

    /// Volume (or area) of one cell.
    pub fn cell_measure(&self) -> f64 {
        self.h[..self.dims].iter().product()
    }

    /// Local coordinates of a world point.
    #[inline]
    pub fn local(&self, p: Vec3) -> Vec3 {
        let d = [
            p[0] - self.origin[0],
            p[1] - self.origin[1],
            p[2] - self.origin[2],
        ];
        let dot = |a: Vec3| a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
        [dot(self.axes[0]), dot(self.axes[1]), dot(self.axes[2])]
    }

    /// The cell (signed, may lie outside the grid) of a local point.
    #[inline]
    pub fn cell_of(&self, l: Vec3) -> [i64; 3] {
        let mut c = [0i64; 3];
        for a in 0..self.dims {
            c[a] = ((l[a] - self.start[a]) / self.h[a]).floor() as i64;
        }
        c
    }

    /// The same cells, grown by whole cells so that `lo..=hi` (cell indices) fit;
    /// returns the new lattice and the offset of old cell 0 in it.
    fn grown(&self, lo: [i64; 3], hi: [i64; 3]) -> (Lattice, [usize; 3]) {
        let mut l = self.clone();
        let mut off = [0usize; 3];
        for a in 0..self.dims {
            let below = (-lo[a]).max(0) as usize;
            let above = (hi[a] + 1 - self.n[a] as i64).max(0) as usize;
            off[a] = below;
            l.start[a] -= below as f64 * self.h[a];
            l.n[a] += below + above;
        }
        (l, off)
    }
}

/// Bits of occupied cells, x fastest, rows of whole 64-bit words.
#[derive(Clone, Debug)]
pub struct BitGrid {
    n: [usize; 3],
    words_per_row: usize,
    words: Vec<u64>,
}

impl BitGrid {
    fn new(n: [usize; 3]) -> BitGrid {
        let words_per_row = n[0].div_ceil(64);
        BitGrid {
            n,
            words_per_row,
            words: vec![0; words_per_row * n[1] * n[2]],
        }
    }

    #[inline]
    fn index(&self, c: [usize; 3]) -> (usize, u64) {
        let row = c[2] * self.n[1] + c[1];
        (row * self.words_per_row + c[0] / 64, 1u64 << (c[0] % 64))
    }

    fn set(&mut self, c: [usize; 3]) {
        let (i, b) = self.index(c);
        self.words[i] |= b;
    }

    #[cfg(test)]
    fn get(&self, c: [usize; 3]) -> bool {
        let (i, b) = self.index(c);
        self.words[i] & b != 0
    }

    /// Occupied cells.
    pub fn count(&self) -> u64 {
        self.words.iter().map(|w| w.count_ones() as u64).sum()
    }

    /// Every occupied cell.
    fn for_each(&self, mut f: impl FnMut([usize; 3])) {
        for z in 0..self.n[2] {
            for y in 0..self.n[1] {
                let row = (z * self.n[1] + y) * self.words_per_row;
                for wi in 0..self.words_per_row {
                    let mut w = self.words[row + wi];
                    while w != 0 {
                        let b = w.trailing_zeros() as usize;
                        w &= w - 1;
                        f([wi * 64 + b, y, z]);
                    }
                }
            }
        }
    }

    /// The word of face neighbours' bits in each direction for word `wi` of
    /// row `(y, z)`; out-of-grid neighbours are empty (or, along an axis the
    /// grid does not use, `full`).
    fn neighbour_words(&self, wi: usize, y: usize, z: usize, dims: usize) -> [u64; 6] {
        let row = |y: usize, z: usize| (z * self.n[1] + y) * self.words_per_row;
        let here = row(y, z);
        let w = self.words[here + wi];
        let prev = if wi > 0 { self.words[here + wi - 1] } else { 0 };
        let next = if wi + 1 < self.words_per_row {
            self.words[here + wi + 1]
        } else {
            0
        };
        let xm = (w << 1) | (prev >> 63);
        let xp = (w >> 1) | (next << 63);
        let ym = if y > 0 {
            self.words[row(y - 1, z) + wi]
        } else {
            0
        };
        let yp = if y + 1 < self.n[1] {
            self.words[row(y + 1, z) + wi]
        } else {
            0
        };
        let (zm, zp) = if dims < 3 {
            (!0, !0)
        } else {
            (
                if z > 0 {
                    self.words[row(y, z - 1) + wi]
                } else {
                    0
                },
                if z + 1 < self.n[2] {
                    self.words[row(y, z + 1) + wi]
                } else {
                    0
                },
            )
        };
        [xm, xp, ym, yp, zm, zp]
    }

    /// Fills the sampling holes (empty cells with every face neighbour occupied).
    fn fill_holes(&self, dims: usize) -> BitGrid {
        let mut out = self.clone();
        let valid = self.valid_mask();
        for z in 0..self.n[2] {
            for y in 0..self.n[1] {
                for (wi, &mask) in valid.iter().enumerate() {
                    let nb = self.neighbour_words(wi, y, z, dims);
                    let all = nb.iter().fold(!0u64, |a, &b| a & b);
                    let i = (z * self.n[1] + y) * self.words_per_row + wi;
                    out.words[i] |= all & mask;
                }
            }
        }
        out
    }

    /// Per word of a row, the bits that are real cells (not padding).
    fn valid_mask(&self) -> Vec<u64> {
        (0..self.words_per_row)
            .map(|wi| {
                let left = self.n[0].saturating_sub(wi * 64).min(64);
                if left == 64 {
                    !0
                } else {
                    (1u64 << left) - 1
                }
            })
            .collect()
    }

    /// Faces between an occupied and an empty cell (the voxelized surface).
    fn boundary_faces(&self, dims: usize) -> u64 {
        let mut n = 0;
        for z in 0..self.n[2] {
            for y in 0..self.n[1] {
                for wi in 0..self.words_per_row {
                    let nb = self.neighbour_words(wi, y, z, dims);
                    let w = self.words[(z * self.n[1] + y) * self.words_per_row + wi];
                    n += nb
                        .iter()
                        .map(|&b| (w & !b).count_ones() as u64)
                        .sum::<u64>();
                }
            }
        }
        n
    }

    /// The grid of cells twice as large on each used axis.
    fn coarsened(&self, dims: usize) -> BitGrid {
        let mut n = self.n;
        for v in n.iter_mut().take(dims) {
            *v = v.div_ceil(2);
        }
        let mut out = BitGrid::new(n);
        self.for_each(|c| {
            let mut cc = c;
            for v in cc.iter_mut().take(dims) {
                *v /= 2;
            }
            out.set(cc);
        });
        out
    }
}

/// A grid that many threads fill at once (bits only ever go from 0 to 1,
/// so the result does not depend on the order).
pub struct SharedGrid {
    /// The cells' geometry.
    pub lattice: Lattice,
    words_per_row: usize,
    words: Vec<AtomicU64>,
}

impl SharedGrid {
    /// An empty grid on `lattice`.
    pub fn new(lattice: Lattice) -> SharedGrid {
        let words_per_row = lattice.n[0].div_ceil(64);
        let len = words_per_row * lattice.n[1] * lattice.n[2];
        SharedGrid {
            lattice,
            words_per_row,
            words: (0..len).map(|_| AtomicU64::new(0)).collect(),
        }
    }

    /// Marks the cell of world point `p`; returns `false` (and marks nothing)
    /// if it lies outside the grid.
    #[inline]
    pub fn insert(&self, p: Vec3) -> bool {
        let l = &self.lattice;
        let c = l.cell_of(l.local(p));
        if (0..3).any(|a| c[a] < 0 || c[a] >= l.n[a] as i64) {
            return false;
        }
        let (x, y, z) = (c[0] as usize, c[1] as usize, c[2] as usize);
        let i = (z * l.n[1] + y) * self.words_per_row + x / 64;
        let bit = 1u64 << (x % 64);
        let w = &self.words[i];
        // Most samples fall in cells already marked: a load is cheaper than an RMW.
        if w.load(Ordering::Relaxed) & bit == 0 {
            w.fetch_or(bit, Ordering::Relaxed);
        }
        true
    }

    /// The finished grid, with the points that fell outside it added (the
    /// grid grows by whole cells, so the cells already marked keep their place).
    pub fn finish(self, outside: &[Vec3]) -> (Lattice, BitGrid) {
        let words: Vec<u64> = self.words.into_iter().map(AtomicU64::into_inner).collect();
        let mut grid = BitGrid {
            n: self.lattice.n,
            words_per_row: self.words_per_row,
            words,
        };
        if outside.is_empty() {
            return (self.lattice, grid);
        }
        let l = &self.lattice;
        let cells: Vec<[i64; 3]> = outside.iter().map(|&p| l.cell_of(l.local(p))).collect();
        let (mut lo, mut hi) = ([0i64; 3], [0i64; 3]);
        for c in &cells {
            for a in 0..3 {
                lo[a] = lo[a].min(c[a] - MARGIN as i64);
                hi[a] = hi[a].max(c[a] + MARGIN as i64);
            }
        }
        let (grown, off) = l.grown(lo, hi);
        let mut g = BitGrid::new(grown.n);
        grid.for_each(|c| g.set([c[0] + off[0], c[1] + off[1], c[2] + off[2]]));
        for c in cells {
            g.set([
                (c[0] + off[0] as i64) as usize,
                (c[1] + off[1] as i64) as usize,
                (c[2] + off[2] as i64) as usize,
            ]);
        }
        grid = g;
        (grown, grid)
    }
}

/// The measure of an occupancy grid and how it was obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct Measure {
    /// Volume (m³) or area (m²).
    pub value: f64,
    /// Error estimate, same unit.
    pub error: f64,
    /// Occupied cells (holes filled).
    pub occupied: u64,
    /// Faces between occupied and empty cells.
    pub faces: u64,
}

fn corrected(grid: &BitGrid, dims: usize, cell: f64) -> (f64, u64, u64) {
    let filled = grid.fill_holes(dims);
    let occupied = filled.count();
    let faces = filled.boundary_faces(dims);
    (
        (occupied as f64 - faces as f64 / 2.0) * cell,
        occupied,
        faces,
    )
}

/// Measures the occupied region of `grid` alone; the error estimate is the
/// change when its cells are merged two by two along each axis.
pub fn measure(lattice: &Lattice, grid: &BitGrid) -> Measure {
    let cell = lattice.cell_measure();
    let (value, occupied, faces) = corrected(grid, lattice.dims, cell);
    let coarse_cell = cell * (1u64 << lattice.dims) as f64;
    let (coarse, _, _) = corrected(&grid.coarsened(lattice.dims), lattice.dims, coarse_cell);
    Measure {
        value,
        error: (value - coarse).abs(),
        occupied,
        faces,
    }
}

/// Measures with Richardson extrapolation: `fine` holds all `N` samples,
/// `coarse` the first `N / 2^d` of them on cells about twice as large (the
/// same samples per cell). The leading error is proportional to the cell
/// size, so `V = (r·V_fine − V_coarse) / (r − 1)` with `r = h_coarse / h_fine`
/// removes it; the error estimate is the size of that correction.
pub fn measure_extrapolated(fine: (&Lattice, &BitGrid), coarse: (&Lattice, &BitGrid)) -> Measure {
    let dims = fine.0.dims;
    let (vf, occupied, faces) = corrected(fine.1, dims, fine.0.cell_measure());
    let (vc, _, _) = corrected(coarse.1, dims, coarse.0.cell_measure());
    let r = (coarse.0.cell_measure() / fine.0.cell_measure()).powf(1.0 / dims as f64);
    let value = (r * vf - vc) / (r - 1.0);
    Measure {
        value,
        error: (value - vf).abs(),
        occupied,
        faces,
    }
}

/// The cells of a grid as a test or a caller builds it.
pub fn grid_from_points(lattice: &Lattice, points: &[Vec3]) -> BitGrid {
    let shared = SharedGrid::new(lattice.clone());
    let outside: Vec<Vec3> = points
        .iter()
        .copied()
        .filter(|&p| !shared.insert(p))
        .collect();
    let (_, g) = shared.finish(&outside);
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    const AXES: [Vec3; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    #[test]
    fn faces_of_the_box_fall_in_the_middle_of_cells() {
        let l = Lattice::around([0.0; 3], AXES, 3, [0.0; 3], [1.0, 2.0, 0.5], 0.1);
        assert_eq!(l.n, [10 + 5, 20 + 5, 5 + 5]);
        let c = l.cell_of([0.0, 0.0, 0.0]);
        let centre = l.start[0] + (c[0] as f64 + 0.5) * l.h[0];
        assert!(centre.abs() < 1e-12);
    }

    #[test]
    fn a_densely_filled_box_measures_its_volume() {
        // Points on a fine regular grid fill the box [0,1]×[0,2]×[0,0.5].
        let l = Lattice::around([0.0; 3], AXES, 3, [0.0; 3], [1.0, 2.0, 0.5], 0.05);
        let mut pts = Vec::new();
        let k = 80;
        for i in 0..=k {
            for j in 0..=2 * k {
                for m in 0..=k / 2 {
                    pts.push([
                        i as f64 / k as f64,
                        2.0 * j as f64 / (2 * k) as f64,
                        m as f64 / k as f64,
                    ]);
                }
            }
        }
        let g = grid_from_points(&l, &pts);
        let m = measure(&l, &g);
        // 21×41×11 occupied cells, faces mid-cell: the faces are exact, the
        // edge and corner cells lose (21 + 41 + 11 − 1) = 72 cells (0.9 %).
        assert!(
            (m.value - (1.0 - 72.0 * 0.05f64.powi(3))).abs() < 1e-9,
            "{m:?}"
        );
        assert!(m.error >= (m.value - 1.0).abs(), "{m:?}");
    }

    #[test]
    fn sampling_holes_are_filled() {
        let l = Lattice::around([0.0; 3], AXES, 3, [0.0; 3], [0.4, 0.4, 0.4], 0.1);
        let mut pts = Vec::new();
        for i in 0..=4 {
            for j in 0..=4 {
                for k in 0..=4 {
                    if (i, j, k) != (2, 2, 2) {
                        pts.push([i as f64 * 0.1, j as f64 * 0.1, k as f64 * 0.1]);
                    }
                }
            }
        }
        let g = grid_from_points(&l, &pts);
        let m = measure(&l, &g);
        assert_eq!(m.occupied, 125);
        assert_eq!(m.faces, 6 * 25);
    }

    #[test]
    fn points_outside_grow_the_grid_without_moving_cells() {
        let l = Lattice::around([0.0; 3], AXES, 3, [0.0; 3], [1.0, 1.0, 1.0], 0.25);
        let shared = SharedGrid::new(l.clone());
        assert!(shared.insert([0.5, 0.5, 0.5]));
        assert!(!shared.insert([3.0, -2.0, 0.5]));
        let (grown, g) = shared.finish(&[[3.0, -2.0, 0.5]]);
        assert_eq!(g.count(), 2);
        assert!(g.get(
            grown
                .cell_of(grown.local([0.5, 0.5, 0.5]))
                .map(|c| c as usize)
        ));
        assert!(g.get(
            grown
                .cell_of(grown.local([3.0, -2.0, 0.5]))
                .map(|c| c as usize)
        ));
        assert_eq!(grown.h, l.h);
    }

    #[test]
    fn a_filled_disc_measures_its_area_in_two_dimensions() {
        let r = 1.0;
        let l = Lattice::around([0.0; 3], AXES, 2, [-r, -r, 0.0], [r, r, 0.0], 0.02);
        let mut pts = Vec::new();
        let k = 1000;
        for i in 0..=k {
            for j in 0..=k {
                let (x, y) = (
                    -r + 2.0 * r * i as f64 / k as f64,
                    -r + 2.0 * r * j as f64 / k as f64,
                );
                if x * x + y * y <= r * r {
                    pts.push([x, y, 0.0]);
                }
            }
        }
        let g = grid_from_points(&l, &pts);
        let m = measure(&l, &g);
        let exact = std::f64::consts::PI;
        assert!((m.value - exact).abs() < 0.005 * exact, "{m:?}");
        assert!(m.error < 0.02 * exact, "{m:?}");
    }
}
