//! The model builder: typed errors that name the elements at fault (with
//! their declaration positions), a joint builder that names parent and child,
//! and passes that are linear in the model's size with no recursion (long
//! chains build in a small stack, and 10× the links take about 10× the time).

use fwdkin::error::{Decl, JointEnd, ModelError};
use fwdkin::model::{JointSpec, ModelBuilder};
use fwdkin::{Error, Pose};
use std::time::{Duration, Instant};

fn model_error(b: &ModelBuilder) -> ModelError {
    match b.build() {
        Err(Error::Model {
            location: None,
            error,
        }) => *error,
        other => panic!("expected a model error, got {other:?}"),
    }
}

fn add_links(b: &mut ModelBuilder, names: &[&str]) {
    for n in names {
        b.add_named_link(*n);
    }
}

#[test]
fn joint_builder_names_parent_and_child() {
    let mut b = ModelBuilder::new("arm");
    add_links(&mut b, &["upper", "base"]);
    b.add_joint(
        JointSpec::prismatic("slide")
            .between("base", "upper")
            .origin_pose(Pose::trans(0.0, 0.0, 0.5))
            .axis([2.0, 0.0, 0.0])
            .limits(-0.1, 0.2),
    );
    let m = b.build().unwrap();
    let j = &m.joints()[0];
    assert_eq!(m.link(j.parent()).unwrap().name, "base");
    assert_eq!(m.link(j.child()).unwrap().name, "upper");
    assert_eq!(j.axis, [1.0, 0.0, 0.0], "axis normalised");
    // q = 0.2 along x, after the origin's 0.5 up z.
    let p = m.frame_pose(&[0.2], "upper").unwrap();
    assert_eq!(p.translation, [0.2, 0.0, 0.5]);
}

#[test]
fn builder_errors_name_the_elements_and_their_positions() {
    let mut b = ModelBuilder::new("dup");
    add_links(&mut b, &["a", "b", "a"]);
    b.add_joint(JointSpec::revolute("j").between("a", "b"));
    assert_eq!(
        model_error(&b),
        ModelError::DuplicateLink {
            name: "a".into(),
            first: 0,
            second: 2
        }
    );

    let mut b = ModelBuilder::new("missing");
    add_links(&mut b, &["a", "b"]);
    b.add_joint(JointSpec::revolute("j0").between("a", "b"));
    b.add_joint(JointSpec::fixed("j1").between("b", "ghost"));
    let e = model_error(&b);
    assert_eq!(
        e,
        ModelError::MissingLink {
            joint: Decl::new(1, "j1"),
            end: JointEnd::Child,
            link: "ghost".into()
        }
    );
    assert_eq!(
        Error::model(e).to_string(),
        "invalid model: joint 'j1': child link 'ghost' does not exist"
    );

    // a → b → c → a, with the root r beside: the cycle lists its joints.
    let mut b = ModelBuilder::new("cycle");
    add_links(&mut b, &["r", "a", "b", "c"]);
    b.add_joint(JointSpec::revolute("ab").between("a", "b"));
    b.add_joint(JointSpec::revolute("bc").between("b", "c"));
    b.add_joint(JointSpec::revolute("ca").between("c", "a"));
    let e = model_error(&b);
    let ModelError::Cycle { joints, links } = &e else {
        panic!("{e:?}")
    };
    let mut names: Vec<&str> = joints.iter().map(|j| j.name.as_str()).collect();
    names.sort();
    assert_eq!(names, ["ab", "bc", "ca"]);
    assert_eq!(links.len(), 4);
    assert_eq!(links.first(), links.last());

    let mut b = ModelBuilder::new("mimic");
    add_links(&mut b, &["a", "b", "c"]);
    b.add_joint(
        JointSpec::revolute("j1")
            .between("a", "b")
            .mimic("j2", 1.0, 0.0),
    );
    b.add_joint(
        JointSpec::revolute("j2")
            .between("b", "c")
            .mimic("j1", 1.0, 0.0),
    );
    assert_eq!(
        model_error(&b).to_string(),
        "mimic cycle: j1 -> j2 -> j1 (each follows the next); one of them must be a free joint"
    );
}

#[test]
fn build_reporting_lists_every_problem_and_fails_with_the_first() {
    let mut b = ModelBuilder::new("many");
    add_links(&mut b, &["a", "b", "a"]);
    b.add_joint(JointSpec::revolute("j").between("a", "nowhere"));
    b.add_joint(JointSpec::revolute("j").between("a", "b"));
    b.add_joint(
        JointSpec::revolute("k")
            .between("a", "b")
            .mimic("gone", 1.0, 0.0),
    );
    let mut seen = Vec::new();
    let e = b
        .build_reporting(&mut |e| {
            seen.push(e);
            Ok(())
        })
        .unwrap_err();
    let kinds: Vec<&str> = seen
        .iter()
        .map(|e| match e {
            ModelError::DuplicateLink { .. } => "duplicate link",
            ModelError::DuplicateJoint { .. } => "duplicate joint",
            ModelError::MissingLink { .. } => "missing link",
            ModelError::MimicOfUnknown { .. } => "unknown mimic",
            _ => "other",
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "duplicate link",
            "missing link",
            "duplicate joint",
            "unknown mimic"
        ]
    );
    assert_eq!(e, Error::model(seen[0].clone()));
}

/// `n` links in a chain, joint i revolute; with `mimic`, every joint after
/// the first follows the one before it (a mimic chain as long as the model).
fn chain(n: usize, mimic: bool) -> ModelBuilder {
    let mut b = ModelBuilder::new("long");
    for i in 0..=n {
        b.add_named_link(format!("l{i}"));
    }
    for i in 0..n {
        let mut j = JointSpec::revolute(format!("j{i}"))
            .between(format!("l{i}"), format!("l{}", i + 1))
            .origin_pose(Pose::trans(1e-3, 0.0, 0.0));
        if mimic && i > 0 {
            j = j.mimic(format!("j{}", i - 1), 1.0, 0.0);
        }
        b.add_joint(j);
    }
    b
}

/// The fastest of three builds of `chain(n, mimic)`, in a thread with a
/// 256 KiB stack (a recursion over 10⁵ links would overflow it).
fn build_time(n: usize, mimic: bool) -> Duration {
    std::thread::Builder::new()
        .stack_size(256 * 1024)
        .spawn(move || {
            let b = chain(n, mimic);
            let mut best = Duration::MAX;
            for _ in 0..3 {
                let t = Instant::now();
                let m = b.build().expect("a long chain builds");
                best = best.min(t.elapsed());
                assert_eq!(m.joints().len(), n);
                assert_eq!(m.dof(), if mimic { 1 } else { n });
            }
            best
        })
        .unwrap()
        .join()
        .expect("the build finished in a small stack")
}

fn assert_linear(mimic: bool) {
    let small = build_time(10_000, mimic);
    let large = build_time(100_000, mimic);
    // Linear: about 10×; quadratic would be 100×.
    let ratio = large.as_secs_f64() / small.as_secs_f64().max(1e-9);
    assert!(
        ratio < 20.0,
        "10⁵ links took {ratio:.1}× as long as 10⁴ ({large:?} vs {small:?})"
    );
}

#[test]
fn serial_chain_of_100k_links_builds_in_linear_time_and_small_stack() {
    assert_linear(false);
}

#[test]
fn mimic_chain_of_100k_joints_builds_in_linear_time_and_small_stack() {
    assert_linear(true);
    // The chain resolves: every joint takes the first one's value.
    let m = chain(1000, true).build().unwrap();
    let mut v = vec![0.0; 1000];
    m.joint_values(&[0.25], &mut v);
    assert!(v.iter().all(|&x| x == 0.25));
}
