//! `fwdkin analyze`: degrees of mobility, task DOF, kinematic redundancy,
//! generic rank of the task Jacobian and (on request) singular configurations.

use crate::common::{fixed6, load_model, CmdResult, Format};
use fwdkin::analysis::{analyze, AnalysisOptions, Task};

/// Arguments of `fwdkin analyze`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// The task: position, orientation, pose, planar, planar-position, or
    /// components such as x,y,z,yaw (default: planar-position for a planar chain, else pose).
    #[arg(long)]
    pub task: Option<String>,
    /// The frame (default: the end effector).
    #[arg(long)]
    pub frame: Option<String>,
    /// Search for configurations where the task Jacobian loses rank.
    #[arg(long)]
    pub singularities: bool,
    /// Configurations sampled for the generic rank.
    #[arg(long, default_value_t = 64, value_parser = crate::values::at_least_one)]
    pub samples: usize,
    /// Seed of the sampler.
    #[arg(long, default_value_t = AnalysisOptions::default().seed)]
    pub seed: u64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Runs `fwdkin analyze`.
pub fn run(args: Args) -> CmdResult {
    let model = load_model(&args.model)?;
    let frame = match &args.frame {
        Some(f) => Some(model.frame_id(f).map_err(|e| e.to_string())?),
        None => None,
    };
    let task = match &args.task {
        Some(t) => Some(Task::parse(t).map_err(|e| e.to_string())?),
        None => None,
    };
    let opts = AnalysisOptions {
        task,
        frame,
        samples: args.samples,
        seed: args.seed,
        singularities: args.singularities,
    };
    let a = analyze(&model, &opts).map_err(|e| e.to_string())?;
    match args.format {
        Format::Json => {
            let out = crate::common::json_with_model(model.name(), &a)?;
            crate::outln!("{out}");
        }
        Format::Text => {
            crate::outln!(
                "model {}, frame {}, task {} ({})",
                model.name(),
                a.frame,
                a.task.name,
                a.task.component_names().join(", ")
            );
            crate::outln!("planar chain: {}", if a.planar { "yes" } else { "no" });
            crate::outln!(
                "degrees of mobility  n = {} ({})",
                a.n,
                a.variables.join(", ")
            );
            crate::outln!("task DOF             m = {}", a.m);
            if a.redundant {
                crate::outln!(
                    "kinematically redundant: yes, degree of redundancy n - m = {}",
                    a.degree
                );
            } else if a.m > a.n {
                crate::outln!(
                    "kinematically redundant: no (m > n: the joints cannot produce every task motion)"
                );
            } else {
                crate::outln!("kinematically redundant: no (n = m)");
            }
            let note = if a.jacobian_rank < a.m {
                format!(
                    ": below m, only {} independent task motions",
                    a.jacobian_rank
                )
            } else {
                String::new()
            };
            crate::outln!(
                "generic rank of the task Jacobian: {} (max over {} sampled configurations){note}",
                a.jacobian_rank,
                a.samples
            );
            if args.singularities {
                if a.singularities.is_empty() {
                    crate::outln!("singular configurations: none found");
                } else {
                    crate::outln!(
                        "singular configurations found (rank < {}):",
                        a.jacobian_rank
                    );
                    for s in &a.singularities {
                        let q: Vec<String> = s.q.iter().map(|&v| fixed6(v)).collect();
                        let how = match s.swept {
                            Some(k) => format!("met sweeping {}", model.variables()[k].name),
                            None => "the zero configuration".to_string(),
                        };
                        crate::outln!("  q = [{}]  rank {}  ({how})", q.join(", "), s.rank);
                    }
                }
                if !a.search_complete {
                    crate::outln!(
                        "(the search stopped at its work budget of {} joint-steps before sweeping \
                         every variable: a long chain; more singularities may exist)",
                        fwdkin::analysis::MAX_WORK
                    );
                }
            }
        }
    }
    Ok(())
}
