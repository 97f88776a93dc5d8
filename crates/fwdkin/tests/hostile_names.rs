//! Random hostile names (quotes, triple quotes, `*/`, newlines,
//! backslashes, NUL, Unicode line separators, bidirectional controls) fed
//! through every writer of fwdkin::escape and the model-file exports; what
//! was written parses back to the same names, by the TOML parser, Python,
//! a C compiler and rustc.

use fwdkin::escape::{c_string, python_string, rust_string, toml_string, xml_text};
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::random::Rng;
use std::process::Command;

const PIECES: &[&str] = &[
    "\"",
    "\"\"\"",
    "'''",
    "*/",
    "/*",
    "\\",
    "\n",
    "\r",
    "\t",
    "\0",
    "\u{1}",
    "\u{1b}[31m",
    "\u{7f}",
    "\u{85}",
    "\u{2028}",
    "\u{2029}",
    "\u{202e}",
    "\u{2066}",
    "\u{feff}",
    "??/",
    "#",
    "${x}",
    "%s",
    "{}",
    "&lt;",
    "<",
    ">",
    "&",
    "é",
    "😀",
    "a",
    "q1",
    " ",
    "import os",
];

/// `n` random names, each of 1 to 6 hostile pieces.
fn hostile_names(seed: u64, n: usize) -> Vec<String> {
    let mut rng = Rng::new(seed);
    let mut names: Vec<String> = Vec::new();
    while names.len() < n {
        let k = 1 + (rng.next_u64() % 6) as usize;
        let name: String = (0..k)
            .map(|_| PIECES[(rng.next_u64() % PIECES.len() as u64) as usize])
            .collect();
        if !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

#[test]
fn hostile_names_round_trip_through_dh_and_mdh_model_files() {
    for (seed, convention) in [(1, Convention::Standard), (2, Convention::Modified)] {
        let names = hostile_names(seed, 7);
        let rows = names[1..]
            .iter()
            .map(|n| {
                let mut r = DhRow::revolute(0.1, 0.5, 0.2);
                r.name = Some(n.clone());
                r
            })
            .collect();
        let table = DhTable::new(names[0].clone(), convention, rows);
        let text = fwdkin::export::dh::to_toml(&table);
        let model = fwdkin::frontend::model_file::load_str(&text, "m.toml")
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(model.name(), names[0]);
        assert_eq!(model.variable_names(), names[1..].to_vec(), "{text}");
        assert_eq!(
            model.joints().iter().filter(|j| j.limits.is_some()).count(),
            0
        );
    }
}

#[test]
fn hostile_names_round_trip_through_toml_strings() {
    for name in hostile_names(3, 200) {
        let doc = format!("a = {}\nb = 1\n", toml_string(&name));
        let v: toml::Table = toml::from_str(&doc).unwrap_or_else(|e| panic!("{e}: {doc:?}"));
        assert_eq!(v["a"].as_str(), Some(name.as_str()));
        assert_eq!(v.len(), 2, "{doc:?}");
    }
}

#[test]
fn hostile_names_round_trip_through_python_string_literals() {
    let names = hostile_names(4, 100);
    let literals: Vec<String> = names.iter().map(|n| python_string(n)).collect();
    let script = format!(
        "import json\nprint(json.dumps([{}]))\n",
        literals.join(", ")
    );
    let out = Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let back: Vec<String> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(back, names);
}

fn hex(s: &str) -> String {
    s.bytes().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn hostile_names_round_trip_through_c_and_rust_string_literals() {
    let names = hostile_names(5, 60);
    let dir = std::env::temp_dir().join(format!("fwdkin-hostile-lit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // C: print every literal's bytes (sizeof - 1: NUL bytes included) in hex.
    let mut c = String::from("#include <stdio.h>\nstatic void put(const char *s, size_t n) { for (size_t i = 0; i < n; i++) printf(\"%02x\", (unsigned char)s[i]); printf(\"\\n\"); }\nint main(void) {\n");
    for n in &names {
        let lit = c_string(n);
        c.push_str(&format!("    put({lit}, sizeof({lit}) - 1);\n"));
    }
    c.push_str("    return 0;\n}\n");
    std::fs::write(dir.join("lit.c"), c).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(cc)
        .args(["-std=c99", "-Wall", "-Werror", "-o"])
        .arg(dir.join("lit-c"))
        .arg(dir.join("lit.c"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(dir.join("lit-c")).output().unwrap();
    let got: Vec<String> = String::from_utf8(run.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(got, names.iter().map(|n| hex(n)).collect::<Vec<_>>());
    // Rust.
    let mut r = String::from("fn main() {\n");
    for n in &names {
        r.push_str(&format!(
            "    for b in {}.bytes() {{ print!(\"{{b:02x}}\"); }}\n    println!();\n",
            rust_string(n)
        ));
    }
    r.push_str("}\n");
    std::fs::write(dir.join("lit.rs"), r).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc)
        .args(["--edition", "2021", "-D", "warnings", "-o"])
        .arg(dir.join("lit-rs"))
        .arg(dir.join("lit.rs"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(dir.join("lit-rs")).output().unwrap();
    let got: Vec<String> = String::from_utf8(run.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(got, names.iter().map(|n| hex(n)).collect::<Vec<_>>());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn hostile_names_in_xml_text_parse_back_without_markup() {
    // XML 1.0 cannot hold most control characters even escaped: those come
    // back as visible \u{HEX}; everything else comes back exactly.
    let names = hostile_names(6, 100);
    let doc: String = names
        .iter()
        .map(|n| format!("<n v=\"{}\">{}</n>", xml_text(n), xml_text(n)))
        .collect();
    let script = "import sys, json, xml.dom.minidom as m\n\
                  d = m.parseString('<r>' + sys.stdin.read() + '</r>')\n\
                  print(json.dumps([[e.getAttribute('v'), e.firstChild.data if e.firstChild else ''] for e in d.getElementsByTagName('n')]))\n";
    let mut child = Command::new("python3")
        .args(["-c", script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(doc.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let back: Vec<[String; 2]> = serde_json::from_slice(&out.stdout).unwrap();
    for (n, [attr, text]) in names.iter().zip(back) {
        let want: String = n
            .chars()
            .map(|c| {
                if c.is_control() && !matches!(c, '\t' | '\n' | '\r') {
                    format!("\\u{{{:x}}}", c as u32)
                } else {
                    c.to_string()
                }
            })
            .collect();
        assert_eq!(attr, want);
        // \t \n \r written as character references survive normalisation.
        assert_eq!(text, want);
    }
}
