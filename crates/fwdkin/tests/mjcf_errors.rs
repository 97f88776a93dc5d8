//! Bad MJCF input: one located error line each, never a panic.

use fwdkin::frontend::mjcf;

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mjcf");

fn err(xml: &str) -> String {
    match mjcf::load_str(xml, Some("t.xml")) {
        Ok(_) => panic!("accepted:\n{xml}"),
        Err(e) => e.to_string(),
    }
}

fn body(inner: &str) -> String {
    format!("<mujoco>\n<worldbody>\n<body name=\"b\">\n{inner}\n</body>\n</worldbody>\n</mujoco>")
}

#[test]
fn each_error_names_file_line_column_and_the_token() {
    let cases: [(&str, &str); 15] = [
        (
            "<replicate count=\"3\"/>",
            "t.xml:4:1: <replicate> is not supported",
        ),
        (
            "<joint axis=\"0 0 x\"/>",
            "t.xml:4:18: <joint>: axis: 'x' is not a number",
        ),
        (
            "<joint axis=\"0 0\"/>",
            "t.xml:4:14: <joint>: axis needs 3 numbers, got 2",
        ),
        ("<joint axis=\"0 0 0\"/>", "t.xml:4:14: <joint>: zero axis"),
        (
            "<joint type=\"screw\"/>",
            "t.xml:4:14: <joint>: unknown joint type 'screw'",
        ),
        (
            "<joint range=\"1 -1\"/>",
            "t.xml:4:15: <joint>: range: lower 1 must not exceed upper -1",
        ),
        (
            "<joint limited=\"true\"/>",
            "t.xml:4:1: <joint>: limited=\"true\" but no range",
        ),
        (
            "<joint limited=\"yes\" range=\"0 1\"/>",
            "t.xml:4:17: <joint>: limited: 'yes'",
        ),
        (
            "<joint class=\"nope\"/>",
            "t.xml:4:15: unknown default class 'nope'",
        ),
        (
            "<joint ref=\"nan\"/>",
            "t.xml:4:13: <joint>: ref: 'nan' is not a finite number",
        ),
        (
            "<site quat=\"0 0 0 0\"/>",
            "t.xml:4:13: <site>: quat: zero quaternion",
        ),
        (
            "<site quat=\"1 0 0 0\" euler=\"0 0 1\"/>",
            "t.xml:4:29: <site>: more than one orientation (quat and euler)",
        ),
        (
            "<site xyaxes=\"1 0 0 2 0 0\"/>",
            "t.xml:4:15: <site>: xyaxes: the axes are zero or parallel",
        ),
        (
            "<body name=\"c\"><freejoint name=\"f\"/></body>",
            "t.xml:4:16: free joint in body 'c', which is not a child of the world",
        ),
        (
            "<joint name=\"h\"/><freejoint name=\"root\"/>",
            "t.xml:4:18: body 'b' has a free joint and other joints",
        ),
    ];
    for (inner, want) in cases {
        let got = err(&body(inner));
        assert!(
            got.starts_with(want),
            "for {inner}\n got: {got}\nwant: {want}"
        );
        assert!(!got.contains('\n'), "{got}");
    }
}

#[test]
fn document_level_errors_are_located() {
    assert!(err("<robot/>").starts_with("t.xml:1:1: the root element is <robot>"));
    assert!(err("<mujoco><worldbody>").starts_with("t.xml:1:20: not well-formed XML"));
    assert!(err("<mujoco><compiler angle=\"grad\"/></mujoco>")
        .starts_with("t.xml:1:26: <compiler> angle: 'grad'"));
    assert!(err("<mujoco><compiler eulerseq=\"xyw\"/></mujoco>")
        .starts_with("t.xml:1:29: <compiler> eulerseq"));
    assert!(err("<mujoco><compiler autolimits=\"false\"/><worldbody><body><joint range=\"0 1\"/></body></worldbody></mujoco>")
        .starts_with("t.xml:1:70: <joint>: has 'range' but not 'limited'"));
    assert!(err("<mujoco><default><default/></default></mujoco>")
        .starts_with("t.xml:1:18: a nested <default> needs a 'class'"));
    assert!(err(
        "<mujoco><default><default class=\"a\"/><default class=\"a\"/></default></mujoco>"
    )
    .starts_with("t.xml:1:38: duplicate default class 'a' (first defined at t.xml:1:18)"));
    assert!(err("<mujoco><worldbody><joint/></worldbody></mujoco>")
        .starts_with("t.xml:1:20: <joint> in <worldbody>"));
    assert!(
        err("<mujoco><worldbody><body name=\"world\"/></worldbody></mujoco>")
            .starts_with("t.xml:1:20: a body cannot be called 'world'")
    );
    assert!(err("<mujoco><worldbody><body><joint name=\"j\"/></body><body><joint name=\"j\"/></body></worldbody></mujoco>")
        .starts_with("t.xml:1:56: duplicate joint name 'j'"));
    assert!(
        err("<mujoco><worldbody><body name=\"a\"/><body name=\"a\"/></worldbody></mujoco>")
            .starts_with("t.xml:1:36: duplicate body name 'a' (first at t.xml:1:20)")
    );
    assert!(err(
        "<mujoco><worldbody><site name=\"s\"/><body><site name=\"s\"/></body></worldbody></mujoco>"
    )
    .starts_with("t.xml:1:42: duplicate site name 's' (first at t.xml:1:20)"));
    assert!(err("<mujoco><worldbody><body><joint/></body></worldbody><keyframe><key qpos=\"1 2\"/></keyframe></mujoco>")
        .starts_with("t.xml:1:74: <key 'key_0'>: qpos has 2 numbers, the model's qpos has 1"));
    let deep = format!(
        "<mujoco><worldbody>{}{}</worldbody></mujoco>",
        "<body>".repeat(200),
        "</body>".repeat(200)
    );
    assert!(err(&deep).contains("nested more than 128 deep"));
}

#[test]
fn include_errors_name_the_chain() {
    let e = mjcf::load_file(&format!("{DATA}/cycle_a.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("cycle_b.xml:3:5: include cycle: 'cycle_a.xml'"),
        "{e}"
    );
    assert!(
        e.ends_with(&format!("(included from {DATA}/cycle_a.xml:2:3)")),
        "{e}"
    );
    let e = mjcf::load_file(&format!("{DATA}/include_bad.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("include_bad_part.xml:3:31: <joint 'j'>: axis: 'x' is not a number"),
        "{e}"
    );
    assert!(e.contains("(included from "), "{e}");
    let e = mjcf::load_str(
        "<mujoco><include file=\"missing.xml\"/></mujoco>",
        Some("t.xml"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("t.xml:1:9: <include file=\"missing.xml\">: cannot read missing.xml: "),
        "{e}"
    );
}

#[test]
fn truncated_or_mangled_files_give_errors_never_panics() {
    let text = std::fs::read_to_string(format!("{DATA}/features.xml")).unwrap();
    let bytes = text.as_bytes();
    let mut outcomes = (0, 0);
    for cut in (0..bytes.len()).step_by(7) {
        let Ok(t) = std::str::from_utf8(&bytes[..cut]) else {
            continue;
        };
        match mjcf::load_str(t, Some("f.xml")) {
            Ok(_) => outcomes.0 += 1,
            Err(e) => {
                assert!(e.to_string().starts_with("f.xml:"), "{e}");
                outcomes.1 += 1
            }
        }
    }
    // Replace one character at a time by characters that break numbers and names.
    for (i, c) in text.char_indices().step_by(5) {
        for r in ["x", "-", "\"", "<", " "] {
            let mut t = text.clone();
            t.replace_range(i..i + c.len_utf8(), r);
            if let Err(e) = mjcf::load_str(&t, Some("f.xml")) {
                assert!(e.to_string().starts_with("f.xml:"), "{e}");
                assert!(!e.to_string().contains('\n'));
            }
        }
    }
    assert!(outcomes.1 > 100, "{outcomes:?}");
}

#[test]
fn check_str_lists_every_problem_and_loading_counts_them() {
    let xml = "<mujoco><worldbody>\n<body name=\"a\"><joint name=\"j\" axis=\"0 0 0\"/></body>\n<body name=\"b\"><joint name=\"j\"/><site name=\"s\" pos=\"1 inf 0\"/></body>\n</worldbody></mujoco>";
    let problems = mjcf::check_str(xml, Some("t.xml"));
    let lines: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    let col = |line: &str, needle: &str| line.find(needle).unwrap() + 1;
    let l2 = xml.lines().nth(1).unwrap();
    let l3 = xml.lines().nth(2).unwrap();
    assert_eq!(
        lines,
        [
            format!(
                "t.xml:2:{}: error: <joint 'j'>: zero axis",
                col(l2, "0 0 0")
            ),
            format!(
                "t.xml:3:{}: error: <site 's'>: pos: 'inf' is not a finite number",
                col(l3, "inf")
            ),
        ]
    );
    assert!(err(xml).ends_with("(and 1 more error: `fwdkin check` lists them all)"));
}

#[test]
fn a_site_whose_placement_overflows_is_located_at_the_site() {
    let xml = body("<site name=\"far\" pos=\"1e308 0 0\"/>")
        .replace("name=\"b\"", "name=\"b\" pos=\"1e308 0 0\"");
    assert_eq!(
        err(&xml),
        "t.xml:4:1: frame 'far': its placement puts it out of the range of f64"
    );
}

#[test]
fn check_goes_on_past_bad_compiler_default_asset_and_keyframe_elements() {
    let xml = [
        "<mujoco>",
        "<compiler angle=\"gradian\" eulerseq=\"xyq\"/>",
        "<default><default class=\"c\"/><default class=\"c\"/></default>",
        "<asset><material name=\"m\" rgba=\"1 0 0\"/><mesh file=\"a.stl\" scale=\"1 nan 1\"/></asset>",
        "<worldbody>",
        "<body name=\"a\"><joint name=\"j\" axis=\"0 0 0\"/></body>",
        "<body name=\"b\"><joint name=\"k\" type=\"twist\"/></body>",
        "</worldbody>",
        "<keyframe><key name=\"home\" qpos=\"1 2 3\"/></keyframe>",
        "</mujoco>",
    ]
    .join("\n");
    let problems = mjcf::check_str(&xml, Some("t.xml"));
    let got: Vec<String> = problems
        .iter()
        .map(|p| p.to_string())
        .filter(|p| p.contains(": error: "))
        .collect();
    // Where each problem is: (line, the token it points at, a part of its message).
    let expected = [
        (2, "gradian", "angle: 'gradian' is neither 'degree' nor 'radian'"),
        (2, "xyq", "eulerseq: 'xyq' is not three of x, y, z"),
        (3, "<default class=\"c\"/></default>", "duplicate default class 'c'"),
        (4, "1 0 0", "rgba needs 4 numbers, got 3"),
        (4, "nan", "'nan'"),
        (6, "0 0 0", "zero axis"),
        (7, "twist", "twist"),
        (9, "1 2 3", "qpos has 3 numbers"),
    ];
    assert_eq!(got.len(), expected.len(), "{got:#?}");
    for ((line, token, part), p) in expected.iter().zip(&got) {
        let text = xml.lines().nth(line - 1).unwrap();
        let col = text.find(token).unwrap() + 1;
        assert!(
            p.starts_with(&format!("t.xml:{line}:{col}: error: ")) && p.contains(part),
            "expected {line}:{col} '{part}', got {p}"
        );
    }
}
