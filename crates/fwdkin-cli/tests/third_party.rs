//! THIRD-PARTY.md lists everything bundled that fwdkin did not write: every
//! font, every JavaScript bundle and every test-data folder in the repository,
//! and names no path that does not exist. A new font, bundle or data folder
//! fails here until it is listed with its origin and licence.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every file under the repository (relative, `/`-separated), without
/// build output, git and npm folders.
fn files(dir: &Path, rel: &str, out: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let entry = entry.unwrap();
        let name = entry.file_name().to_string_lossy().into_owned();
        if ["target", ".git", "node_modules", ".venv", "__pycache__"].contains(&name.as_str()) {
            continue;
        }
        let path = if rel.is_empty() {
            name.clone()
        } else {
            format!("{rel}/{name}")
        };
        if entry.file_type().unwrap().is_dir() {
            out.push(format!("{path}/"));
            files(&entry.path(), &path, out);
        } else {
            out.push(path);
        }
    }
}

fn third_party() -> String {
    std::fs::read_to_string(root().join("THIRD-PARTY.md")).expect("THIRD-PARTY.md exists")
}

fn listed(text: &str, path: &str) -> bool {
    text.contains(&format!("`{path}`"))
}

#[test]
fn every_bundled_font_js_bundle_and_test_data_folder_is_listed() {
    let text = third_party();
    let mut all = Vec::new();
    files(&root(), "", &mut all);
    let mut missing = Vec::new();
    for f in &all {
        let lower = f.to_ascii_lowercase();
        let font = [".ttf", ".otf", ".woff", ".woff2"]
            .iter()
            .any(|e| lower.ends_with(e));
        // A bundle: a JavaScript file built from someone else's package.
        let bundle = lower.ends_with(".bundle.js") || lower.ends_with(".min.js");
        // A test-data folder: a folder directly inside a `tests/data/`.
        let data_folder = f.ends_with('/')
            && f.trim_end_matches('/')
                .rsplit_once('/')
                .is_some_and(|(parent, _)| parent.ends_with("tests/data"));
        if (font || bundle || data_folder) && !listed(&text, f) {
            missing.push(f.clone());
        }
    }
    assert!(
        missing.is_empty(),
        "not listed in THIRD-PARTY.md (add each with its origin and licence): {missing:?}"
    );
    // Each bundled file's licence text is in the repository beside it.
    for licence in [
        "crates/fwdkin-cli/assets/DejaVuSans-LICENSE.txt",
        "crates/fwdkin-cli/assets/viewer/three.LICENSE",
        "LICENSE-MIT",
        "LICENSE-APACHE",
    ] {
        assert!(root().join(licence).is_file(), "{licence} is missing");
    }
}

#[test]
fn every_test_data_folder_says_where_its_files_come_from() {
    let mut all = Vec::new();
    files(&root(), "", &mut all);
    for f in all.iter().filter(|f| f.ends_with('/')) {
        let Some((parent, _)) = f.trim_end_matches('/').rsplit_once('/') else {
            continue;
        };
        if !parent.ends_with("tests/data") {
            continue;
        }
        let dir = root().join(f);
        let own = ["README.md", "LICENSES.md"]
            .iter()
            .any(|n| dir.join(n).is_file());
        // Or the data folder's README names it.
        let name = f.trim_end_matches('/').rsplit('/').next().unwrap();
        let parent_readme =
            std::fs::read_to_string(root().join(parent).join("README.md")).unwrap_or_default();
        assert!(
            own || parent_readme.contains(&format!("`{name}/`")),
            "{f}: no README.md or LICENSES.md, and {parent}/README.md does not describe it"
        );
    }
}

#[test]
fn every_path_third_party_md_names_exists() {
    let text = third_party();
    for (k, piece) in text.split('`').enumerate() {
        // Odd pieces are inside backticks; paths are those with a '/'.
        let looks_like_path = k % 2 == 1
            && piece.contains('/')
            && !piece.contains(' ')
            && !piece.contains("://")
            && !piece.contains('@');
        if looks_like_path && (piece.starts_with("crates/") || piece.starts_with("docs/")) {
            assert!(
                root().join(piece).exists(),
                "THIRD-PARTY.md names {piece}, which does not exist"
            );
        }
    }
}

#[test]
fn the_readme_names_the_licence_files() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    for f in ["LICENSE-MIT", "LICENSE-APACHE", "THIRD-PARTY.md"] {
        assert!(readme.contains(f), "README.md does not mention {f}");
    }
}
