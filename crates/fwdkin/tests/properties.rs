//! Property tests (proptest) of the invariants other tests check by hand, on
//! random serial chains of revolute and prismatic joints with random origins
//! and axes, written as URDF text and loaded as a user's file would be:
//!
//! - compiled FK = a reference tree walk, computed here with plain 4×4
//!   matrices (URDF's `Trans(xyz)·Rz(y)·Ry(p)·Rx(r)`, then Rodrigues or a
//!   slide along the axis), independent of fwdkin's pose code, to 1e-12;
//! - the batch evaluator = one configuration at a time;
//! - export → load round trips (URDF, MJCF, and the DH, modified DH, POE and
//!   ETS model files of `fwdkin convert`) give the same poses;
//! - relative placements from a filled `Data` compose (`a_T_b · b_T_c = a_T_c`)
//!   and equal the reference matrices' `inv(world_T_a) · world_T_b`;
//! - the pose laws: inverse, associativity, `(a·b)⁻¹ = b⁻¹·a⁻¹`, points.
//!
//! A failing case is shrunk and printed with its URDF; proptest stores its
//! seed under `proptest-regressions/` so it is tried first next time.

use fwdkin::export::convert::{convert, Output, Target};
use fwdkin::frontend::{mjcf, model_file, urdf};
use fwdkin::{Model, Pose};
use proptest::prelude::*;
use std::f64::consts::PI;

/// A 4×4 homogeneous matrix, row-major.
type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn identity() -> M4 {
    let mut m = [[0.0; 4]; 4];
    (0..4).for_each(|i| m[i][i] = 1.0);
    m
}

fn translation(t: [f64; 3]) -> M4 {
    let mut m = identity();
    (0..3).for_each(|i| m[i][3] = t[i]);
    m
}

fn rotation(r: [[f64; 3]; 3]) -> M4 {
    let mut m = identity();
    (0..3).for_each(|i| (0..3).for_each(|j| m[i][j] = r[i][j]));
    m
}

/// URDF's `rpy`: `Rz(yaw)·Ry(pitch)·Rx(roll)`, written out.
fn rpy(r: f64, p: f64, y: f64) -> M4 {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    rotation([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])
}

/// Rotation by `angle` about the unit axis `k` (Rodrigues).
fn axis_angle(k: [f64; 3], angle: f64) -> M4 {
    let (s, c) = angle.sin_cos();
    let v = 1.0 - c;
    let [x, y, z] = k;
    rotation([
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
    ])
}

/// The inverse of a rigid transform: `[Rᵀ, -Rᵀt]`.
fn rigid_inverse(m: &M4) -> M4 {
    let mut r = identity();
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = m[j][i];
        }
        r[i][3] = -(0..3).map(|k| m[k][i] * m[k][3]).sum::<f64>();
    }
    r
}

fn max_diff(p: &Pose, m: &M4) -> f64 {
    let a = p.to_matrix();
    (0..3)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| (a[i][j] - m[i][j]).abs())
        .fold(0.0, f64::max)
}

/// One joint of a random chain.
#[derive(Clone, Debug)]
struct JointGen {
    prismatic: bool,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
}

/// A random chain: its joints, a fixed tool offset, and configurations.
#[derive(Clone, Debug)]
struct Chain {
    joints: Vec<JointGen>,
    tool: ([f64; 3], [f64; 3]),
    qs: Vec<Vec<f64>>,
}

fn vec3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

/// A unit axis, away from the zero vector.
fn unit_axis() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        // The axes real robots use most, exactly.
        Just([0.0, 0.0, 1.0]),
        Just([1.0, 0.0, 0.0]),
        Just([0.0, -1.0, 0.0]),
        vec3(1.0)
            .prop_filter("a direction", |v| v.iter().map(|x| x * x).sum::<f64>()
                > 0.01)
            .prop_map(|v| {
                let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                v.map(|x| x / n)
            }),
    ]
}

fn joint() -> impl Strategy<Value = JointGen> {
    (any::<bool>(), vec3(1.0), vec3(PI), unit_axis()).prop_map(|(prismatic, xyz, rpy, axis)| {
        JointGen {
            prismatic,
            xyz,
            rpy,
            axis,
        }
    })
}

/// Chains of 1 to `max` joints, with `configs` configurations within ±3 (rad or m).
fn chain(max: usize, configs: usize) -> impl Strategy<Value = Chain> {
    (1..=max)
        .prop_flat_map(move |n| {
            (
                prop::collection::vec(joint(), n),
                (vec3(0.5), vec3(PI)),
                prop::collection::vec(prop::collection::vec(-3.0..3.0_f64, n), configs),
            )
        })
        .prop_map(|(joints, tool, qs)| Chain { joints, tool, qs })
}

/// `[a, b, c]` as a URDF attribute value (Rust prints f64 exactly).
fn triple(v: [f64; 3]) -> String {
    format!("{:?} {:?} {:?}", v[0], v[1], v[2])
}

/// The chain as URDF: links `l0 … ln` and `tool`, joints `j1 … jn` and `tool_joint`.
fn to_urdf(c: &Chain) -> String {
    let mut s = String::from("<robot name=\"random\">\n  <link name=\"l0\"/>\n");
    for (i, j) in c.joints.iter().enumerate() {
        let kind = if j.prismatic { "prismatic" } else { "revolute" };
        s += &format!(
            "  <link name=\"l{n}\"/>\n  <joint name=\"j{n}\" type=\"{kind}\">\n    \
             <parent link=\"l{i}\"/><child link=\"l{n}\"/>\n    \
             <origin xyz=\"{}\" rpy=\"{}\"/>\n    <axis xyz=\"{}\"/>\n    \
             <limit lower=\"-4.0\" upper=\"4.0\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n",
            triple(j.xyz),
            triple(j.rpy),
            triple(j.axis),
            n = i + 1
        );
    }
    s += &format!(
        "  <link name=\"tool\"/>\n  <joint name=\"tool_joint\" type=\"fixed\">\n    \
         <parent link=\"l{}\"/><child link=\"tool\"/>\n    \
         <origin xyz=\"{}\" rpy=\"{}\"/>\n  </joint>\n</robot>\n",
        c.joints.len(),
        triple(c.tool.0),
        triple(c.tool.1)
    );
    s
}

/// `world_T_l0 … world_T_ln, world_T_tool` by the reference walk.
fn reference_walk(c: &Chain, q: &[f64]) -> Vec<M4> {
    let mut t = identity();
    let mut out = vec![t];
    for (j, &qi) in c.joints.iter().zip(q) {
        let origin = mul(&translation(j.xyz), &rpy(j.rpy[0], j.rpy[1], j.rpy[2]));
        let motion = if j.prismatic {
            translation(j.axis.map(|a| a * qi))
        } else {
            axis_angle(j.axis, qi)
        };
        t = mul(&t, &mul(&origin, &motion));
        out.push(t);
    }
    let (xyz, r) = c.tool;
    out.push(mul(&t, &mul(&translation(xyz), &rpy(r[0], r[1], r[2]))));
    out
}

fn frame_names(c: &Chain) -> Vec<String> {
    (0..=c.joints.len())
        .map(|i| format!("l{i}"))
        .chain(["tool".to_string()])
        .collect()
}

/// The model's `q` for the chain's joint values (by variable name).
fn q_of(model: &Model, c: &Chain, values: &[f64]) -> Vec<f64> {
    let mut q = vec![0.0; model.dof()];
    for (i, v) in values.iter().enumerate().take(c.joints.len()) {
        let at = model.variable_id(&format!("j{}", i + 1)).unwrap().index();
        q[at] = *v;
    }
    q
}

fn load(c: &Chain) -> (Model, String) {
    let text = to_urdf(c);
    let model = urdf::load_str(&text, Some("random.urdf"))
        .unwrap_or_else(|e| panic!("the random chain does not load: {e}\n{text}"));
    (model, text)
}

/// `world_T_frame` of every named frame at `q`.
fn world_poses(model: &Model, names: &[String], q: &[f64]) -> Vec<Pose> {
    let mut data = model.data();
    model.forward_kinematics(q, &mut data).unwrap();
    names
        .iter()
        .map(|n| data.frame(model.frame_id(n).unwrap()).unwrap())
        .collect()
}

fn pose_of(xyz: [f64; 3], r: [f64; 3]) -> Pose {
    Pose::from_translation(xyz) * Pose::from_rpy(r[0], r[1], r[2])
}

fn pose() -> impl Strategy<Value = Pose> {
    (vec3(2.0), vec3(PI)).prop_map(|(t, r)| pose_of(t, r))
}

/// `default` cases, or `PROPTEST_CASES` when it is set (for a longer run).
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(256)))]

    #[test]
    fn compiled_fk_equals_the_reference_walk(c in chain(7, 4)) {
        let (model, text) = load(&c);
        let names = frame_names(&c);
        for values in &c.qs {
            let got = world_poses(&model, &names, &q_of(&model, &c, values));
            let want = reference_walk(&c, values);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                let d = max_diff(g, w);
                prop_assert!(d < 1e-12, "frame {} at q = {values:?}: {d:e}\n{text}", names[k]);
            }
        }
    }

    #[test]
    fn batch_equals_one_configuration_at_a_time(c in chain(7, 9)) {
        let (model, _) = load(&c);
        let names = frame_names(&c);
        let frames: Vec<fwdkin::FrameId> = names.iter().map(|n| model.frame_id(n).unwrap()).collect();
        let qs: Vec<Vec<f64>> = c.qs.iter().map(|v| q_of(&model, &c, v)).collect();
        let soa = fwdkin::batch::to_soa(&model, &qs).unwrap();
        let batch = fwdkin::batch::BatchFk::new(&model, &frames).unwrap();
        let mut out = vec![Pose::IDENTITY; qs.len() * frames.len()];
        batch.poses(&soa, &mut out).unwrap();
        for (i, q) in qs.iter().enumerate() {
            let single = world_poses(&model, &names, q);
            for (k, s) in single.iter().enumerate() {
                let d = out[i * frames.len() + k].max_abs_diff(s);
                prop_assert!(d < 1e-12, "configuration {i}, frame {}: {d:e}", names[k]);
            }
        }
    }

    #[test]
    fn relative_placements_compose_and_match_the_reference(
        c in chain(6, 1),
        picks in [any::<prop::sample::Index>(), any::<prop::sample::Index>(), any::<prop::sample::Index>()],
    ) {
        let (model, _) = load(&c);
        let names = frame_names(&c);
        let world = world_poses(&model, &names, &q_of(&model, &c, &c.qs[0]));
        let reference = reference_walk(&c, &c.qs[0]);
        let [a, b, cc] = picks.map(|p| p.index(names.len()));
        let rel = |x: usize, y: usize| world[x].inverse() * world[y]; // x_T_y
        let d = (rel(a, b) * rel(b, cc)).max_abs_diff(&rel(a, cc));
        prop_assert!(d < 1e-12, "{0}_T_{1} · {1}_T_{2} ≠ {0}_T_{2}: {d:e}", names[a], names[b], names[cc]);
        let want = mul(&rigid_inverse(&reference[a]), &reference[b]);
        let d = max_diff(&rel(a, b), &want);
        prop_assert!(d < 1e-12, "{}_T_{}: {d:e}", names[a], names[b]);
    }

    #[test]
    fn pose_inverse_and_composition_laws(a in pose(), b in pose(), c in pose(), p in vec3(3.0)) {
        prop_assert!((a * a.inverse()).max_abs_diff(&Pose::IDENTITY) < 1e-14);
        prop_assert!((a.inverse() * a).max_abs_diff(&Pose::IDENTITY) < 1e-14);
        prop_assert!(((a * b) * c).max_abs_diff(&(a * (b * c))) < 1e-13);
        prop_assert!((a * b).inverse().max_abs_diff(&(b.inverse() * a.inverse())) < 1e-13);
        let ab_p = (a * b).transform_point(p);
        let a_b_p = a.transform_point(b.transform_point(p));
        prop_assert!((0..3).all(|k| (ab_p[k] - a_b_p[k]).abs() < 1e-13));
        // Composition is the 4×4 product, computed here independently.
        let want = mul(&a.to_matrix(), &b.to_matrix());
        prop_assert!(max_diff(&(a * b), &want) < 1e-14);
        let back = Pose::from_matrix(&a.to_matrix()).unwrap();
        prop_assert!(back.max_abs_diff(&a) == 0.0);
    }
}

proptest! {
    // Each case derives DH, modified DH, POE and ETS forms: fewer cases.
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn export_and_load_again_gives_the_same_poses(c in chain(6, 3)) {
        let (model, text) = load(&c);
        let names = frame_names(&c);
        // URDF and MJCF keep the links' names: every frame is compared.
        let as_urdf = fwdkin::export::urdf::to_urdf(&model).unwrap().text;
        let from_urdf = urdf::load_str(&as_urdf, None).unwrap();
        let as_mjcf = fwdkin::export::mjcf::to_mjcf(&model).unwrap();
        let from_mjcf = mjcf::load_str(&as_mjcf, None)
            .unwrap_or_else(|e| panic!("MJCF export does not load: {e}\n{as_mjcf}"));
        for values in &c.qs {
            let want = reference_walk(&c, values);
            for (via, back) in [("URDF", &from_urdf), ("MJCF", &from_mjcf)] {
                let got = world_poses(back, &names, &q_of(back, &c, values));
                for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                    let d = max_diff(g, w);
                    prop_assert!(d < 1e-9, "{via}: frame {} at {values:?}: {d:e}\n{text}", names[k]);
                }
            }
        }
        // The convert targets write the chain's end as `tool`, joints in chain order.
        for target in [Target::Dh, Target::Mdh, Target::Poe, Target::Ets] {
            let toml = convert(&model, target, None, Output::Toml, &Default::default())
                .unwrap_or_else(|e| panic!("{target:?}: {e}\n{text}"))
                .text;
            let back = model_file::load_str(&toml, "converted.toml")
                .unwrap_or_else(|e| panic!("{target:?} does not load back: {e}\n{toml}"));
            prop_assert_eq!(back.dof(), c.joints.len());
            for values in &c.qs {
                let got = back.frame_pose(values, "tool").unwrap();
                let want = reference_walk(&c, values);
                let d = max_diff(&got, want.last().unwrap());
                prop_assert!(d < 1e-9, "{target:?} at {values:?}: {d:e}\n{text}\n{toml}");
            }
        }
    }
}
