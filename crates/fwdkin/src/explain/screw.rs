//! A chain in Lynch & Park's screw form, read from the model: each joint's
//! screw axis `S_i = (ω_i, v_i)` at q = 0 (space form, in frame 0) or
//! `B_i = Ad_{M⁻¹} S_i` (body form, in the end-effector frame at home), the
//! home pose `M`, and each exponential `e^{[S_i]θ_i}` in closed form:
//! rotation `I + sin θ [ω] + (1 − cos θ) [ω]²` (Rodrigues), translation
//! `(Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v`.
//!
//! The axes come from the chain's own factors (`T_0i(0)` = the product of the
//! joints' origins), so any chain of single revolute or prismatic joints has
//! a screw form, whatever front end built it.

use crate::error::{Error, Result};
use crate::model::{JointType, Model};
use crate::symbolic::{Angle, Options, SymExpr, SymbolicFk};

/// One joint's screw axis and exponential.
#[derive(Clone, Debug)]
pub struct ScrewAxis {
    /// `ω_i` (zero for a prismatic joint).
    pub w: [SymExpr; 3],
    /// `v_i`.
    pub v: [SymExpr; 3],
    /// A prismatic joint (`ω = 0`, `e^{[S]θ} = [I, vθ; 0 1]`).
    pub prismatic: bool,
    /// `e^{[S_i]θ_i}` as a 4×4 matrix.
    pub exp: SymbolicFk,
}

/// A chain in screw form.
#[derive(Clone, Debug)]
pub struct ScrewForm {
    /// Body form (`T = M e^{[B1]θ1} ⋯`) rather than space form.
    pub body: bool,
    /// The axes `S_i` (or `B_i`).
    pub axes: Vec<ScrewAxis>,
    /// `M`: the frame's pose in frame 0 at q = 0.
    pub home: SymbolicFk,
    /// `T_b0`: the model's base.
    pub base: SymbolicFk,
}

fn cross(a: &[SymExpr; 3], b: &[SymExpr; 3]) -> [SymExpr; 3] {
    let c = |i: usize, j: usize| {
        let mut e = &a[i] * &b[j];
        e.add_scaled(-1.0, &(&a[j] * &b[i]));
        e
    };
    [c(1, 2), c(2, 0), c(0, 1)]
}

fn rotate(t: &SymbolicFk, v: [f64; 3]) -> [SymExpr; 3] {
    [0, 1, 2].map(|i| {
        let mut e = SymExpr::zero();
        for (j, x) in v.iter().enumerate() {
            e.add_scaled(*x, &t.matrix[i][j]);
        }
        e
    })
}

/// `e^{[S]θ}` of joint variable `variable` in closed form (Lynch & Park
/// (3.51), (3.88)), over the symbols of `like`.
#[allow(clippy::needless_range_loop)] // (i, j) index the matrix as the book writes it
fn exponential(
    like: &SymbolicFk,
    variable: usize,
    w: &[SymExpr; 3],
    v: &[SymExpr; 3],
    prismatic: bool,
) -> Result<SymbolicFk> {
    let theta = like.symbols.joint(variable).ok_or_else(|| {
        Error::unsupported(
            format!("joint variable {}", variable + 1),
            "it has no symbol",
        )
    })?;
    let mut out = like.clone();
    let one = SymExpr::constant(1.0);
    let t = SymExpr::symbol(theta);
    if prismatic {
        for i in 0..3 {
            for j in 0..3 {
                out.matrix[i][j] = if i == j { one.clone() } else { SymExpr::zero() };
            }
            out.matrix[i][3] = &v[i] * &t;
        }
    } else {
        let angle = Angle::new([(theta, 1.0)], 0.0);
        let (c, s) = (SymExpr::cos(&angle), SymExpr::sin(&angle));
        let mut one_minus_c = one.clone();
        one_minus_c.add_scaled(-1.0, &c);
        // [ω] and [ω]² = ωωᵀ − I (|ω| = 1).
        let hat = |i: usize, j: usize| -> SymExpr {
            match (i, j) {
                (0, 1) => w[2].scale(-1.0),
                (0, 2) => w[1].clone(),
                (1, 0) => w[2].clone(),
                (1, 2) => w[0].scale(-1.0),
                (2, 0) => w[1].scale(-1.0),
                (2, 1) => w[0].clone(),
                _ => SymExpr::zero(),
            }
        };
        let hat2 = |i: usize, j: usize| -> SymExpr {
            let mut e = &w[i] * &w[j];
            if i == j {
                e.add_scaled(-1.0, &one);
            }
            e
        };
        let mut theta_minus_s = t.clone();
        theta_minus_s.add_scaled(-1.0, &s);
        for i in 0..3 {
            let mut p = SymExpr::zero();
            for j in 0..3 {
                let mut r = if i == j { one.clone() } else { SymExpr::zero() };
                r.add_scaled(1.0, &(&s * &hat(i, j)));
                r.add_scaled(1.0, &(&one_minus_c * &hat2(i, j)));
                out.matrix[i][j] = r;
                // (Iθ + (1 − c)[ω] + (θ − s)[ω]²) v
                let mut g = if i == j { t.clone() } else { SymExpr::zero() };
                g.add_scaled(1.0, &(&one_minus_c * &hat(i, j)));
                g.add_scaled(1.0, &(&theta_minus_s * &hat2(i, j)));
                p.add_scaled(1.0, &(&g * &v[j]));
            }
            out.matrix[i][3] = p;
        }
    }
    for i in 0..4 {
        out.matrix[3][i] = if i == 3 { one.clone() } else { SymExpr::zero() };
    }
    // Folding through the identity: c1² + s1² = 1, sums of angles.
    let mut id = out.clone();
    for i in 0..4 {
        for j in 0..4 {
            id.matrix[i][j] = if i == j { one.clone() } else { SymExpr::zero() };
        }
    }
    Ok(id.then(&out))
}

/// The screw form of the chain to `frame`: the space form, or with `body`
/// the body form. Errors for a joint that is not a single revolute,
/// prismatic or screw (helical) one, or has an offset (Lynch & Park's θ_i is
/// the joint value).
pub fn screw_form(model: &Model, frame: &str, body: bool, options: &Options) -> Result<ScrewForm> {
    let chain = model.chain_slots(model.frame(frame)?.link);
    let factors = SymbolicFk::chain_factors(model, frame, options)?;
    let n = chain.len();
    let mut zero = factors[0].clone(); // T_0,i at q = 0, before joint i's motion
    for i in 0..4 {
        for j in 0..4 {
            zero.matrix[i][j] = SymExpr::constant(if i == j { 1.0 } else { 0.0 });
        }
    }
    let mut frames = Vec::with_capacity(n);
    for (k, &j) in chain.iter().enumerate() {
        let joint = &model.joints()[j];
        let simple = matches!(
            joint.joint_type,
            JointType::Revolute
                | JointType::Continuous
                | JointType::Prismatic
                | JointType::Helical { .. }
        ) && joint.mimic.is_none()
            && joint.variable.is_some();
        if !simple || joint.offset != 0.0 {
            return Err(Error::unsupported(
                format!("joint '{}'", joint.name),
                "not a plain revolute, prismatic or screw joint without offset: no screw form",
            ));
        }
        zero = zero.then(&factors[2 * k + 1]);
        frames.push(zero.clone());
    }
    let home = zero.then(&factors[2 * n + 1]);
    let to_body = home.inverse();
    let mut axes = Vec::with_capacity(n);
    for (k, &j) in chain.iter().enumerate() {
        let joint = &model.joints()[j];
        let sign = if joint.flip { -1.0 } else { 1.0 };
        let at = if body {
            to_body.then(&frames[k])
        } else {
            frames[k].clone()
        };
        let axis = rotate(&at, joint.axis.map(|a| sign * a));
        let prismatic = joint.joint_type == JointType::Prismatic;
        let point = [0, 1, 2].map(|i| at.matrix[i][3].clone());
        let (w, v) = if prismatic {
            ([SymExpr::zero(), SymExpr::zero(), SymExpr::zero()], axis)
        } else {
            // v = −ω × q + hω = q × ω + hω (pitch h: 0 for a revolute joint)
            let mut v = cross(&point, &axis);
            if let JointType::Helical { pitch } = joint.joint_type {
                for (vi, wi) in v.iter_mut().zip(&axis) {
                    vi.add_scaled(pitch, wi);
                }
            }
            (axis, v)
        };
        let variable = joint.variable.unwrap_or_default();
        let exp = exponential(&factors[0], variable, &w, &v, prismatic)?;
        axes.push(ScrewAxis {
            w,
            v,
            prismatic,
            exp,
        });
    }
    Ok(ScrewForm {
        body,
        axes,
        home,
        base: factors[0].clone(),
    })
}

/// Whether the model's chain is in the body form as the screw front end
/// compiles it: joint 1's origin is the home pose `M` (a numeric pose)
/// followed by translations, every other origin and the frame's placement
/// pure translations.
pub fn looks_like_body_form(model: &Model, frame: &str) -> bool {
    use crate::elementary::Elementary;
    let Ok(f) = model.frame(frame) else {
        return false;
    };
    let chain = model.chain_slots(f.link);
    let trans = |s: &[Elementary]| s.iter().all(|e| matches!(e, Elementary::Trans(..)));
    !chain.is_empty()
        && chain.iter().enumerate().all(|(k, &j)| {
            let seq = &model.joints()[j].origin.sequence;
            match k {
                0 => matches!(seq.first(), Some(Elementary::Pose(_))) && trans(&seq[1..]),
                _ => trans(seq),
            }
        })
        && trans(&f.placement.sequence)
}
