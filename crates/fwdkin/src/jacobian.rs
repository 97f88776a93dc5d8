//! The geometric Jacobian of a frame, its manipulability, and the analytical
//! Jacobian of a minimal orientation representation.
//!
//! For a frame F with world pose `(R_F, p_F)`, the geometric Jacobian maps
//! joint rates to F's twist: `[ṗ_F; ω_F] = J(q) q̇`, 6 × n, **linear rows
//! first** (`vx, vy, vz, ωx, ωy, ωz`). Which velocity, in which axes, is the
//! [`Reference`], named after what it is, with Pinocchio's names beside:
//!
//! | fwdkin | Pinocchio | linear part | axes |
//! |---|---|---|---|
//! | [`Reference::WorldAligned`] | `LOCAL_WORLD_ALIGNED` | velocity of F's origin | world |
//! | [`Reference::Local`] | `LOCAL` | velocity of F's origin (`diag(R_Fᵀ, R_Fᵀ) J`) | F's own |
//! | [`Reference::Spatial`] | `WORLD` | velocity of the body point at the world origin (`ṗ_F − ω × p_F`) | world |
//!
//! The first is the textbook geometric Jacobian (Siciliano's, Corke's
//! `jacob0`; `fwdkin jacobian` prints it by default).
//!
//! Column of a joint with world axis `z` through the point `p` (Siciliano
//! eq. 3.30), for the rate of its value `v`:
//! revolute / continuous `[z × (p_F − p); z]`, prismatic `[z; 0]`, helical
//! `[z × (p_F − p) + pitch · z; z]`. Its variable's column receives it times
//! `dv/dq`: −1 for a flipped joint, and for a mimic joint the product of the
//! multipliers down to the variable it follows (so a mimic adds to the
//! followed variable's column). Floating joints give one column per
//! variable (`x, y, z` along the joint frame's axes; roll, pitch, yaw about
//! `Rz(yaw)Ry(pitch)x`, `Rz(yaw)y`, `z` of the joint frame); planar joints
//! likewise (`x, y` along the plane's basis, `theta` about the normal).
//! With a ball or free joint, `q` (4 or 7 numbers, a quaternion `w x y z`)
//! has more entries than the joint has velocity DOF: the Jacobian has one
//! column per velocity DOF ([`Model::nv`] columns, named by
//! [`Model::velocity_names`]), MuJoCo's `qvel` convention: a ball joint's
//! three columns are the angular velocity about the child frame's own axes
//! `x, y, z` (`[w × (p_F − p_c); w]` for each axis `w` of the moved child
//! frame `c`), so that `q ⊗ exp(ω dt / 2)` is the quaternion after a step; a
//! free joint has first three columns along the joint frame's axes (for an
//! MJCF free body, the world's) and then those three angular ones.
//! Joints not between the root and F give zero columns. Everything comes
//! from one FK pass; nothing is differentiated numerically.
//!
//! ```
//! use fwdkin::jacobian::Reference;
//! use fwdkin::orientation::Quaternion;
//! let m = fwdkin::load("builtin:puma560").unwrap();
//! let tool = m.frame_id("tool").unwrap();
//! let q = [0.0, 0.5, -0.5, 0.0, 0.3, 0.0];
//! let j = m.jacobian(&q, tool, Reference::WorldAligned).unwrap(); // 6×n, linear rows first
//! let w = j.manipulability(&[0, 1, 2, 3, 4, 5]);          // √det(J Jᵀ)
//! let quat = Quaternion::from_rotation(&m.frame_pose(&q, tool).unwrap().rotation);
//! assert!((w - 0.018809).abs() < 1e-6 && quat.w > 0.0);
//! ```

use crate::dispatch::isa_dispatch;
use crate::error::{Error, Result};
use crate::fk::Data;
use crate::ids::{FrameId, IntoFrameId};
use crate::joint_placement::JointPlacement;
use crate::model::{planar_basis, JointType, Model};
use crate::orientation::{Representation, Rpy, Zyz};
use crate::plan::{Plan, MAX_CHAIN};
use crate::pose::{cross, mat_vec, transpose, Pose, Rotation, Vec3};

/// Which velocity the Jacobian's rows give, in which axes (see the
/// [module docs](crate::jacobian) for Pinocchio's names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reference {
    /// The velocity of the frame's origin and its angular velocity, in
    /// world (base) axes: Pinocchio's `LOCAL_WORLD_ALIGNED`, the textbook
    /// geometric Jacobian.
    WorldAligned,
    /// The same velocities in the frame's own axes: Pinocchio's `LOCAL`.
    Local,
    /// The spatial velocity (twist) in world axes: the linear part is the
    /// velocity of the body point at the world origin, `ṗ_F − ω × p_F`;
    /// Pinocchio's `WORLD`.
    Spatial,
}

impl Reference {
    /// Every reference, in the order of the table in the module docs.
    pub const ALL: [Reference; 3] = [
        Reference::WorldAligned,
        Reference::Local,
        Reference::Spatial,
    ];

    /// Pinocchio's name for it (`LOCAL_WORLD_ALIGNED`, `LOCAL`, `WORLD`).
    #[must_use]
    pub fn pinocchio_name(self) -> &'static str {
        match self {
            Reference::WorldAligned => "LOCAL_WORLD_ALIGNED",
            Reference::Local => "LOCAL",
            Reference::Spatial => "WORLD",
        }
    }
}

/// Row labels of a 6 × n Jacobian, in order.
pub const ROW_LABELS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

/// A 6 × n Jacobian (linear rows first), stored by columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    cols: Vec<[f64; 6]>,
}

impl Jacobian {
    /// A zero 6 × n Jacobian.
    #[must_use]
    pub fn zeros(n: usize) -> Jacobian {
        Jacobian {
            cols: vec![[0.0; 6]; n],
        }
    }

    /// Overwrites the entries with `m`, a 6 × [`Jacobian::ncols`] row-major
    /// block (as [`crate::batch::BatchJacobian::jacobians`] writes one per
    /// configuration); `m` must hold `6 · ncols` values.
    pub fn copy_from_row_major(&mut self, m: &[f64]) {
        let n = self.cols.len();
        for (c, col) in self.cols.iter_mut().enumerate() {
            for (r, x) in col.iter_mut().enumerate() {
                *x = m[r * n + c];
            }
        }
    }

    /// Number of columns: the velocity DOF ([`Model::nv`]; the joint variables unless a ball or free joint takes a quaternion).
    #[must_use]
    pub fn ncols(&self) -> usize {
        self.cols.len()
    }

    /// Entry `(row, col)`.
    #[must_use]
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.cols[col][row]
    }

    /// Column `k`: `[vx, vy, vz, ωx, ωy, ωz]` per unit rate of velocity DOF `k` ([`Model::velocity_names`]).
    #[must_use]
    pub fn column(&self, k: usize) -> [f64; 6] {
        self.cols[k]
    }

    /// The 6 rows, each of length n.
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<f64>> {
        (0..6).map(|r| self.row(r)).collect()
    }

    /// Row `r` (length n).
    #[must_use]
    pub fn row(&self, r: usize) -> Vec<f64> {
        self.cols.iter().map(|c| c[r]).collect()
    }

    /// The rows `rows` (indices into `vx, vy, vz, ωx, ωy, ωz`), row-major.
    #[must_use]
    pub fn select(&self, rows: &[usize]) -> Vec<Vec<f64>> {
        rows.iter().map(|&r| self.row(r)).collect()
    }

    /// Rank of the sub-Jacobian made of `rows` (Gaussian elimination with
    /// complete pivoting; a pivot below `1e-9 ·` the largest entry counts as zero).
    #[must_use]
    pub fn rank(&self, rows: &[usize]) -> usize {
        rank(&self.select(rows), 1e-9)
    }

    /// Manipulability `√det(J Jᵀ)` of the sub-Jacobian made of `rows`
    /// (Yoshikawa). Zero when it has more rows than columns, since `J Jᵀ`
    /// is then singular.
    ///
    /// Computed as the product of the norms of the rows after Gram–Schmidt
    /// orthogonalisation (`J = L Q`, `det(J Jᵀ) = Π l_ii²`), which keeps its
    /// accuracy near singularities, where forming `J Jᵀ` would not.
    #[must_use]
    pub fn manipulability(&self, rows: &[usize]) -> f64 {
        if rows.len() > self.ncols() {
            return 0.0;
        }
        let mut basis: Vec<Vec<f64>> = Vec::with_capacity(rows.len());
        let mut w = 1.0;
        for &r in rows {
            let mut v = self.row(r);
            for _ in 0..2 {
                // Twice: classical re-orthogonalisation.
                for e in &basis {
                    let d: f64 = v.iter().zip(e).map(|(a, b)| a * b).sum();
                    v.iter_mut().zip(e).for_each(|(a, b)| *a -= d * b);
                }
            }
            let n = v.iter().map(|a| a * a).sum::<f64>().sqrt();
            if n == 0.0 {
                return 0.0;
            }
            w *= n;
            basis.push(v.into_iter().map(|a| a / n).collect());
        }
        w
    }

    #[inline(always)]
    fn add(&mut self, k: usize, factor: f64, lin: Vec3, ang: Vec3) {
        let c = &mut self.cols[k];
        for i in 0..3 {
            c[i] += factor * lin[i];
            c[i + 3] += factor * ang[i];
        }
    }
}

/// Rank of a row-major matrix, Gaussian elimination with complete pivoting;
/// pivots below `rel_tol ·` the largest entry count as zero.
#[must_use]
pub fn rank(m: &[Vec<f64>], rel_tol: f64) -> usize {
    pivot_minor(m, rel_tol).0.len()
}

/// The rows and columns of the pivots of Gaussian elimination with complete
/// pivoting on `m`, as many as its numerical rank (pivots below `rel_tol ·`
/// the largest entry count as zero): the rows and columns of a
/// well-conditioned square minor of that size.
#[must_use]
pub fn pivot_minor(m: &[Vec<f64>], rel_tol: f64) -> (Vec<usize>, Vec<usize>) {
    let mut a: Vec<Vec<f64>> = m.to_vec();
    let rows = a.len();
    let cols = a.first().map_or(0, |r| r.len());
    let mut ri: Vec<usize> = (0..rows).collect();
    let mut ci: Vec<usize> = (0..cols).collect();
    let scale = a.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    let tol = rel_tol * scale;
    let mut r = 0;
    while r < rows.min(cols) {
        let (mut pi, mut pj, mut best) = (r, r, 0.0);
        for (i, row) in a.iter().enumerate().skip(r) {
            for (j, v) in row.iter().enumerate().skip(r) {
                if v.abs() > best {
                    (pi, pj, best) = (i, j, v.abs());
                }
            }
        }
        if best <= tol || best == 0.0 {
            break;
        }
        a.swap(r, pi);
        ri.swap(r, pi);
        for row in a.iter_mut() {
            row.swap(r, pj);
        }
        ci.swap(r, pj);
        eliminate_below(&mut a, r);
        r += 1;
    }
    ri.truncate(r);
    ci.truncate(r);
    (ri, ci)
}

/// One step of Gaussian elimination: subtracts multiples of row `k` from the
/// rows below it, zeroing column `k` there.
fn eliminate_below(a: &mut [Vec<f64>], k: usize) {
    let (top, bottom) = a.split_at_mut(k + 1);
    let pivot = &top[k];
    for row in bottom {
        let f = row[k] / pivot[k];
        for (x, p) in row[k..].iter_mut().zip(&pivot[k..]) {
            *x -= f * p;
        }
    }
}

/// Determinant of a square matrix (Gaussian elimination, partial pivoting).
#[must_use]
pub fn det(mut a: Vec<Vec<f64>>) -> f64 {
    let n = a.len();
    let mut d = 1.0;
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
            .expect("non-empty range");
        if a[p][k] == 0.0 {
            return 0.0;
        }
        if p != k {
            a.swap(p, k);
            d = -d;
        }
        d *= a[k][k];
        eliminate_below(&mut a, k);
    }
    d
}

/// The column `(linear, angular)` of a revolute, prismatic or helical joint
/// with unit `axis`, from its child link's world pose `o_m_child` and the
/// frame's origin `pe` (world axes), per unit joint value: `[z × (pe − p); z]`,
/// `[z; 0]`, or `[z × (pe − p) + pitch · z; z]`, with `z = R_child · axis`
/// and `p` the child's origin. The joint's motion turns the child about its
/// axis (which leaves `z` fixed) and moves it along `z` (which `z × ·`
/// cancels), so this is the joint frame's column without composing the
/// joint frame (`world_T_parent · origin`: a pose product per joint saved).
/// One formula for [`Model::jacobian_into`] and
/// [`crate::batch::BatchJacobian`], so that they agree bit for bit.
#[inline(always)]
pub(crate) fn one_dof_column(
    kind: JointType,
    axis: Vec3,
    o_m_child: &Pose,
    pe: Vec3,
) -> (Vec3, Vec3) {
    let z = mat_vec(&o_m_child.rotation, axis);
    let p = o_m_child.translation;
    match kind {
        JointType::Prismatic => (z, [0.0; 3]),
        JointType::Helical { pitch } => {
            let l = cross(z, sub(pe, p));
            (
                [
                    l[0] + pitch * z[0],
                    l[1] + pitch * z[1],
                    l[2] + pitch * z[2],
                ],
                z,
            )
        }
        _ => (cross(z, sub(pe, p)), z),
    }
}

#[inline(always)]
fn col(r: &Rotation, k: usize) -> Vec3 {
    [r[0][k], r[1][k], r[2][k]]
}

#[inline(always)]
fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

impl Model {
    /// The geometric Jacobian of frame `frame` (an id or a name) at `q`; see
    /// the [module docs](crate::jacobian).
    ///
    /// ```
    /// use fwdkin::jacobian::Reference;
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let tool = m.frame_id("tool").unwrap();
    /// let j = m.jacobian(&[0.0, std::f64::consts::FRAC_PI_2], tool, Reference::WorldAligned).unwrap();
    /// // Siciliano (3.41): ∂x/∂θ1 = −a1 s1 − a2 s12 = −1, ∂y/∂θ2 = a2 c12 = 0.
    /// assert!((j.get(0, 0) + 1.0).abs() < 1e-15 && j.get(1, 1).abs() < 1e-15);
    /// assert_eq!(j.get(5, 0), 1.0);
    /// ```
    pub fn jacobian(
        &self,
        q: &[f64],
        frame: impl IntoFrameId,
        reference: Reference,
    ) -> Result<Jacobian> {
        let mut data = self.data();
        let mut j = Jacobian::zeros(self.nv());
        self.jacobian_into(q, frame, reference, &mut data, &mut j)?;
        Ok(j)
    }

    /// As [`Model::jacobian`], writing into reused scratch and output
    /// (allocation-free: `jac` must have [`Model::nv`] columns); returns
    /// `world_T_frame`. A `data` or frame id of another model is an error.
    ///
    /// It computes only the poses it needs: those of the links the frame's
    /// moving joints carry (left in `data.o_m_link`, with the base's; the
    /// other entries are unspecified). After [`Model::forward_kinematics`] at
    /// the same `q`, or to have every pose, call
    /// [`Model::forward_kinematics_jacobian`], which computes both in one pass.
    pub fn jacobian_into(
        &self,
        q: &[f64],
        frame: impl IntoFrameId,
        reference: Reference,
        data: &mut Data,
        jac: &mut Jacobian,
    ) -> Result<Pose> {
        let frame = frame.into_frame_id(self)?;
        self.check_jacobian_buffer(jac)?;
        self.check_data(data)?;
        self.require_numeric()?;
        self.check_q(q)?;
        let f = frame.index();
        // The common case: a chain of 1-DOF joints and joint values far from
        // the range of f64 (so every pose is finite): FK of the frame's
        // chain only, then its columns, in one dispatched call.
        let mut buf = [0u32; MAX_CHAIN];
        if data.plan.surely_finite(q) {
            if let Some(chain) = data.plan.one_dof_chain(f, &mut buf) {
                let o_m_f = chain_jacobian(
                    self,
                    &data.plan,
                    q,
                    chain,
                    f,
                    reference,
                    &mut data.o_m_link,
                    jac,
                );
                self.check_finite_columns(f, jac)?;
                return Ok(o_m_f);
            }
        }
        self.link_poses_unchecked(q, data);
        self.check_finite_links(q, data)?;
        let o_m_f = data.frame(frame)?;
        self.check_finite_frames(std::slice::from_ref(&o_m_f))
            .map_err(|_| {
                Error::not_finite(
                    crate::error::Quantity::FramePose,
                    self.frames[f].name.clone(),
                    "its placement overflowed",
                )
            })?;
        self.jacobian_of_poses(q, f, &o_m_f, reference, data, jac)?;
        Ok(o_m_f)
    }

    /// Forward kinematics and the Jacobian of one frame in one pass: every
    /// link and frame pose into `data` (as [`Model::forward_kinematics`]),
    /// then the geometric Jacobian of `frame` from those poses (as
    /// [`Model::jacobian_into`], same numbers), so the poses are computed
    /// once, not twice as with `forward_kinematics` followed by
    /// `jacobian_into`. Returns `world_T_frame`; allocation-free (`jac` must
    /// have [`Model::nv`] columns).
    ///
    /// ```
    /// use fwdkin::jacobian::{Jacobian, Reference};
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let tool = m.frame_id("tool").unwrap();
    /// let (mut data, mut j) = (m.data(), Jacobian::zeros(m.nv()));
    /// let q = [0.0, std::f64::consts::FRAC_PI_2];
    /// let pose = m.forward_kinematics_jacobian(&q, tool, Reference::WorldAligned, &mut data, &mut j).unwrap();
    /// // The tool at (1, 1); ∂x/∂θ1 = −a1 s1 − a2 s12 = −1 (Siciliano 3.41).
    /// assert!((pose.translation[1] - 1.0).abs() < 1e-12 && (j.get(0, 0) + 1.0).abs() < 1e-12);
    /// assert_eq!(data.o_m_frame[tool.index()], pose);
    /// ```
    pub fn forward_kinematics_jacobian(
        &self,
        q: &[f64],
        frame: impl IntoFrameId,
        reference: Reference,
        data: &mut Data,
        jac: &mut Jacobian,
    ) -> Result<Pose> {
        let frame = frame.into_frame_id(self)?;
        self.check_jacobian_buffer(jac)?;
        self.forward_kinematics(q, data)?;
        let f = frame.index();
        let o_m_f = data.o_m_frame[f];
        let mut buf = [0u32; MAX_CHAIN];
        if let Some(chain) = data.plan.one_dof_chain(f, &mut buf) {
            chain_columns(&data.plan, chain, &o_m_f, reference, &data.o_m_link, jac);
            self.check_finite_columns(f, jac)?;
            return Ok(o_m_f);
        }
        self.jacobian_of_poses(q, f, &o_m_f, reference, data, jac)?;
        Ok(o_m_f)
    }

    /// Of `frames`, the one with the most moving joints between it and the
    /// root (the first of equals; `None` for none; frames of another model
    /// are left out): the frame whose Jacobian
    /// has the most columns to fill. `fwdkin bench` and the Jacobian benches
    /// time the Jacobian of the deepest [`Model::end_effector_frames`].
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let (link1, tool) = (m.frame_id("link1").unwrap(), m.frame_id("tool").unwrap());
    /// assert_eq!(m.deepest_frame(&[link1, tool]), Some(tool));
    /// ```
    #[must_use]
    pub fn deepest_frame(&self, frames: &[FrameId]) -> Option<FrameId> {
        let depth = |f: &FrameId| {
            let Ok(i) = f.checked(&self.lineage, self.frames.len()) else {
                return None;
            };
            let mut link = self.frames[i].link;
            let mut n = 0usize;
            while let Some(j) = self.links[link].parent_joint {
                n += usize::from(self.joints[j].joint_type != JointType::Fixed);
                link = self.joints[j].parent;
            }
            Some(n)
        };
        // `max_by_key` keeps the last of equals: reversed, the first.
        frames
            .iter()
            .rev()
            .filter_map(|f| Some((*f, depth(f)?)))
            .max_by_key(|&(_, n)| n)
            .map(|(f, _)| f)
    }

    fn check_jacobian_buffer(&self, jac: &Jacobian) -> Result<()> {
        if jac.ncols() == self.nv() {
            Ok(())
        } else {
            Err(Error::BufferSize {
                buffer: "Jacobian buffer (columns)",
                expected: format!("the model has {} velocity DOF", self.nv()),
                got: jac.ncols(),
            })
        }
    }

    /// The Jacobian of frame `f` (its world pose `o_m_f`) from the link
    /// poses in `data.o_m_link` at `q` (dispatched, see [`crate::dispatch`]),
    /// then the check that every column is finite.
    fn jacobian_of_poses(
        &self,
        q: &[f64],
        f: usize,
        o_m_f: &Pose,
        reference: Reference,
        data: &Data,
        jac: &mut Jacobian,
    ) -> Result<()> {
        jacobian_columns(self, q, f, o_m_f, reference, &data.o_m_link, jac);
        self.check_finite_columns(f, jac)
    }

    /// A finite pose can still give an infinite column (a lever arm near
    /// the range of f64, a huge mimic multiplier): an error, never a NaN.
    /// Branch-free on the way through (`x − x` is 0 unless `x` is not finite).
    #[inline]
    #[allow(clippy::eq_op)] // `x − x` on purpose: NaN for ±∞ and NaN, else 0
    fn check_finite_columns(&self, f: usize, jac: &Jacobian) -> Result<()> {
        let mut acc = [0.0f64; 6];
        for c in &jac.cols {
            for r in 0..6 {
                acc[r] += c[r] - c[r];
            }
        }
        if acc.iter().all(|&a| a == 0.0) {
            return Ok(());
        }
        let v = jac
            .cols
            .iter()
            .position(|c| c.iter().any(|x| !x.is_finite()))
            .unwrap_or(0);
        Err(Error::not_finite(
            crate::error::Quantity::Jacobian,
            self.frames[f].name.clone(),
            format!("its column of variable '{}'", self.velocity_names()[v]),
        ))
    }

    /// The analytical Jacobian `J_A = T_A(φ)⁻¹ J` of frame `frame` for the
    /// minimal representation `repr` ([`Representation::Rpy`] or
    /// [`Representation::Zyz`]), with `ẋ = [ṗ; φ̇] = J_A q̇`, and φ itself.
    ///
    /// Rows 3..6 hold `φ̇` in the order of the representation (`roll, pitch,
    /// yaw` or `α, β, γ`). At a representation singularity (`T(φ)` not
    /// invertible: pitch = ±π/2, β = 0 or π) this is an error.
    pub fn analytical_jacobian(
        &self,
        q: &[f64],
        frame: impl IntoFrameId,
        repr: Representation,
    ) -> Result<(Jacobian, [f64; 3])> {
        let frame = frame.into_frame_id(self)?;
        let mut data = self.data();
        let mut j = Jacobian::zeros(self.nv());
        let o_m_f = self.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut j)?;
        let r = &o_m_f.rotation;
        let name = &self.frames[frame.index()].name;
        let (t, phi, singular) = match repr {
            Representation::Rpy => {
                let a = Rpy::from_rotation(r);
                (a.rate_matrix(), a.to_array(), a.singular)
            }
            Representation::Zyz => {
                let a = Zyz::from_rotation(r);
                (a.rate_matrix(), a.to_array(), a.singular)
            }
            other => {
                return Err(Error::unsupported(
                    "the analytical Jacobian",
                    format!("defined here for rpy and zyz, not {}", other.name()),
                ))
            }
        };
        let inv = inverse3(&t).filter(|_| !singular).ok_or_else(|| {
            Error::unsupported(
                format!("frame '{name}'"),
                format!(
                    "at a representation singularity of {} ({:?}): T(φ) is not \
                     invertible, so the analytical Jacobian does not exist there",
                    repr.name(),
                    phi
                ),
            )
        })?;
        for c in j.cols.iter_mut() {
            let a = mat_vec(&inv, [c[3], c[4], c[5]]);
            c[3..6].copy_from_slice(&a);
        }
        Ok((j, phi))
    }
}

isa_dispatch! {
    #[allow(clippy::too_many_arguments)]
    fn chain_jacobian(model: &Model, plan: &Plan, q: &[f64], chain: &[u32], f: usize, reference: Reference, o_m_link: &mut [Pose], jac: &mut Jacobian) -> Pose = chain_jacobian_body;
}

isa_dispatch! {
    fn chain_columns(plan: &Plan, chain: &[u32], o_m_f: &Pose, reference: Reference, o_m_link: &[Pose], jac: &mut Jacobian) = chain_columns_body;
}

/// [`Model::jacobian_into`] on a chain of 1-DOF joints ([`Plan::one_dof_chain`]):
/// the poses of the chain's links only (the plan's arithmetic, so the same
/// bits as all links), then the columns; returns `world_T_frame`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn chain_jacobian_body(
    model: &Model,
    plan: &Plan,
    q: &[f64],
    chain: &[u32],
    f: usize,
    reference: Reference,
    o_m_link: &mut [Pose],
    jac: &mut Jacobian,
) -> Pose {
    plan.chain_poses_body(model, q, chain, o_m_link);
    let source = &plan.frames[f];
    let o_m_f = source.x.place(&o_m_link[source.body]);
    chain_columns_body(plan, chain, &o_m_f, reference, o_m_link, jac);
    o_m_f
}

/// The columns of the joints of `chain` (root first) from their child
/// links' poses in `o_m_link`, frame at `o_m_f`: the tree walk's columns,
/// added in its order (frame to root), with the flip and mimic factors and
/// velocity columns resolved in the plan.
#[inline(always)]
fn chain_columns_body(
    plan: &Plan,
    chain: &[u32],
    o_m_f: &Pose,
    reference: Reference,
    o_m_link: &[Pose],
    jac: &mut Jacobian,
) {
    let pe = o_m_f.translation;
    jac.cols.iter_mut().for_each(|c| *c = [0.0; 6]);
    for &s in chain.iter().rev() {
        let c = &plan.columns[s as usize];
        let Some(vel) = c.vel else {
            continue;
        };
        let o_m_child = &o_m_link[plan.steps[s as usize].child];
        let (lin, ang) = one_dof_column(c.kind, c.axis, o_m_child, pe);
        jac.add(vel, c.factor, lin, ang);
    }
    apply_reference(reference, o_m_f, jac);
}

isa_dispatch! {
    fn jacobian_columns(model: &Model, q: &[f64], f: usize, o_m_f: &Pose, reference: Reference, o_m_link: &[Pose], jac: &mut Jacobian) = jacobian_columns_body;
}

/// The columns of [`Model::jacobian_into`] from the link poses `o_m_link`
/// at `q`, frame `f` at `o_m_f`: the joints from the frame to the root.
#[inline(always)]
fn jacobian_columns_body(
    model: &Model,
    q: &[f64],
    f: usize,
    o_m_f: &Pose,
    reference: Reference,
    o_m_link: &[Pose],
    jac: &mut Jacobian,
) {
    let pe = o_m_f.translation;
    jac.cols.iter_mut().for_each(|c| *c = [0.0; 6]);
    let mut link = model.frames[f].link;
    while let Some(j) = model.links[link].parent_joint {
        let joint = &model.joints[j];
        link = joint.parent;
        if joint.joint_type == JointType::Fixed {
            continue;
        }
        // The variable this joint's value derives from, and dv/dq.
        let mut factor = if joint.flip { -1.0 } else { 1.0 };
        let mut root = j;
        while let Some(m) = model.joints[root].mimic {
            factor *= m.multiplier;
            root = m.joint;
        }
        let (Some(var), Some(vel)) = (model.joints[root].variable, model.joints[root].velocity)
        else {
            continue;
        };
        match joint.joint_type {
            JointType::Fixed => {}
            JointType::Revolute
            | JointType::Continuous
            | JointType::Prismatic
            | JointType::Helical { .. } => {
                // The child's pose has the joint frame's axis and (but for
                // a helical or prismatic joint's travel along the axis,
                // which the column does not see) its origin.
                let (lin, ang) =
                    one_dof_column(joint.joint_type, joint.axis, &o_m_link[joint.child], pe);
                jac.add(vel, factor, lin, ang);
            }
            JointType::Floating => {
                let r0 = JointPlacement::of(joint, o_m_link).world_T_joint;
                let pc = o_m_link[joint.child].translation;
                let (pitch, yaw) = (q[var + 4], q[var + 5]);
                for k in 0..3 {
                    jac.add(vel + k, 1.0, col(&r0.rotation, k), [0.0; 3]);
                }
                let r_yaw = (r0 * Pose::rot_axis([0.0, 0.0, 1.0], yaw)).rotation;
                let r_pitch =
                    (Pose::from_rotation(r_yaw) * Pose::rot_axis([0.0, 1.0, 0.0], pitch)).rotation;
                let axes = [col(&r_pitch, 0), col(&r_yaw, 1), col(&r0.rotation, 2)];
                for (k, w) in axes.into_iter().enumerate() {
                    jac.add(vel + 3 + k, 1.0, cross(w, sub(pe, pc)), w);
                }
            }
            JointType::Ball | JointType::Free => {
                // MuJoCo's qvel: a free joint's linear velocity along the
                // joint frame's axes, then (both kinds) the angular
                // velocity in the moving (child) frame's axes.
                let o_m_c = o_m_link[joint.child];
                let mut k0 = vel;
                if joint.joint_type == JointType::Free {
                    let r0 = JointPlacement::of(joint, o_m_link).world_T_joint.rotation;
                    for k in 0..3 {
                        jac.add(vel + k, 1.0, col(&r0, k), [0.0; 3]);
                    }
                    k0 += 3;
                }
                let arm = sub(pe, o_m_c.translation);
                for k in 0..3 {
                    let w = col(&o_m_c.rotation, k);
                    jac.add(k0 + k, 1.0, cross(w, arm), w);
                }
            }
            JointType::Planar => {
                let r0 = JointPlacement::of(joint, o_m_link).world_T_joint.rotation;
                let pc = o_m_link[joint.child].translation;
                let (u, w) = planar_basis(joint.axis);
                jac.add(vel, 1.0, mat_vec(&r0, u), [0.0; 3]);
                jac.add(vel + 1, 1.0, mat_vec(&r0, w), [0.0; 3]);
                let z = mat_vec(&r0, joint.axis);
                jac.add(vel + 2, 1.0, cross(z, sub(pe, pc)), z);
            }
        }
    }
    apply_reference(reference, o_m_f, jac);
}

/// World-aligned columns to `reference`'s, frame at `o_m_f`.
#[inline(always)]
fn apply_reference(reference: Reference, o_m_f: &Pose, jac: &mut Jacobian) {
    let pe = o_m_f.translation;
    match reference {
        Reference::WorldAligned => {}
        Reference::Local => {
            let rt = transpose(&o_m_f.rotation);
            for c in jac.cols.iter_mut() {
                let l = mat_vec(&rt, [c[0], c[1], c[2]]);
                let a = mat_vec(&rt, [c[3], c[4], c[5]]);
                *c = [l[0], l[1], l[2], a[0], a[1], a[2]];
            }
        }
        Reference::Spatial => {
            // v_O = v_F + ω × (O − p_F) = v_F − ω × p_F.
            for c in jac.cols.iter_mut() {
                let w = cross([c[3], c[4], c[5]], pe);
                c[0] -= w[0];
                c[1] -= w[1];
                c[2] -= w[2];
            }
        }
    }
}

/// Inverse of a 3×3 matrix, `None` when `|det| < 1e-12`.
fn inverse3(m: &Rotation) -> Option<Rotation> {
    let c0 = col(m, 0);
    let c1 = col(m, 1);
    let c2 = col(m, 2);
    let d = crate::pose::dot(c0, cross(c1, c2));
    if d.abs() < 1e-12 {
        return None;
    }
    // Rows of the inverse are the cross products of the columns / det.
    let r0 = cross(c1, c2);
    let r1 = cross(c2, c0);
    let r2 = cross(c0, c1);
    Some([r0, r1, r2].map(|r| r.map(|v| v / d)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rank_of_parallel_columns_drops() {
        let m = vec![vec![1.0, 2.0, 0.0], vec![0.5, 1.0, 0.0]];
        assert_eq!(rank(&m, 1e-9), 1);
        assert_eq!(rank(&[vec![1.0, 0.0], vec![0.0, 1e-3]], 1e-9), 2);
        assert_eq!(rank(&[vec![0.0; 3]], 1e-9), 0);
    }

    #[test]
    fn determinant_and_inverse() {
        assert!((det(vec![vec![2.0, 1.0], vec![1.0, 3.0]]) - 5.0).abs() < 1e-15);
        assert_eq!(
            pivot_minor(&[vec![0.0, 2.0], vec![0.0, 1.0]], 1e-9),
            (vec![0], vec![1])
        );
        let m = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 2.0]];
        let i = inverse3(&m).unwrap();
        let p = crate::pose::mat_mul(&m, &i);
        assert!(p
            .iter()
            .flatten()
            .zip(crate::pose::IDENTITY_ROTATION.iter().flatten())
            .all(|(a, b)| (a - b).abs() < 1e-15));
        assert!(inverse3(&[[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).is_none());
    }

    #[test]
    fn manipulability_keeps_its_accuracy_next_to_a_singularity() {
        // Forming det(J Jᵀ) = sin²θ2 ≈ 1e-20 drowns it in rounding (~1e-15,
        // so w would be off by ~3e-8); the orthogonalised rows keep w to the
        // ~1e-16 absolute accuracy of J's entries.
        let m = crate::load("builtin:planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let j = m
            .jacobian(&[0.7, 1e-10], tool, Reference::WorldAligned)
            .unwrap();
        let w = j.manipulability(&[0, 1]);
        assert!((w - 1e-10).abs() < 1e-15, "{w:e}");
    }

    /// Pinocchio's WORLD (spatial) Jacobian of the planar 2R, a1 = a2 = 1,
    /// worked by hand: joint 1 turns about z through the origin, so its
    /// column has no linear part; joint 2 turns about z through
    /// p2 = (c1, s1, 0), so its linear part is −z × p2 = (s1, −c1, 0).
    #[test]
    fn spatial_jacobian_of_planar_2r_is_the_closed_form() {
        let m = crate::load("builtin:planar2r").unwrap();
        let (q1, q2) = (0.7f64, -0.4f64);
        let j = m.jacobian(&[q1, q2], "tool", Reference::Spatial).unwrap();
        let want = [
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [q1.sin(), -q1.cos(), 0.0, 0.0, 0.0, 1.0],
        ];
        for (k, w) in want.iter().enumerate() {
            for (got, want) in j.column(k).iter().zip(w) {
                assert!((got - want).abs() < 1e-15, "{:?}", j.column(k));
            }
        }
        // LOCAL: DH frame 2's x axis is along the last link, so joint 2's
        // linear velocity (a2 = 1 m arm) is 1 m/s along its y, ω along its z.
        let l = m.jacobian(&[q1, q2], "link2", Reference::Local).unwrap();
        for (got, want) in l.column(1).iter().zip([0.0, 1.0, 0.0, 0.0, 0.0, 1.0]) {
            assert!((got - want).abs() < 1e-12, "{:?}", l.column(1));
        }
        assert_eq!(Reference::Spatial.pinocchio_name(), "WORLD");
    }

    #[test]
    fn planar_2r_manipulability_is_a1_a2_abs_sin_theta2() {
        let m = crate::load("builtin:planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        for q2 in [0.3, -1.2, 2.5] {
            let j = m
                .jacobian(&[0.7, q2], tool, Reference::WorldAligned)
                .unwrap();
            let w = j.manipulability(&[0, 1]);
            assert!(
                (w - q2.sin().abs()).abs() < 1e-14,
                "{w} vs {}",
                q2.sin().abs()
            );
            assert_eq!(j.manipulability(&[0, 1, 2, 3, 4, 5]), 0.0);
        }
    }
}
