//! Which notation a model's chain was written in, read from what the model
//! records (each constant transform keeps its elementary sequence), and the
//! chain's factors regrouped into that notation's per-joint transforms: a
//! standard DH table's `A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)`, a modified
//! one's `A_i = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i)`, a POE chain's
//! `T_{i-1,i} = [e^{ĥ_i θ_i}, p_{i-1,i}; 0 1]`, any other chain's
//! `T_{i-1,i} = origin · motion`.

use super::math::Math;
use super::steps::Inline;
use crate::elementary::{ConstTransform, Elementary};
use crate::error::{Error, Result};
use crate::model::{JointType, Model};
use crate::symbolic::{Options, SymbolicFk};

/// The notation of a chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notation {
    /// Standard DH (Spong, Siciliano): `A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)`.
    StandardDh,
    /// Modified DH (Craig): `A_i = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i)`.
    ModifiedDh,
    /// Product of exponentials with joint axes `h_i` and offsets `p_{i-1,i}`,
    /// all frames in the base orientation at q = 0 (POE, screw in space
    /// form, an ETS or URDF chain whose origins are pure translations).
    Poe,
    /// Screw axes in the space form (Lynch & Park): `T = e^{[S1]θ1} ⋯ e^{[Sn]θn} M`.
    Screw,
    /// Screw axes in the body form (Lynch & Park): `T = M e^{[B1]θ1} ⋯ e^{[Bn]θn}`.
    ScrewBody,
    /// Any other chain (ETS, URDF): `T_{i-1,i}` = the joint's origin, as its
    /// elementary transforms, times its motion.
    General,
}

impl Notation {
    /// How the notation reads in a sentence.
    pub fn describe(self) -> &'static str {
        match self {
            Notation::StandardDh => "a standard DH table: A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)",
            Notation::ModifiedDh => {
                "a modified DH table: A_i = Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i) Tz(d_i)"
            }
            Notation::Poe => "product of exponentials: joint axes h_i and offsets p_{i−1,i}",
            Notation::Screw => {
                "screw axes, space form: T = e^[S1]θ1 ⋯ e^[Sn]θn M, S_i = (ω_i, v_i) in frame 0"
            }
            Notation::ScrewBody => {
                "screw axes, body form: T = M e^[B1]θ1 ⋯ e^[Bn]θn, B_i = Ad_M⁻¹ S_i in the end-effector frame"
            }
            Notation::General => "elementary transforms: T_{i−1,i} = origin · joint motion",
        }
    }

    /// The notation named `name` (`dh`, `mdh`, `poe`, `screw`, `screw-space`,
    /// `screw-body`, `general`); `None` for `auto`.
    pub fn parse(name: &str) -> Result<Option<Notation>> {
        Ok(Some(match name {
            "auto" => return Ok(None),
            "dh" => Notation::StandardDh,
            "mdh" => Notation::ModifiedDh,
            "poe" => Notation::Poe,
            "screw" | "screw-space" => Notation::Screw,
            "screw-body" => Notation::ScrewBody,
            "general" => Notation::General,
            other => {
                return Err(Error::UnknownName {
                    kind: "notation",
                    name: other.to_string(),
                    expected: [
                        "auto",
                        "dh",
                        "mdh",
                        "poe",
                        "screw",
                        "screw-space",
                        "screw-body",
                        "general",
                    ]
                    .map(String::from)
                    .to_vec(),
                })
            }
        }))
    }

    /// Whether this is a screw-axis form (space or body).
    pub fn is_screw(self) -> bool {
        matches!(self, Notation::Screw | Notation::ScrewBody)
    }
}

/// One joint's step of the chain.
#[derive(Clone, Debug)]
pub struct Link {
    /// `T_{i-1,i}` (or `A_i`).
    pub transform: SymbolicFk,
    /// The joint's axis in frame `i-1` (POE's `h_i`, flip included).
    pub axis: [f64; 3],
    /// A prismatic joint.
    pub prismatic: bool,
    /// What the step is made of, as the model wrote it (`Tz(d1) Rx(pi/2)`).
    pub description: Vec<Inline>,
    /// In a DH table, the row's `[θ_i, d_i, a_i, α_i]` as the model wrote
    /// them (modified DH: `α_{i−1}` and `a_{i−1}` in the α and a places).
    pub dh_row: Option<[Math; 4]>,
    /// The joint's offset (added to its variable).
    pub offset: f64,
}

/// The chain to one frame in its notation.
#[derive(Clone, Debug)]
pub struct Grouped {
    /// The notation.
    pub notation: Notation,
    /// `T_b0`: the model's base transform.
    pub base: SymbolicFk,
    /// The joints' steps.
    pub links: Vec<Link>,
    /// `T_ne`: from the last joint's frame to the frame derived.
    pub tool: SymbolicFk,
}

/// An elementary transform's argument as the model wrote it, numbers tidied
/// (`0.67183`, `π/2`, a parameter's name).
fn arg_text(x: &crate::expr::Expr, angle: bool) -> String {
    use std::f64::consts::FRAC_PI_2;
    let constant = match x.param_names().is_empty() {
        true => x.eval(&Default::default()).ok(),
        false => None,
    };
    match constant {
        Some(v) if angle && v != 0.0 && (v / FRAC_PI_2 - (v / FRAC_PI_2).round()).abs() < 1e-12 => {
            match (v / FRAC_PI_2).round() as i64 {
                1 => "π/2".to_string(),
                -1 => "−π/2".to_string(),
                2 => "π".to_string(),
                -2 => "−π".to_string(),
                k => format!("{k}π/2").replace('-', "−"),
            }
        }
        Some(v) => super::math::number(v).replace('-', "−"),
        None => x.to_string().replace("pi", "π").replace("-", "−"),
    }
}

/// An elementary transform as the model wrote it (`Tz(0.67183)`, `Rx(π/2)`).
fn elementary_text(e: &Elementary) -> String {
    match e {
        Elementary::Rot(a, x) => format!("R{}({})", a.name(), arg_text(x, true)),
        Elementary::Trans(a, x) => format!("T{}({})", a.name(), arg_text(x, false)),
        Elementary::Pose(_) => e.to_string(),
    }
}

/// An elementary transform's argument as a formula: a multiple of π/2, a
/// number, a parameter's name, or the expression's text.
fn arg_math(x: &crate::expr::Expr, angle: bool) -> Math {
    use std::f64::consts::FRAC_PI_2;
    let names = x.param_names();
    let constant = match names.is_empty() {
        true => x.eval(&Default::default()).ok(),
        false => None,
    };
    let pi = || Math::name("π", "");
    match constant {
        Some(v) if angle && v != 0.0 && (v / FRAC_PI_2 - (v / FRAC_PI_2).round()).abs() < 1e-12 => {
            let k = (v / FRAC_PI_2).round() as i64;
            let sign = if k < 0 { vec![Math::op("−")] } else { vec![] };
            let body = match k.abs() {
                1 => vec![pi(), Math::op("/"), Math::Num("2".into())],
                2 => vec![pi()],
                k => vec![
                    Math::Num(k.to_string()),
                    pi(),
                    Math::op("/"),
                    Math::Num("2".into()),
                ],
            };
            Math::row(sign.into_iter().chain(body).collect())
        }
        Some(v) => Math::Num(super::math::number(v)),
        None if names.len() == 1 && x.to_string() == names[0] => Math::name(names[0], ""),
        None => Math::Text(x.to_string()),
    }
}

/// One row of a DH table: `[θ_i, d_i, a_i, α_i]` (modified DH: `α_{i−1}`
/// and `a_{i−1}` in the α and a places), from the row's elementary
/// transforms and the joint's variable.
fn dh_row<'a>(model: &Model, j: usize, seq: impl Iterator<Item = &'a Elementary>) -> [Math; 4] {
    use crate::elementary::Axis;
    let mut cells: [Vec<Math>; 4] = Default::default();
    for e in seq {
        let (slot, m) = match e {
            Elementary::Rot(Axis::Z, x) => (0, arg_math(x, true)),
            Elementary::Trans(Axis::Z, x) => (1, arg_math(x, false)),
            Elementary::Trans(Axis::X, x) => (2, arg_math(x, false)),
            Elementary::Rot(Axis::X, x) => (3, arg_math(x, true)),
            _ => continue,
        };
        cells[slot].push(m);
    }
    let joint = &model.joints()[j];
    let var = Math::name(
        "θ",
        joint.variable.map_or("?".into(), |v| (v + 1).to_string()),
    );
    let var = match joint.flip {
        true => Math::row(vec![Math::op("−"), var]),
        false => var,
    };
    let slot = if joint.joint_type == JointType::Prismatic {
        1
    } else {
        0
    };
    cells[slot].insert(0, var);
    cells.map(|c| match c.len() {
        0 => Math::Num("0".into()),
        1 => c.into_iter().next().unwrap_or(Math::Num("0".into())),
        _ => {
            let mut parts = Vec::new();
            for (k, m) in c.into_iter().enumerate() {
                if k > 0 {
                    parts.push(Math::op("+"));
                }
                parts.push(m);
            }
            Math::row(parts)
        }
    })
}

fn seq_text(seq: &[Elementary]) -> String {
    seq.iter()
        .map(elementary_text)
        .collect::<Vec<_>>()
        .join(" ")
}

fn is_z(e: &Elementary) -> bool {
    use crate::elementary::Axis;
    matches!(
        e,
        Elementary::Trans(Axis::Z, _) | Elementary::Rot(Axis::Z, _)
    )
}

fn is_trans(e: &Elementary) -> bool {
    matches!(e, Elementary::Trans(..))
}

fn motion_text(model: &Model, j: usize) -> String {
    let joint = &model.joints()[j];
    let var = joint.variable.map_or("q".into(), |v| format!("θ{}", v + 1));
    let mut arg = if joint.flip { format!("−{var}") } else { var };
    if joint.offset != 0.0 {
        let sign = if joint.offset < 0.0 { "−" } else { "+" };
        arg = format!("{arg} {sign} {}", super::math::number(joint.offset.abs()));
    }
    let axis = joint.axis;
    let letter = match axis {
        [0.0, 0.0, 1.0] => "z",
        [0.0, 1.0, 0.0] => "y",
        [1.0, 0.0, 0.0] => "x",
        _ => "",
    };
    match (joint.joint_type, letter) {
        (JointType::Prismatic, "") => format!("T(h, {arg})"),
        (JointType::Prismatic, l) => format!("T{l}({arg})"),
        (JointType::Fixed, _) => String::new(),
        (_, "") => format!("Rot(h, {arg})"),
        (_, l) => format!("R{l}({arg})"),
    }
}

/// The frame fixed to `link` whose placement is a DH row's `Tx(a) Rx(α)`
/// (the front end drops the zero ones), preferring a non-empty one.
fn dh_frame(model: &Model, link: usize) -> Option<usize> {
    use crate::elementary::Axis;
    let x_only = |f: &crate::model::Frame| {
        f.link == link
            && f.placement.sequence.iter().all(|e| {
                matches!(
                    e,
                    Elementary::Trans(Axis::X, _) | Elementary::Rot(Axis::X, _)
                )
            })
    };
    let frames = model.frames();
    let candidates: Vec<usize> = (0..frames.len()).filter(|&f| x_only(&frames[f])).collect();
    candidates
        .iter()
        .copied()
        .find(|&f| !frames[f].placement.sequence.is_empty())
        .or(candidates.first().copied())
}

fn starts_with(t: &ConstTransform, prefix: &ConstTransform) -> bool {
    let (a, b) = (&t.sequence, &prefix.sequence);
    a.len() >= b.len() && a[..b.len()] == b[..]
}

/// Groups the chain to `frame` in the notation its transforms were written in.
/// `choice` forces a notation (an error where the chain is not written in
/// it); `None` takes the one the model's transforms record.
pub fn group(
    model: &Model,
    frame: &str,
    options: &Options,
    choice: Option<Notation>,
) -> Result<Grouped> {
    let chain = model.chain_slots(model.frame(frame)?.link);
    let factors = SymbolicFk::chain_factors(model, frame, options)?;
    let n = chain.len();
    let single = chain.iter().all(|&j| {
        let t = model.joints()[j].joint_type;
        matches!(
            t,
            JointType::Revolute | JointType::Continuous | JointType::Prismatic
        ) && model.joints()[j].mimic.is_none()
    });
    if n == 0 {
        return Err(Error::unsupported(
            format!("frame '{frame}'"),
            "it moves with no joint: there is nothing to derive",
        ));
    }
    let z_axes = chain
        .iter()
        .all(|&j| model.joints()[j].axis == [0.0, 0.0, 1.0]);
    // Standard DH: a frame `Tx(a_i) Rx(α_i)` on each link, which the next
    // joint's origin starts with.
    let dh_frames: Vec<Option<usize>> = chain
        .iter()
        .map(|&j| dh_frame(model, model.joints()[j].child))
        .collect();
    let standard = single
        && z_axes
        && dh_frames.iter().all(Option::is_some)
        && dh_frames
            .iter()
            .flatten()
            .any(|&f| !model.frames()[f].placement.sequence.is_empty())
        && (1..n).all(|k| {
            let f = dh_frames[k - 1].map(|f| &model.frames()[f].placement);
            f.is_some_and(|p| starts_with(&model.joints()[chain[k]].origin, p))
        })
        // What is left of each origin is the row's Tz(d_i) (or Rz(θ_i)).
        && (0..n).all(|k| {
            let skip = match k {
                0 => 0,
                _ => dh_frames[k - 1].map_or(0, |f| model.frames()[f].placement.sequence.len()),
            };
            let seq = &model.joints()[chain[k]].origin.sequence;
            seq.get(skip..).is_some_and(|rest| rest.iter().all(is_z))
        });
    // Modified DH: each origin is X rotations and translations, then Z ones.
    let modified = single
        && z_axes
        && chain.iter().all(|&j| {
            let seq = &model.joints()[j].origin.sequence;
            let is_x = |e: &Elementary| {
                matches!(
                    e,
                    Elementary::Trans(crate::elementary::Axis::X, _)
                        | Elementary::Rot(crate::elementary::Axis::X, _)
                )
            };
            let split = seq.iter().position(|e| !is_x(e)).unwrap_or(seq.len());
            seq[split..].iter().all(is_z)
        })
        && chain.iter().any(|&j| {
            model.joints()[j]
                .origin
                .sequence
                .iter()
                .any(|e| matches!(e, Elementary::Rot(crate::elementary::Axis::X, _)))
        });
    let poe = single
        && chain
            .iter()
            .all(|&j| model.joints()[j].origin.sequence.iter().all(is_trans));
    let notation = match choice {
        None if super::screw::looks_like_body_form(model, frame) && single => Notation::ScrewBody,
        None if standard => Notation::StandardDh,
        None if modified => Notation::ModifiedDh,
        None if poe => Notation::Poe,
        None => Notation::General,
        Some(Notation::StandardDh) if !standard => {
            return Err(Error::unsupported(
                "notation dh",
                format!("the chain to '{frame}' is not a standard DH table"),
            ))
        }
        Some(Notation::ModifiedDh) if !modified => {
            return Err(Error::unsupported(
                "notation mdh",
                format!("the chain to '{frame}' is not a modified DH table"),
            ))
        }
        Some(Notation::Poe) if !poe => {
            return Err(Error::unsupported(
                "notation poe",
                format!("the chain to '{frame}' has an origin that is not a pure translation"),
            ))
        }
        Some(n) => n,
    };
    let standard = notation == Notation::StandardDh;
    let base = factors[0].clone();
    let mut links = Vec::with_capacity(n);
    let mut tool = factors[2 * n + 1].clone();
    // Standard DH: P_i = Tx(a_i) Rx(α_i), the placement of link i's DH frame.
    let placements: Vec<SymbolicFk> = if standard {
        let mut out = Vec::new();
        for f in dh_frames.iter().flatten() {
            let name = &model.frames()[*f].name;
            let fs = SymbolicFk::chain_factors(model, name, options)?;
            let mut p = fs[fs.len() - 1].clone();
            p.symbols = factors[0].symbols.clone();
            out.push(p);
        }
        out
    } else {
        Vec::new()
    };
    for (k, &j) in chain.iter().enumerate() {
        let joint = &model.joints()[j];
        let (origin, motion) = (&factors[2 * k + 1], &factors[2 * k + 2]);
        let sign = if joint.flip { -1.0 } else { 1.0 };
        let axis = joint.axis.map(|a| sign * a);
        let prismatic = joint.joint_type == JointType::Prismatic;
        let mut description = vec![
            Inline::Text(format!("joint {} (", k + 1)),
            Inline::Name(joint.name.clone()),
            Inline::Text("): ".into()),
        ];
        let origin_seq = &joint.origin.sequence;
        let mut dh_row_cells = None;
        let transform = if standard {
            let own = if k == 0 {
                origin.clone()
            } else {
                placements[k - 1].inverse().then(origin)
            };
            let skip = if k == 0 {
                0
            } else {
                dh_frames[k - 1].map_or(0, |f| model.frames()[f].placement.sequence.len())
            };
            let own_seq = origin_seq.get(skip..).unwrap_or(&[]);
            let placement = &model.frames()[dh_frames[k].unwrap_or_default()].placement;
            description.push(Inline::Math(super::math::Math::name(
                "A",
                (k + 1).to_string(),
            )));
            let parts = [
                motion_text(model, j),
                seq_text(own_seq),
                seq_text(&placement.sequence),
            ];
            let parts: Vec<&str> = parts
                .iter()
                .map(String::as_str)
                .filter(|p| !p.is_empty())
                .collect();
            description.push(Inline::Text(format!(" = {}", parts.join(" "))));
            dh_row_cells = Some(dh_row(
                model,
                j,
                own_seq.iter().chain(placement.sequence.iter()),
            ));
            own.then(motion).then(&placements[k])
        } else {
            if notation == Notation::ModifiedDh {
                dh_row_cells = Some(dh_row(model, j, origin_seq.iter()));
            }
            let label = match notation {
                Notation::ModifiedDh => super::math::Math::name("A", (k + 1).to_string()),
                _ => super::math::Math::name("T", super::steps::sub(k, k + 1)),
            };
            description.push(Inline::Math(label));
            let o = seq_text(origin_seq);
            let o = if o.is_empty() && !joint.origin.is_identity() {
                "(numeric origin)".to_string()
            } else {
                o
            };
            let parts = [o, motion_text(model, j)];
            let parts: Vec<&str> = parts
                .iter()
                .map(String::as_str)
                .filter(|p| !p.is_empty())
                .collect();
            description.push(Inline::Text(format!(" = {}", parts.join(" "))));
            origin.then(motion)
        };
        links.push(Link {
            transform,
            axis,
            prismatic,
            description,
            dh_row: dh_row_cells,
            offset: joint.offset,
        });
    }
    if standard {
        tool = placements[n - 1].inverse().then(&tool);
    }
    Ok(Grouped {
        notation,
        base,
        links,
        tool,
    })
}
