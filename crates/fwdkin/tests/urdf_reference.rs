//! Every link of every robot in tests/data/robots against the reference poses
//! (Pinocchio, cross-checked with yourdfpy and an independent numpy FK) at
//! all 50 configurations, to 1e-9.

mod support;

use fwdkin::frontend::urdf;
use std::path::Path;

#[test]
fn every_link_of_every_robot_matches_the_reference_at_all_50_configurations() {
    for robot in support::URDF_ROBOTS {
        let reference = support::reference(&format!("{robot}.json"));
        let path = support::data(&format!("robots/{robot}.urdf"));
        assert!(Path::new(&path).exists());
        let model = urdf::load_file(&path).unwrap();
        // Variable order: the file order of the moving, non-mimic joints.
        let expected_names: Vec<String> = reference["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j["name"].as_str().unwrap().to_string())
            .collect();
        assert_eq!(model.variable_names(), expected_names, "{robot}");
        let links: Vec<&str> = reference["links"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l.as_str().unwrap())
            .collect();
        assert_eq!(model.links().len(), links.len(), "{robot}");
        let cases = reference["cases"].as_array().unwrap();
        assert_eq!(cases.len(), 50, "{robot}");
        let mut data = model.data();
        let mut worst = 0.0f64;
        for (k, case) in cases.iter().enumerate() {
            let q: Vec<f64> = expected_names
                .iter()
                .map(|n| case["q"][n].as_f64().unwrap())
                .collect();
            model.forward_kinematics(&q, &mut data).unwrap();
            for link in &links {
                let f = model.frame_id(link).unwrap();
                let expect = support::pose(&case["poses"][link]);
                let d = data.o_m_frame[f.index()].max_abs_diff(&expect);
                worst = worst.max(d);
                assert!(d < 1e-9, "{robot} case {k} link {link}: off by {d:e}");
            }
            // Mimic joints take the derived values the reference gives.
            let mut joint_values = vec![0.0; model.joints().len()];
            model.joint_values(&q, &mut joint_values);
            for (name, v) in case["mimic_values"].as_object().unwrap() {
                let j = model.joint_id(name).unwrap().index();
                let got = joint_values[j];
                assert!((got - v.as_f64().unwrap()).abs() < 1e-12, "{robot} {name}");
            }
        }
        eprintln!("{robot}: worst difference {worst:e}");
    }
}

#[test]
fn panda_finger_joint2_mimics_joint1_and_cannot_be_set() {
    let model = urdf::load_file(&support::data("robots/panda.urdf")).unwrap();
    let e = model.variable_id("panda_finger_joint2").unwrap_err();
    assert_eq!(
        e.to_string(),
        "joint 'panda_finger_joint2' mimics 'panda_finger_joint1' and cannot be set; \
         set 'panda_finger_joint1' instead"
    );
}

#[test]
fn real_files_keep_extras_inertials_and_meshes() {
    let model = urdf::load_file(&support::data("robots/panda.urdf")).unwrap();
    let j1 = &model.joints()[model.joint_id("panda_joint1").unwrap().index()];
    assert_eq!(j1.extras.effort, Some(87.0));
    assert_eq!(j1.extras.velocity, Some(2.175));
    assert_eq!(j1.extras.k_position, Some(100.0));
    assert_eq!(j1.extras.k_velocity, Some(40.0));
    assert_eq!(j1.extras.soft_lower_limit, Some(-2.8973));
    let l = &j1.limits.unwrap();
    assert_eq!((l.lower, l.upper), (-2.8973, 2.8973));
    let f1 = &model.joints()[model.joint_id("panda_finger_joint1").unwrap().index()];
    assert_eq!(f1.extras.damping, Some(0.3));
    let hand = &model.links()[model.link_id("panda_leftfinger").unwrap().index()];
    assert_eq!(hand.inertial.as_ref().unwrap().mass, 0.015);
    assert!(!hand.visuals.is_empty());
    let kinova = urdf::load_file(&support::data("robots/kinova_j2s6s200.urdf")).unwrap();
    let l1 = &kinova.links()[kinova.link_id("j2s6s200_link_1").unwrap().index()];
    match &l1.visuals[0].shape {
        fwdkin::model::Shape::Mesh { filename, .. } => assert_eq!(
            filename,
            "package://example-robot-data/robots/kinova_description/meshes/shoulder.dae"
        ),
        other => panic!("{other:?}"),
    }
}
