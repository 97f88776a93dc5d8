//! At the library's API: a result that is not finite is an
//! `Error::NotFinite` naming where it overflowed, in fk, batch, Jacobian,
//! workspace and symbolic evaluation; loading refuses constants whose
//! composition cannot be finite; generated variable names never collide.

use fwdkin::elementary::ConstTransform;
use fwdkin::model::{JointSpec, JointType, ModelBuilder};
use fwdkin::{Error, Pose};

fn data(rel: &str) -> String {
    format!("{}/tests/data/hostile/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// base → j1 (revolute z) → m0 (mimics j1 ×a) → m1 (mimics m0 ×b, offset 0.5).
fn mimic_chain(a: f64, b: f64) -> Result<fwdkin::Model, Error> {
    let mut builder = ModelBuilder::new("mimic");
    for l in ["base", "l1", "l2", "tool"] {
        builder.add_named_link(l);
    }
    let rev = |name: &str, parent: &str, child: &str| {
        JointSpec::of_type(name, JointType::Revolute)
            .between(parent, child)
            .origin(ConstTransform::identity())
            .axis([0.0, 0.0, 1.0])
    };
    builder.add_joint(rev("j1", "base", "l1"));
    let mut m0 = rev("m0", "l1", "l2");
    m0.mimic = Some(("j1".into(), a, 0.0));
    builder.add_joint(m0);
    let mut m1 = rev("m1", "l2", "tool");
    m1.mimic = Some(("m0".into(), b, 0.5));
    builder.add_joint(m1);
    builder.build()
}

#[test]
fn mimic_multipliers_1e200_times_1e200_are_refused_at_load() {
    let e = mimic_chain(1e200, 1e200).unwrap_err();
    assert!(
        matches!(&e, Error::Model { error, .. }
            if matches!(**error, fwdkin::error::ModelError::MimicOverflow { .. })),
        "{e:?}"
    );
    let text = e.to_string();
    assert!(
        text.contains("joint 'm1'") && text.contains("m1 → m0 → j1"),
        "{text}"
    );
}

#[test]
fn mimic_chain_with_a_finite_product_keeps_the_exact_pose_rz_half() {
    // 1e100 · 1e100 = 1e200 is an f64: at q = 0 the pose is exactly Rz(0.5).
    let m = mimic_chain(1e100, 1e100).unwrap();
    let tool = m.frame_id("tool").unwrap();
    let pose = m.frame_pose(&[0.0], tool).unwrap();
    let want = Pose::rot_axis([0.0, 0.0, 1.0], 0.5);
    assert!(pose.max_abs_diff(&want) < 1e-15, "{pose:?}");
    // At q = 1 the value 1e200 rad still has a sine: finite, no error.
    assert!(m.frame_pose(&[1.0], tool).unwrap().is_finite());
}

#[test]
fn two_origins_of_1e308_in_a_row_are_refused_at_load_naming_the_joint() {
    let e = fwdkin::load(&data("origins_1e308.urdf")).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("joint 'j2'"), "{text}");
    assert!(text.contains("origins_1e308.urdf:"), "{text}");
}

#[test]
fn floating_joint_variable_float_x_colliding_with_a_joint_float_x_is_refused() {
    let e = fwdkin::load(&data("float_collision.urdf")).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("'float/x'") && text.contains("floating joint 'float'"),
        "{text}"
    );
}

fn slide() -> fwdkin::Model {
    fwdkin::load(&data("slide_1e308.toml")).unwrap()
}

#[test]
fn fk_overflow_at_run_time_is_not_finite_error_in_every_checked_path() {
    let m = slide();
    let q = [1e308, 0.0];
    let mut d = m.data();
    for e in [
        m.forward_kinematics(&q, &mut d).unwrap_err(),
        m.forward_kinematics_reference(&q, &mut d).unwrap_err(),
        m.frame_pose(&q, "tool").unwrap_err(),
        m.jacobian(
            &q,
            m.frame_id("tool").unwrap(),
            fwdkin::jacobian::Reference::WorldAligned,
        )
        .unwrap_err(),
    ] {
        assert!(matches!(e, Error::NotFinite(_)), "{e:?}");
        assert!(e.to_string().contains("'tool'"), "{e}");
    }
    // The unchecked path stays unchecked (and fast): it computes what it computes.
    m.forward_kinematics_unchecked(&q, &mut d);
}

#[test]
fn link_pose_overflow_names_the_joint_and_its_value() {
    // Two prismatic joints of 1e308 each: finite constants, overflowing sum.
    let m = fwdkin::frontend::ets::EtsChain::parse("two", "Tx(q1) Tx(q2)")
        .unwrap()
        .to_model()
        .unwrap();
    let mut d = m.data();
    let e = m.forward_kinematics(&[1e308, 1e308], &mut d).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("joint 'q2'") && text.contains("value 1e308"),
        "{text}"
    );
}

#[test]
fn batch_positions_overflow_names_the_configuration() {
    let m = slide();
    let tool = m.frame_id("tool").unwrap();
    let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0], vec![1e308, 0.0]]).unwrap();
    let mut out = vec![[0.0; 3]; 2];
    let e = fwdkin::batch::positions(&m, tool, &qs, &mut out).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("configuration 2"), "{text}");
    let mut poses = vec![Pose::IDENTITY; 2];
    let e = fwdkin::batch::fk_batch(&m, &[tool], &qs, &mut poses).unwrap_err();
    assert!(matches!(e, Error::NotFinite(_)), "{e:?}");
    // Finite configurations pass, with the real value.
    let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0]]).unwrap();
    fwdkin::batch::positions(&m, tool, &qs, &mut out[..1]).unwrap();
    assert_eq!(out[0], [1e308, 0.0, 0.0]);
}

#[test]
fn symbolic_evaluation_that_overflows_is_an_error() {
    let m = slide();
    let fk = fwdkin::symbolic::forward_kinematics(&m, "tool", &Default::default()).unwrap();
    let params = fwdkin::expr::Params::new();
    let e = fk.eval(&[1e308, 0.0], &params).unwrap_err();
    assert!(matches!(e, Error::NotFinite(_)), "{e:?}");
    let e = fk.eval_jacobian(&[0.0, 0.0], &params);
    // ∂y/∂q2 = 1e308 is finite: the Jacobian evaluates.
    assert_eq!(e.unwrap()[1][1], 1e308);
}

#[test]
fn workspace_whose_extent_overflows_is_an_error_not_a_planar_nan() {
    // Limits ±1e308 are refused at load: their width overflows.
    let e = fwdkin::load(&data("prismatic_1e308.toml")).unwrap_err();
    assert!(
        e.to_string()
            .contains("joint 'q1': limits [-1e308, 1e308] are wider than the range of f64"),
        "{e}"
    );
    // ±8e307 load, and the workspace they span overflows when measured.
    let text = std::fs::read_to_string(data("prismatic_1e308.toml"))
        .unwrap()
        .replace("[-1e308, 1e308]", "[-8e307, 8e307]");
    let m = fwdkin::frontend::model_file::load_str(&text, "narrower.toml").unwrap();
    let options = fwdkin::workspace::Options {
        samples: 2000,
        ..Default::default()
    };
    let e = fwdkin::workspace::sample(&m, &options, None).unwrap_err();
    assert!(e.to_string().contains("too large to measure"), "{e}");
}
