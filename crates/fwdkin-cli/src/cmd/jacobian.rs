//! `fwdkin jacobian`: the geometric (or analytical) Jacobian of a frame, and
//! the manipulability measure.

use crate::common::{self, CmdResult, Format, ModelAtQ};
use fwdkin::analysis::Task;
use fwdkin::jacobian::{Reference, ROW_LABELS};
use fwdkin::orientation::Representation;
use serde_json::json;

/// The axes the Jacobian's rows are written in (`--in`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum In {
    /// The world (base) frame's axes, at the frame's origin
    /// (`Reference::WorldAligned`, Pinocchio's LOCAL_WORLD_ALIGNED).
    Base,
    /// The frame's own axes (`Reference::Local`, Pinocchio's LOCAL).
    Frame,
}

/// Which Jacobian (`--kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Kind {
    /// The geometric Jacobian: rows vx, vy, vz, wx, wy, wz.
    Geometric,
    /// The analytical Jacobian of roll-pitch-yaw angles: rows vx, vy, vz, droll, dpitch, dyaw.
    Rpy,
    /// The analytical Jacobian of Z-Y-Z Euler angles: rows vx, vy, vz, dalpha, dbeta, dgamma.
    Zyz,
}

/// Arguments of `fwdkin jacobian`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub at: ModelAtQ,
    /// Read angles in degrees (lengths stay in metres; the Jacobian stays per radian).
    #[arg(long)]
    pub deg: bool,
    /// Joint values outside their limits are an error, not a warning.
    #[arg(long)]
    pub strict: bool,
    /// The frame (default: the end effector).
    #[arg(long)]
    pub frame: Option<String>,
    /// Axes of the rows: the base (world) frame's at the frame's origin
    /// (Pinocchio's LOCAL_WORLD_ALIGNED) or the frame's own (LOCAL).
    #[arg(long = "in", value_enum, default_value_t = In::Base)]
    pub reference: In,
    /// The geometric Jacobian, or the analytical Jacobian of rpy or zyz angles.
    #[arg(long, value_enum, default_value_t = Kind::Geometric)]
    pub kind: Kind,
    /// Rows of the geometric Jacobian (base axes) that the manipulability
    /// √det(J Jᵀ) is taken over: a task as in `fwdkin analyze` (default:
    /// planar-position for a planar chain, else pose).
    #[arg(long)]
    pub task: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Runs `fwdkin jacobian`.
pub fn run(args: Args) -> CmdResult {
    let (model, q, q_user) = args.at.load(args.deg, args.strict)?;
    let frame = match &args.frame {
        Some(f) => model.frame_id(f).map_err(|e| e.to_string())?,
        None => *model
            .end_effector_frames()
            .first()
            .ok_or("the model has no end-effector frame; choose one with --frame")?,
    };
    let frame_name = &model.frames()[frame.index()].name;
    let reference = match args.reference {
        In::Base => Reference::WorldAligned,
        In::Frame => Reference::Local,
    };
    let repr = match args.kind {
        Kind::Geometric => None,
        Kind::Rpy => Some(Representation::Rpy),
        Kind::Zyz => Some(Representation::Zyz),
    };
    let (jac, phi) = match repr {
        None => (
            model
                .jacobian(&q, frame, reference)
                .map_err(|e| e.to_string())?,
            None,
        ),
        Some(repr) => {
            if reference == Reference::Local {
                return Err("--in frame applies to the geometric Jacobian only".into());
            }
            let (j, phi) = model
                .analytical_jacobian(&q, frame, repr)
                .map_err(|e| e.to_string())?;
            (j, Some(phi))
        }
    };
    let task = match &args.task {
        Some(t) => Task::parse(t).map_err(|e| e.to_string())?,
        None => fwdkin::analysis::default_task(&model, frame),
    };
    // Yoshikawa's measure is of the geometric Jacobian in base axes, whatever is printed.
    let w = if reference == Reference::WorldAligned && repr.is_none() {
        jac.manipulability(&task.rows)
    } else {
        model
            .jacobian(&q, frame, Reference::WorldAligned)
            .map_err(|e| e.to_string())?
            .manipulability(&task.rows)
    };
    if !w.is_finite() {
        return Err(format!(
            "the manipulability of frame '{}' is not finite (det(J J^T) overflows f64 at this q)",
            model.frames()[frame.index()].name
        ));
    }
    let mut labels: Vec<String> = ROW_LABELS.iter().map(|s| s.to_string()).collect();
    if let Some(r) = repr {
        for (i, l) in r.labels().iter().enumerate() {
            labels[3 + i] = format!("d{l}");
        }
    }
    // One column per velocity DOF (a ball joint has 3, a free joint 6).
    let names = model.velocity_names();
    match args.format {
        Format::Json => {
            let mut out = json!({
                "frame": frame_name,
                "in": if reference == Reference::WorldAligned { "base" } else { "frame" },
                "kind": repr.map_or("geometric", |r| r.name()),
                "q": common::q_json(&model, &q_user),
                "variables": names,
                "rows": labels,
                "jacobian": jac,
                "manipulability": w,
                "task": task.name,
            });
            if let (Some(r), Some(p)) = (repr, phi) {
                out[r.key()] = json!(p);
            }
            crate::outln!("{out}");
        }
        Format::Text => {
            let axes = if reference == Reference::WorldAligned {
                "base axes"
            } else {
                "frame axes"
            };
            let what = match repr {
                None => "geometric Jacobian".to_string(),
                Some(r) => format!("analytical Jacobian ({})", r.name()),
            };
            crate::outln!(
                "{}: {}",
                model.name(),
                common::q_text(&model, &q_user, args.deg)
            );
            crate::outln!("{what} of frame {frame_name} ({axes}), linear rows first");
            if let (Some(r), Some(p)) = (repr, phi) {
                let parts: Vec<String> = r
                    .labels()
                    .iter()
                    .zip(p)
                    .map(|(l, v)| format!("{l} = {}", common::fixed6(v)))
                    .collect();
                crate::outln!("at {}", parts.join(", "));
            }
            let width = names.iter().map(|n| n.len()).max().unwrap_or(0).max(10);
            crate::out!("{:>8}", "");
            for n in &names {
                crate::out!(" {n:>width$}");
            }
            crate::outln!();
            for (r, label) in labels.iter().enumerate() {
                crate::out!("{label:>8}");
                for v in jac.row(r) {
                    crate::out!(" {:>width$}", common::fixed6(v));
                }
                crate::outln!();
            }
            crate::outln!(
                "manipulability sqrt(det(J J^T)) of the geometric Jacobian over {} ({}): {}",
                task.name,
                task.component_names().join(", "),
                common::fixed6(w)
            );
        }
    }
    Ok(())
}
