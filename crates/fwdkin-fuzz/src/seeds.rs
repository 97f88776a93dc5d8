//! The seed inputs: the project's own test data and examples, read at run
//! time from the repository (found from this crate's folder), plus the files
//! of a `--corpus` folder.

use crate::targets::Target;
use std::path::{Path, PathBuf};

/// One seed: where it came from and its text.
#[derive(Clone, Debug)]
pub struct Seed {
    /// The file it was read from (a xacro seed's includes resolve from its folder).
    pub path: String,
    /// Its text.
    pub text: String,
}

/// The repository root (two folders above this crate).
fn repo_root() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.canonicalize().unwrap_or(root)
}

/// Every file under `dir` (recursively), sorted, so the seed list and the
/// inputs made from it are the same on every run.
fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_under(&p, out);
        } else if p.is_file() {
            out.push(p);
        }
    }
}

/// Whether a file of test data is a seed for `target`.
fn is_seed_for(target: Target, path: &Path, text: &str) -> bool {
    let name = path.to_string_lossy().to_ascii_lowercase();
    let head = text.trim_start_matches('\u{feff}').trim_start();
    let xml = head.starts_with('<');
    match target {
        Target::Urdf => {
            !name.ends_with(".xacro") && xml && text.contains("<robot") && !text.contains("xacro:")
        }
        Target::Mjcf => xml && text.contains("<mujoco"),
        Target::Xacro => name.ends_with(".xacro") || (xml && text.contains("xacro:")),
        Target::ModelFile => name.ends_with(".toml"),
        // ETS strings and expressions are pulled out of the model files below.
        Target::Ets | Target::Expr => false,
    }
}

/// The quoted strings of a TOML text's `ets = "..."` keys.
fn ets_strings(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| {
            let rest = l
                .trim()
                .strip_prefix("ets")?
                .trim_start()
                .strip_prefix('=')?;
            let rest = rest.trim().strip_prefix('"')?;
            Some(rest.split('"').next()?.to_string())
        })
        .collect()
}

/// Expressions found in TOML texts (quoted values such as `"-pi/2"`, `"l1"`)
/// and inside ETS terms' parentheses.
fn expressions(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for piece in text.split('"').skip(1).step_by(2) {
        if !piece.is_empty() && piece.len() < 200 && !piece.contains('(') {
            out.push(piece.to_string());
        }
    }
    for ets in ets_strings(text) {
        for arg in ets.split('(').skip(1) {
            if let Some(inner) = arg.split(')').next() {
                out.push(inner.to_string());
            }
        }
    }
    out
}

/// Expressions that reach each rule of the grammars.
const EXPRESSIONS: &[&str] = &[
    "-0.5*l1 + pi/2",
    "(l1 + 0.1) * -(a1 - d_3) / 2",
    "1e-3",
    ".5",
    "2*pi/3",
    "-(-(-pi))",
    "l1/0",
    "θ1 + θ2",
    "cos(q1) + sin(q1 + q2)",
    "l1² + 2·l1·l2·c2 + l2^2",
    "sqrt(2)/2",
    "90°",
];

/// The seeds of `target`: the repository's test data and examples, the
/// built-in robots as ETS strings, and the files of `corpus`.
pub fn seeds(target: Target, corpus: Option<&Path>) -> Vec<Seed> {
    let root = repo_root();
    let mut files = Vec::new();
    files_under(&root.join("crates/fwdkin/tests/data"), &mut files);
    files_under(&root.join("examples"), &mut files);
    let mut out = Vec::new();
    let mut add = |path: String, text: String| {
        if !out.iter().any(|s: &Seed| s.text == text) {
            out.push(Seed { path, text });
        }
    };
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue;
        };
        let path = file.to_string_lossy().into_owned();
        if is_seed_for(target, file, &text) {
            add(path.clone(), text.clone());
        }
        if path.ends_with(".toml") {
            match target {
                Target::Ets => ets_strings(&text)
                    .into_iter()
                    .for_each(|s| add(path.clone(), s)),
                Target::Expr => expressions(&text)
                    .into_iter()
                    .for_each(|s| add(path.clone(), s)),
                _ => {}
            }
        }
    }
    // Every built-in robot, as the ETS string the exporter writes and as the model file.
    for name in fwdkin::builtin::names() {
        let Ok(model) = fwdkin::builtin::load(&name) else {
            continue;
        };
        let Ok(chain) = fwdkin::derive::SerialChain::extract(&model, None) else {
            continue;
        };
        let path = format!("builtin:{name}");
        match target {
            Target::Ets => add(path, fwdkin::export::ets::to_ets(&chain)),
            Target::ModelFile => add(path, fwdkin::export::ets::to_toml(&chain)),
            _ => {}
        }
    }
    if target == Target::Expr {
        for e in EXPRESSIONS {
            add("built-in".into(), e.to_string());
        }
    }
    if let Some(dir) = corpus {
        let mut extra = Vec::new();
        files_under(dir, &mut extra);
        for file in extra {
            if let Ok(bytes) = std::fs::read(&file) {
                let path = file.to_string_lossy().into_owned();
                add(path, String::from_utf8_lossy(&bytes).into_owned());
            }
        }
    }
    out
}

/// Writes the seeds of `target` (and of `corpus`) into `dir`, one file
/// each, named by their number and the target's extension: the starting
/// corpus of a coverage-guided fuzzer; and the target's dictionary beside it
/// as `dir.dict` in libFuzzer's format. Returns how many seeds were written.
///
/// # Errors
/// When `dir` cannot be made or a file in it cannot be written.
pub fn write_seeds(target: Target, corpus: Option<&Path>, dir: &Path) -> std::io::Result<usize> {
    std::fs::create_dir_all(dir)?;
    let seeds = seeds(target, corpus);
    for (i, seed) in seeds.iter().enumerate() {
        let file = dir.join(format!("seed-{i:04}.{}", target.extension()));
        std::fs::write(file, &seed.text)?;
    }
    std::fs::write(
        dir.with_extension("dict"),
        crate::mutate::libfuzzer_dictionary(target),
    )?;
    Ok(seeds.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_target_has_seeds_from_the_test_data() {
        for t in Target::ALL {
            let s = seeds(t, None);
            assert!(s.len() >= 3, "{}: {} seeds", t.name(), s.len());
        }
        let ets = seeds(Target::Ets, None);
        assert!(ets.iter().any(|s| s.text.contains("Rz(q1)")), "{ets:?}");
    }

    #[test]
    fn the_seeds_written_as_a_corpus_are_the_seeds() {
        let dir = std::env::temp_dir().join(format!("fwdkin-fuzz-seeds-{}", std::process::id()));
        let n = write_seeds(Target::Ets, None, &dir).unwrap();
        let mut written: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
            .collect();
        std::fs::remove_dir_all(&dir).unwrap();
        let dict = std::fs::read_to_string(dir.with_extension("dict")).unwrap();
        std::fs::remove_file(dir.with_extension("dict")).unwrap();
        assert!(dict.contains("\"Rz(q1)\""), "{dict}");
        let mut want: Vec<String> = seeds(Target::Ets, None)
            .into_iter()
            .map(|s| s.text)
            .collect();
        written.sort();
        want.sort();
        assert_eq!(n, want.len());
        assert_eq!(written, want);
    }

    #[test]
    fn ets_strings_are_read_from_model_files() {
        let text = "name = \"p\"\nets = \"Rz(q1) Tx(l1)\"\n";
        assert_eq!(ets_strings(text), ["Rz(q1) Tx(l1)"]);
        assert!(expressions(text).contains(&"l1".to_string()));
    }
}
