//! Walking a model by typed ids: the parents, children, parent joints,
//! variables and mimics the items hand out match what the URDF's text says
//! (read here with a few string searches, not with fwdkin's parser), and the
//! ids they mint are refused by another model and by a sibling derived
//! separately from the same parent, accepted by descendants.

mod support;

use fwdkin::elementary::ConstTransform;
use fwdkin::{Error, Model, Pose};
use std::collections::HashMap;

/// A URDF joint as its text says: `(name, parent link, child link, mimicked joint)`.
type TextJoint = (String, String, String, Option<String>);

/// The value of `attr="..."` in the first `tag` element of `text`.
fn attribute(text: &str, tag: &str, attr: &str) -> Option<String> {
    let at = text.find(&format!("<{tag} "))?;
    let rest = &text[at..];
    let end = rest.find('>')?;
    let element = &rest[..end];
    let key = format!("{attr}=\"");
    let from = element.find(&key)? + key.len();
    let len = element[from..].find('"')?;
    Some(element[from..from + len].to_string())
}

/// Every `<joint>` of a URDF's text, in file order (no nested `<joint>`
/// inside a joint in these files; `<transmission>` joints have no `<parent>`).
fn joints_of_text(text: &str) -> Vec<TextJoint> {
    let mut out = Vec::new();
    for chunk in text.split("<joint ").skip(1) {
        let body = &chunk[..chunk.find("</joint>").unwrap_or(chunk.len())];
        let element = format!("<joint {body}");
        let (Some(name), Some(parent), Some(child)) = (
            attribute(&element, "joint", "name"),
            attribute(body, "parent", "link"),
            attribute(body, "child", "link"),
        ) else {
            continue;
        };
        out.push((name, parent, child, attribute(body, "mimic", "joint")));
    }
    out
}

fn load_with_text(rel: &str) -> (Model, Vec<TextJoint>) {
    let text = std::fs::read_to_string(support::data(rel)).unwrap();
    (support::load(rel), joints_of_text(&text))
}

#[test]
fn walking_the_ur5_and_panda_trees_by_ids_gives_the_parents_the_urdf_names() {
    for (rel, joints) in [("robots/ur5.urdf", 10), ("robots/panda.urdf", 12)] {
        let (m, text) = load_with_text(rel);
        assert_eq!(text.len(), joints, "{rel}: joints in the text");
        assert_eq!(m.joints().len(), joints, "{rel}");
        let by_name: HashMap<&str, &TextJoint> = text.iter().map(|t| (t.0.as_str(), t)).collect();
        for (id, j) in m.joint_ids().zip(m.joints()) {
            let (_, parent, child, mimic) = by_name[j.name.as_str()];
            assert_eq!(
                &m.link(j.parent()).unwrap().name,
                parent,
                "{rel} {}",
                j.name
            );
            assert_eq!(&m.link(j.child()).unwrap().name, child, "{rel} {}", j.name);
            // The child link's parent joint is this one.
            assert_eq!(m.link(j.child()).unwrap().parent_joint(), Some(id));
            // A mimic names the joint the text names.
            let followed = j.mimic.map(|mm| m.joint(mm.joint()).unwrap().name.clone());
            assert_eq!(followed.as_ref(), mimic.as_ref(), "{rel} {}", j.name);
            // A joint with a variable is that variable's joint.
            if let Some(v) = j.variable() {
                assert_eq!(m.variable(v).unwrap().joint(), id, "{rel} {}", j.name);
            }
        }
        // Exactly one link has no parent joint: the one no joint of the text names as child.
        let children: Vec<&str> = text.iter().map(|t| t.2.as_str()).collect();
        let roots: Vec<&str> = m
            .links()
            .iter()
            .filter(|l| l.parent_joint().is_none())
            .map(|l| l.name.as_str())
            .collect();
        assert_eq!(roots.len(), 1, "{rel}");
        assert!(!children.contains(&roots[0]), "{rel}: {roots:?}");
        // Every link frame is on its link.
        for l in m.link_ids() {
            let name = &m.link(l).unwrap().name;
            assert_eq!(m.frame(name).unwrap().link(), l, "{rel} {name}");
        }
    }
}

#[test]
fn the_chain_to_the_panda_tcp_is_the_urdf_path_from_the_root() {
    let (m, text) = load_with_text("robots/panda.urdf");
    // The path by the text: from the tcp link up through the parents.
    let mut want = Vec::new();
    let mut link = "panda_hand_tcp".to_string();
    while let Some(t) = text.iter().find(|t| t.2 == link) {
        want.push(t.0.clone());
        link = t.1.clone();
    }
    want.reverse();
    assert_eq!(want.len(), 10);
    let tcp = m.frame("panda_hand_tcp").unwrap().link();
    let got: Vec<String> = m
        .chain_to_link(tcp)
        .unwrap()
        .into_iter()
        .map(|j| m.joint(j).unwrap().name.clone())
        .collect();
    assert_eq!(got, want);
    // The leaves: the tcp and the two fingers (the text's children that are no parent).
    let parents: Vec<&str> = text.iter().map(|t| t.1.as_str()).collect();
    let mut want_leaves: Vec<&str> = text
        .iter()
        .map(|t| t.2.as_str())
        .filter(|c| !parents.contains(c))
        .collect();
    want_leaves.sort_unstable();
    let mut leaves: Vec<&str> = m
        .leaf_links()
        .into_iter()
        .map(|l| m.link(l).unwrap().name.as_str())
        .collect();
    leaves.sort_unstable();
    assert_eq!(leaves, want_leaves);
    assert_eq!(leaves.len(), 3);
    // The mimic order lists the one mimic joint.
    let mimics: Vec<&str> = m
        .mimic_order()
        .into_iter()
        .map(|j| m.joint(j).unwrap().name.as_str())
        .collect();
    assert_eq!(mimics, ["panda_finger_joint2"]);
    // The tree read downwards: the hand's child joints are the text's.
    let hand = m.link_id("panda_hand").unwrap();
    let mut below: Vec<&str> = m.child_joints()[hand.index()]
        .iter()
        .map(|&j| m.joint(j).unwrap().name.as_str())
        .collect();
    below.sort_unstable();
    let mut want_below: Vec<&str> = text
        .iter()
        .filter(|t| t.1 == "panda_hand")
        .map(|t| t.0.as_str())
        .collect();
    want_below.sort_unstable();
    assert_eq!(below, want_below);
}

#[test]
fn separately_loaded_models_are_equal_but_refuse_each_others_ids() {
    let a = support::load("robots/ur5.urdf");
    let b = support::load("robots/ur5.urdf");
    assert_eq!(
        a, b,
        "equal robots are equal models, whatever ids they mint"
    );
    assert_eq!(a.joints(), b.joints());
    let j = &a.joints()[2];
    assert!(matches!(
        b.link(j.parent()),
        Err(Error::ForeignId { kind: "link", .. })
    ));
    assert!(matches!(
        b.chain_to_link(j.child()),
        Err(Error::ForeignId { kind: "link", .. })
    ));
    assert!(matches!(
        b.variable(j.variable().unwrap()),
        Err(Error::ForeignId {
            kind: "variable",
            ..
        })
    ));
    let v = &a.variables()[0];
    assert!(matches!(
        b.joint(v.joint()),
        Err(Error::ForeignId { kind: "joint", .. })
    ));
    let f = a.frame_id("tool0").unwrap();
    assert!(matches!(
        b.clone().with_frame_aliases(vec![("tcp".into(), f)]),
        Err(Error::ForeignId { kind: "frame", .. })
    ));
    // The same ids in their own model: the same links, joints and variables.
    assert_eq!(
        a.link(j.parent()).unwrap(),
        b.link(b.joints()[2].parent()).unwrap()
    );
    assert_eq!(a.joint(v.joint()).unwrap().name, "shoulder_pan_joint");
}

#[test]
fn ids_from_a_frame_added_by_with_frame_are_refused_by_a_sibling_and_kept_by_descendants() {
    let m = fwdkin::load("builtin:planar2r").unwrap();
    let x = ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.1));
    let a = m.clone().with_frame("tcp", "link1", x.clone()).unwrap();
    let b = m.clone().with_frame("tcp", "link1", x).unwrap();
    // The same frame, added separately: equal models.
    assert_eq!(a, b);
    let from_a = a.frame("tcp").unwrap().link();
    let from_b = b.frame("tcp").unwrap().link();
    assert_eq!(from_a.index(), from_b.index());
    assert_eq!(a.link(from_a).unwrap().name, "link1");
    // The sibling does not know a's revision.
    assert!(matches!(
        b.link(from_a),
        Err(Error::ForeignId { kind: "link", .. })
    ));
    assert!(matches!(
        a.link(from_b),
        Err(Error::ForeignId { kind: "link", .. })
    ));
    // Nor does the parent.
    assert!(matches!(
        m.link(from_a),
        Err(Error::ForeignId { kind: "link", .. })
    ));
    // Descendants of a do.
    let c = a
        .clone()
        .with_base(&ConstTransform::from_pose(Pose::trans(1.0, 0.0, 0.0)));
    let d = c
        .clone()
        .with_frame("cam", "tcp", ConstTransform::identity())
        .unwrap();
    for desc in [&c, &d] {
        assert_eq!(desc.link(from_a).unwrap().name, "link1");
        let chain = desc.chain_to_link(from_a).unwrap();
        assert_eq!(chain.len(), 1);
        assert_eq!(desc.joint(chain[0]).unwrap().name, "q1");
    }
    // Ids the parent's items hand out are valid in both siblings (the same links).
    let q2 = m.joint(m.joint_id("q2").unwrap()).unwrap();
    assert_eq!(a.link(q2.child()).unwrap().name, "link2");
    assert_eq!(b.link(q2.child()).unwrap().name, "link2");
}
