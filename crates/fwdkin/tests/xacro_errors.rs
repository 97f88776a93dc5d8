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

/// The expansion of `<link name="${expr}"/>`, or its error.
fn link_name(expr: &str) -> Result<String, String> {
    let path = dir().join("expr.xacro");
    let path = path.to_str().unwrap().to_string();
    let text = format!(
        "{HEAD}\n<xacro:property name=\"a\" value=\"1\"/>\n<link name=\"${{{expr}}}\"/></robot>"
    );
    match expand_str(&text, &path, &LoadOptions::default()) {
        Ok(x) => {
            let start = x.urdf.find("<link name=\"").expect("a link") + 12;
            let len = x.urdf[start..].find('"').expect("a closing quote");
            Ok(x.urdf[start..start + len].to_string())
        }
        Err(e) => Err(e.to_string().replace(&path, "t.xacro")),
    }
}

/// Asserts that `expr` is refused at the depth limit with a one-line,
/// located, readable message.
fn assert_too_deep(expr: &str) {
    let e = link_name(expr).unwrap_err();
    assert!(e.starts_with("t.xacro:3:1: "), "{}", &e[..200.min(e.len())]);
    assert!(
        e.contains(&format!(
            "the expression nests more than {} deep",
            fwdkin::frontend::xacro::MAX_EXPR_DEPTH
        )),
        "{}",
        &e[..300.min(e.len())]
    );
    assert!(!e.contains('\n'), "one line");
    assert!(e.len() < 1000, "a readable message: {} bytes", e.len());
}

#[test]
fn an_expression_of_100000_nested_brackets_stops_at_the_depth_limit() {
    let n = 100_000;
    assert_too_deep(&format!("{}1{}", "(".repeat(n), ")".repeat(n)));
    assert_too_deep(&format!("{}1{}", "[".repeat(n), "]".repeat(n)));
    assert_too_deep(&format!("{}1{}", "min(".repeat(n), ")".repeat(n)));
    // Just inside the limit, the nesting evaluates as Python does.
    let d = fwdkin::frontend::xacro::MAX_EXPR_DEPTH - 1;
    assert_eq!(
        link_name(&format!("{}a + 1{}", "(".repeat(d), ")".repeat(d))).unwrap(),
        "2"
    );
}

#[test]
fn an_expression_of_100000_unary_minus_stops_at_the_depth_limit() {
    assert_too_deep(&format!("{}1", "- ".repeat(100_000)));
    assert_too_deep(&format!("{}1", "-".repeat(100_000)));
    // 2 ** 2 ** 2 ... nests to the right, as Python's power does.
    assert_too_deep(&format!("{}1", "1 ** ".repeat(100_000)));
    // An even number of minus signs within the limit: the value itself.
    assert_eq!(link_name(&format!("{}3", "- ".repeat(98))).unwrap(), "3");
}

#[test]
fn an_expression_of_100000_nots_stops_at_the_depth_limit() {
    assert_too_deep(&format!("{}True", "not ".repeat(100_000)));
    assert_eq!(
        link_name(&format!("{}True", "not ".repeat(99))).unwrap(),
        "False"
    );
}

#[test]
fn an_expression_of_100000_postfix_operations_stops_at_the_depth_limit() {
    assert_too_deep(&format!("[1]{}", "[0:1]".repeat(100_000)));
    assert_too_deep(&format!("'a'{}", ".upper".repeat(100_000)));
}

#[test]
fn a_chain_of_100000_additions_evaluates_in_bounded_stack() {
    // Flat chains may be as long as the file allows: a sum of 10^5 terms.
    let n = 100_000;
    let sum = format!("a{}", " + a".repeat(n - 1));
    assert_eq!(link_name(&sum).unwrap(), n.to_string());
    let mixed = format!("a{}", " * a - a + a".repeat(n / 4));
    assert_eq!(link_name(&mixed).unwrap(), "1");
    let and = format!("a{}", " and a".repeat(n - 1));
    assert_eq!(link_name(&and).unwrap(), "1");
    let or = format!("0{} or 7", " or 0".repeat(n));
    assert_eq!(link_name(&or).unwrap(), "7");
    // A 10^5-term string concatenation is linear, not quadratic.
    let text = format!("'x'{}", " + 'y'".repeat(n));
    let got = link_name(&text).unwrap();
    assert_eq!(got.len(), n + 1);
    assert!(got.starts_with("xyy") && got.ends_with("yyy"));
}

#[test]
fn the_deepest_expression_of_every_operator_evaluates_within_the_limit() {
    // Each level nests every kind of node (or, and, comparison, both chains,
    // a call and an index): the evaluator's deepest recursion at the limit.
    // Six levels each: four brackets, the call and its argument.
    let levels = fwdkin::frontend::xacro::MAX_EXPR_DEPTH / 6;
    let mut e = "a".to_string();
    for _ in 0..levels {
        e = format!("(0 or (a and (1 &lt; [a + 1 * min({e}, 5)][0])))");
    }
    assert_eq!(link_name(&e).unwrap(), "True");
}

#[test]
fn a_string_repeated_beyond_the_value_limit_is_refused() {
    let e = link_name("'x' * 1000000 * 1000000").unwrap_err();
    assert!(
        e.contains("the value would be longer than 16777216 characters or items"),
        "{e}"
    );
    let e = link_name("[0] * 100000000").unwrap_err();
    assert!(e.contains("would be longer than"), "{e}");
}
