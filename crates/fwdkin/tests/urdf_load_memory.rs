//! Loading a URDF takes a bounded amount of memory per link on top of the
//! file: the file is parsed a piece at a time (no tree of the whole
//! document) and its links and joints move into the model without copies.
//! The load runs in a child process (this test run again), so that the peak
//! resident memory (VmHWM, Linux) is that of the load alone.

use std::process::Command;

const LINKS: usize = 20_000;
const CHILD: &str = "FWDKIN_URDF_LOAD_MEMORY_FILE";

/// A serial chain of `n` revolute joints, as `cargo bench --bench load_growth` writes it.
fn chain(n: usize) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        s += &format!(
            "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.001 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        );
    }
    s + "</robot>\n"
}

fn peak_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn urdf_chain_loads_within_1_5_kb_per_link_over_the_file() {
    if let Ok(path) = std::env::var(CHILD) {
        let before = peak_kib().unwrap_or(0);
        let model = fwdkin::frontend::urdf::load_file(&path).unwrap();
        let after = peak_kib().unwrap_or(0);
        println!(
            "PEAK {} {}",
            after.saturating_sub(before),
            model.links().len()
        );
        return;
    }
    if peak_kib().is_none() {
        return; // no /proc (not Linux): nothing to measure
    }
    let dir = std::env::temp_dir().join(format!("fwdkin-urdf-load-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("chain.urdf");
    let text = chain(LINKS);
    std::fs::write(&path, &text).unwrap();
    let out = Command::new(std::env::current_exe().unwrap())
        .args([
            "urdf_chain_loads_within_1_5_kb_per_link_over_the_file",
            "--exact",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD, &path)
        .output()
        .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find_map(|l| l.split("PEAK ").nth(1))
        .unwrap_or_else(|| panic!("the child says its peak: {stdout}"));
    let [peak_kib, links]: [u64; 2] = line
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect::<Vec<u64>>()
        .try_into()
        .unwrap();
    assert_eq!(links as usize, LINKS + 1);
    let per_link = (peak_kib as f64 * 1024.0 - text.len() as f64) / LINKS as f64;
    // About 1.2 KB now (docs/limits.md); 3 KB with a tree of the whole file
    // and copies of the links and joints. 1.5 KB is a 10⁶-link chain in 1.5 GB.
    assert!(
        per_link < 1500.0,
        "{per_link:.0} bytes per link over the file"
    );
}
