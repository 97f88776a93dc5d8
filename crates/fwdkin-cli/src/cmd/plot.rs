//! `fwdkin plot`: draw the robot at a configuration — links as a skeleton
//! from joint origin to joint origin, joints marked by type and axis, every
//! frame as an RGB triad with its name.

use crate::common::{CmdResult, ModelAtQ};
use crate::render::{self, ImageFormat, JointKind, JointMark, Scene, Triad, View};
use fwdkin::{JointType, Model};
use std::collections::{HashMap, HashSet};

/// Arguments of `fwdkin plot`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub at: ModelAtQ,
    /// Read angles in degrees.
    #[arg(long)]
    pub deg: bool,
    /// The picture: .png or .svg.
    #[arg(long, value_name = "FILE")]
    pub out: String,
    /// How to look at the robot.
    #[arg(long, value_enum, default_value_t = View::Iso)]
    pub view: View,
}

/// Runs `fwdkin plot`.
pub fn run(args: Args) -> CmdResult {
    ImageFormat::of(&args.out)?;
    let (model, q, _) = args.at.load(args.deg, false)?;
    let scene = scene(&model, &q, model.name())?;
    render::draw_robot(&args.out, &scene, args.view)
}

/// The skeleton, joints and frames of `model` at `q`.
pub fn scene(model: &Model, q: &[f64], title: &str) -> Result<Scene, String> {
    let mut data = model.data();
    model
        .forward_kinematics(q, &mut data)
        .map_err(|e| e.to_string())?;
    let mut s = Scene {
        title: title.to_string(),
        ..Scene::default()
    };
    let placements = model.joint_placements(&data).map_err(|e| e.to_string())?;
    for (joint, placement) in model.joints().iter().zip(placements) {
        let o_m_parent = data.o_m_link[joint.parent().index()];
        let at = placement.world_T_joint.translation;
        let child = data.o_m_link[joint.child().index()].translation;
        s.links.push((o_m_parent.translation, at));
        let kind = match joint.joint_type {
            JointType::Revolute | JointType::Continuous | JointType::Helical { .. } => {
                JointKind::Revolute
            }
            JointType::Prismatic => JointKind::Prismatic,
            _ => JointKind::Fixed,
        };
        if kind == JointKind::Prismatic {
            s.slides.push((at, child));
        }
        s.joints.push(JointMark {
            position: at,
            // Fixed, floating, ball and free joints have no single axis.
            axis: placement.world_axis.unwrap_or([0.0; 3]),
            kind,
        });
    }
    // Frames placed away from their link (DH frames, the tool): a segment too.
    for (f, frame) in model.frames().iter().enumerate() {
        let o = data.o_m_frame[f].translation;
        let l = data.o_m_link[frame.link().index()].translation;
        if !frame.placement.is_identity() && dist(o, l) > 1e-9 {
            s.links.push((l, o));
        }
    }
    // One triad per distinct pose, named after all its frames; the end
    // effectors and the base are the labels a crowded picture keeps.
    // Sets and a hash of positions, not searches of lists: a 10⁵-link chain
    // draws in linear time.
    let mut ends: HashSet<usize> = model
        .end_effector_frames()
        .into_iter()
        .map(|f| f.index())
        .collect();
    let parents: HashSet<usize> = model.joints().iter().map(|j| j.parent().index()).collect();
    ends.extend(
        (0..model.frames().len()).filter(|&f| !parents.contains(&model.frames()[f].link().index())),
    );
    let mut triads: Vec<(fwdkin::Pose, Vec<String>, bool)> = Vec::new();
    // Triads by their position rounded to 1e-7 m: equal poses share a bucket.
    let mut at: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (f, frame) in model.frames().iter().enumerate() {
        let pose = data.o_m_frame[f];
        let important = f == 0 || ends.contains(&f);
        let key = pose.translation.map(|x| (x * 1e7).round() as i64);
        let bucket = at.entry(key).or_default();
        match bucket
            .iter()
            .copied()
            .find(|&t| triads[t].0.max_abs_diff(&pose) < 1e-9)
        {
            Some(t) => {
                triads[t].1.push(frame.name.clone());
                triads[t].2 |= important;
            }
            None => {
                bucket.push(triads.len());
                triads.push((pose, vec![frame.name.clone()], important));
            }
        }
    }
    s.triads = triads
        .into_iter()
        .map(|(p, names, important)| {
            let r = p.rotation;
            Triad {
                origin: p.translation,
                axes: [0, 1, 2].map(|c| [r[0][c], r[1][c], r[2][c]]),
                label: triad_label(&names),
                important,
            }
        })
        .collect();
    Ok(s)
}

/// Names shown beside one triad at most; the rest are counted.
const MAX_NAMES_PER_LABEL: usize = 3;
/// Characters of one name shown at most in a label.
const MAX_NAME_CHARS: usize = 40;

/// The label of a triad: its frames' names, a few of them, each cut to a
/// readable length (a picture is no place for a 1 MB name).
fn triad_label(names: &[String]) -> String {
    let cut = |n: &String| -> String {
        if n.chars().count() > MAX_NAME_CHARS {
            let head: String = n.chars().take(MAX_NAME_CHARS - 1).collect();
            format!("{head}…")
        } else {
            n.clone()
        }
    };
    let mut label: Vec<String> = names.iter().take(MAX_NAMES_PER_LABEL).map(cut).collect();
    if names.len() > MAX_NAMES_PER_LABEL {
        label.push(format!("+{} more", names.len() - MAX_NAMES_PER_LABEL));
    }
    label.join(", ")
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        dist(a, b) < 1e-12
    }

    #[test]
    fn planar_2r_skeleton_runs_through_the_joints_to_the_tool() {
        let m = fwdkin::builtin::load("planar2r").unwrap();
        let q1 = std::f64::consts::FRAC_PI_2;
        let s = scene(&m, &[q1, 0.0], "2r").unwrap();
        // Joints at the base and at the elbow (a1 = 1 along y for q1 = 90°).
        assert_eq!(s.joints.len(), 2);
        assert!(close(s.joints[0].position, [0.0, 0.0, 0.0]));
        assert!(close(s.joints[1].position, [0.0, 1.0, 0.0]));
        assert!(s
            .joints
            .iter()
            .all(|j| j.kind == JointKind::Revolute && close(j.axis, [0.0, 0.0, 1.0])));
        // The tool triad at (0, 2, 0): Siciliano's tool frame, n = z0 and
        // a (its z axis) along link 2.
        let tool = s.triads.iter().find(|t| t.label.contains("tool")).unwrap();
        assert!(close(tool.origin, [0.0, 2.0, 0.0]));
        assert!(close(tool.axes[0], [0.0, 0.0, 1.0]));
        assert!(close(tool.axes[2], [0.0, 1.0, 0.0]));
        // Some link segment ends at the tool.
        assert!(s.links.iter().any(|&(_, b)| close(b, [0.0, 2.0, 0.0])));
    }

    #[test]
    fn prismatic_joints_get_a_slide() {
        let m = fwdkin::builtin::load("cartesian").unwrap();
        let s = scene(&m, &[0.2, 0.3, 0.4], "ppp").unwrap();
        assert_eq!(s.slides.len(), 3);
        let travel: Vec<f64> = s.slides.iter().map(|&(a, b)| dist(a, b)).collect();
        for (t, want) in travel.iter().zip([0.2, 0.3, 0.4]) {
            assert!((t - want).abs() < 1e-12, "{travel:?}");
        }
    }
}
