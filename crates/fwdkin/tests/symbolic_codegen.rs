//! The generated Rust, C and Python, compiled and run, equal the numeric FK
//! to 1e-12 at random configurations, for every built-in and reference model,
//! in the expanded and in the nested form (a 20-joint DH chain, too large to
//! expand, included), and the planar 3R's equals its textbook closed form.

mod support;

use fwdkin::expr::Params;
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::symbolic::{
    forward_kinematics, nested_forward_kinematics, Language, NestedFk, Options, SymbolicFk, Symbols,
};
use std::f64::consts::FRAC_PI_2;
use std::fmt::Write;
use std::path::PathBuf;
use std::process::Command;
use support::models::*;
use support::*;

/// The form a function is generated from.
enum Form {
    Expanded(Box<SymbolicFk>),
    Nested(NestedFk),
}

impl Form {
    fn to_code(&self, lang: Language, name: &str) -> String {
        match self {
            Form::Expanded(fk) => fk.to_code(lang, name).unwrap(),
            Form::Nested(n) => n.to_code(lang, name).unwrap(),
        }
    }

    fn symbols(&self) -> &Symbols {
        match self {
            Form::Expanded(fk) => &fk.symbols,
            Form::Nested(n) => &n.factors[0].symbols,
        }
    }
}

/// One generated function and the configurations it is run at.
struct Case {
    label: String,
    fk: Form,
    /// `(q, expected)`.
    runs: Vec<(Vec<f64>, Matrix)>,
}

/// A 20-joint DH chain (a = 0.3, d = 0.1, α alternating π/2 and 0.7): its
/// expanded closed form is past the size bound, its nested form is not.
fn dh20() -> fwdkin::Model {
    let rows = (0..20)
        .map(|i| DhRow::revolute(0.1, 0.3, if i % 2 == 1 { FRAC_PI_2 } else { 0.7 }))
        .collect();
    DhTable::new("dh20", Convention::Standard, rows)
        .to_model()
        .unwrap()
}

/// The planar 3R's pose in closed form: `Rz(θ1 + θ2 + θ3)` and
/// `x = a1c1 + a2c12 + a3c123`, `y = a1s1 + a2s12 + a3s123`.
fn planar3r_closed_form(a: [f64; 3], q: &[f64]) -> Matrix {
    let (t1, t12, t123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
    let x = a[0] * t1.cos() + a[1] * t12.cos() + a[2] * t123.cos();
    let y = a[0] * t1.sin() + a[1] * t12.sin() + a[2] * t123.sin();
    [
        [t123.cos(), -t123.sin(), 0.0, x],
        [t123.sin(), t123.cos(), 0.0, y],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// A chain whose parameter names clash with the generated locals and with
/// keywords of the three languages.
fn awkward_names() -> fwdkin::Model {
    use fwdkin::elementary::{ConstTransform, Elementary};
    use fwdkin::expr::Expr;
    use fwdkin::JointType;
    let names = ["s1", "c12", "t0", "q", "def", "int", "l-1", "T", "fk_0"];
    let params: Params = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.to_string(), 0.1 * (i + 1) as f64))
        .collect();
    let seq = |e: Vec<Elementary>| ConstTransform::from_sequence(e, &params).0;
    let p = |n: &str| Expr::param(n);
    let joints = vec![
        (
            JointType::Revolute,
            seq(vec![Elementary::tx(p("s1")), Elementary::tz(p("c12"))]),
            [0.0, 0.0, 1.0],
        ),
        (
            JointType::Revolute,
            seq(vec![Elementary::ty(p("t0")), Elementary::rx(p("q"))]),
            [0.0, 0.0, 1.0],
        ),
        (
            JointType::Prismatic,
            seq(vec![Elementary::tx(p("def")), Elementary::ty(p("int"))]),
            [0.0, 1.0, 0.0],
        ),
    ];
    let tool = seq(vec![
        Elementary::tx(p("l-1")),
        Elementary::tz(p("T")),
        Elementary::ty(p("fk_0")),
    ]);
    serial(
        "awkward",
        ConstTransform::identity(),
        joints,
        tool,
        params,
        vec![],
    )
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let mut models = all_models();
    models.push(("awkward-names".into(), awkward_names(), vec!["tool".into()]));
    for (name, m, frames) in models {
        for frame in frames {
            let fk = forward_kinematics(&m, &frame, &Options::default()).unwrap();
            let nested = nested_forward_kinematics(&m, &frame, &Options::default()).unwrap();
            let f = m.frame_id(&frame).unwrap();
            for form in [Form::Expanded(Box::new(fk)), Form::Nested(nested)] {
                let runs = random_q(&m, 17 + out.len() as u64, 3)
                    .into_iter()
                    .map(|q| {
                        let t = m.frame_pose(&q, f).unwrap().to_matrix();
                        (q, t)
                    })
                    .collect();
                let what = match form {
                    Form::Expanded(_) => "",
                    Form::Nested(_) => " (nested)",
                };
                out.push(Case {
                    label: format!("{name} frame {frame}{what}"),
                    fk: form,
                    runs,
                });
            }
        }
    }
    assert!(out.len() >= 28, "only {} cases", out.len());
    // Only the nested form exists for the 20-joint chain.
    let m = dh20();
    let frame = ee_frames(&m).remove(0);
    assert!(forward_kinematics(&m, &frame, &Options::default()).is_err());
    let f = m.frame_id(&frame).unwrap();
    let runs = random_q(&m, 5, 3)
        .into_iter()
        .map(|q| {
            let t = m.frame_pose(&q, f).unwrap().to_matrix();
            (q, t)
        })
        .collect();
    let nested = nested_forward_kinematics(&m, &frame, &Options::default()).unwrap();
    assert_eq!(nested.factors.len(), 22);
    out.push(Case {
        label: "20-joint DH chain (nested)".into(),
        fk: Form::Nested(nested),
        runs,
    });
    // The planar 3R against its textbook closed form, not the numeric FK.
    let a = [0.7, 0.5, 0.3];
    let m = planar(3, &a);
    let frame = ee_frames(&m).remove(0);
    let runs = random_q(&m, 6, 3)
        .into_iter()
        .map(|q| {
            let t = planar3r_closed_form(a, &q);
            (q, t)
        })
        .collect();
    let nested = nested_forward_kinematics(&m, &frame, &Options::default()).unwrap();
    out.push(Case {
        label: "planar 3R (nested) against x = a1c1 + a2c12 + a3c123".into(),
        fk: Form::Nested(nested),
        runs,
    });
    out
}

fn temp_dir(what: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fwdkin-symbolic-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn param_values(symbols: &Symbols) -> Vec<f64> {
    symbols
        .params()
        .map(|(_, s)| s.value.expect("test models have values"))
        .collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Parses the driver's output lines `case run m00 … m33` and compares.
fn check_output(stdout: &str, cases: &[Case], language: &str) {
    let mut seen = 0;
    for line in stdout.lines() {
        let v: Vec<&str> = line.split_whitespace().collect();
        let (c, r): (usize, usize) = (v[0].parse().unwrap(), v[1].parse().unwrap());
        let got: Vec<f64> = v[2..].iter().map(|x| x.parse().unwrap()).collect();
        assert_eq!(got.len(), 16, "{line}");
        let want = &cases[c].runs[r].1;
        let mut m = [[0.0; 4]; 4];
        for i in 0..16 {
            m[i / 4][i % 4] = got[i];
        }
        let d = max_diff(&m, want);
        assert!(
            d < 1e-12,
            "{language} code of {} differs by {d:e} at {:?}",
            cases[c].label,
            cases[c].runs[r].0
        );
        seen += 1;
    }
    let expected: usize = cases.iter().map(|c| c.runs.len()).sum();
    assert_eq!(seen, expected, "{language}: not every run printed a result");
}

#[test]
fn generated_rust_compiles_and_equals_the_numeric_fk() {
    let cases = cases();
    let mut src = String::new();
    for (i, c) in cases.iter().enumerate() {
        writeln!(
            src,
            "mod m{i} {{\n{}}}",
            c.fk.to_code(Language::Rust, &format!("fk_{i}"))
        )
        .unwrap();
    }
    src.push_str("fn main() {\n");
    for (i, c) in cases.iter().enumerate() {
        for (r, (q, _)) in c.runs.iter().enumerate() {
            let mut args = vec![format!("&[{}]", list(q))];
            args.extend(
                param_values(c.fk.symbols())
                    .iter()
                    .map(|v| format!("{v:?}")),
            );
            writeln!(
                src,
                "    let t = m{i}::fk_{i}({});\n    print!(\"{i} {r}\");\n    for x in t.iter().flatten() {{ print!(\" {{x:?}}\"); }}\n    println!();",
                args.join(", ")
            )
            .unwrap();
        }
    }
    src.push_str("}\n");
    let dir = temp_dir("rust");
    std::fs::write(dir.join("main.rs"), &src).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(&rustc)
        .args(["--edition", "2021", "-C", "opt-level=0", "-o"])
        .arg(dir.join("generated"))
        .arg(dir.join("main.rs"))
        .output()
        .expect("rustc runs");
    assert!(
        out.status.success(),
        "rustc failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let warnings = String::from_utf8_lossy(&out.stderr);
    assert!(!warnings.contains("warning"), "rustc warns:\n{warnings}");
    let run = Command::new(dir.join("generated")).output().unwrap();
    assert!(run.status.success());
    check_output(&String::from_utf8_lossy(&run.stdout), &cases, "Rust");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generated_c_compiles_and_equals_the_numeric_fk() {
    let cases = cases();
    let mut src = String::from("#include <stdio.h>\n");
    for (i, c) in cases.iter().enumerate() {
        src.push_str(&c.fk.to_code(Language::C, &format!("fk_{i}")));
    }
    src.push_str("int main(void)\n{\n    double T[4][4];\n");
    for (i, c) in cases.iter().enumerate() {
        for (r, (q, _)) in c.runs.iter().enumerate() {
            let q = if q.is_empty() {
                "0.0".to_string()
            } else {
                list(q)
            };
            let mut args = vec![format!("(const double[]){{{q}}}")];
            args.extend(
                param_values(c.fk.symbols())
                    .iter()
                    .map(|v| format!("{v:?}")),
            );
            args.push("T".into());
            writeln!(
                src,
                "    fk_{i}({});\n    printf(\"{i} {r}\");\n    for (int k = 0; k < 16; k++) printf(\" %.17g\", T[k / 4][k % 4]);\n    printf(\"\\n\");",
                args.join(", ")
            )
            .unwrap();
        }
    }
    src.push_str("    return 0;\n}\n");
    let dir = temp_dir("c");
    std::fs::write(dir.join("main.c"), &src).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = match Command::new(&cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-O0", "-o"])
        .arg(dir.join("generated"))
        .arg(dir.join("main.c"))
        .arg("-lm")
        .output()
    {
        Ok(out) => out,
        Err(_) => {
            eprintln!("note: no C compiler ({cc}); the generated C was not compiled");
            return;
        }
    };
    assert!(
        out.status.success(),
        "cc failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let warnings = String::from_utf8_lossy(&out.stderr);
    assert!(!warnings.contains("warning"), "cc warns:\n{warnings}");
    let run = Command::new(dir.join("generated")).output().unwrap();
    assert!(run.status.success());
    check_output(&String::from_utf8_lossy(&run.stdout), &cases, "C");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generated_python_runs_and_equals_the_numeric_fk() {
    let cases = cases();
    let dir = temp_dir("python");
    let mut driver = String::from("import sys\nsys.path.insert(0, '.')\n");
    for (i, c) in cases.iter().enumerate() {
        std::fs::write(
            dir.join(format!("m{i}.py")),
            c.fk.to_code(Language::Python, "fk"),
        )
        .unwrap();
        writeln!(driver, "import m{i}").unwrap();
        for (r, (q, _)) in c.runs.iter().enumerate() {
            writeln!(
                driver,
                "print('{i} {r} ' + ' '.join(repr(x) for row in m{i}.fk([{}]) for x in row))",
                list(q)
            )
            .unwrap();
        }
    }
    std::fs::write(dir.join("driver.py"), &driver).unwrap();
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let out = match Command::new(&python)
        .arg("driver.py")
        .current_dir(&dir)
        .output()
    {
        Ok(out) => out,
        Err(_) => {
            eprintln!("note: {python} not found; the generated Python was not run");
            return;
        }
    };
    assert!(
        out.status.success(),
        "python failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    check_output(&String::from_utf8_lossy(&out.stdout), &cases, "Python");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generated_python_takes_parameters_by_name_and_rejects_bad_input() {
    let m = scara(None);
    let fk = forward_kinematics(&m, "tool", &Options::default()).unwrap();
    let dir = temp_dir("python-params");
    std::fs::write(
        dir.join("scara.py"),
        fk.to_code(Language::Python, "fk").unwrap(),
    )
    .unwrap();
    let q = [0.3, -0.5, 0.1, 0.2];
    let script = format!(
        "import scara\n\
         print(' '.join(repr(x) for row in scara.fk({q:?}, d0=1.0, l1=0.5, d1=0.2, l2=0.4, d3=0.1) for x in row))\n\
         for bad in [lambda: scara.fk([0.0]), lambda: scara.fk([0.0] * 4, d0=1.0), lambda: scara.fk([0.0] * 4, zz=1.0)]:\n\
         \x20   try:\n\
         \x20       bad()\n\
         \x20       print('accepted')\n\
         \x20   except (ValueError, TypeError) as e:\n\
         \x20       print('error:', e)\n"
    );
    std::fs::write(dir.join("run.py"), script).unwrap();
    let Ok(out) = Command::new("python3")
        .arg("run.py")
        .current_dir(&dir)
        .output()
    else {
        eprintln!("note: python3 not found; the generated Python was not run");
        return;
    };
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let mut lines = stdout.lines();
    let got: Vec<f64> = lines
        .next()
        .unwrap()
        .split(' ')
        .map(|x| x.parse().unwrap())
        .collect();
    let values: Params = [
        ("d0", 1.0),
        ("l1", 0.5),
        ("d1", 0.2),
        ("l2", 0.4),
        ("d3", 0.1),
    ]
    .map(|(n, v)| (n.to_string(), v))
    .into();
    let want = fk.eval(&q, &values).unwrap();
    for i in 0..16 {
        assert!((got[i] - want[i / 4][i % 4]).abs() < 1e-12);
    }
    let errors: Vec<&str> = lines.collect();
    assert!(errors[0].contains("expected 4 joint values"), "{errors:?}");
    assert!(
        errors[1].contains("parameter l1 has no value"),
        "{errors:?}"
    );
    assert!(errors[2].contains("unknown parameters: zz"), "{errors:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generated_code_computes_each_sine_and_cosine_once() {
    let puma = dh_references()
        .into_iter()
        .find(|r| r.name == "dh/puma560")
        .unwrap();
    let fk = forward_kinematics(&puma.model, "tool", &Options::default()).unwrap();
    let rust = fk.to_code(Language::Rust, "fk").unwrap();
    // θ1, θ2, θ2+θ3, θ4, θ5, θ6: six sin_cos calls and no other trig.
    assert_eq!(rust.matches(".sin_cos()").count(), 6, "{rust}");
    assert_eq!(
        rust.matches(".sin()").count() + rust.matches(".cos()").count(),
        0
    );
    assert!(
        rust.contains("let (s23, c23) = (q[1] + q[2]).sin_cos();"),
        "{rust}"
    );
    // Shared subexpressions became locals.
    assert!(rust.contains("let t0 = "), "{rust}");
    let c = fk.to_code(Language::C, "fk").unwrap();
    assert_eq!(c.matches("sin(").count(), 6);
    assert_eq!(c.matches("cos(").count(), 6);
}

/// The generated functions the bench uses (benches/generated/*.rs) are what
/// the generator makes now; `FWDKIN_BLESS=1` rewrites them.
#[test]
fn bench_generated_code_is_up_to_date() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("benches/generated");
    for name in ["puma560", "ur5"] {
        let model = fwdkin::builtin::load(name).unwrap();
        let fk = forward_kinematics(&model, "tool", &Options::default()).unwrap();
        let code = format!(
            "// Generated by `fwdkin symbolic builtin:{name} --format rust`\n\
             // (the test bench_generated_code_is_up_to_date checks it; FWDKIN_BLESS=1 rewrites it).\n\n{}",
            fk.to_code(Language::Rust, "fk").unwrap()
        );
        let path = dir.join(format!("{name}.rs"));
        if std::env::var_os("FWDKIN_BLESS").is_some() {
            std::fs::write(&path, &code).unwrap();
        }
        let stored = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            stored == code,
            "{} is out of date: run FWDKIN_BLESS=1 cargo test -p fwdkin --test symbolic_codegen",
            path.display()
        );
    }
}

#[test]
fn nested_code_multiplies_per_joint_matrices_over_shared_intermediates() {
    // The Puma560's nested Rust: each sine and cosine once (θ1 … θ6), no
    // angle sums (those belong to the expanded form), intermediates of the
    // products as locals, and a size linear in the joints.
    let puma = fwdkin::builtin::load("puma560").unwrap();
    let n = nested_forward_kinematics(&puma, "tool", &Options::default()).unwrap();
    let rust = n.to_code(Language::Rust, "fk").unwrap();
    assert_eq!(rust.matches(".sin_cos()").count(), 6, "{rust}");
    assert!(!rust.contains("(q[1] + q[2])"), "{rust}");
    assert!(rust.contains("let T6_00 = "), "{rust}");
    assert!(rust.contains("nested form: the product of 8 per-joint matrices"));
    let m = dh20();
    let frame = ee_frames(&m).remove(0);
    let n = nested_forward_kinematics(&m, &frame, &Options::default()).unwrap();
    let c = n.to_code(Language::C, "fk").unwrap();
    assert_eq!(c.matches("sin(").count(), 20, "one sine per joint");
    // 20 joints, each at most 12 products of 3 terms: a few hundred lines.
    assert!(
        c.lines().count() < 20 * 16 + 60,
        "{} lines",
        c.lines().count()
    );
}
