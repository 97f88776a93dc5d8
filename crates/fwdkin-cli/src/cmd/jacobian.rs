//! `fwdkin jacobian`: the geometric (or analytical) Jacobian of a frame, and
//! the manipulability measure.

use crate::common::{load_model, CmdResult};
use fwdkin::analysis::{check_planar, Task};
use fwdkin::jacobian::{Reference, ROW_LABELS};
use fwdkin::orientation::Representation;
use serde_json::json;

/// Arguments of `fwdkin jacobian`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// Joint values, comma-separated, in the model's variable order.
    #[arg(long, allow_hyphen_values = true)]
    pub q: String,
    /// Joint angles in degrees (lengths stay in metres).
    #[arg(long)]
    pub deg: bool,
    /// The frame (default: the end effector).
    #[arg(long)]
    pub frame: Option<String>,
    /// Axes of the rows: `base` (world) or the frame's own.
    #[arg(long = "in", value_name = "base|frame", default_value = "base")]
    pub reference: String,
    /// `geometric`, or the analytical Jacobian of `rpy` or `zyz` angles
    /// (rows 4-6 are then the angles' rates, in world axes).
    #[arg(long, default_value = "geometric")]
    pub kind: String,
    /// Rows that the manipulability √det(J Jᵀ) is taken over: a task as in
    /// `fwdkin analyze` (default: `planar-position` for a planar chain, else `pose`).
    #[arg(long)]
    pub task: Option<String>,
    /// Output format.
    #[arg(long, value_name = "text|json", default_value = "text")]
    pub format: String,
}

/// Runs `fwdkin jacobian`.
pub fn run(args: Args) -> CmdResult {
    let model = load_model(&args.model)?;
    let q = crate::cmd::analyze::parse_q(&model, &args.q, args.deg)?;
    let frame = match &args.frame {
        Some(f) => model.frame_index(f).map_err(|e| e.to_string())?,
        None => *model
            .end_effector_frames()
            .first()
            .ok_or("the model has no end-effector frame; choose one with --frame")?,
    };
    let frame_name = &model.frames()[frame].name;
    let reference = match args.reference.as_str() {
        "base" | "world" => Reference::World,
        "frame" => Reference::Frame,
        other => return Err(format!("--in: expected base or frame, got '{other}'")),
    };
    let (jac, phi, repr) = match args.kind.as_str() {
        "geometric" => (
            model
                .jacobian(&q, frame, reference)
                .map_err(|e| e.to_string())?,
            None,
            None,
        ),
        k => {
            let repr: Representation = k.parse().map_err(|e: fwdkin::Error| e.to_string())?;
            if reference == Reference::Frame {
                return Err("--in frame applies to the geometric Jacobian only".into());
            }
            let (j, phi) = model
                .analytical_jacobian(&q, frame, repr)
                .map_err(|e| e.to_string())?;
            (j, Some(phi), Some(repr))
        }
    };
    let planar = check_planar(&model, Some(frame)).is_ok();
    let task = match &args.task {
        Some(t) => Task::parse(t).map_err(|e| e.to_string())?,
        None => Task::parse(if planar { "planar-position" } else { "pose" })
            .map_err(|e| e.to_string())?,
    };
    let w = jac.manipulability(&task.rows);
    let mut labels: Vec<String> = ROW_LABELS.iter().map(|s| s.to_string()).collect();
    if let Some(r) = repr {
        for (i, l) in r.labels().iter().enumerate() {
            labels[3 + i] = format!("d{l}");
        }
    }
    let names = model.variable_names();
    match args.format.as_str() {
        "json" => {
            let mut out = json!({
                "frame": frame_name,
                "in": if reference == Reference::World { "base" } else { "frame" },
                "kind": args.kind,
                "variables": names,
                "rows": labels,
                "jacobian": jac.rows(),
                "manipulability": w,
                "task": task.name,
            });
            if let (Some(r), Some(p)) = (repr, phi) {
                out[r.key()] = json!(p);
            }
            println!("{out}");
        }
        "text" => {
            let axes = if reference == Reference::World {
                "base axes"
            } else {
                "frame axes"
            };
            let what = match repr {
                None => "geometric Jacobian".to_string(),
                Some(r) => format!("analytical Jacobian ({})", r.name()),
            };
            println!("{what} of frame {frame_name} ({axes}), linear rows first");
            if let (Some(r), Some(p)) = (repr, phi) {
                let parts: Vec<String> = r
                    .labels()
                    .iter()
                    .zip(p)
                    .map(|(l, v)| format!("{l} = {v:.6}"))
                    .collect();
                println!("at {}", parts.join(", "));
            }
            let width = names.iter().map(|n| n.len()).max().unwrap_or(0).max(10);
            print!("{:>8}", "");
            for n in &names {
                print!(" {n:>width$}");
            }
            println!();
            for (r, label) in labels.iter().enumerate() {
                print!("{label:>8}");
                for v in jac.row(r) {
                    print!(" {:>width$.6}", v + 0.0);
                }
                println!();
            }
            println!(
                "manipulability sqrt(det(J J^T)) over {} ({}): {w:.6}",
                task.name,
                task.component_names().join(", ")
            );
        }
        other => return Err(format!("--format: expected text or json, got '{other}'")),
    }
    Ok(())
}
