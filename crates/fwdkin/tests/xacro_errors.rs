//! xacro errors: each names the xacro file, line and column, then the
//! macro-call and include stack; never a panic.

use fwdkin::frontend::xacro::expand_str;
use fwdkin::LoadOptions;

fn dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("fwdkin-xacro-errors-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn err(text: &str) -> String {
    let path = dir().join("t.xacro");
    let path = path.to_str().unwrap().to_string();
    match expand_str(text, &path, &LoadOptions::default()) {
        Ok(x) => panic!("expanded:\n{}", x.urdf),
        Err(e) => e.to_string().replace(&path, "t.xacro"),
    }
}

const HEAD: &str = r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">"#;

#[test]
fn an_undefined_property_in_a_macro_names_the_call_stack() {
    let e = err(&format!(
        "{HEAD}\n<xacro:macro name=\"leg\" params=\"n\">\n  <link name=\"${{prefx}}_${{n}}\"/>\n</xacro:macro>\n<xacro:leg n=\"1\"/>\n</robot>"
    ));
    assert!(
        e.starts_with("t.xacro:3:3: name 'prefx' is not defined"),
        "{e}"
    );
    assert!(e.ends_with("; in macro 'leg' called at t.xacro:5:1"), "{e}");
}

#[test]
fn unknown_macros_parameters_and_args_suggest_the_intended_name() {
    let e = err(&format!(
        "{HEAD}<xacro:macro name=\"arm_link\" params=\"length\"/><xacro:arm_lnk length=\"1\"/></robot>"
    ));
    assert!(
        e.contains("unknown macro name: xacro:arm_lnk (did you mean 'xacro:arm_link'?)"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}<xacro:macro name=\"m\" params=\"length\"/><xacro:m lenght=\"1\"/></robot>"
    ));
    assert!(
        e.contains("invalid parameter \"lenght\" (did you mean 'length'?)"),
        "{e}"
    );
    let e = err(&format!("{HEAD}<link name=\"$(arg nme)\"/></robot>"));
    assert!(
        e.contains("undefined substitution argument 'nme'")
            && e.contains("xacro argument nme:=VALUE (LoadOptions::xacro_args)"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}<xacro:macro name=\"m\" params=\"a b\"/><xacro:m a=\"1\"/></robot>"
    ));
    assert!(e.contains("macro 'm': undefined parameters [b]"), "{e}");
}

#[test]
fn recursion_without_end_stops_at_the_depth_limit() {
    let e = err(&format!(
        "{HEAD}<xacro:macro name=\"down\" params=\"n\"><xacro:down n=\"${{n + 1}}\"/></xacro:macro><xacro:down n=\"0\"/></robot>"
    ));
    assert!(
        e.contains("macro calls nest more than 100 deep"),
        "{}",
        &e[..200.min(e.len())]
    );
}

#[test]
fn exponential_macros_stop_at_the_element_limit() {
    let mut text = format!("{HEAD}<xacro:macro name=\"m0\"><link name=\"x\"/></xacro:macro>");
    for i in 1..30 {
        text.push_str(&format!(
            "<xacro:macro name=\"m{i}\"><xacro:m{p}/><xacro:m{p}/></xacro:macro>",
            p = i - 1
        ));
    }
    text.push_str("<xacro:m29/></robot>");
    let e = err(&text);
    assert!(
        e.contains("more than 500000 elements"),
        "{}",
        &e[..200.min(e.len())]
    );
}

#[test]
fn bad_expressions_circular_properties_and_missing_packages_are_located() {
    let e = err(&format!("{HEAD}\n<link name=\"${{1 +}}\"/></robot>"));
    assert!(
        e.starts_with("t.xacro:2:1: unexpected end of the expression (in '${1 +}')"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}<xacro:property name=\"a\" value=\"${{b}}\"/><xacro:property name=\"b\" value=\"${{a}}\"/><link name=\"${{a}}\"/></robot>"
    ));
    assert!(e.contains("circular property definition"), "{e}");
    let e = err(&format!(
        "{HEAD}<xacro:include filename=\"$(find no_such_pkg)/x.xacro\"/></robot>"
    ));
    assert!(
        e.contains("$(find no_such_pkg): package 'no_such_pkg' not found (searched: "),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}<xacro:include filename=\"missing.xacro\"/></robot>"
    ));
    assert!(
        e.contains("cannot read") && e.contains("missing.xacro"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}<link name=\"${{__import__('os')}}\"/></robot>"
    ));
    assert!(e.contains("use of invalid name '__import__'"), "{e}");
    let e = err(&format!(
        "{HEAD}<xacro:if value=\"maybe\"><link name=\"a\"/></xacro:if></robot>"
    ));
    assert!(e.contains("which is not a boolean"), "{e}");
    let e = err("<robot><link></robot>");
    assert!(e.starts_with("t.xacro:1:"), "{e}");
}

#[test]
fn an_error_in_an_included_file_names_the_include() {
    let d = dir();
    std::fs::write(
        d.join("inner.xacro"),
        format!("{HEAD}\n  <link name=\"${{missing}}\"/>\n</robot>"),
    )
    .unwrap();
    let e = err(&format!(
        "{HEAD}\n<xacro:include filename=\"inner.xacro\"/></robot>"
    ));
    assert!(
        e.contains("inner.xacro:2:3: name 'missing' is not defined"),
        "{e}"
    );
    assert!(e.ends_with("; included from t.xacro:2:1"), "{e}");
}

#[test]
fn urdf_errors_in_the_expansion_point_at_the_xacro_source() {
    let d = dir();
    let path = d.join("bad_urdf.xacro");
    std::fs::write(
        &path,
        format!("{HEAD}\n<link name=\"a\"/>\n<xacro:macro name=\"j\" params=\"p\">\n  <joint name=\"j\" type=\"fixed\"><parent link=\"${{p}}\"/><child link=\"a\"/></joint>\n</xacro:macro>\n<xacro:j p=\"nope\"/>\n</robot>"),
    )
    .unwrap();
    let e = fwdkin::load(path.to_str().unwrap())
        .unwrap_err()
        .to_string();
    let shown = e.replace(path.to_str().unwrap(), "bad_urdf.xacro");
    assert!(
        shown.starts_with("bad_urdf.xacro:4:32: joint 'j': parent link 'nope' does not exist"),
        "{shown}"
    );
}

#[test]
fn truncated_and_mutated_xacro_files_never_panic() {
    // Every truncation and thousands of byte mutations of a real package's
    // entry file: an error or a model, never a panic.
    let root = format!("{}/tests/data/xacro", env!("CARGO_MANIFEST_DIR"));
    let path = format!("{root}/demo_description/urdf/demo.urdf.xacro");
    let text = std::fs::read_to_string(&path).unwrap();
    let options = LoadOptions {
        xacro_args: Vec::new(),
        package_paths: vec![root.into()],
    };
    let try_one = |t: &str| {
        if let Ok(x) = expand_str(t, &path, &options) {
            let _ = fwdkin::frontend::xacro::load_expansion(&x, &path);
        }
    };
    for end in (0..text.len()).step_by(7) {
        if text.is_char_boundary(end) {
            try_one(&text[..end]);
        }
    }
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let specials = b"${}()<>\"'=:*^|.[]-+/ 0a_\n";
    for _ in 0..3000 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let mut bytes = text.clone().into_bytes();
        let at = (state % bytes.len() as u64) as usize;
        bytes[at] = specials[((state >> 32) % specials.len() as u64) as usize];
        if let Ok(t) = String::from_utf8(bytes) {
            try_one(&t);
        }
    }
}
