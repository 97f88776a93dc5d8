//! Every console example in README.md and in the user guide (docs/guide/*.md)
//! is run and its output compared with what the page shows, so the docs
//! cannot drift from the command.
//!
//! Why our own harness and not `trycmd`: the examples are shell lines a
//! reader pastes — pipes (`| head -6`), `printf ... |`, `> file`, `echo $?` —
//! which trycmd does not run (it execs one binary per case), and a failure
//! here names the page, the line and how to update it.
//!
//! The rules (also in docs/guide/README.md, "How the examples are tested"):
//! - A fenced block tagged `console` is executed: each `$ COMMAND` line
//!   (continued by a trailing `\`) runs in bash from the **repository root**,
//!   with the freshly built `fwdkin` first on PATH, all commands of one block
//!   in one shell (so `cd` and `$?` carry over within the block, never into the
//!   next block). The lines after a command, up to the next `$ `, are its
//!   output: stdout and stderr together.
//! - In the expected output a line `...` stands for any number of lines, and
//!   `[..]` inside a line for any text. Trailing blank lines and trailing
//!   spaces are ignored.
//! - `console timing`: machine-dependent figures (timings, thread counts);
//!   every number is masked, so the shape is checked and the numbers are not.
//! - `console not-executed`: shown only (a browser, a server, Python or ROS);
//!   the text beside it says why.
//! - A command must exit with status 0 unless its output shows an error line
//!   or the next command is `echo $?`.
//! - A block of another kind that contains `$ fwdkin` lines is an error (an
//!   example that silently escaped the tests).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// How a console block is checked.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Exact,
    Timing,
    NotExecuted,
}

/// One `$ COMMAND` with the output the page shows under it.
#[derive(Debug)]
struct Example {
    /// 1-based line of the `$` in the page.
    line: usize,
    command: String,
    expected: Vec<String>,
}

#[derive(Debug)]
struct Block {
    /// 1-based line of the opening fence.
    line: usize,
    mode: Mode,
    examples: Vec<Example>,
}

/// The console blocks of a markdown page; errors for `$ fwdkin` examples in
/// blocks that are not tagged `console`.
fn parse(page: &str, text: &str) -> Result<Vec<Block>, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let fence = lines[i].trim_start();
        if !fence.starts_with("```") {
            i += 1;
            continue;
        }
        let info = fence.trim_start_matches('`').trim().to_string();
        let start = i;
        let mut body = Vec::new();
        i += 1;
        while i < lines.len() && !lines[i].trim_start().starts_with("```") {
            body.push(lines[i]);
            i += 1;
        }
        i += 1; // the closing fence
        let mut words = info.split_whitespace();
        let mode = match (words.next(), words.next()) {
            (Some("console"), None) => Mode::Exact,
            (Some("console"), Some("timing")) => Mode::Timing,
            (Some("console"), Some("not-executed")) => Mode::NotExecuted,
            (Some("console"), Some(other)) => {
                return Err(format!(
                "{page}:{}: unknown console block tag '{other}' (expected timing or not-executed)",
                start + 1
            ))
            }
            _ => {
                if let Some(k) = body.iter().position(|l| l.starts_with("$ fwdkin")) {
                    return Err(format!(
                        "{page}:{}: a `$ fwdkin` example in a ```{info} block: tag the block \
                         ```console (tested), ```console timing or ```console not-executed",
                        start + 2 + k
                    ));
                }
                continue;
            }
        };
        let mut examples: Vec<Example> = Vec::new();
        let mut k = 0;
        while k < body.len() {
            if let Some(cmd) = body[k].strip_prefix("$ ") {
                let line = start + 2 + k;
                let mut command = cmd.to_string();
                while command.ends_with('\\') && k + 1 < body.len() {
                    command.pop();
                    k += 1;
                    command.push(' ');
                    command.push_str(body[k].trim_start());
                }
                examples.push(Example {
                    line,
                    command,
                    expected: Vec::new(),
                });
            } else if let Some(ex) = examples.last_mut() {
                ex.expected.push(body[k].to_string());
            } else if !body[k].trim().is_empty() {
                return Err(format!(
                    "{page}:{}: a console block must start with a `$ COMMAND` line",
                    start + 2 + k
                ));
            }
            k += 1;
        }
        blocks.push(Block {
            line: start + 1,
            mode,
            examples,
        });
    }
    Ok(blocks)
}

/// Every number replaced by `#`, for figures that depend on the machine.
fn mask_numbers(line: &str) -> String {
    let mut out = String::new();
    let mut in_number = false;
    for c in line.chars() {
        if c.is_ascii_digit() || (in_number && c == '.') {
            if !in_number {
                out.push('#');
            }
            in_number = true;
        } else {
            in_number = false;
            out.push(c);
        }
    }
    out
}

/// Whether `actual` matches the pattern `expected`, in which `[..]` stands
/// for any text.
fn line_matches(expected: &str, actual: &str) -> bool {
    let parts: Vec<&str> = expected.split("[..]").collect();
    if parts.len() == 1 {
        return expected == actual;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !actual.starts_with(first) || actual.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &actual[first.len()..];
    for part in &parts[1..parts.len() - 1] {
        match rest.find(part) {
            Some(p) => rest = &rest[p + part.len()..],
            None => return false,
        }
    }
    rest.ends_with(last)
}

/// Whether `actual` matches `expected`, where an expected line `...` stands
/// for any number of lines.
fn lines_match(expected: &[String], actual: &[String]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((e, rest)) if e == "..." => {
            (0..=actual.len()).any(|skip| lines_match(rest, &actual[skip..]))
        }
        Some((e, rest)) => {
            !actual.is_empty() && line_matches(e, &actual[0]) && lines_match(rest, &actual[1..])
        }
    }
}

fn normalise(lines: &[String], mode: Mode) -> Vec<String> {
    let mut v: Vec<String> = lines
        .iter()
        .map(|l| {
            let l = l.trim_end();
            if mode == Mode::Timing {
                // Numbers of other widths shift the columns: spaces collapse too.
                mask_numbers(l)
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" ")
            } else {
                l.to_string()
            }
        })
        .collect();
    while v.last().is_some_and(|l| l.is_empty()) {
        v.pop();
    }
    v
}

const MARK: &str = "@@fwdkin-docs-example";

/// Runs one block's commands in one bash shell from the repository root;
/// returns each command's output lines and exit status.
fn run_block(block: &Block) -> Vec<(Vec<String>, i32)> {
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_fwdkin"))
        .parent()
        .expect("the binary has a folder")
        .to_path_buf();
    let mut script = String::from("__s=0\n");
    for (i, ex) in block.examples.iter().enumerate() {
        // `(exit $__s)` gives the next command the previous one's `$?`.
        writeln!(
            script,
            "(exit $__s)\n{{ {}\n}} 2>&1; __s=$?; printf '\\n{MARK} {i} %d\\n' $__s",
            ex.command
        )
        .unwrap();
    }
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(repo_root())
        .env("PATH", path)
        .env_remove("ROS_PACKAGE_PATH")
        .env_remove("AMENT_PREFIX_PATH")
        .env_remove("RUSTFLAGS")
        .output()
        .expect("bash runs");
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    let mut results = Vec::new();
    let mut current = Vec::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix(MARK) {
            let status = rest
                .split_whitespace()
                .nth(1)
                .and_then(|s| s.parse().ok())
                .unwrap_or(-1);
            // The marker's own leading newline.
            if current.last().is_some_and(|l: &String| l.is_empty()) {
                current.pop();
            }
            results.push((std::mem::take(&mut current), status));
        } else {
            current.push(line.to_string());
        }
    }
    results
}

/// Runs every console example of `page` (relative to the repository root)
/// and returns one message per example that differs.
fn check_page(page: &str) -> Vec<String> {
    let text = std::fs::read_to_string(repo_root().join(page))
        .unwrap_or_else(|e| panic!("cannot read {page}: {e}"));
    let blocks = match parse(page, &text) {
        Ok(b) => b,
        Err(e) => return vec![e],
    };
    let mut failures = Vec::new();
    for block in blocks.iter().filter(|b| b.mode != Mode::NotExecuted) {
        let results = run_block(block);
        if results.len() != block.examples.len() {
            failures.push(format!(
                "{page}:{}: the block's shell ended early ({} of {} commands ran)",
                block.line,
                results.len(),
                block.examples.len()
            ));
            continue;
        }
        for (k, (ex, (actual, status))) in block.examples.iter().zip(&results).enumerate() {
            let expected = normalise(&ex.expected, block.mode);
            let got = normalise(actual, block.mode);
            if !lines_match(&expected, &got) {
                failures.push(format!(
                    "{page}:{}: the output of\n    $ {}\ndiffers from what {page} shows \
                     (run from the repository root).\n--- {page} shows:\n{}\n--- the command printed:\n{}\n\
                     If the new output is right, paste it into {page} under line {} \
                     (`...` for lines and `[..]` for text that may vary); otherwise the \
                     change broke a documented behaviour.",
                    ex.line,
                    ex.command,
                    indent(&ex.expected),
                    indent(actual),
                    ex.line
                ));
                continue;
            }
            let shows_error = ex.expected.iter().any(|l| l.contains("error:"));
            let next_reads_status = block
                .examples
                .get(k + 1)
                .is_some_and(|n| n.command.trim() == "echo $?");
            if *status != 0 && !shows_error && !next_reads_status {
                failures.push(format!(
                    "{page}:{}: `$ {}` printed what the page shows but exited with status {status}",
                    ex.line, ex.command
                ));
            }
            if *status == 0 && shows_error {
                failures.push(format!(
                    "{page}:{}: `$ {}` shows an error but exited with status 0",
                    ex.line, ex.command
                ));
            }
        }
    }
    failures
}

fn indent(lines: &[String]) -> String {
    lines
        .iter()
        .map(|l| format!("    | {l}"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn assert_page(page: &str) {
    let failures = check_page(page);
    assert!(
        failures.is_empty(),
        "{} documented example(s) in {page} no longer match:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn readme_examples_print_what_the_readme_shows() {
    assert_page("README.md");
}

#[test]
fn guide_student_examples_print_what_the_guide_shows() {
    assert_page("docs/guide/student.md");
}

#[test]
fn guide_engineer_examples_print_what_the_guide_shows() {
    assert_page("docs/guide/engineer.md");
}

#[test]
fn guide_converter_examples_print_what_the_guide_shows() {
    assert_page("docs/guide/converter.md");
}

#[test]
fn guide_library_examples_print_what_the_guide_shows() {
    assert_page("docs/guide/library.md");
}

#[test]
fn every_guide_page_is_tested() {
    let tested = [
        "README.md",
        "student.md",
        "engineer.md",
        "converter.md",
        "library.md",
    ];
    let dir = repo_root().join("docs/guide");
    for entry in std::fs::read_dir(&dir).expect("docs/guide exists") {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".md") && !tested.contains(&name.as_str()) {
            // A page without a test of its own must have no examples at all.
            let page = format!("docs/guide/{name}");
            let text = std::fs::read_to_string(dir.join(&name)).unwrap();
            let blocks = parse(&page, &text).unwrap_or_else(|e| panic!("{e}"));
            assert!(
                blocks.iter().all(|b| b.mode == Mode::NotExecuted),
                "{page} has console examples but no test: add it to docs_examples.rs"
            );
        }
    }
    // The index page's examples (if any) are checked too.
    assert_page("docs/guide/README.md");
}

// The harness itself: these are the rules the pages rely on.

#[test]
fn wildcards_match_lines_and_text() {
    let e = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(lines_match(
        &e(&["a", "...", "d"]),
        &e(&["a", "b", "c", "d"])
    ));
    assert!(lines_match(&e(&["a", "...", "d"]), &e(&["a", "d"])));
    assert!(!lines_match(&e(&["a", "...", "d"]), &e(&["a", "b"])));
    assert!(lines_match(&e(&["took [..] ms"]), &e(&["took 12.5 ms"])));
    assert!(!lines_match(&e(&["took [..] ms"]), &e(&["took 12.5 s"])));
    assert!(!lines_match(&e(&["a"]), &e(&["a", "b"])));
    assert_eq!(mask_numbers("110.9 ns, 2 threads"), "# ns, # threads");
}

#[test]
fn an_untagged_fwdkin_example_is_refused() {
    let err = parse("x.md", "text\n```text\n$ fwdkin list\n```\n").unwrap_err();
    assert!(err.starts_with("x.md:3:"), "{err}");
    let blocks = parse(
        "x.md",
        "```console\n$ fwdkin a \\\n  --b\nout\n$ echo $?\n1\n```\n",
    )
    .unwrap();
    assert_eq!(blocks[0].examples[0].command, "fwdkin a  --b");
    assert_eq!(blocks[0].examples[0].expected, ["out"]);
    assert_eq!(blocks[0].examples[1].line, 5);
}

// Regression: `docs/make-images.sh`, and the README's commands beside the
// pictures, wrote over the committed, quantised pictures with larger files.
#[test]
fn no_documented_command_writes_over_the_committed_pictures() {
    let script = std::fs::read_to_string(repo_root().join("docs/make-images.sh")).unwrap();
    for (i, line) in script.lines().enumerate() {
        // Comments and messages may name the folder; commands may not.
        let code = line.split('#').next().unwrap_or("");
        let code = if code.trim_start().starts_with("echo ") {
            ""
        } else {
            code
        };
        assert!(
            !code.contains("docs/img") && !code.contains("docs/images"),
            "docs/make-images.sh:{}: writes into the committed pictures: {line}",
            i + 1
        );
    }
    for page in [
        "README.md",
        "docs/guide/student.md",
        "docs/guide/engineer.md",
    ] {
        let text = std::fs::read_to_string(repo_root().join(page)).unwrap();
        for (i, line) in text.lines().enumerate() {
            for opt in ["--plot docs/", "--out docs/", "> docs/"] {
                assert!(
                    !line.contains(opt),
                    "{page}:{}: a documented command writes into docs/: {line}",
                    i + 1
                );
            }
        }
    }
}

/// Pages another piece of work writes; the link is allowed to dangle until
/// it is merged (then this list is emptied).
const PENDING_PAGES: [&str; 0] = [];

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces to '-'.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    let mut in_code = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            in_code = !in_code;
        } else if !in_code && line.starts_with('#') {
            out.push(slug(line.trim_start_matches('#')));
        }
    }
    out
}

#[test]
fn every_relative_link_of_the_readme_and_the_guide_resolves() {
    let mut pages = vec!["README.md".to_string(), "THIRD-PARTY.md".to_string()];
    for e in std::fs::read_dir(repo_root().join("docs/guide")).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".md") {
            pages.push(format!("docs/guide/{name}"));
        }
    }
    let mut broken = Vec::new();
    for page in &pages {
        let text = std::fs::read_to_string(repo_root().join(page)).unwrap();
        let dir = Path::new(page).parent().unwrap().to_path_buf();
        for (i, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(p) = rest.find("](") {
                rest = &rest[p + 2..];
                let Some(end) = rest.find(')') else { break };
                let target = &rest[..end];
                rest = &rest[end..];
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let (file, anchor) = match target.split_once('#') {
                    Some((f, a)) => (f, Some(a)),
                    None => (target, None),
                };
                let path = if file.is_empty() {
                    PathBuf::from(page)
                } else {
                    normalise_path(&dir.join(file))
                };
                let shown = path.to_string_lossy().replace('\\', "/");
                if PENDING_PAGES.contains(&shown.as_str()) && !repo_root().join(&path).exists() {
                    continue;
                }
                if !repo_root().join(&path).exists() {
                    broken.push(format!("{page}:{}: {target} (no file {shown})", i + 1));
                    continue;
                }
                if let Some(a) = anchor {
                    if shown.ends_with(".md") {
                        let t = std::fs::read_to_string(repo_root().join(&path)).unwrap();
                        if !anchors(&t).iter().any(|x| x == a) {
                            broken.push(format!(
                                "{page}:{}: {target} (no heading #{a} in {shown})",
                                i + 1
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

/// `a/b/../c` → `a/c`, without touching the file system.
fn normalise_path(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            c => out.push(c),
        }
    }
    out
}
