//! URDF `<material>`: a visual's own colour, a robot-level material by name
//! (declared before or after the link), textures kept as written.

use fwdkin::frontend::urdf;

const URDF: &str = r#"<robot name="painted">
  <material name="blue"><color rgba="0 0 0.8 1"/></material>
  <link name="base">
    <visual><geometry><box size="1 1 1"/></geometry><material name="blue"/></visual>
    <visual><geometry><sphere radius="0.1"/></geometry>
      <material name="own"><color rgba="1 0.5 0 0.25"/></material></visual>
    <visual><geometry><sphere radius="0.1"/></geometry><material name="late"/></visual>
    <visual><geometry><sphere radius="0.1"/></geometry></visual>
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <material name="late"><texture filename="package://pkg/tex.png"/><color rgba="0.1 0.2 0.3 1"/></material>
</robot>"#;

#[test]
fn visual_materials_resolve_by_name_and_keep_their_own_colour() {
    let model = urdf::load_str(URDF, None).unwrap();
    let v = &model.links()[0].visuals;
    let m0 = v[0].material.as_ref().unwrap();
    assert_eq!(m0.name.as_deref(), Some("blue"));
    assert_eq!(m0.rgba, Some([0.0, 0.0, 0.8, 1.0]));
    assert_eq!(
        v[1].material.as_ref().unwrap().rgba,
        Some([1.0, 0.5, 0.0, 0.25])
    );
    let m2 = v[2].material.as_ref().unwrap();
    assert_eq!(m2.rgba, Some([0.1, 0.2, 0.3, 1.0]));
    assert_eq!(m2.texture.as_deref(), Some("package://pkg/tex.png"));
    assert!(v[3].material.is_none());
    assert!(model.links()[0].collisions[0].material.is_none());
}

#[test]
fn a_bad_colour_is_a_located_error() {
    let bad = URDF.replace("0 0 0.8 1", "0 0 blue 1");
    let e = urdf::load_str(&bad, Some("painted.urdf"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("painted.urdf:2:"), "{e}");
}
