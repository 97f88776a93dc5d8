//! "Every command that prints results takes `--format json`" (README, the
//! `fwdkin` command): checked against the commands `fwdkin --help` lists, so a
//! new command without JSON output, or a README that forgets one, fails here.

mod support;

use serde_json::Value;
use support::fwdkin;

/// The commands without `--format json`, and why (the README names them).
const WITHOUT_JSON: [&str; 4] = ["plot", "xacro", "view", "help"];

fn commands() -> Vec<String> {
    let help = String::from_utf8(fwdkin(&["--help"]).stdout).unwrap();
    let list = help
        .split("Commands:")
        .nth(1)
        .and_then(|s| s.split("Options:").next())
        .expect("`fwdkin --help` lists its commands");
    list.lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_string)
        .collect()
}

#[test]
fn every_command_that_prints_results_takes_format_json() {
    let commands = commands();
    assert!(commands.len() >= 14, "{commands:?}");
    for c in &commands {
        if WITHOUT_JSON.contains(&c.as_str()) {
            continue;
        }
        let help = String::from_utf8(fwdkin(&[c, "--help"]).stdout).unwrap();
        assert!(
            help.contains("--format") && help.contains("- json"),
            "`fwdkin {c}` has no --format json (README: every command that prints results takes it)"
        );
    }
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
    let sentence = readme
        .lines()
        .skip_while(|l| !l.starts_with("Every command that prints results takes `--format json`"))
        .take(3)
        .collect::<Vec<_>>()
        .join(" ");
    for c in &WITHOUT_JSON[..3] {
        assert!(
            sentence.contains(&format!("`{c}`")),
            "the README's --format json sentence does not name `{c}`: {sentence}"
        );
    }
}

fn json_of(args: &[&str]) -> Value {
    let out = fwdkin(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{args:?}: not JSON: {e}"))
}

// Regression: `symbolic --format json` was rejected although the README said
// every command but `plot` took it.
#[test]
fn symbolic_format_json_gives_the_planar_2r_closed_form() {
    let v = json_of(&["symbolic", "builtin:planar2r", "--format", "json"]);
    assert_eq!(v["model"], "planar2r");
    assert_eq!(v["frame"], "tool");
    // The textbook: px = a1c1 + a2c12 with a1 = a2 = 1, py = a1s1 + a2s12.
    assert_eq!(v["matrix"][0][3], "c1 + c12");
    assert_eq!(v["matrix"][1][3], "s1 + s12");
    assert_eq!(v["matrix"][3], serde_json::json!(["0", "0", "0", "1"]));
    assert_eq!(v["latex"][0][3], "c_{1} + c_{12}");
    assert_eq!(v["symbols"][0]["kind"], "joint");
}

// Regression: `convert --format json` was rejected likewise.
#[test]
fn convert_format_json_gives_the_dh_rows_and_a_file_that_loads_back() {
    let v = json_of(&[
        "convert",
        "builtin:planar2r",
        "--to",
        "dh",
        "--format",
        "json",
    ]);
    assert_eq!(v["to"], "dh");
    let rows = v["joints"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // The planar 2R of unit links: a1 = a2 = 1, every α = d = 0.
    for r in rows {
        assert_eq!(r["a"], 1.0);
        assert_eq!(r["alpha"], 0.0);
        assert_eq!(r["d"], 0.0);
    }
    let file = v["file"].as_str().unwrap();
    let m = fwdkin::frontend::model_file::load_str(file, "planar2r.toml").unwrap();
    let tool = m.frame_id("tool").unwrap();
    let p = m.frame_pose(&[0.3, 0.4], tool).unwrap().translation;
    assert!(
        (p[0] - (0.3f64.cos() + 0.7f64.cos())).abs() < 1e-12,
        "{p:?}"
    );
    let u = json_of(&[
        "convert",
        "builtin:planar2r",
        "--to",
        "urdf",
        "--format",
        "json",
    ]);
    assert!(u["file"]
        .as_str()
        .unwrap()
        .contains("<robot name=\"planar2r\">"));
    let bad = fwdkin(&[
        "convert",
        "builtin:planar2r",
        "--to",
        "urdf",
        "--format",
        "text",
    ]);
    assert!(!bad.status.success());
}
