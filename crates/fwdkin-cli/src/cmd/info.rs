//! `fwdkin info`: a model's joints in q order, its frames, degrees of mobility
//! and its tree of links and joints.

use crate::common::{self, short, table, CmdResult, Format};
use fwdkin::escape::terminal_text;
use fwdkin::pose::IDENTITY_ROTATION;
use fwdkin::{Joint, JointType, Limits, Model};

/// Arguments of `fwdkin info`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Runs `fwdkin info`.
pub fn run(args: Args) -> CmdResult {
    let model = common::load_model(&args.model)?;
    match args.format {
        Format::Text => common::out_str(&text(&model)),
        // The library's model summary (feature `serde`), on one line,
        // streamed into the output.
        Format::Json => common::out_json(&fwdkin::serialize::ModelSummary(&model)),
    }
}

/// A joint type for people (`revolute`, `helical (pitch 0.1)`).
fn type_text(t: JointType) -> String {
    match t {
        JointType::Helical { pitch } => format!("helical (pitch {})", short(pitch)),
        t => t.name().to_string(),
    }
}

/// An axis for people: `z`, `-y`, or `[0.6, 0, 0.8]`.
fn axis_text(a: [f64; 3]) -> String {
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        let others_zero = (0..3).filter(|&k| k != i).all(|k| a[k] == 0.0);
        if others_zero && a[i] == 1.0 {
            return name.to_string();
        }
        if others_zero && a[i] == -1.0 {
            return format!("-{name}");
        }
    }
    format!("[{}, {}, {}]", short(a[0]), short(a[1]), short(a[2]))
}

/// Limits for people, with degrees beside radians for angles.
fn limits_text(l: Option<Limits>, angular: bool) -> String {
    match l {
        None => "none".into(),
        Some(l) if angular => format!(
            "[{}, {}] rad = [{}°, {}°]",
            short(l.lower),
            short(l.upper),
            short(l.lower.to_degrees()),
            short(l.upper.to_degrees())
        ),
        Some(l) => format!("[{}, {}] m", short(l.lower), short(l.upper)),
    }
}

/// Whether a joint has an axis worth showing.
fn has_axis(j: &Joint) -> bool {
    !matches!(
        j.joint_type,
        JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free
    )
}

/// What a joint's `q` entries are, by component: `angle`, `length`, `quaternion`.
fn component_text(j: &Joint, v: &fwdkin::Variable) -> &'static str {
    let quat_from = match j.joint_type {
        JointType::Ball => 0,
        JointType::Free => 3,
        _ => usize::MAX,
    };
    if v.component >= quat_from {
        "quaternion"
    } else if v.angular {
        "angle"
    } else {
        "length"
    }
}

/// `q[a..b]` for people (`q[3]` for one entry, `q[3..7]` for several), 0-based.
fn range_text(r: &std::ops::Range<usize>) -> String {
    if r.len() == 1 {
        format!("q[{}]", r.start)
    } else {
        format!("q[{}..{}]", r.start, r.end)
    }
}

/// The `q` layout, keyframes, equalities and frame aliases (models from MJCF
/// have them): the text sections after the frames, each only when non-empty.
fn extras_text(model: &Model) -> String {
    let joints = model.joints();
    let mut out = String::new();
    if model.has_quaternions() {
        out += "\nq layout (0-based; quaternions w x y z, normalised before use):\n";
        let mut rows = vec![vec![
            "joint".to_string(),
            "type".into(),
            "q entries".into(),
            "velocity DOF (Jacobian columns)".into(),
        ]];
        for s in model.q_layout() {
            let v = if s.v.len() == 1 {
                format!("{}", s.v.start)
            } else {
                format!("{}..{}", s.v.start, s.v.end)
            };
            rows.push(vec![
                terminal_text(&joints[s.joint().index()].name),
                type_text(joints[s.joint().index()].joint_type),
                range_text(&s.q),
                v,
            ]);
        }
        out += &table(&rows, "  ");
    }
    if !model.configurations().is_empty() {
        out += "
named configurations (MJCF keyframes; use their q with --q):
";
        for c in model.configurations() {
            let q: Vec<String> = c.q.iter().map(|&x| short(x)).collect();
            out += &format!(
                "  {}: {}
",
                terminal_text(&c.name),
                q.join(" ")
            );
        }
    }
    if !model.equalities().is_empty() {
        out += "
equality constraints (kept, not applied by FK):
";
        for e in model.equalities() {
            out += &format!(
                "  {}
",
                terminal_text(&e.describe())
            );
        }
    }
    if !model.frame_aliases().is_empty() {
        // `site:hand` for frame `hand` goes without saying; others are listed.
        let (plain, other): (Vec<_>, Vec<_>) =
            model.frame_aliases().into_iter().partition(|(alias, f)| {
                alias
                    .split_once(':')
                    .is_some_and(|(_, bare)| bare == model.frames()[f.index()].name)
            });
        out += &format!(
            "\nframe aliases: {} frames also answer to body:NAME, site:NAME or camera:NAME\n",
            plain.len()
        );
        let rows: Vec<Vec<String>> = other
            .iter()
            .map(|(alias, f)| {
                vec![
                    terminal_text(alias),
                    format!("= {}", terminal_text(&model.frames()[f.index()].name)),
                ]
            })
            .collect();
        if !rows.is_empty() {
            out += &table(&rows, "  ");
        }
    }
    out
}

fn text(model: &Model) -> String {
    let joints = model.joints();
    let mut out = format!("model: {}\n", terminal_text(model.name()));
    if model.has_quaternions() {
        out += &format!(
            "degrees of mobility: {} ({} joints, {} links); q has {} entries (ball and free \
             joints take a quaternion)\n",
            model.nv(),
            joints.len(),
            model.links().len(),
            model.nq()
        );
    } else {
        out += &format!(
            "degrees of mobility: {} ({} joints, {} links)\n",
            model.dof(),
            joints.len(),
            model.links().len()
        );
    }
    if !model.unbound_params().is_empty() {
        out += &format!(
            "symbolic parameters without a value: {}\n",
            model.unbound_params().join(", ")
        );
    }

    // Joint variables, in q order.
    out += "\njoint variables (the order of q):\n";
    let of_joint = |v: &fwdkin::Variable| &joints[v.joint().index()];
    let with_offset = model.variables().iter().any(|v| of_joint(v).offset != 0.0);
    let with_flip = model.variables().iter().any(|v| of_joint(v).flip);
    let mut header = vec!["#", "name", "type", "axis", "limits"];
    header.extend(with_offset.then_some("offset"));
    header.extend(with_flip.then_some("flip"));
    let mut rows = vec![header.iter().map(|h| h.to_string()).collect::<Vec<_>>()];
    for (i, v) in model.variables().iter().enumerate() {
        let j = of_joint(v);
        let mut t = type_text(j.joint_type);
        if j.joint_type.dof() > 1 {
            t += &format!(" ({})", component_text(j, v));
        }
        let axis = if has_axis(j) {
            axis_text(j.axis)
        } else {
            "-".into()
        };
        let mut row = vec![
            (i + 1).to_string(),
            v.name.clone(),
            t,
            axis,
            limits_text(v.limits, v.angular),
        ];
        // Offset and flip act on the joint's first variable only.
        let first = v.component == 0;
        if with_offset {
            row.push(if first { short(j.offset) } else { "0".into() });
        }
        if with_flip {
            row.push(if first && j.flip { "yes" } else { "no" }.into());
        }
        rows.push(row);
    }
    if model.dof() == 0 {
        out += "  (none)\n";
    } else {
        out += &table(&rows, "  ");
    }
    // The rows of a 10⁶-joint model are hundreds of MB: gone before the next table.
    drop(rows);

    let mimics: Vec<(&Joint, fwdkin::model::Mimic)> =
        joints.iter().filter_map(|j| Some((j, j.mimic?))).collect();
    if !mimics.is_empty() {
        out += "\nmimic joints (no variable of their own):\n";
        let rows: Vec<Vec<String>> = mimics
            .iter()
            .map(|&(j, m)| {
                vec![
                    j.name.clone(),
                    format!(
                        "= {} · {} + {}",
                        short(m.multiplier),
                        joints[m.joint().index()].name,
                        short(m.offset)
                    ),
                    type_text(j.joint_type),
                    axis_text(j.axis),
                ]
            })
            .collect();
        out += &table(&rows, "  ");
    }

    // Frames.
    out += "\nframes:\n";
    let mut rows = vec![vec![
        "name".to_string(),
        "on link".into(),
        "placement".into(),
    ]];
    for f in model.frames() {
        let p = &f.placement.value;
        let placement = if f.placement.is_identity() {
            "link frame".to_string()
        } else {
            let t = p.translation;
            let mut s = format!("p = [{}, {}, {}]", short(t[0]), short(t[1]), short(t[2]));
            if p.rotation != IDENTITY_ROTATION {
                s += ", rotated";
            }
            s
        };
        rows.push(vec![
            f.name.clone(),
            model.links()[f.link().index()].name.clone(),
            placement,
        ]);
    }
    out += &table(&rows, "  ");
    drop(rows);
    let ee: Vec<&str> = model
        .end_effector_frames()
        .iter()
        .map(|&f| model.frames()[f.index()].name.as_str())
        .collect();
    out += &format!(
        "end effector (fk --frames ee): {}\n",
        terminal_text(&ee.join(", "))
    );

    out += &extras_text(model);
    out += "\ntree:\n";
    out += &tree(model, "  ");
    out
}

/// The tree of links and joints, one link per line, children indented under
/// their parent: `└─ JOINT (type axis) → LINK  [frames on it]`.
fn tree(model: &Model, indent: &str) -> String {
    let links = model.links();
    let joints = model.joints();
    let children = model.child_joints();
    // Frames other than the link's own, shown beside the link.
    let mut extra_frames: Vec<Vec<&str>> = vec![Vec::new(); links.len()];
    for f in model.frames() {
        if f.name != links[f.link().index()].name {
            extra_frames[f.link().index()].push(&f.name);
        }
    }
    let link_text = |l: usize| {
        terminal_text(&if extra_frames[l].is_empty() {
            links[l].name.clone()
        } else {
            format!("{}  [{}]", links[l].name, extra_frames[l].join(", "))
        })
    };
    let mut out = format!("{indent}{}\n", link_text(0));
    // Iterative depth-first walk (deep chains must not overflow the stack):
    // (joint, prefix of its line, whether it is its parent's last child, depth).
    // Indentation stops growing at MAX_INDENT levels, so that the text stays
    // linear in the model's size; deeper lines say their depth instead.
    const MAX_INDENT: usize = 32;
    let mut stack: Vec<(usize, String, bool, usize)> = Vec::new();
    let push_children =
        |stack: &mut Vec<(usize, String, bool, usize)>, l: usize, prefix: &str, depth: usize| {
            let n = children[l].len();
            for (k, &j) in children[l].iter().enumerate().rev() {
                stack.push((j.index(), prefix.to_string(), k + 1 == n, depth));
            }
        };
    push_children(&mut stack, 0, "", 1);
    while let Some((j, prefix, last, depth)) = stack.pop() {
        let joint = &joints[j];
        let mut label = type_text(joint.joint_type);
        if has_axis(joint) {
            label += &format!(" {}", axis_text(joint.axis));
        }
        if let Some(m) = joint.mimic {
            label += &format!(
                ", mimics {}",
                terminal_text(&joints[m.joint().index()].name)
            );
        }
        let deep = if depth > MAX_INDENT {
            format!("[depth {depth}] ")
        } else {
            String::new()
        };
        out += &format!(
            "{indent}{prefix}{}{deep}{} ({label}) → {}\n",
            if last { "└─ " } else { "├─ " },
            terminal_text(&joint.name),
            link_text(joint.child().index())
        );
        let child_prefix = if depth < MAX_INDENT {
            format!("{prefix}{}", if last { "   " } else { "│  " })
        } else {
            prefix
        };
        push_children(&mut stack, joint.child().index(), &child_prefix, depth + 1);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_shows_every_branch_indented_under_its_parent() {
        let m = crate::common::test_tree();
        assert_eq!(
            tree(&m, ""),
            "body\n\
             ├─ l_hip (revolute y) → l_thigh\n\
             │  └─ l_knee (prismatic -z) → l_shin\n\
             │     └─ l_ankle (fixed) → l_foot  [tcp]\n\
             └─ r_hip (revolute y) → r_thigh\n\
             \x20  └─ r_knee (prismatic -z, mimics l_knee) → r_shin\n"
        );
    }

    #[test]
    fn text_lists_variables_in_q_order_mimics_and_end_effectors() {
        let t = text(&crate::common::test_tree());
        assert!(
            t.starts_with("model: biped\ndegrees of mobility: 3 (5 joints, 6 links)\n"),
            "{t}"
        );
        assert!(
            t.contains("  1  l_hip   revolute   y     [-1, 1] rad = [-57.29578°, 57.29578°]\n"),
            "{t}"
        );
        assert!(
            t.contains("  2  l_knee  prismatic  -z    [0, 0.5] m\n"),
            "{t}"
        );
        assert!(
            t.contains("  r_knee  = 2 · l_knee + 0.1  prismatic  -z\n"),
            "{t}"
        );
        assert!(t.contains("  tcp      l_foot   p = [0.05, 0, 0]\n"), "{t}");
        // The leaf links: no tool frame in this model.
        assert!(
            t.contains("end effector (fk --frames ee): l_foot, r_shin\n"),
            "{t}"
        );
    }

    #[test]
    fn deep_chains_print_without_recursion() {
        use fwdkin::elementary::ConstTransform;
        use fwdkin::model::JointSpec;
        let mut b = fwdkin::ModelBuilder::new("deep");
        b.add_named_link("l0");
        for i in 1..=20_000 {
            b.add_named_link(format!("l{i}"));
            b.add_joint(
                JointSpec::of_type(format!("j{i}"), JointType::Revolute)
                    .between(format!("l{}", i - 1), format!("l{i}"))
                    .origin(ConstTransform::identity())
                    .axis([0.0, 0.0, 1.0]),
            );
        }
        let t = tree(&b.build().unwrap(), "");
        assert_eq!(t.lines().count(), 20_001);
        let last = t.lines().last().unwrap();
        assert_eq!(
            last,
            format!(
                "{}└─ [depth 20000] j20000 (revolute z) → l20000",
                " ".repeat(93)
            )
        );
        assert!(t.len() < 20_001 * 150, "linear in the depth");
    }

    #[test]
    fn axes_print_by_name_when_on_a_coordinate_axis() {
        assert_eq!(axis_text([0.0, 0.0, 1.0]), "z");
        assert_eq!(axis_text([0.0, -1.0, 0.0]), "-y");
        assert_eq!(axis_text([0.6, 0.0, 0.8]), "[0.6, 0, 0.8]");
    }

    #[test]
    fn limits_show_degrees_for_angles() {
        let l = Some(Limits {
            lower: -std::f64::consts::FRAC_PI_2,
            upper: 1.0,
        });
        assert_eq!(
            limits_text(l, true),
            "[-1.570796, 1] rad = [-90°, 57.29578°]"
        );
        assert_eq!(limits_text(l, false), "[-1.570796, 1] m");
        assert_eq!(limits_text(None, true), "none");
    }
}
