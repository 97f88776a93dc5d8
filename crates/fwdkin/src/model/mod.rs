//! The kinematic model: a tree of links joined by joints, with named frames.
//!
//! Every front end (DH, modified DH, POE, screw axes, ETS, URDF) compiles into
//! a [`Model`]; every back end (FK, batches, Jacobians, workspaces, symbolic
//! FK, export) reads only a `Model`. A model is immutable once built, so
//! many threads can share one; the scratch space of a computation lives in
//! [`crate::Data`].
//!
//! Conventions:
//! - links are stored in topological order: link 0 is the root, and joint
//!   `j` is the parent joint of link `j + 1` (`joints.len() == links.len() - 1`);
//! - `world_T_root = base`, and for joint `j` with parent link `P` and child `C`:
//!   `world_T_C = world_T_P · origin · motion(q)`;
//! - the joint variables `q` are in the order the front end declared the
//!   moving, non-mimic joints (for a URDF, file order), which need not be the
//!   topological order.

use crate::diagnostic::Diagnostic;
use crate::elementary::ConstTransform;
use crate::error::{Error, ModelError, Result};
use crate::expr::Params;
use crate::ids::{FrameId, IntoFrameId, JointId, Lineage, LinkId, Rev, VarId};
use crate::pose::{norm, Pose, Vec3};
mod builder;
mod index;
mod tree;
pub(crate) use builder::mimic_affine;
pub use builder::{JointSpec, JointStart, ModelBuilder};
use index::NameIndex;

/// The kind of motion a joint allows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointType {
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis, no limits.
    Continuous,
    /// Translation along the axis.
    Prismatic,
    /// No motion.
    Fixed,
    /// Rotation about the axis by `v` and translation along it by `pitch · v`
    /// (a screw joint, as a Lynch & Park screw axis with non-zero pitch).
    Helical {
        /// Translation per radian.
        pitch: f64,
    },
    /// Six variables `x, y, z, roll, pitch, yaw`: `Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll)`.
    Floating,
    /// Three variables `x, y, theta`: translation in the plane normal to the
    /// axis, then rotation about it (see [`planar_basis`]).
    Planar,
    /// A ball (spherical) joint, MuJoCo's `ball`: four entries of `q`, a
    /// quaternion `(w, x, y, z)` (normalised before use; a zero one is an
    /// error), three velocity DOF (angular velocity in the moving frame, see
    /// [`crate::jacobian`]). The rotation is about the joint frame's origin.
    Ball,
    /// A free joint, MuJoCo's `free`: seven entries of `q`, the position
    /// `x, y, z` then the quaternion `(w, x, y, z)` of the child in the joint
    /// frame; six velocity DOF (linear velocity in the joint frame's axes,
    /// angular velocity in the moving frame, as MuJoCo's `qvel`).
    Free,
}

impl JointType {
    /// How many entries of `q` this joint has when it is not a mimic (its
    /// `nq`: 4 for a ball joint, 7 for a free one; see [`JointType::nv`]).
    #[must_use]
    pub fn dof(self) -> usize {
        match self {
            JointType::Fixed => 0,
            JointType::Floating => 6,
            JointType::Planar => 3,
            JointType::Ball => 4,
            JointType::Free => 7,
            _ => 1,
        }
    }

    /// How many velocity degrees of freedom (Jacobian columns) this joint
    /// has: as [`JointType::dof`] except 3 for a ball joint and 6 for a free one.
    #[must_use]
    pub fn nv(self) -> usize {
        match self {
            JointType::Ball => 3,
            JointType::Free => 6,
            t => t.dof(),
        }
    }

    /// Whether part of this joint's `q` is a unit quaternion (ball, free),
    /// so that `q` has more entries than the joint has velocity DOF.
    pub fn has_quaternion(self) -> bool {
        matches!(self, JointType::Ball | JointType::Free)
    }

    /// The name used in model files and URDF (`revolute`, `prismatic`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            JointType::Revolute => "revolute",
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
            JointType::Fixed => "fixed",
            JointType::Helical { .. } => "helical",
            JointType::Floating => "floating",
            JointType::Planar => "planar",
            JointType::Ball => "ball",
            JointType::Free => "free",
        }
    }

    /// Whether the (single) variable is an angle.
    #[must_use]
    pub fn is_angular(self) -> bool {
        matches!(
            self,
            JointType::Revolute | JointType::Continuous | JointType::Helical { .. }
        )
    }
}

/// Limits on a joint variable, `lower ≤ q ≤ upper`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower limit.
    pub lower: f64,
    /// Upper limit.
    pub upper: f64,
}

impl Limits {
    /// Whether `q` lies within the limits (inclusive, with a 1e-12 slack).
    #[must_use]
    pub fn contains(&self, q: f64) -> bool {
        q >= self.lower - 1e-12 && q <= self.upper + 1e-12
    }
}

/// A joint that follows another: `q = multiplier · q_followed + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// Index of the followed joint in [`Model::joints`] (see [`Mimic::joint`]).
    pub(crate) joint: usize,
    /// Multiplier.
    pub multiplier: f64,
    /// Offset.
    pub offset: f64,
    /// The revision it entered the model with (see [`Mimic::joint`]).
    pub(crate) rev: Rev,
}

impl Mimic {
    /// The joint this one follows.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// // planar2r has no mimic joints: every joint moves on its own.
    /// assert!(m.joints().iter().all(|j| j.mimic.is_none()));
    /// ```
    #[inline]
    #[must_use]
    pub fn joint(&self) -> JointId {
        JointId::new(self.joint, self.rev.0)
    }
}

/// Data that other tools keep on a joint (URDF `<limit>` effort and velocity,
/// `<dynamics>`, `<calibration>`, `<safety_controller>`). Kinematics ignores it.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct JointExtras {
    /// `<limit effort>`.
    pub effort: Option<f64>,
    /// `<limit velocity>`.
    pub velocity: Option<f64>,
    /// `<dynamics damping>`.
    pub damping: Option<f64>,
    /// `<dynamics friction>`.
    pub friction: Option<f64>,
    /// `<calibration rising>`.
    pub calibration_rising: Option<f64>,
    /// `<calibration falling>`.
    pub calibration_falling: Option<f64>,
    /// `<safety_controller soft_lower_limit>`.
    pub soft_lower_limit: Option<f64>,
    /// `<safety_controller soft_upper_limit>`.
    pub soft_upper_limit: Option<f64>,
    /// `<safety_controller k_position>`.
    pub k_position: Option<f64>,
    /// `<safety_controller k_velocity>`.
    pub k_velocity: Option<f64>,
}

/// A joint's [`JointExtras`], kept only when it has any and shared between
/// joints that have the same (the joints of a URDF often repeat their
/// `<limit effort velocity>`): 8 bytes on a joint instead of 160. It reads
/// and writes as a `JointExtras` (`joint.extras.effort`).
///
/// ```
/// use fwdkin::model::{JointExtras, SharedExtras};
/// let mut a = SharedExtras::from(JointExtras { effort: Some(1.0), ..Default::default() });
/// let b = a.clone();
/// a.velocity = Some(2.0); // copied on write: `b` keeps its own
/// assert_eq!((a.effort, a.velocity), (Some(1.0), Some(2.0)));
/// assert_eq!((b.effort, b.velocity), (Some(1.0), None));
/// assert_eq!(SharedExtras::default().damping, None);
/// ```
#[derive(Clone, Default)]
pub struct SharedExtras(Option<std::sync::Arc<JointExtras>>);

/// What a joint without extras reads.
static NO_EXTRAS: JointExtras = JointExtras {
    effort: None,
    velocity: None,
    damping: None,
    friction: None,
    calibration_rising: None,
    calibration_falling: None,
    soft_lower_limit: None,
    soft_upper_limit: None,
    k_position: None,
    k_velocity: None,
};

impl SharedExtras {
    /// These extras, sharing `other`'s storage when they are the same.
    #[must_use]
    pub fn shared_with(self, other: &SharedExtras) -> SharedExtras {
        if *self == **other {
            other.clone()
        } else {
            self
        }
    }
}

impl std::ops::Deref for SharedExtras {
    type Target = JointExtras;
    fn deref(&self) -> &JointExtras {
        self.0.as_deref().unwrap_or(&NO_EXTRAS)
    }
}

impl std::ops::DerefMut for SharedExtras {
    fn deref_mut(&mut self) -> &mut JointExtras {
        std::sync::Arc::make_mut(self.0.get_or_insert_with(Default::default))
    }
}

impl From<JointExtras> for SharedExtras {
    fn from(x: JointExtras) -> Self {
        SharedExtras((x != NO_EXTRAS).then(|| std::sync::Arc::new(x)))
    }
}

impl PartialEq for SharedExtras {
    fn eq(&self, other: &SharedExtras) -> bool {
        **self == **other
    }
}

impl std::fmt::Debug for SharedExtras {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        (**self).fmt(f)
    }
}

/// A joint: how a child link moves relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Unique name.
    pub name: String,
    /// Kind of motion.
    pub joint_type: JointType,
    /// Parent link index (see [`Joint::parent`]).
    pub(crate) parent: usize,
    /// Child link index, always `index + 1` (see [`Joint::child`]).
    pub(crate) child: usize,
    /// `parent_T_joint` at zero motion.
    pub origin: ConstTransform,
    /// Unit axis in the joint frame (ignored for fixed and floating joints).
    pub axis: Vec3,
    /// Limits on the joint variable (single-variable joints).
    pub limits: Option<Limits>,
    /// Added to the (possibly flipped) variable: `v = (flip ? −q : q) + offset`.
    pub offset: f64,
    /// Negate the joint variable (as Corke's toolbox `flip`).
    pub flip: bool,
    /// The joint this one follows, if any; a mimic joint has no variable of its own.
    pub mimic: Option<Mimic>,
    /// Index in `q` of this joint's first variable (see [`Joint::variable`]).
    pub(crate) variable: Option<usize>,
    /// Index of this joint's first velocity DOF (see [`Joint::velocity`]).
    pub(crate) velocity: Option<usize>,
    /// Data kept for other tools.
    pub extras: SharedExtras,
    /// The revision it entered the model with: what its ids carry.
    pub(crate) rev: Rev,
}

impl Joint {
    /// The link this joint hangs from.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let elbow = m.joint(m.joint_id("q2").unwrap()).unwrap();
    /// assert_eq!(m.link(elbow.parent()).unwrap().name, "link1");
    /// assert_eq!(m.link(elbow.child()).unwrap().name, "link2");
    /// ```
    #[inline]
    #[must_use]
    pub fn parent(&self) -> LinkId {
        LinkId::new(self.parent, self.rev.0)
    }

    /// The link this joint moves (the next link in [`Model::links`] order).
    #[inline]
    #[must_use]
    pub fn child(&self) -> LinkId {
        LinkId::new(self.child, self.rev.0)
    }

    /// This joint's first variable, its first entry of `q` (`None` for
    /// fixed and mimic joints); a joint with several variables (floating,
    /// planar, ball, free) has its others right after it.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let elbow = m.joint(m.joint_id("q2").unwrap()).unwrap();
    /// let v = elbow.variable().unwrap();
    /// assert_eq!(m.variable(v).unwrap().name, "q2");
    /// ```
    #[inline]
    #[must_use]
    pub fn variable(&self) -> Option<VarId> {
        self.variable.map(|v| VarId::new(v, self.rev.0))
    }

    /// This joint's first velocity DOF, its first Jacobian column (`None`
    /// for fixed and mimic joints). A column, not an entry of `q`: it
    /// differs from [`Joint::variable`]'s index after a ball or free joint
    /// (four and seven entries of `q`, three and six columns).
    #[inline]
    #[must_use]
    pub fn velocity(&self) -> Option<usize> {
        self.velocity
    }

    /// This joint's quaternion (its `w`; `x, y, z` follow in `q`): the
    /// first variable of a ball joint, the fourth of a free one. `None`
    /// for other joints and for a joint without variables.
    #[must_use]
    pub fn quaternion_at(&self) -> Option<VarId> {
        self.quaternion_slot().map(|v| VarId::new(v, self.rev.0))
    }

    /// The index in `q` of [`Joint::quaternion_at`].
    #[must_use]
    pub(crate) fn quaternion_slot(&self) -> Option<usize> {
        let v = self.variable?;
        match self.joint_type {
            JointType::Ball => Some(v),
            JointType::Free => Some(v + 3),
            _ => None,
        }
    }

    /// The joint's motion for its (already resolved) variable values.
    ///
    /// `values` holds [`JointType::dof`] numbers, before flip and offset.
    #[must_use]
    pub fn motion(&self, values: &[f64]) -> Pose {
        let v = |i: usize| {
            let q = values[i];
            if i == 0 {
                (if self.flip { -q } else { q }) + self.offset
            } else {
                q
            }
        };
        let a = self.axis;
        match self.joint_type {
            JointType::Fixed => Pose::IDENTITY,
            JointType::Revolute | JointType::Continuous => Pose::rot_axis(a, v(0)),
            JointType::Prismatic => {
                let d = v(0);
                Pose::trans(a[0] * d, a[1] * d, a[2] * d)
            }
            JointType::Helical { pitch } => {
                let t = v(0);
                let mut p = Pose::rot_axis(a, t);
                p.translation = [a[0] * pitch * t, a[1] * pitch * t, a[2] * pitch * t];
                p
            }
            JointType::Floating => {
                let mut p = Pose::from_rpy(values[3], values[4], values[5]);
                p.translation = [values[0], values[1], values[2]];
                p
            }
            JointType::Ball => Pose::from_rotation(quaternion_rotation(&values[0..4])),
            JointType::Free => {
                let mut p = Pose::from_rotation(quaternion_rotation(&values[3..7]));
                p.translation = [values[0], values[1], values[2]];
                p
            }
            JointType::Planar => {
                let (u, w) = planar_basis(a);
                let (x, y) = (values[0], values[1]);
                let mut p = Pose::rot_axis(a, values[2]);
                p.translation = [
                    x * u[0] + y * w[0],
                    x * u[1] + y * w[1],
                    x * u[2] + y * w[2],
                ];
                p
            }
        }
    }
}

/// The rotation of the quaternion `[w, x, y, z]`, normalised first (as
/// MuJoCo's `mj_kinematics` does with a ball or free joint's `qpos`).
/// Scaled by its largest component first, so that tiny or huge (but
/// non-zero, finite) quaternions normalise exactly; a zero one gives NaN,
/// which [`Model::check_q`] refuses first.
#[must_use]
pub fn quaternion_rotation(q: &[f64]) -> crate::pose::Rotation {
    let m = q[..4].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    crate::orientation::Quaternion {
        w: q[0] / m,
        x: q[1] / m,
        y: q[2] / m,
        z: q[3] / m,
    }
    .to_rotation()
}

/// The in-plane directions `(u, w)` of a planar joint with unit normal `n`:
/// `u` is the coordinate axis least aligned with `n` (x first on a tie), made
/// orthogonal to `n`; `w = n × u`. For `n = z` this is `(x, y)`.
#[must_use]
pub fn planar_basis(n: Vec3) -> (Vec3, Vec3) {
    let mut k = 0;
    for i in 1..3 {
        if n[i].abs() < n[k].abs() - 1e-12 {
            k = i;
        }
    }
    let mut u = [0.0; 3];
    u[k] = 1.0;
    let d = crate::pose::dot(u, n);
    let u = [u[0] - d * n[0], u[1] - d * n[1], u[2] - d * n[2]];
    let l = norm(u);
    let u = [u[0] / l, u[1] / l, u[2] / l];
    (u, crate::pose::cross(n, u))
}

/// Mass properties of a link (URDF `<inertial>`).
#[derive(Clone, Debug, PartialEq)]
pub struct Inertial {
    /// `link_T_com`.
    pub origin: Pose,
    /// Mass (kg).
    pub mass: f64,
    /// `[ixx, ixy, ixz, iyy, iyz, izz]` about the centre of mass, in the `origin` frame.
    pub inertia: [f64; 6],
}

/// A geometric shape (URDF `<geometry>`), kept as data.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A box with its side lengths.
    Box {
        /// Side lengths.
        size: Vec3,
    },
    /// A cylinder along z.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length.
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A mesh file, its path kept exactly as written (`package://...`), never resolved.
    Mesh {
        /// The file name as written.
        filename: String,
        /// Scale factors.
        scale: Vec3,
    },
}

/// The look of a visual element (URDF `<material>`), kept for viewers.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Material {
    /// Its `name`, if any (a URDF visual may refer to a robot-level material by name).
    pub name: Option<String>,
    /// Red, green, blue, alpha in [0, 1], from `<color rgba>` (or the named material's).
    pub rgba: Option<[f64; 4]>,
    /// A texture file name as written (`package://...`), never resolved.
    pub texture: Option<String>,
}

/// A visual or collision element of a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// Its `name` attribute, if any.
    pub name: Option<String>,
    /// `link_T_geometry`.
    pub origin: Pose,
    /// The shape.
    pub shape: Shape,
    /// Its material (visual elements only).
    pub material: Option<Material>,
}

/// A rigid body of the tree.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Link {
    /// Unique name.
    pub name: String,
    /// The joint whose child this link is (see [`Link::parent_joint`]).
    pub(crate) parent_joint: Option<usize>,
    /// Mass properties, if known.
    pub inertial: Option<Box<Inertial>>,
    /// Visual elements.
    pub visuals: Vec<Geometry>,
    /// Collision elements.
    pub collisions: Vec<Geometry>,
    /// The revision it entered the model with: what its ids carry.
    pub(crate) rev: Rev,
}

impl Link {
    /// A link called `name` with no mass properties and no geometry (set
    /// [`Link::inertial`], [`Link::visuals`], [`Link::collisions`] after),
    /// for [`ModelBuilder::add_link`].
    ///
    /// ```
    /// let base = fwdkin::Link::new("base");
    /// let mut b = fwdkin::ModelBuilder::new("one");
    /// b.add_link(base, true);
    /// let m = b.build().unwrap();
    /// assert_eq!(m.links()[0].name, "base");
    /// assert_eq!(m.links()[0].parent_joint(), None);
    /// ```
    #[must_use]
    pub fn new(name: impl Into<String>) -> Link {
        Link {
            name: name.into(),
            ..Default::default()
        }
    }

    /// The joint whose child this link is (`None` for the root).
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let link2 = m.link(m.link_id("link2").unwrap()).unwrap();
    /// let j = link2.parent_joint().unwrap();
    /// assert_eq!(m.joint(j).unwrap().name, "q2");
    /// ```
    #[inline]
    #[must_use]
    pub fn parent_joint(&self) -> Option<JointId> {
        self.parent_joint.map(|j| JointId::new(j, self.rev.0))
    }
}

/// A named frame fixed to a link: `link_T_frame = placement`.
///
/// Link frames (placement identity), DH frames, the tool and user frames
/// (a TCP, a camera) are all frames.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Unique name.
    pub name: String,
    /// The link it is fixed to (see [`Frame::link`]).
    pub(crate) link: usize,
    /// `link_T_frame`.
    pub placement: ConstTransform,
    /// The revision it entered the model with: what its ids carry.
    pub(crate) rev: Rev,
}

impl Frame {
    /// The link it is fixed to.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let tool = m.frame("tool").unwrap();
    /// assert_eq!(m.link(tool.link()).unwrap().name, "link2");
    /// ```
    #[inline]
    #[must_use]
    pub fn link(&self) -> LinkId {
        LinkId::new(self.link, self.rev.0)
    }
}

/// One joint variable, an entry of `q`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Its name (the joint's name; `JOINT/x`, ... for floating and planar joints).
    pub name: String,
    /// Index of its joint in [`Model::joints`] (see [`Variable::joint`]).
    pub(crate) joint: usize,
    /// Which of the joint's variables (0 for single-variable joints).
    pub component: usize,
    /// Limits, if any.
    pub limits: Option<Limits>,
    /// Whether it is an angle (rad) rather than a length (m).
    pub angular: bool,
    /// The revision it entered the model with: what its ids carry.
    pub(crate) rev: Rev,
}

impl Variable {
    /// The joint it moves.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let q2 = m.variable(m.variable_id("q2").unwrap()).unwrap();
    /// assert_eq!(m.joint(q2.joint()).unwrap().name, "q2");
    /// ```
    #[inline]
    #[must_use]
    pub fn joint(&self) -> JointId {
        JointId::new(self.joint, self.rev.0)
    }
}

/// A kinematic model: links, joints, frames and joint variables.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) frames: Vec<Frame>,
    pub(crate) variables: Vec<Variable>,
    pub(crate) base: ConstTransform,
    pub(crate) params: Params,
    pub(crate) unbound: Vec<String>,
    /// Frames by name: a frame's position, or `ALIAS | i` for alias `i`.
    pub(crate) frame_index: NameIndex,
    pub(crate) variable_index: NameIndex,
    pub(crate) nv: usize,
    pub(crate) configurations: Vec<NamedConfiguration>,
    pub(crate) equalities: Vec<Equality>,
    pub(crate) frame_aliases: Vec<(String, usize)>,
    /// Which model revisions this one descends from: what typed ids and a
    /// [`crate::Data`] are checked against (the model owns no compiled
    /// plan: a `Data` does, see [`crate::fk`]).
    pub(crate) lineage: Lineage,
    /// What the front end tolerated while loading it (compared as equal
    /// always: equal robots are equal models however they were loaded).
    pub(crate) diagnostics: LoadDiagnostics,
}

/// A model's load diagnostics; any two compare equal (see [`Model::diagnostics`]).
#[derive(Clone, Debug, Default)]
pub(crate) struct LoadDiagnostics(pub(crate) Vec<Diagnostic>);

impl PartialEq for LoadDiagnostics {
    fn eq(&self, _: &LoadDiagnostics) -> bool {
        true
    }
}

impl Model {
    /// The model's name (TOML `name`, URDF robot name, or the built-in's name).
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Links in topological order (link 0 is the root).
    pub fn links(&self) -> &[Link] {
        &self.links
    }
    /// Joints; joint `j` is the parent joint of link `j + 1`.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// Named frames.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }
    /// The joint variables, in `q` order.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }
    /// Number of joint variables, the length of `q` (Pinocchio's `nq`,
    /// MuJoCo's `nq`): a ball joint counts 4, a free joint 7.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.variables.len()
    }
    /// The length of `q`, as [`Model::dof`].
    #[must_use]
    pub fn nq(&self) -> usize {
        self.variables.len()
    }
    /// Number of velocity degrees of freedom, the Jacobian's columns
    /// (Pinocchio's and MuJoCo's `nv`): [`Model::dof`] minus one per ball
    /// or free joint.
    #[must_use]
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// The neutral configuration (Pinocchio's `neutral`): every variable 0,
    /// every ball or free joint's quaternion `1 0 0 0` (no rotation). The `q`
    /// to use where a model's "zero" configuration is meant.
    #[must_use]
    pub fn neutral_q(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.variables.len()];
        for j in &self.joints {
            if let Some(at) = j.quaternion_slot() {
                q[at] = 1.0;
            }
        }
        q
    }
    /// Names of the velocity DOF (the Jacobian's columns): the variable names,
    /// except `J/wx J/wy J/wz` for a ball joint `J` and `J/vx ... J/wz` for a free one.
    #[must_use]
    pub fn velocity_names(&self) -> Vec<String> {
        let mut out = Vec::with_capacity(self.nv);
        let mut i = 0;
        while i < self.variables.len() {
            let v = &self.variables[i];
            let joint = &self.joints[v.joint];
            let names: &[&str] = match joint.joint_type {
                JointType::Ball => &["wx", "wy", "wz"],
                JointType::Free => &["vx", "vy", "vz", "wx", "wy", "wz"],
                _ => {
                    out.push(v.name.clone());
                    i += 1;
                    continue;
                }
            };
            out.extend(names.iter().map(|s| format!("{}/{s}", joint.name)));
            i += joint.joint_type.dof();
        }
        out
    }
    /// Whether `q` and the velocities differ in size (a ball or free joint).
    #[must_use]
    pub fn has_quaternions(&self) -> bool {
        self.nv != self.variables.len()
    }
    /// The `q` layout: for every joint with variables of its own, in `q`
    /// order, its index in [`Model::joints`], the range of its entries in
    /// `q` and the range of its velocity DOF (Jacobian columns).
    #[must_use]
    pub fn q_layout(&self) -> Vec<QSlice> {
        let mut out: Vec<QSlice> = self
            .joints
            .iter()
            .enumerate()
            .filter_map(|(j, joint)| {
                let (q, v) = (joint.variable?, joint.velocity?);
                Some(QSlice {
                    joint: j,
                    q: q..q + joint.joint_type.dof(),
                    v: v..v + joint.joint_type.nv(),
                    rev: Rev(self.lineage.current()),
                })
            })
            .collect();
        out.sort_by_key(|s| s.q.start);
        out
    }
    /// Named configurations (MJCF `<keyframe>` qpos), in file order.
    pub fn configurations(&self) -> &[NamedConfiguration] {
        &self.configurations
    }
    /// The named configuration called `name`.
    pub fn configuration(&self, name: &str) -> Result<&[f64]> {
        self.configurations
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.q.as_slice())
            .ok_or_else(|| Error::UnknownName {
                kind: "named configuration",
                name: name.to_string(),
                expected: self.configurations.iter().map(|c| c.name.clone()).collect(),
            })
    }
    /// Equality constraints kept from the file (MJCF `<equality>`), not applied.
    pub fn equalities(&self) -> &[Equality] {
        &self.equalities
    }
    /// The same model with named configurations added (each checked as a `q`).
    pub fn with_configurations(mut self, configurations: Vec<NamedConfiguration>) -> Result<Model> {
        for c in &configurations {
            self.check_q(&c.q).map_err(|e| ModelError::Configuration {
                name: c.name.clone(),
                reason: Box::new(e),
            })?;
        }
        self.configurations.extend(configurations);
        Ok(self)
    }
    /// The warnings and notes of loading this model (a URDF revolute joint
    /// without `<limit>`, an MJCF equality kept but not applied), in source
    /// order; empty for a model built in code. They do not take part in
    /// comparing models.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics.0
    }
    /// The same model with `diagnostics` as its load diagnostics (replacing
    /// any it had): what a front end sets.
    #[must_use]
    pub fn with_diagnostics(mut self, diagnostics: Vec<Diagnostic>) -> Model {
        self.diagnostics = LoadDiagnostics(diagnostics);
        self
    }
    /// The same model with equality constraints kept (they are not applied).
    #[must_use]
    pub fn with_equalities(mut self, equalities: Vec<Equality>) -> Model {
        self.equalities.extend(equalities);
        self
    }
    /// The same model with extra names for frames (`site:NAME` beside `NAME`):
    /// [`Model::frame_id`] finds a frame by any of them. An alias that is already a
    /// frame's name or another alias is an error, and the id of a frame of
    /// another model is an [`Error::ForeignId`].
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let tool = m.frame_id("tool").unwrap();
    /// let m = m.with_frame_aliases(vec![("tcp".into(), tool)]).unwrap();
    /// assert_eq!(m.frame_id("tcp").unwrap(), tool);
    /// assert_eq!(m.frame_aliases(), [("tcp", tool)]);
    /// ```
    pub fn with_frame_aliases(mut self, aliases: Vec<(String, FrameId)>) -> Result<Model> {
        for (alias, id) in aliases {
            let f = self.frame_slot(id)?;
            match self.find_frame(&alias) {
                Some(g) if g == f => continue,
                Some(_) => return Err(ModelError::AliasTaken { alias }.into()),
                None => {
                    let a = index_value(self.frame_aliases.len())? | ALIAS;
                    self.frame_aliases.push((alias, f));
                    let (frames, aliases) = (&self.frames, &self.frame_aliases);
                    let (alias, _) = &aliases[aliases.len() - 1];
                    self.frame_index
                        .insert(alias, a, |v| frame_name(frames, aliases, v));
                }
            }
        }
        Ok(self)
    }
    /// Extra frame names (`(alias, frame)`), in the order they were added;
    /// see [`Model::with_frame_aliases`].
    #[must_use]
    pub fn frame_aliases(&self) -> Vec<(&str, FrameId)> {
        let r = self.lineage.current();
        self.frame_aliases
            .iter()
            .map(|(a, f)| (a.as_str(), FrameId::new(*f, r)))
            .collect()
    }
    /// Names of the joint variables, in `q` order.
    #[must_use]
    pub fn variable_names(&self) -> Vec<String> {
        self.variables.iter().map(|v| v.name.clone()).collect()
    }
    /// `world_T_root`.
    pub fn base(&self) -> &ConstTransform {
        &self.base
    }
    /// Parameter values the constant transforms were valued with.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// Parameters used by the model that have no value (symbolic models).
    pub fn unbound_params(&self) -> &[String] {
        &self.unbound
    }
    /// Errors unless every parameter has a value (numeric work needs that).
    pub fn require_numeric(&self) -> Result<()> {
        if self.unbound.is_empty() {
            Ok(())
        } else {
            Err(Error::Unbound {
                params: self.unbound.clone(),
            })
        }
    }

    /// The id of the frame called `name` (or one of its aliases, see
    /// [`Model::with_frame_aliases`]); on a miss, [`Error::UnknownFrame`]
    /// with the model's frame names.
    pub fn frame_id(&self, name: &str) -> Result<FrameId> {
        self.find_frame(name)
            .map(|i| FrameId::new(i, self.lineage.current()))
            .ok_or_else(|| Error::UnknownFrame {
                name: name.to_string(),
                known: self.frames.iter().map(|f| f.name.clone()).collect(),
            })
    }

    /// Whether the model has a frame called `name` (a hash lookup: unlike a
    /// failed [`Model::frame_id`], it builds no list of the known names, so
    /// a loader adding 10⁴ frames stays linear).
    #[must_use]
    pub fn has_frame(&self, name: &str) -> bool {
        self.find_frame(name).is_some()
    }

    /// The position of the frame called `name` or with that alias.
    fn find_frame(&self, name: &str) -> Option<usize> {
        let (frames, aliases) = (&self.frames, &self.frame_aliases);
        let v = self
            .frame_index
            .get(name, |v| frame_name(frames, aliases, v))?;
        Some(if v & ALIAS != 0 {
            aliases[(v & !ALIAS) as usize].1
        } else {
            v as usize
        })
    }

    /// The frame given by id or name.
    pub fn frame(&self, frame: impl IntoFrameId) -> Result<&Frame> {
        let f = frame.into_frame_id(self)?;
        Ok(&self.frames[f.index()])
    }

    /// The id of every frame, in [`Model::frames`] order.
    #[must_use]
    pub fn frame_ids(&self) -> impl ExactSizeIterator<Item = FrameId> + '_ {
        let r = self.lineage.current();
        (0..self.frames.len()).map(move |i| FrameId::new(i, r))
    }

    /// The index of a frame id, checked to be of this model.
    #[inline]
    pub(crate) fn frame_slot(&self, frame: FrameId) -> Result<usize> {
        frame.checked(&self.lineage, self.frames.len())
    }

    /// The id of the variable (entry of `q`) called `name`. A mimic joint's
    /// name gives [`Error::MimicJoint`], naming the joint it follows.
    pub fn variable_id(&self, name: &str) -> Result<VarId> {
        let variables = &self.variables;
        if let Some(i) = self
            .variable_index
            .get(name, |v| variables[v as usize].name.as_str())
        {
            return Ok(VarId::new(i as usize, self.lineage.current()));
        }
        if let Some(j) = self.joints.iter().find(|j| j.name == name) {
            if let Some(m) = j.mimic {
                return Err(Error::MimicJoint {
                    name: name.to_string(),
                    follows: self.joints[m.joint].name.clone(),
                });
            }
        }
        Err(Error::UnknownJoint {
            name: name.to_string(),
            known: self.variable_names(),
        })
    }

    /// The variable of an id, checked to be of this model.
    pub fn variable(&self, var: VarId) -> Result<&Variable> {
        Ok(&self.variables[var.checked(&self.lineage, self.variables.len())?])
    }

    /// The id of the link called `name`; on a miss, [`Error::UnknownLink`]
    /// with the model's link names.
    pub fn link_id(&self, name: &str) -> Result<LinkId> {
        self.links
            .iter()
            .position(|l| l.name == name)
            .map(|i| LinkId::new(i, self.lineage.current()))
            .ok_or_else(|| Error::UnknownLink {
                name: name.to_string(),
                known: self.links.iter().map(|l| l.name.clone()).collect(),
            })
    }

    /// The link of an id, checked to be of this model.
    pub fn link(&self, link: LinkId) -> Result<&Link> {
        Ok(&self.links[self.link_slot(link)?])
    }

    /// The id of every link, in [`Model::links`] order.
    #[must_use]
    pub fn link_ids(&self) -> impl ExactSizeIterator<Item = LinkId> + '_ {
        let r = self.lineage.current();
        (0..self.links.len()).map(move |i| LinkId::new(i, r))
    }

    /// The index of a link id, checked to be of this model.
    #[inline]
    pub(crate) fn link_slot(&self, link: LinkId) -> Result<usize> {
        link.checked(&self.lineage, self.links.len())
    }

    /// The id of the joint called `name` (moving, fixed or mimic); on a
    /// miss, [`Error::UnknownJoint`] with the model's joint names.
    pub fn joint_id(&self, name: &str) -> Result<JointId> {
        self.joints
            .iter()
            .position(|j| j.name == name)
            .map(|i| JointId::new(i, self.lineage.current()))
            .ok_or_else(|| Error::UnknownJoint {
                name: name.to_string(),
                known: self.joints.iter().map(|j| j.name.clone()).collect(),
            })
    }

    /// The joint of an id, checked to be of this model.
    pub fn joint(&self, joint: JointId) -> Result<&Joint> {
        Ok(&self.joints[self.joint_slot(joint)?])
    }

    /// The id of every joint, in [`Model::joints`] order.
    #[must_use]
    pub fn joint_ids(&self) -> impl ExactSizeIterator<Item = JointId> + '_ {
        let r = self.lineage.current();
        (0..self.joints.len()).map(move |i| JointId::new(i, r))
    }

    /// The index of a joint id, checked to be of this model.
    #[inline]
    pub(crate) fn joint_slot(&self, joint: JointId) -> Result<usize> {
        joint.checked(&self.lineage, self.joints.len())
    }

    /// The model's revision, what a [`crate::Data`] is checked against.
    #[inline]
    pub(crate) fn revision(&self) -> u64 {
        self.lineage.current()
    }

    /// Links that are no joint's parent (the leaves of the tree), in
    /// [`Model::links`] order.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let leaves = m.leaf_links();
    /// assert_eq!(leaves, [m.link_id("link2").unwrap()]);
    /// ```
    #[must_use]
    pub fn leaf_links(&self) -> Vec<LinkId> {
        let r = self.lineage.current();
        self.leaf_slots()
            .into_iter()
            .map(|l| LinkId::new(l, r))
            .collect()
    }

    /// The indices of [`Model::leaf_links`].
    pub(crate) fn leaf_slots(&self) -> Vec<usize> {
        let mut is_parent = vec![false; self.links.len()];
        for j in &self.joints {
            is_parent[j.parent] = true;
        }
        (0..self.links.len()).filter(|&l| !is_parent[l]).collect()
    }

    /// The end-effector frames, fwdkin's one definition (what `fwdkin fk`
    /// prints by default, what `fwdkin bench` and the batch benches time,
    /// the Python package's `end_effectors`): the frame `tool` if the model
    /// has one (a DH, POE or ETS model's flange or TCP, a model file's
    /// `tool`), else the link frame of every leaf link (a link that is no
    /// joint's parent), in link order — a URDF's or MJCF's tips.
    ///
    /// ```
    /// let arm = fwdkin::load("builtin:puma560").unwrap();
    /// assert_eq!(arm.end_effector_frames(), [arm.frame_id("tool").unwrap()]);
    /// ```
    #[must_use]
    pub fn end_effector_frames(&self) -> Vec<FrameId> {
        if let Ok(t) = self.frame_id("tool") {
            return vec![t];
        }
        let mut is_leaf = vec![false; self.links.len()];
        for l in self.leaf_slots() {
            is_leaf[l] = true;
        }
        let r = self.lineage.current();
        self.frames
            .iter()
            .enumerate()
            .filter(|(_, f)| is_leaf[f.link] && f.placement.is_identity())
            .map(|(i, _)| FrameId::new(i, r))
            .collect()
    }

    /// The same model with `base` composed in front of its base:
    /// `world_T_root = base · (old world_T_root)`.
    #[must_use]
    pub fn with_base(mut self, base: &ConstTransform) -> Model {
        self.base = base.then(&self.base);
        // A Data's compiled plan folds the base in: refuse Data made before.
        self.lineage.derive();
        self
    }

    /// The same model with another name.
    #[must_use]
    pub fn with_name(mut self, name: impl Into<String>) -> Model {
        self.name = name.into();
        self
    }

    /// The same model with a named frame added at `placement` from `parent`,
    /// which is a frame of the model (its placement is composed in front) or,
    /// failing that, a link.
    ///
    /// Errors if the name is taken, the parent does not exist, or the placement
    /// is not finite.
    ///
    /// ```
    /// use fwdkin::elementary::ConstTransform;
    /// use fwdkin::Pose;
    /// let m = fwdkin::builtin::load("planar2r").unwrap();
    /// let m = m.with_frame("tcp", "link2", ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.1))).unwrap();
    /// let p = m.frame_pose(&[0.0, 0.0], "tcp").unwrap();
    /// assert_eq!(p.translation, [2.0, 0.0, 0.1]);
    /// ```
    pub fn with_frame(
        mut self,
        name: impl Into<String>,
        parent: &str,
        placement: ConstTransform,
    ) -> Result<Model> {
        self.add_frame(name, parent, placement)?;
        Ok(self)
    }

    /// Adds a named frame at `placement` from `parent` in place, as
    /// [`Model::with_frame`] does, and returns its id; on an error the model
    /// is left as it was (so a check can go on without a copy of it).
    ///
    /// Errors if the name is taken, the parent does not exist, or the
    /// placement, or its composition with a parent frame's, is not finite.
    ///
    /// ```
    /// use fwdkin::elementary::ConstTransform;
    /// use fwdkin::Pose;
    /// let mut m = fwdkin::builtin::load("planar2r").unwrap();
    /// let far = ConstTransform::from_pose(Pose::trans(1e308, 0.0, 0.0));
    /// m.add_frame("far", "link2", far.clone()).unwrap();
    /// // On top of "far", the translations add up past the range of f64.
    /// assert!(m.add_frame("farther", "far", far).is_err());
    /// assert!(!m.has_frame("farther") && m.has_frame("far"));
    /// ```
    pub fn add_frame(
        &mut self,
        name: impl Into<String>,
        parent: &str,
        placement: ConstTransform,
    ) -> Result<FrameId> {
        let name = name.into();
        if self.has_frame(&name) {
            return Err(ModelError::DuplicateFrame { name }.into());
        }
        if !placement.value.is_finite() {
            return Err(ModelError::NotFinite {
                subject: crate::error::Subject::Frame(name),
                what: "placement",
            }
            .into());
        }
        let (link, placement) = if let Some(f) = self.find_frame(parent) {
            let pf = &self.frames[f];
            (pf.link, pf.placement.then_folded(&placement))
        } else if let Ok(l) = self.link_id(parent).map(LinkId::index) {
            (l, placement)
        } else {
            let mut known: Vec<String> = self.frames.iter().map(|f| f.name.clone()).collect();
            for l in &self.links {
                if !known.contains(&l.name) {
                    known.push(l.name.clone());
                }
            }
            return Err(ModelError::UnknownFrameParent {
                frame: name,
                parent: parent.to_string(),
                known,
            }
            .into());
        };
        if !placement.value.is_finite() {
            return Err(ModelError::NotFinite {
                subject: crate::error::Subject::Frame(name),
                what: "placement (composed with its parent frame's)",
            }
            .into());
        }
        let f = index_value(self.frames.len())?;
        // Ids made so far stay valid; a Data made before has too few frames.
        self.lineage.derive();
        self.frames.push(Frame {
            name,
            link,
            placement,
            rev: Rev(self.lineage.current()),
        });
        let (frames, aliases) = (&self.frames, &self.frame_aliases);
        self.frame_index.insert(&frames[f as usize].name, f, |v| {
            frame_name(frames, aliases, v)
        });
        Ok(FrameId::new(f as usize, self.lineage.current()))
    }

    /// The joints on the path from the root to `link`, root first; an
    /// [`Error::ForeignId`] for a link of another model.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let chain = m.chain_to_link(m.link_id("link2").unwrap()).unwrap();
    /// let names: Vec<&str> = chain.iter().map(|&j| m.joint(j).unwrap().name.as_str()).collect();
    /// assert_eq!(names, ["q1", "q2"]);
    /// ```
    pub fn chain_to_link(&self, link: LinkId) -> Result<Vec<JointId>> {
        let l = self.link_slot(link)?;
        let r = self.lineage.current();
        Ok(self
            .chain_slots(l)
            .into_iter()
            .map(|j| JointId::new(j, r))
            .collect())
    }

    /// The indices of [`Model::chain_to_link`], for a link index.
    pub(crate) fn chain_slots(&self, link: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut l = link;
        while let Some(j) = self.links[l].parent_joint {
            out.push(j);
            l = self.joints[j].parent;
        }
        out.reverse();
        out
    }

    /// Checks a joint-value vector: its length and that every value is finite.
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        if q.len() != self.variables.len() {
            return Err(Error::JointCount {
                expected: self.variables.len(),
                got: q.len(),
                names: self.variable_names(),
            });
        }
        for (v, &x) in self.variables.iter().zip(q) {
            if !x.is_finite() {
                return Err(Error::NonFinite {
                    joint: v.name.clone(),
                    value: x,
                });
            }
        }
        if self.has_quaternions() {
            for j in &self.joints {
                if let Some(at) = j.quaternion_slot() {
                    if q[at..at + 4].iter().all(|&c| c == 0.0) {
                        return Err(Error::not_finite(
                            crate::error::Quantity::Quaternion,
                            j.name.clone(),
                            format!(
                                "q[{at}..{}] (w x y z) of this {} joint; \
                                 give a non-zero one, e.g. 1 0 0 0 for no rotation",
                                at + 4,
                                j.joint_type.name(),
                            ),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The variables whose values in `q` lie outside their limits.
    #[must_use]
    pub fn limit_violations(&self, q: &[f64]) -> Vec<Error> {
        self.variables
            .iter()
            .zip(q)
            .filter_map(|(v, &x)| {
                let l = v.limits?;
                (!l.contains(x)).then(|| Error::OutOfLimits {
                    joint: v.name.clone(),
                    value: x,
                    lower: l.lower,
                    upper: l.upper,
                })
            })
            .collect()
    }

    /// The value of every joint's variables, mimics resolved, before flip
    /// and offset: `out[j]` holds joint `j`'s first variable (0 for fixed joints).
    /// Floating and planar joints read their further variables from `q` directly.
    pub fn joint_values(&self, q: &[f64], out: &mut [f64]) {
        // Mimic chains were ordered at build time so that a followed joint's
        // value is known first (see `mimic_order`).
        for (j, joint) in self.joints.iter().enumerate() {
            out[j] = match joint.variable {
                Some(v) => q[v],
                None => 0.0,
            };
        }
        for j in self.mimic_slots() {
            let m = self.joints[j].mimic.expect("mimic_slots yields mimics");
            out[j] = m.multiplier * out[m.joint] + m.offset;
        }
    }

    /// Mimic joints ordered so that each comes after the joint it follows.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// assert!(m.mimic_order().is_empty());
    /// ```
    #[must_use]
    pub fn mimic_order(&self) -> Vec<JointId> {
        let r = self.lineage.current();
        self.mimic_slots()
            .into_iter()
            .map(|j| JointId::new(j, r))
            .collect()
    }

    /// The indices of [`Model::mimic_order`].
    pub(crate) fn mimic_slots(&self) -> Vec<usize> {
        // Iterative (a mimic chain may be 10⁵ long): walk up to a joint
        // already placed, then place the walk from the top down.
        let mut order = Vec::new();
        let mut done = vec![false; self.joints.len()];
        let mut walk = Vec::new();
        for start in 0..self.joints.len() {
            let mut j = start;
            while !done[j] {
                done[j] = true;
                walk.push(j);
                match self.joints[j].mimic {
                    Some(mm) => j = mm.joint,
                    None => break,
                }
            }
            while let Some(k) = walk.pop() {
                if self.joints[k].mimic.is_some() {
                    order.push(k);
                }
            }
        }
        order
    }
}

/// Where one joint's numbers lie in `q` and in the velocities; see [`Model::q_layout`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QSlice {
    /// The joint (index in [`Model::joints`], see [`QSlice::joint`]).
    pub(crate) joint: usize,
    /// Its entries of `q`.
    pub q: std::ops::Range<usize>,
    /// Its velocity DOF (Jacobian columns).
    pub v: std::ops::Range<usize>,
    /// The revision of the model that listed it.
    pub(crate) rev: Rev,
}

impl QSlice {
    /// The joint.
    #[inline]
    #[must_use]
    pub fn joint(&self) -> JointId {
        JointId::new(self.joint, self.rev.0)
    }
}

/// A named configuration of the model (an MJCF `<keyframe>`'s `qpos`).
#[derive(Clone, Debug, PartialEq)]
pub struct NamedConfiguration {
    /// Its name.
    pub name: String,
    /// The joint values, a whole `q`.
    pub q: Vec<f64>,
}

/// An equality constraint kept from a model file (MJCF `<equality>`):
/// stored and listed, never applied by FK (as MuJoCo's `mj_kinematics`).
#[derive(Clone, Debug, PartialEq)]
pub struct Equality {
    /// `connect`, `weld`, `joint`, `tendon` or `flex`.
    pub kind: String,
    /// Its name, if any.
    pub name: Option<String>,
    /// Its attributes as written (`joint1`, `joint2`, `polycoef`, `body1`, ...).
    pub attributes: Vec<(String, String)>,
}

impl Equality {
    /// For a `<joint>` equality that is linear (`polycoef` zero beyond the
    /// first two): `(joint1, joint2, offset, multiplier)` with
    /// `q1 = offset + multiplier · q2`; MuJoCo's default polycoef is `0 1 0 0 0`.
    /// Without `joint2`, joint1 is held at `offset` (returned with an empty joint2).
    #[must_use]
    pub fn linear_joint_coupling(&self) -> Option<(String, String, f64, f64)> {
        if self.kind != "joint" {
            return None;
        }
        let get = |n: &str| {
            self.attributes
                .iter()
                .find(|(k, _)| k == n)
                .map(|(_, v)| v.clone())
        };
        let j1 = get("joint1")?;
        let j2 = get("joint2").unwrap_or_default();
        let coef: Vec<f64> = match get("polycoef") {
            Some(p) => p
                .split_ascii_whitespace()
                .map(|t| t.parse().ok())
                .collect::<Option<_>>()?,
            None => vec![0.0, 1.0, 0.0, 0.0, 0.0],
        };
        if coef.iter().skip(2).any(|c| *c != 0.0) {
            return None;
        }
        Some((
            j1,
            j2,
            coef.first().copied().unwrap_or(0.0),
            coef.get(1).copied().unwrap_or(0.0),
        ))
    }

    /// One line for listings: `joint 'a' = 0 + 1·'b'`, `weld body1=... body2=...`.
    #[must_use]
    pub fn describe(&self) -> String {
        let name = self
            .name
            .as_ref()
            .map(|n| format!(" '{n}'"))
            .unwrap_or_default();
        let attrs: Vec<String> = self
            .attributes
            .iter()
            .filter(|(k, _)| {
                !matches!(
                    k.as_str(),
                    "name" | "class" | "solref" | "solimp" | "active"
                )
            })
            .map(|(k, v)| format!("{k}=\"{v}\""))
            .collect();
        format!("<equality> {}{name}: {}", self.kind, attrs.join(" "))
    }
}

/// The tag of an alias's position in [`Model`]'s frame index.
pub(crate) const ALIAS: u32 = 1 << 31;

/// The name of frame index entry `v`: a frame's or an alias's.
pub(crate) fn frame_name<'a>(
    frames: &'a [Frame],
    aliases: &'a [(String, usize)],
    v: u32,
) -> &'a str {
    if v & ALIAS != 0 {
        &aliases[(v & !ALIAS) as usize].0
    } else {
        &frames[v as usize].name
    }
}

/// `i` as a position in a name index: below 2³¹.
pub(crate) fn index_value(i: usize) -> Result<u32> {
    u32::try_from(i)
        .ok()
        .filter(|v| v & ALIAS == 0)
        .ok_or_else(|| Error::unsupported("model", "more than 2^31 frames or variables"))
}
