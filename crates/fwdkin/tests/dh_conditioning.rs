//! `convert --to dh|mdh` says when a derived table is ill-conditioned
//! (two axes tilted by 1e-8 rad give d = ±1e8 m, exact in theory
//! and 1e-8 wrong in floating point).

use fwdkin::derive::{DeriveOptions, SerialChain};
use fwdkin::frontend::dh::Convention;

fn two_axes(tilt: f64) -> fwdkin::Model {
    let urdf = format!(
        r#"<robot name="tilted"><link name="base"/><link name="l1"/><link name="l2"/><link name="tool"/>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
  <origin xyz="0.5 0 0" rpy="0 {tilt} 0"/><axis xyz="0 0 1"/></joint>
<joint name="t" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0.4 0 0"/></joint></robot>"#
    );
    fwdkin::frontend::urdf::load_str(&urdf, None).unwrap()
}

#[test]
fn nearly_parallel_axes_give_a_warning_naming_the_joints() {
    let m = two_axes(1e-8);
    let chain = SerialChain::extract(&m, Some("tool")).unwrap();
    // The default tolerance (1e-9) is below the tilt: the axes are skew and
    // the common normal lies about 0.5 / 1e-8 = 5e7 m away.
    let opts = DeriveOptions::default();
    for conv in [Convention::Standard, Convention::Modified] {
        let d = chain.dh(conv, &opts).unwrap();
        let big = d
            .table
            .rows
            .iter()
            .filter_map(|r| r.d.as_number())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(big > 1e7, "{big}");
        assert!(!d.warnings.is_empty(), "{conv:?}");
        let w = &d.warnings[0].message;
        assert_eq!(d.warnings[0].subject, "DH row 1 ('j1')");
        assert!(
            w.contains("'j1'") && w.contains("'j2'") && w.contains("nearly parallel"),
            "{w}"
        );
        assert!(w.contains("(1.0e-8 rad from parallel)"), "{w}");
        // The round trip through the table is measurably off, and says so.
        assert!(
            d.warnings
                .iter()
                .any(|w| w.message.contains("FK round trip")),
            "{:?}",
            d.warnings
        );
    }
    // A tolerance above the tilt treats them as parallel: sane lengths, and
    // the price (the 1e-8 tilt over the 0.4 m link, ~4e-9 m) is within what
    // that tolerance asks for.
    let d = chain
        .dh(Convention::Standard, &DeriveOptions { tolerance: 1e-7 })
        .unwrap();
    assert!(d.warnings.is_empty(), "{:?}", d.warnings);
    // Exactly parallel axes: nothing to say.
    let chain = SerialChain::extract(&two_axes(0.0), Some("tool")).unwrap();
    let d = chain
        .dh(Convention::Standard, &DeriveOptions::default())
        .unwrap();
    assert!(d.warnings.is_empty(), "{:?}", d.warnings);
}

#[test]
fn textbook_robots_convert_without_warnings() {
    for name in ["puma560", "stanford", "planar2r", "ur5", "panda-mdh"] {
        let m = fwdkin::builtin::load(name).unwrap();
        let chain = SerialChain::extract(&m, None).unwrap();
        for conv in [Convention::Standard, Convention::Modified] {
            let d = chain.dh(conv, &DeriveOptions::default()).unwrap();
            assert!(d.warnings.is_empty(), "{name} {conv:?}: {:?}", d.warnings);
        }
    }
    // The UR5 URDF's 1.57079632679 is snapped to a right angle on purpose:
    // the 1e-12-level FK difference that makes is no warning.
    let path = format!("{}/tests/data/robots/ur5.urdf", env!("CARGO_MANIFEST_DIR"));
    let m = fwdkin::load(&path).unwrap();
    let chain = SerialChain::extract(&m, Some("tool0")).unwrap();
    for conv in [Convention::Standard, Convention::Modified] {
        let d = chain.dh(conv, &DeriveOptions::default()).unwrap();
        assert!(d.warnings.is_empty(), "ur5.urdf {conv:?}: {:?}", d.warnings);
    }
}
