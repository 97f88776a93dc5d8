//! The library's model builders and whole-model tools (workspace, symbolic
//! FK, conversion, analysis), called with plain Rust values: the second and
//! last adapter between this package and the fwdkin library.

use fwdkin::elementary::ConstTransform;
use fwdkin::export::convert::{convert as convert_chain, Output, Target};
use fwdkin::expr::Expr;
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::frontend::ets::EtsChain;
use fwdkin::symbolic::Language;
use fwdkin::workspace::{self, Method, RangeOverride};
use fwdkin::{Error, JointType, LoadOptions, Model, Pose, Result};

/// `fwdkin::load_with_options`: `builtin:NAME` or a URDF, xacro, MJCF or TOML
/// file (its warnings in [`Model::diagnostics`]).
pub fn load(
    spec: &str,
    xacro_args: Vec<(String, String)>,
    package_paths: Vec<String>,
) -> Result<Model> {
    let options = LoadOptions {
        xacro_args,
        package_paths: package_paths.into_iter().map(Into::into).collect(),
    };
    fwdkin::load_with_options(spec, &options)
}

/// Whether `spec` names a URDF file (which pickles as its text).
pub fn is_urdf_file(spec: &str) -> bool {
    !spec.starts_with("builtin:") && fwdkin::detect_format(spec) == fwdkin::FileFormat::Urdf
}

/// A URDF from a string; `file_name` is named in errors.
pub fn from_urdf_string(text: &str, file_name: Option<&str>) -> Result<Model> {
    fwdkin::frontend::urdf::load_str(text, file_name)
}

/// One row of a DH table as given: θ, d, a, α, and the joint type.
pub struct DhInput {
    /// θ, d, a, α (θ is an offset for a revolute joint, d for a prismatic one).
    pub row: [f64; 4],
    /// Prismatic instead of revolute.
    pub prismatic: bool,
    /// Added to the joint variable.
    pub offset: f64,
    /// Limits on the joint variable.
    pub limits: Option<(f64, f64)>,
}

/// A model from a DH table (standard, or Craig's modified convention).
pub fn from_dh(
    name: &str,
    rows: Vec<DhInput>,
    modified: bool,
    base: Option<Pose>,
    tool: Option<Pose>,
) -> Result<Model> {
    let rows = rows
        .into_iter()
        .map(|r| {
            let [theta, d, a, alpha] = r.row;
            let mut row = if r.prismatic {
                DhRow::prismatic(theta, a, alpha)
            } else {
                DhRow::revolute(d, a, alpha)
            };
            row.theta = Expr::Num(theta);
            row.d = Expr::Num(d);
            row.offset = r.offset;
            if let Some((lo, hi)) = r.limits {
                row = row.with_limits(lo, hi);
            }
            row
        })
        .collect();
    let convention = if modified {
        Convention::Modified
    } else {
        Convention::Standard
    };
    let mut table = DhTable::new(name, convention, rows);
    if let Some(b) = base {
        table.base = ConstTransform::from_pose(b);
    }
    if let Some(t) = tool {
        table.tool = ConstTransform::from_pose(t);
    }
    table.to_model()
}

/// A model from an ETS string with parameter values.
pub fn from_ets(name: &str, text: &str, params: Vec<(String, f64)>) -> Result<Model> {
    let mut chain = EtsChain::parse(name, text)?;
    chain.params.extend(params);
    chain.to_model()
}

/// A pose from a row-major 4×4 matrix (checked to be rigid).
pub fn pose_from_matrix(m: &[[f64; 4]; 4]) -> Result<Pose> {
    Pose::from_matrix(m).map_err(|e| Error::unsupported("matrix", e.to_string()))
}

/// The name of a joint type (`revolute`, `prismatic`, ...).
pub fn joint_type_name(t: JointType) -> &'static str {
    t.name()
}

/// Workspace sampling options as given from Python.
pub struct WorkspaceArgs {
    /// The frame (`None`: the first end effector).
    pub frame: Option<String>,
    /// `random`, `sobol` or `grid`.
    pub method: String,
    /// Samples.
    pub samples: u64,
    /// Seed.
    pub seed: u64,
    /// `(joint, lower, upper)` replacing or supplying limits.
    pub ranges: Vec<(String, f64, f64)>,
}

/// Samples the workspace; with `keep_points`, also every sampled position
/// (in sample order).
pub fn workspace(
    model: &Model,
    args: WorkspaceArgs,
    keep_points: bool,
) -> Result<(workspace::Workspace, Vec<[f64; 3]>)> {
    let method: Method = args.method.parse()?;
    let options = workspace::Options {
        frame: args.frame,
        method,
        samples: args.samples,
        seed: args.seed,
        ranges: args
            .ranges
            .into_iter()
            .map(|(joint, lower, upper)| RangeOverride {
                joint,
                lower,
                upper,
            })
            .collect(),
    };
    if !keep_points {
        return Ok((workspace::sample(model, &options, None)?, Vec::new()));
    }
    let chunks = std::sync::Mutex::new(Vec::<(u64, Vec<[f64; 3]>)>::new());
    let keep = |c: &workspace::Chunk<'_>| {
        let mut chunks = chunks.lock().unwrap_or_else(|p| p.into_inner());
        chunks.push((c.first, c.positions.to_vec()));
    };
    let ws = workspace::sample(model, &options, Some(&keep))?;
    let mut chunks = chunks.into_inner().unwrap_or_else(|p| p.into_inner());
    chunks.sort_by_key(|c| c.0);
    // A pass that is rerun (a pilot that looked planar) reports its chunks
    // again, with the same samples: keep one copy of each, in sample order.
    let mut points: Vec<[f64; 3]> = Vec::new();
    let mut main: Vec<(u64, Vec<[f64; 3]>)> = Vec::new();
    for c in chunks.into_iter().rev() {
        if main.iter().any(|m| m.0 == c.0) {
            continue;
        }
        main.push(c);
    }
    main.sort_by_key(|c| c.0);
    for (_, p) in main {
        points.extend(p);
    }
    Ok((ws, points))
}

/// Symbolic FK of `frame` as text, LaTeX or code.
pub fn symbolic(
    model: &Model,
    frame: &str,
    format: &str,
    name: &str,
    substitute_params: bool,
) -> Result<String> {
    let options = fwdkin::symbolic::Options {
        substitute_params,
        ..Default::default()
    };
    let fk = fwdkin::symbolic::forward_kinematics(model, frame, &options)?;
    Ok(match format {
        "text" => fk.to_text(),
        "latex" => fk.to_latex(),
        "python" => fk.to_code(Language::Python, name)?,
        "rust" => fk.to_code(Language::Rust, name)?,
        "c" => fk.to_code(Language::C, name)?,
        other => {
            return Err(Error::UnknownName {
                kind: "symbolic format",
                name: other.to_string(),
                expected: ["text", "latex", "python", "rust", "c"]
                    .map(String::from)
                    .to_vec(),
            })
        }
    })
}

/// The model in another description (`dh`, `mdh`, `poe`, `ets` as TOML or
/// text; `urdf` for the whole model), with what it could not hold.
pub fn convert(
    model: &Model,
    to: &str,
    frame: Option<&str>,
    text: bool,
    tolerance: f64,
) -> Result<fwdkin::export::Written> {
    let target = match to {
        "urdf" => {
            if frame.is_some() || text {
                return Err(Error::InvalidArgument {
                    argument: "frame and format".into(),
                    reason: "they apply to dh, mdh, poe and ets; to='urdf' writes the whole model"
                        .into(),
                });
            }
            return fwdkin::export::urdf::to_urdf(model);
        }
        "dh" => Target::Dh,
        "mdh" => Target::Mdh,
        "poe" => Target::Poe,
        "ets" => Target::Ets,
        other => {
            return Err(Error::UnknownName {
                kind: "target",
                name: other.to_string(),
                expected: ["dh", "mdh", "poe", "ets", "urdf"]
                    .map(String::from)
                    .to_vec(),
            })
        }
    };
    let output = if text { Output::Text } else { Output::Toml };
    let options = fwdkin::derive::DeriveOptions { tolerance };
    convert_chain(model, target, frame, output, &options)
}

/// Mobility, redundancy and Jacobian rank of a frame for a task.
pub fn analyze(
    model: &Model,
    task: Option<&str>,
    frame: Option<fwdkin::FrameId>,
    samples: usize,
    seed: u64,
    singularities: bool,
) -> Result<fwdkin::analysis::Analysis> {
    let task = task.map(fwdkin::analysis::Task::parse).transpose()?;
    let options = fwdkin::analysis::AnalysisOptions {
        task,
        frame,
        samples,
        seed,
        singularities,
    };
    fwdkin::analysis::analyze(model, &options)
}
