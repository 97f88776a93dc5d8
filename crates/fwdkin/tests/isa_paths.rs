//! Every instruction-set path this CPU can run ([`fwdkin::dispatch`]),
//! forced one after another, against the reference tree walk (an
//! independent, unoptimised composition of every joint's transform) to
//! 1e-12, joint values of ±1000 rad included: single-configuration FK,
//! the single Jacobian (alone and with FK in one pass) and the batches, all
//! dispatched. One test function: forcing a path is process-wide.
//! And the library holds no `unsafe` code: the dispatch's one `unsafe`
//! call lives in the `fwdkin-isa` crate.

mod support;

use fwdkin::batch::{self, BatchFk};
use fwdkin::dispatch::{self, Isa};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::{Model, Pose};

/// Configurations: within the limits, uniform in ±1000 rad, and all ±1000.
fn configs(m: &Model) -> Vec<Vec<f64>> {
    support::configs_to_1000_rad(m, 12, 20, 20)
}

/// What one path computes for one model: every link and frame pose of every
/// configuration, the batch poses of the leaf frames, and the Jacobians.
struct Results {
    links: Vec<Vec<Pose>>,
    frames: Vec<Vec<Pose>>,
    batch: Vec<Pose>,
    jacobians: Vec<Jacobian>,
}

fn run(m: &Model, qs: &[Vec<f64>]) -> Results {
    let mut data = m.data();
    let (mut links, mut frames, mut jacobians) = (vec![], vec![], vec![]);
    let frame = m.frame_ids().last().unwrap();
    for q in qs {
        m.forward_kinematics(q, &mut data).unwrap();
        links.push(data.o_m_link.clone());
        frames.push(data.o_m_frame.clone());
        let mut j = Jacobian::zeros(m.nv());
        m.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut j)
            .unwrap();
        // FK and the Jacobian in one pass: the same poses and columns.
        let mut one_pass = Jacobian::zeros(m.nv());
        m.forward_kinematics_jacobian(q, frame, Reference::WorldAligned, &mut data, &mut one_pass)
            .unwrap();
        assert_eq!(data.o_m_frame, *frames.last().unwrap());
        for k in 0..j.ncols() {
            for (a, b) in j.column(k).iter().zip(one_pass.column(k)) {
                assert!((a - b).abs() < 1e-12, "{} column {k}", m.name());
            }
        }
        jacobians.push(j);
    }
    let fk = BatchFk::end_effectors(m).unwrap();
    let soa = batch::to_soa(m, qs).unwrap();
    let mut out = vec![Pose::IDENTITY; qs.len() * fk.frames().len()];
    fk.poses(&soa, &mut out).unwrap();
    Results {
        links,
        frames,
        batch: out,
        jacobians,
    }
}

#[test]
fn every_supported_isa_path_matches_the_reference_walk_to_1e_12() {
    let paths = Isa::supported();
    assert!(paths.contains(&Isa::Baseline));
    for rel in support::DISPATCH_MODELS {
        let m = support::load(rel);
        let qs = configs(&m);
        let mut reference = m.data();
        let mut baseline: Option<Results> = None;
        for &isa in &paths {
            dispatch::force(isa).unwrap();
            assert_eq!(fwdkin::isa(), isa.name());
            let got = run(&m, &qs);
            let leaves = BatchFk::end_effectors(&m).unwrap().frames().to_vec();
            for (c, q) in qs.iter().enumerate() {
                m.forward_kinematics_reference(q, &mut reference).unwrap();
                let what =
                    |kind: &str, i: usize| format!("{rel} {} {kind} {i} q={q:?}", isa.name());
                for (l, want) in reference.o_m_link.iter().enumerate() {
                    let d = got.links[c][l].max_abs_diff(want);
                    assert!(d < 1e-12, "{}: {d:e}", what("link", l));
                }
                for (f, want) in reference.o_m_frame.iter().enumerate() {
                    let d = got.frames[c][f].max_abs_diff(want);
                    assert!(d < 1e-12, "{}: {d:e}", what("frame", f));
                }
                for (k, &f) in leaves.iter().enumerate() {
                    let d = got.batch[c * leaves.len() + k]
                        .max_abs_diff(&reference.o_m_frame[f.index()]);
                    assert!(d < 1e-12, "{}: {d:e}", what("batch frame", f.index()));
                }
            }
            // The Jacobian against central differences of FK (an
            // independent derivative), ±1000 rad included.
            let frame = m.frame_ids().last().unwrap();
            for (c, q) in qs.iter().enumerate() {
                if m.nv() != m.dof() {
                    break; // quaternion joints: velocity ≠ position coordinates
                }
                let fd = support::fd_jacobian(&m, q, frame);
                for (k, col) in fd.iter().enumerate() {
                    let got_col = got.jacobians[c].column(k);
                    for r in 0..6 {
                        let d = (got_col[r] - col[r]).abs();
                        assert!(d < 1e-6, "{rel} {} J[{r}][{k}]: {d:e}", isa.name());
                    }
                }
            }
            // Paths differ only in instruction selection, not in arithmetic:
            // the results equal the baseline's bit for bit (no fused
            // multiply-adds in a default build; with `target-cpu=native`
            // every path fuses alike).
            match &baseline {
                None => baseline = Some(got),
                Some(b) => {
                    for (x, y) in b.jacobians.iter().zip(&got.jacobians) {
                        for k in 0..x.ncols() {
                            for (u, v) in x.column(k).iter().zip(y.column(k)) {
                                assert_eq!(u.to_bits(), v.to_bits(), "{rel} {}", isa.name());
                            }
                        }
                    }
                    for (x, y) in b.batch.iter().zip(&got.batch) {
                        assert_eq!(x.max_abs_diff(y), 0.0, "{rel} {}", isa.name());
                    }
                    for (x, y) in b.links.iter().flatten().zip(got.links.iter().flatten()) {
                        assert_eq!(x.max_abs_diff(y), 0.0, "{rel} {} link", isa.name());
                    }
                    for (x, y) in b.frames.iter().flatten().zip(got.frames.iter().flatten()) {
                        assert_eq!(x.max_abs_diff(y), 0.0, "{rel} {} frame", isa.name());
                    }
                }
            }
        }
    }
    // Back to what the environment asked for (or the best path).
    dispatch::force(Isa::best()).unwrap();
}

/// `unsafe` as a keyword (a block, `unsafe fn`, `impl`, `trait`, `extern`),
/// outside comments, in a line of Rust; words such as `unsafe_name` or the
/// string `"unsafe"` do not count.
fn uses_unsafe(line: &str) -> bool {
    let code = line.split("//").next().unwrap_or("");
    let mut rest = code;
    while let Some(at) = rest.find("unsafe") {
        let before = rest[..at].chars().next_back();
        let after = rest[at + 6..].trim_start();
        let word_start = !before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '"');
        let keyword_use = after.starts_with('{')
            || ["fn ", "impl", "trait ", "extern "]
                .iter()
                .any(|k| after.starts_with(k));
        if word_start && keyword_use {
            return true;
        }
        rest = &rest[at + 6..];
    }
    false
}

#[test]
fn the_library_holds_no_unsafe_code() {
    assert!(uses_unsafe("    return unsafe { v3(k) };"));
    assert!(uses_unsafe("pub unsafe fn f() {}"));
    assert!(uses_unsafe("unsafe impl Send for X {}"));
    assert!(!uses_unsafe(
        "fn unsafe_or_unsupported_python_is_refused() {"
    ));
    assert!(!uses_unsafe("    \"unsafe\", \"use\","));
    assert!(!uses_unsafe("// calls `unsafe { }` elsewhere"));
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut dirs = vec![src];
    let mut found = vec![];
    let mut files = 0;
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files += 1;
                let text = std::fs::read_to_string(&path).unwrap();
                for (n, line) in text.lines().enumerate() {
                    if uses_unsafe(line) {
                        found.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
                    }
                }
            }
        }
    }
    assert!(files > 20, "read only {files} source files");
    assert!(
        found.is_empty(),
        "unsafe code in the library:\n{}",
        found.join("\n")
    );
}
