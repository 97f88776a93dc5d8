//! Load time and peak memory against model size: serial URDF
//! chains of 10³ … 10⁶ links, and TOML model files with 10³ … 10⁵ chained
//! `[[frames]]` and `[params]`.
//!
//! `cargo bench -p fwdkin --bench load_growth` (add `-- --max 100000` to stop
//! earlier). Each size is loaded in a fresh child process (this binary run
//! again with `--child`), so its peak resident memory (VmHWM, Linux) is its
//! own; the table gives the file size, the load time and the peak memory on
//! top of the file, per link. Linear loading shows as flat per-link columns.

use std::io::Write;
use std::time::Instant;

/// A serial URDF chain of `n` revolute links.
fn urdf_chain(n: usize) -> String {
    let mut s = String::with_capacity(n * 230);
    s.push_str("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.001 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

/// A TOML model with `n` chained frames.
fn toml_frames(n: usize) -> String {
    let mut s = String::from("ets = \"Rz(q1) Tx(1)\"\n");
    let mut parent = "tool".to_string();
    for i in 0..n {
        s.push_str(&format!(
            "[[frames]]\nname = \"f{i}\"\nparent = \"{parent}\"\nxyz = [0.001, 0, 0]\n"
        ));
        parent = format!("f{i}");
    }
    s
}

/// A TOML model whose one length is the end of a chain of `n` parameters.
fn toml_params(n: usize) -> String {
    let mut s = String::from("ets = \"Rz(q1) Tx(l)\"\n[params]\nl = \"p0\"\n");
    for i in 0..n - 1 {
        s.push_str(&format!("p{i} = \"p{} * 1\"\n", i + 1));
    }
    s.push_str(&format!("p{} = 0.5\n", n - 1));
    s
}

fn peak_rss_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|k| k.parse::<u64>().ok())
        })
        .map_or(0, |k| k * 1024)
}

/// In the child: load `path`, print `seconds peak_bytes links`.
fn child(path: &str) {
    let before = peak_rss_bytes();
    let start = Instant::now();
    let model = fwdkin::load(path).expect("the generated model loads");
    let secs = start.elapsed().as_secs_f64();
    println!(
        "{secs} {} {} {}",
        peak_rss_bytes().saturating_sub(before),
        model.links().len(),
        model.frames().len()
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--child") {
        return child(&args[i + 1]);
    }
    // `cargo bench` passes `--bench`; only our own options matter.
    let max: usize = args
        .iter()
        .position(|a| a == "--max")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let dir = std::env::temp_dir().join(format!("fwdkin-load-growth-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = std::env::current_exe().unwrap();
    println!(
        "{:<12} {:>9} {:>10} {:>10} {:>11} {:>12}",
        "model", "size", "file MB", "load s", "peak MB", "peak B/elem"
    );
    type Gen = fn(usize) -> String;
    let cases: [(&str, Gen, &str, usize); 3] = [
        ("urdf links", urdf_chain, "urdf", 1_000_000),
        ("toml frames", toml_frames, "toml", 10_000),
        ("toml params", toml_params, "toml", 100_000),
    ];
    for (name, generate, ext, most) in cases {
        let mut n = 1000;
        while n <= most.min(max) {
            let path = dir.join(format!("m{n}.{ext}"));
            let text = generate(n);
            std::fs::File::create(&path)
                .and_then(|mut f| f.write_all(text.as_bytes()))
                .unwrap();
            let out = std::process::Command::new(&exe)
                .args(["--child", path.to_str().unwrap()])
                .output()
                .unwrap();
            let line = String::from_utf8_lossy(&out.stdout);
            let v: Vec<f64> = line
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect();
            if !out.status.success() || v.len() < 2 {
                println!(
                    "{name:<12} {n:>9}  failed: {}",
                    String::from_utf8_lossy(&out.stderr).trim()
                );
            } else {
                let peak_over_file = (v[1] - text.len() as f64).max(0.0);
                println!(
                    "{name:<12} {n:>9} {:>10.1} {:>10.3} {:>11.1} {:>12.0}",
                    text.len() as f64 / 1e6,
                    v[0],
                    v[1] / 1e6,
                    peak_over_file / n as f64
                );
            }
            std::fs::remove_file(&path).unwrap();
            n *= 10;
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
