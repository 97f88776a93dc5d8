//! Hostile and huge inputs: every size that comes from the input
//! either runs in memory independent of it or is refused before anything is
//! allocated, with one line that says the limit and how to raise it. Each
//! test is named after the hostile input it reproduces, at a size scaled so the
//! suite stays fast; the limits themselves are tested by lowering them.

mod support;

use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Command, Output, Stdio};
use support::{err_alone, ok, tmp_dir};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
}

fn run(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = bin();
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("the fwdkin binary runs")
}

fn tmp(name: &str) -> String {
    tmp_dir("limits").join(name).to_string_lossy().into_owned()
}

/// The peak resident memory (VmHWM) of a running process, in KiB.
fn peak_rss_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Runs `fwdkin args`, polling its peak memory until it exits; the output
/// and the largest peak seen, in MiB.
fn run_measured(args: &[&str]) -> (Output, f64) {
    let child = bin()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fwdkin binary runs");
    let pid = child.id();
    let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let watcher = {
        let done = done.clone();
        std::thread::spawn(move || {
            let mut peak = 0;
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                if let Some(k) = peak_rss_kib(pid) {
                    peak = peak.max(k);
                }
                std::thread::sleep(std::time::Duration::from_millis(5));
            }
            peak
        })
    };
    let out = child.wait_with_output().unwrap();
    done.store(true, std::sync::atomic::Ordering::Relaxed);
    let peak = watcher.join().unwrap();
    (out, peak as f64 / 1024.0)
}

// ---------------------------------------------------------------------------
// Memory or time that follows a number in the input

#[test]
fn workspace_samples_of_a_trillion_is_refused_before_allocating() {
    let e = err_alone(run(
        &["workspace", "builtin:puma560", "--samples", "1000000000000"],
        &[],
    ));
    assert_eq!(
        e,
        "--samples 1000000000000 is over the limit of 1000000000 \
         (set FWDKIN_MAX_SAMPLES=1000000000000 to allow it)"
    );
    for method in ["grid", "sobol", "random"] {
        let e = err_alone(run(
            &[
                "workspace",
                "builtin:puma560",
                "--samples",
                "18446744073709551615",
                "--method",
                method,
            ],
            &[],
        ));
        assert!(e.contains("over the limit"), "{method}: {e}");
    }
}

#[test]
fn workspace_samples_limit_is_raisable_and_checked_exactly() {
    let args = [
        "workspace",
        "builtin:planar2r",
        "--samples",
        "5000",
        "--format",
        "json",
    ];
    let e = err_alone(run(&args, &[("FWDKIN_MAX_SAMPLES", "4999")]));
    assert!(e.contains("over the limit of 4999"), "{e}");
    let out = ok(run(&args, &[("FWDKIN_MAX_SAMPLES", "5000")]));
    assert!(out.contains("\"samples\":5000"), "{out}");
    let e = err_alone(run(&args, &[("FWDKIN_MAX_SAMPLES", "lots")]));
    assert_eq!(e, "FWDKIN_MAX_SAMPLES=lots: expected a whole number");
}

#[test]
fn workspace_out_points_csv_streams_in_flat_memory() {
    // Four times the samples, about the same memory: the points are written
    // as they are computed, not kept (1M points would be 24 MB kept).
    let small = tmp("flat-small.csv");
    let large = tmp("flat-large.csv");
    let (o1, m1) = run_measured(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "250000",
        "--out",
        &small,
        "--quiet",
    ]);
    let (o2, m2) = run_measured(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "1000000",
        "--out",
        &large,
        "--quiet",
    ]);
    ok(o1);
    ok(o2);
    let lines = BufReader::new(std::fs::File::open(&large).unwrap())
        .lines()
        .count();
    assert_eq!(lines, 1_000_001, "header and every point");
    assert!(
        m2 - m1 < 12.0,
        "peak {m1:.1} MiB for 250k samples, {m2:.1} MiB for 1M"
    );
    for p in [small, large] {
        std::fs::remove_file(p).unwrap();
    }
}

#[test]
fn workspace_ctrl_c_stops_cleanly_with_a_well_formed_points_file() {
    let ply = tmp("interrupted.ply");
    let mut child = bin()
        .args([
            "workspace",
            "builtin:puma560",
            "--samples",
            "200000000",
            "--out",
            &ply,
            "--quiet",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until points are being written, then press Ctrl-C.
    let start = std::time::Instant::now();
    while std::fs::metadata(&ply).map_or(0, |m| m.len()) < 200_000 {
        assert!(start.elapsed().as_secs() < 60, "no points written");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let stderr = support::read_stderr(&mut child);
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("fwdkin: error: interrupted after "),
        "{stderr}"
    );
    let n: u64 = stderr["fwdkin: error: interrupted after ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(n > 0 && n < 200_000_000);
    // The file holds exactly those points, and says so in its header.
    let text = std::fs::read_to_string(&ply).unwrap();
    let (header, body) = text.split_once("end_header\n").unwrap();
    let count: u64 = header
        .lines()
        .find_map(|l| l.strip_prefix("element vertex "))
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    assert_eq!(count, n);
    assert_eq!(body.lines().count() as u64, n);
    assert!(body.ends_with('\n'));
    assert!(body
        .lines()
        .all(|l| l.split(' ').filter(|x| x.parse::<f64>().is_ok()).count() == 3));
    std::fs::remove_file(&ply).unwrap();
}

#[test]
fn bench_configs_and_reps_near_usize_max_are_limit_errors_not_panics() {
    let max = usize::MAX.to_string();
    let e = err_alone(run(&["bench", "builtin:puma560", "--configs", &max], &[]));
    assert!(
        e.starts_with(&format!(
            "--configs {max} is over the limit of 1000000 (set FWDKIN_MAX_CONFIGS="
        )),
        "{e}"
    );
    let e = err_alone(run(&["bench", "builtin:puma560", "--reps", &max], &[]));
    assert!(
        e.starts_with(&format!("--reps {max} is over the limit of 10000")),
        "{e}"
    );
    // Raised past the count limit, the memory it would take is still checked.
    let e = err_alone(run(
        &["bench", "builtin:puma560", "--configs", "10000000000"],
        &[("FWDKIN_MAX_CONFIGS", "100000000000")],
    ));
    assert!(
        e.contains("needs about") && e.contains("FWDKIN_MAX_MEMORY="),
        "{e}"
    );
}

#[test]
fn fk_q_file_dev_zero_is_a_line_length_error_at_once() {
    let start = std::time::Instant::now();
    let e = err_alone(run(
        &["fk", "builtin:puma560", "--q-file", "/dev/zero"],
        &[],
    ));
    assert_eq!(
        e,
        "/dev/zero:1: line longer than the limit of 1048576 bytes \
         (set FWDKIN_MAX_LINE_LENGTH=16777216 to allow longer lines)"
    );
    assert!(start.elapsed().as_secs() < 10);
}

#[test]
fn fk_q_file_line_limit_is_exact_and_raisable() {
    let path = tmp("long-line.txt");
    // A valid line padded with spaces to 100 bytes, then a short one.
    let line = format!("{:<100}", "0,0");
    std::fs::write(&path, format!("{line}\n0.5,0\n")).unwrap();
    let args = [
        "fk",
        "builtin:planar2r",
        "--q-file",
        &path,
        "--format",
        "json",
    ];
    let e = err_alone(run(&args, &[("FWDKIN_MAX_LINE_LENGTH", "99")]));
    assert!(
        e.starts_with(&format!("{path}:1: line longer than the limit of 99 bytes")),
        "{e}"
    );
    let out = ok(run(&args, &[("FWDKIN_MAX_LINE_LENGTH", "100")]));
    assert_eq!(out.lines().count(), 2);
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn fk_q_file_that_is_a_directory_is_one_clean_line() {
    let dir = tmp_dir("limits-dir");
    let d = dir.to_string_lossy();
    let e = err_alone(run(&["fk", "builtin:planar2r", "--q-file", &d], &[]));
    assert_eq!(e, format!("cannot read {d}: is a directory"));
    let e = err_alone(run(
        &["fk", "builtin:planar2r", "--q-file", "/no/such/q.txt"],
        &[],
    ));
    assert_eq!(e, "cannot read /no/such/q.txt: No such file or directory");
}

#[test]
fn fk_model_path_dev_zero_or_urandom_is_refused_not_read() {
    for dev in ["/dev/zero", "/dev/urandom"] {
        let e = err_alone(run(&["fk", dev], &[]));
        assert!(
            e.starts_with(&format!("cannot read {dev}: not a regular file")),
            "{e}"
        );
    }
    // Through a TOML model that wraps a URDF.
    let toml = tmp("wraps-dev-zero.toml");
    std::fs::write(&toml, "urdf = \"/dev/zero\"\n").unwrap();
    let e = err_alone(run(&["fk", &toml], &[]));
    assert!(
        e.contains("/dev/zero") && e.contains("not a regular file"),
        "{e}"
    );
}

#[test]
fn model_file_over_the_size_limit_names_the_limit_and_how_to_raise_it() {
    let urdf = tmp("padded.urdf");
    let robot = "<robot name=\"r\"><link name=\"a\"/></robot>\n";
    std::fs::write(&urdf, format!("{robot}{}", " ".repeat(2048))).unwrap();
    let e = err_alone(run(&["info", &urdf], &[("FWDKIN_MAX_FILE_SIZE", "1K")]));
    assert_eq!(
        e,
        format!(
            "cannot read {urdf}: larger than the 1 KB limit for a model file \
             (set FWDKIN_MAX_FILE_SIZE, e.g. FWDKIN_MAX_FILE_SIZE=2G, to raise it)"
        )
    );
    ok(run(&["info", &urdf], &[("FWDKIN_MAX_FILE_SIZE", "4K")]));
    let e = err_alone(run(&["info", &urdf], &[("FWDKIN_MAX_FILE_SIZE", "a lot")]));
    assert!(e.contains("FWDKIN_MAX_FILE_SIZE=a lot: not a size"), "{e}");
}

#[test]
fn toml_model_with_thousands_of_chained_frames_loads_in_linear_memory() {
    // 2 000 frames, each 1 mm along x from the previous, from the tool 1 m
    // out: the last one is 3 m out along the arm (was quadratic: every frame
    // copied the chain before it).
    let n = 2000;
    let mut text = String::from("ets = \"Rz(q1) Tx(1)\"\n");
    let mut parent = "tool".to_string();
    for i in 0..n {
        text.push_str(&format!(
            "[[frames]]\nname = \"f{i}\"\nparent = \"{parent}\"\nxyz = [0.001, 0, 0]\n"
        ));
        parent = format!("f{i}");
    }
    let path = tmp("chained-frames.toml");
    std::fs::write(&path, text).unwrap();
    let last = format!("f{}", n - 1);
    let (out, peak) = run_measured(&[
        "fk", &path, "--frame", &last, "--q", "0.5", "--format", "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&ok(out)).unwrap();
    let p = &v["frames"][last.as_str()];
    let reach = 1.0 + 0.001 * n as f64;
    let (x, y) = (p[0][3].as_f64().unwrap(), p[1][3].as_f64().unwrap());
    assert!((x - reach * 0.5f64.cos()).abs() < 1e-9, "{x}");
    assert!((y - reach * 0.5f64.sin()).abs() < 1e-9, "{y}");
    assert!(peak < 150.0, "peak {peak:.0} MiB");
}

#[test]
fn params_chain_of_twenty_thousand_loads_in_linear_time() {
    // p0 = p1·1, p1 = p2·1, ..., in name order the worst case for valuing in passes.
    let n = 20_000;
    let mut text = String::from("ets = \"Rz(q1) Tx(l)\"\n[params]\nl = \"p0\"\n");
    for i in 0..n - 1 {
        text.push_str(&format!("p{i} = \"p{} * 1\"\n", i + 1));
    }
    text.push_str(&format!("p{} = 0.75\n", n - 1));
    let path = tmp("params-chain.toml");
    std::fs::write(&path, text).unwrap();
    let start = std::time::Instant::now();
    let out = ok(run(&["fk", &path, "--format", "json"], &[]));
    assert!(start.elapsed().as_secs() < 20, "{:?}", start.elapsed());
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["frames"]["tool"][0][3], 0.75);
    // A cycle in a long chain is still found and named.
    let cyclic = "ets = \"Rz(q1) Tx(a)\"\n[params]\na = \"b\"\nb = \"c\"\nc = \"a\"\n";
    std::fs::write(&path, cyclic).unwrap();
    let e = err_alone(run(&["fk", &path], &[]));
    assert!(
        e.contains("parameter a uses parameter 'b', which depends on it in turn (a cycle)"),
        "{e}"
    );
}

#[test]
fn huge_expression_in_a_model_file_gives_a_short_error_with_the_column() {
    let path = tmp("huge-expr.toml");
    let expr = format!("{}2 + )", "1 + ".repeat(500));
    std::fs::write(
        &path,
        format!("ets = \"Rz(q1) Tx(l)\"\n[params]\nl = \"{expr}\"\n"),
    )
    .unwrap();
    let e = err_alone(run(&["fk", &path], &[]));
    assert!(e.len() < 300, "{} bytes: {e}", e.len());
    assert!(e.contains('…'), "{e}");
    // The column is that of the ')' in the file: after `l = "` and the expression.
    let col = 5 + expr.len();
    assert!(e.starts_with(&format!("{path}:3:{col}: ")), "{e}");
}

#[test]
fn symbolic_of_a_20_joint_dh_chain_ends_with_the_nested_form() {
    let path = tmp("dh20.toml");
    std::fs::write(&path, support::dh20_model_file()).unwrap();
    let start = std::time::Instant::now();
    let out = run(&["symbolic", &path], &[]);
    assert!(start.elapsed().as_secs() < 30, "{:?}", start.elapsed());
    assert!(out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr
            .starts_with("fwdkin: warning: the expanded closed form of frame 'tool' reaches size "),
        "{stderr}"
    );
    assert!(
        stderr.contains("over the bound of 60000")
            && stderr.ends_with("printing the nested form instead\n"),
        "{stderr}"
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("nested form"), "{text}");
    assert!(text.contains("T20 = T19 · A20   (joint q20)"), "{text}");
    assert!(text.contains("world_T_tool = T20 · F"), "{text}");
    // Every format falls back the same way (the code: per-joint products).
    let rust = run(&["symbolic", &path, "--format", "rust"], &[]);
    assert!(rust.status.success());
    let code = String::from_utf8(rust.stdout).unwrap();
    assert!(
        code.contains("(nested form: the product of 22 per-joint matrices)"),
        "{code}"
    );
    // Raised, the bound lets a 12-term-ish chain of 4 joints expand (a tiny bound refuses it).
    let e = run(
        &["symbolic", "builtin:puma560"],
        &[("FWDKIN_MAX_SYMBOLIC_TERMS", "10")],
    );
    assert!(String::from_utf8_lossy(&e.stderr).contains("over the bound of 10"));
}

#[test]
fn plot_of_a_long_chain_draws_in_bounded_time_with_bounded_labels() {
    let n = 3000;
    let mut urdf = String::from("<robot name=\"long\"><link name=\"l0\"/>");
    for i in 1..=n {
        urdf.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.001 0 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
            i - 1
        ));
    }
    urdf.push_str("</robot>");
    let path = tmp("long.urdf");
    std::fs::write(&path, urdf).unwrap();
    let svg = tmp("long.svg");
    let start = std::time::Instant::now();
    ok(run(&["plot", &path, "--out", &svg], &[]));
    assert!(start.elapsed().as_secs() < 30, "{:?}", start.elapsed());
    let text = std::fs::read_to_string(&svg).unwrap();
    let labels = text.matches("<text").count();
    assert!(labels < 400, "{labels} text elements");
}

#[test]
fn plot_into_a_directory_is_one_clean_line() {
    let dir = tmp_dir("limits-plot").join("picture.png");
    std::fs::create_dir_all(&dir).unwrap();
    let d = dir.to_string_lossy();
    let e = err_alone(run(&["plot", "builtin:planar2r", "--out", &d], &[]));
    assert_eq!(e, format!("cannot write {d}: is a directory"));
    let e = err_alone(run(&["workspace", "builtin:planar2r", "--plot", &d], &[]));
    assert_eq!(e, format!("cannot write {d}: is a directory"));
}

// ---------------------------------------------------------------------------
// Streaming q-files

/// Streams `lines` configurations through `fk --q-file - --format json`;
/// returns the lines read back, the peak memory (MiB) and the seconds taken.
fn stream_configs(lines: u64) -> (u64, f64, f64) {
    let start = std::time::Instant::now();
    let mut child = bin()
        .args(["fk", "builtin:puma560", "--q-file", "-", "--format", "json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id();
    let mut stdin = std::io::BufWriter::new(child.stdin.take().unwrap());
    let writer = std::thread::spawn(move || {
        for i in 0..lines {
            let q = (i % 1000) as f64 * 1e-3;
            if writeln!(stdin, "{q},0.1,0.2,0.3,0.4,{q}").is_err() {
                break;
            }
        }
    });
    let stdout = child.stdout.take().unwrap();
    let mut read = 0u64;
    let mut peak = 0u64;
    for line in BufReader::new(stdout).lines() {
        let line = line.unwrap();
        if read == 0 {
            let v: serde_json::Value = serde_json::from_str(&line).unwrap();
            assert!(v["frames"]["tool"].is_array(), "{line}");
        }
        read += 1;
        if read % 4096 == 0 {
            peak = peak.max(peak_rss_kib(pid).unwrap_or(0));
        }
    }
    writer.join().unwrap();
    assert!(child.wait().unwrap().success());
    (read, peak as f64 / 1024.0, start.elapsed().as_secs_f64())
}

#[test]
fn fk_q_file_stdin_streams_json_lines_in_flat_memory() {
    let (n1, m1, _) = stream_configs(5_000);
    let (n2, m2, _) = stream_configs(40_000);
    assert_eq!((n1, n2), (5_000, 40_000));
    assert!(
        m2 < 40.0 && m2 - m1 < 4.0,
        "peak {m1:.1} MiB then {m2:.1} MiB"
    );
}

/// The soak test: 10⁷ configurations through `fk --q-file - --format json`,
/// peak memory flat (checked via /proc), throughput reported. Minutes in a
/// debug build: run in release by `.ci/steps/50-soak.sh`.
#[test]
#[ignore]
fn soak_ten_million_configurations_stream_with_flat_memory() {
    let (n, peak, secs) = stream_configs(10_000_000);
    assert_eq!(n, 10_000_000);
    eprintln!(
        "soak: {n} configurations in {secs:.1} s ({:.0} per second), peak RSS {peak:.1} MiB",
        n as f64 / secs
    );
    assert!(peak < 40.0, "peak {peak:.1} MiB");
}

#[test]
fn interrupted_fk_stream_keeps_whole_lines() {
    let mut child = bin()
        .args(["fk", "builtin:puma560", "--q-file", "-", "--format", "json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    for _ in 0..100 {
        writeln!(stdin, "0,0,0,0,0,0").unwrap();
    }
    stdin.flush().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut first = String::new();
    stdout.read_line(&mut first).unwrap();
    // The 100 lines are answered; the command now waits for more input.
    let mut rest = Vec::new();
    for _ in 0..99 {
        let mut l = String::new();
        stdout.read_line(&mut l).unwrap();
        rest.push(l);
    }
    Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    // One more line wakes the reader, which then sees the interrupt.
    let _ = writeln!(stdin, "0,0,0,0,0,0");
    drop(stdin);
    let mut tail = String::new();
    stdout.read_to_string(&mut tail).unwrap();
    let status = child.wait().unwrap();
    // Every line written, before and after Ctrl-C, is a whole JSON object.
    let lines: Vec<&str> = std::iter::once(first.as_str())
        .chain(rest.iter().map(String::as_str))
        .chain(tail.lines())
        .collect();
    assert!(lines.len() >= 100 && lines.len() <= 101, "{}", lines.len());
    for l in lines {
        let v: serde_json::Value = serde_json::from_str(l.trim_end()).unwrap();
        assert!(v["frames"]["tool"].is_array());
    }
    assert!(tail.is_empty() || tail.ends_with('\n'));
    // Stopped by Ctrl-C (130), or, had the handler not run yet, at the end of input.
    assert!(matches!(status.code(), Some(130) | Some(0)), "{status:?}");
}
