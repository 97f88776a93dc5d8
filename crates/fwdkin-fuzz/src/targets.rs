//! The parsers under test and what each input must satisfy.
//!
//! An input either gives an error — one non-empty line — or a model that
//! computes finite poses at its neutral configuration (or says why not, with
//! an error), evaluates in a batch like one configuration, and is written as
//! URDF (when the exporter accepts it) that loads back with the same
//! variables. Anything else is a finding; a panic is caught by the caller.

use fwdkin::expr::{Expr, Params};
use fwdkin::frontend::ets::EtsChain;
use fwdkin::frontend::{mjcf, model_file, urdf, xacro};
use fwdkin::{LoadOptions, Model};

/// One parser the harness drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// `frontend::urdf::load_str`.
    Urdf,
    /// `frontend::mjcf::load_str`.
    Mjcf,
    /// `frontend::xacro::expand_str`, then the expansion loaded as URDF.
    Xacro,
    /// `frontend::model_file::load_str` (TOML: DH, MDH, POE, screw, ETS tables).
    ModelFile,
    /// `EtsChain::parse`, then `to_model`.
    Ets,
    /// `Expr::parse` and `eval`, and the symbolic back end's expression parser.
    Expr,
}

impl Target {
    /// Every target, in the order `all` runs them.
    pub const ALL: [Target; 6] = [
        Target::Urdf,
        Target::Mjcf,
        Target::Xacro,
        Target::ModelFile,
        Target::Ets,
        Target::Expr,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Target::Urdf => "urdf",
            Target::Mjcf => "mjcf",
            Target::Xacro => "xacro",
            Target::ModelFile => "model-file",
            Target::Ets => "ets",
            Target::Expr => "expr",
        }
    }

    /// The target named `name` on the command line.
    pub fn from_name(name: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The file extension of a saved input.
    pub fn extension(self) -> &'static str {
        match self {
            Target::Urdf => "urdf",
            Target::Mjcf => "xml",
            Target::Xacro => "xacro",
            Target::ModelFile => "toml",
            Target::Ets | Target::Expr => "txt",
        }
    }
}

/// What one input did.
#[derive(Debug, PartialEq)]
pub enum Outcome {
    /// It loaded, and its poses at the neutral configuration are finite.
    Loaded,
    /// It was refused with a one-line error.
    Rejected,
    /// A contract the parser promises was broken (not a panic): the message says which.
    Finding(String),
}

/// Runs `input` through `target`'s parser and checks the result. `seed_path`
/// is the path of the seed the input came from: a xacro file's includes are
/// resolved from its folder.
pub fn run(target: Target, input: &str, seed_path: &str) -> Outcome {
    let result = match target {
        Target::Urdf => urdf::load_str(input, Some("fuzz.urdf")),
        Target::Mjcf => mjcf::load_str(input, Some("fuzz.xml")),
        Target::Xacro => xacro::expand_str(input, seed_path, &LoadOptions::default())
            .and_then(|x| xacro::load_expansion(&x, seed_path)),
        Target::ModelFile => model_file::load_str(input, "fuzz.toml"),
        Target::Ets => EtsChain::parse("fuzz", input).and_then(|c| c.to_model()),
        Target::Expr => return run_expr(input),
    };
    match result {
        Ok(model) => check_model(&model),
        Err(e) => check_error(&e.to_string()),
    }
}

/// Where a coverage-guided fuzzer's xacro inputs are taken to come from: a
/// xacro package of the test data, so `<xacro:include>` of its files and
/// `$(find demo_description)` resolve.
pub const XACRO_SEED_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../fwdkin/tests/data/xacro/demo_description/urdf/fuzz.xacro"
);

/// One input of a coverage-guided fuzzer (the cargo-fuzz targets of the
/// repository's `fuzz/` folder): `bytes` read as text (invalid UTF-8
/// replaced, as the mutation fuzzer's inputs are) and [`run`]; a finding
/// panics with its message, so the fuzzer records the input as a crash.
///
/// # Panics
/// When the input breaks the contract (a [`Outcome::Finding`]), and when
/// the parser itself panics.
///
/// ```
/// fwdkin_fuzz::targets::fuzz_one(fwdkin_fuzz::targets::Target::Expr, b"l1 * (2 + pi)");
/// ```
pub fn fuzz_one(target: Target, bytes: &[u8]) {
    let input = String::from_utf8_lossy(bytes);
    let seed_path = if target == Target::Xacro {
        XACRO_SEED_PATH
    } else {
        ""
    };
    if let Outcome::Finding(finding) = run(target, &input, seed_path) {
        panic!("finding ({}): {finding}", target.name());
    }
}

/// An error message must be one non-empty line.
fn check_error(message: &str) -> Outcome {
    if message.trim().is_empty() {
        Outcome::Finding("an empty error message".into())
    } else if message.contains('\n') {
        Outcome::Finding(format!("an error of more than one line: {message:?}"))
    } else {
        Outcome::Rejected
    }
}

/// Random configurations (within the limits) tried besides the neutral one.
const RANDOM_CONFIGURATIONS: usize = 3;

/// What loads computes finite poses at the neutral configuration and at a
/// few random ones within its limits (or an error of one line), a batch
/// equal to the neutral one, and exports to URDF that loads again.
fn check_model(model: &Model) -> Outcome {
    let q = model.neutral_q();
    let mut data = model.data();
    if let Err(e) = model.forward_kinematics(&q, &mut data) {
        // A model whose neutral pose is out of range may say so.
        return match check_error(&e.to_string()) {
            Outcome::Rejected => Outcome::Loaded,
            finding => finding,
        };
    }
    if let Some(i) = data.o_m_frame.iter().position(|p| !p.is_finite()) {
        return Outcome::Finding(format!(
            "frame {i} has a non-finite pose at the neutral configuration without an error"
        ));
    }
    if let Some(finding) = check_batch(model, &q, &data) {
        return finding;
    }
    // The same generator and stream for every input: a finding replays.
    let mut rng = fwdkin::random::Rng::new(1);
    let mut other = model.data();
    for _ in 0..RANDOM_CONFIGURATIONS {
        let q = fwdkin::random::random_configuration(model, &mut rng);
        match model.forward_kinematics(&q, &mut other) {
            Err(e) => {
                if let finding @ Outcome::Finding(_) = check_error(&e.to_string()) {
                    return finding;
                }
            }
            Ok(()) => {
                if let Some(i) = other.o_m_frame.iter().position(|p| !p.is_finite()) {
                    return Outcome::Finding(format!(
                        "frame {i} has a non-finite pose at q = {q:?} without an error"
                    ));
                }
            }
        }
    }
    // What loads can be written out and read again. The export may turn
    // variables into mimics (an MJCF joint equality becomes a URDF <mimic>),
    // so the variables read back are some of the model's, none new.
    if let Ok(fwdkin::export::Written { text, .. }) = fwdkin::export::urdf::to_urdf(model) {
        match urdf::load_str(&text, Some("exported.urdf")) {
            Ok(back) => {
                let names = model.variable_names();
                if let Some(v) = back.variable_names().iter().find(|v| !names.contains(v)) {
                    return Outcome::Finding(format!(
                        "exported URDF loads back with a variable '{v}' the model does not have ({names:?})"
                    ));
                }
            }
            Err(e) => return Outcome::Finding(format!("exported URDF does not load back: {e}")),
        }
    }
    Outcome::Loaded
}

/// The batch path at the neutral configuration gives the frames' positions
/// of the one-configuration path.
fn check_batch(model: &Model, q: &[f64], data: &fwdkin::Data) -> Option<Outcome> {
    if model.has_quaternions() || model.frames().is_empty() {
        return None;
    }
    let frame = model.frame_ids().last()?;
    let qs = fwdkin::batch::to_soa(model, &[q.to_vec()]).ok()?;
    let mut out = [[0.0; 3]; 1];
    // The batch evaluator may refuse what it does not support; it must not differ.
    fwdkin::batch::positions(model, frame, &qs, &mut out).ok()?;
    let want = data.frame(frame).ok()?.translation;
    let scale = want.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    let differs = (0..3).any(|k| (out[0][k] - want[k]).abs() > 1e-9 * scale);
    differs.then(|| {
        Outcome::Finding(format!(
            "batch position of frame {frame} {:?} differs from forward_kinematics {want:?}",
            out[0]
        ))
    })
}

/// Parameters the expression inputs may name.
fn params() -> Params {
    let mut p = Params::new();
    for (name, value) in [("l1", 0.4), ("l2", 0.3), ("a1", 1.0), ("d_3", -0.2)] {
        p.insert(name.into(), value);
    }
    p
}

/// `Expr::parse` then `eval`, and the symbolic parser over the planar 2R's symbols.
fn run_expr(input: &str) -> Outcome {
    let first = match Expr::parse(input) {
        Ok(e) => {
            // Unknown names and non-finite values are the caller's to refuse:
            // evaluating must simply return.
            let _ = e.eval(&params());
            let _ = e.param_names();
            let _ = e.to_string();
            Outcome::Loaded
        }
        Err((at, message)) => {
            if at > input.len() {
                return Outcome::Finding(format!(
                    "error offset {at} past the end of the {}-byte input",
                    input.len()
                ));
            }
            check_error(&message)
        }
    };
    if let Outcome::Finding(_) = first {
        return first;
    }
    SYMBOLIC.with(|fk| match fk {
        Some(fk) => match fk.parse(input) {
            Ok(_) => first,
            Err(e) => match check_error(&e.to_string()) {
                Outcome::Rejected => first,
                finding => finding,
            },
        },
        None => first,
    })
}

thread_local! {
    /// The planar 2R's symbolic FK, whose symbols the symbolic parser reads.
    static SYMBOLIC: Option<fwdkin::symbolic::SymbolicFk> = fwdkin::builtin::load("planar2r")
        .ok()
        .and_then(|m| {
            fwdkin::symbolic::forward_kinematics(&m, "tool", &Default::default()).ok()
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_good_input_loads_and_a_bad_one_is_rejected() {
        assert_eq!(run(Target::Ets, "Rz(q1) Tx(0.5)", ""), Outcome::Loaded);
        assert_eq!(run(Target::Ets, "Rz(q1) Tx(0.5", ""), Outcome::Rejected);
        assert_eq!(run(Target::Expr, "-0.5*l1 + pi/2", ""), Outcome::Loaded);
        assert_eq!(run(Target::Expr, "l1 + * 2", ""), Outcome::Rejected);
        assert_eq!(
            run(Target::Urdf, "<robot name='r'><link name='a'/></robot>", ""),
            Outcome::Loaded
        );
        assert_eq!(run(Target::Urdf, "<robot", ""), Outcome::Rejected);
    }

    #[test]
    fn every_target_has_a_distinct_name() {
        for t in Target::ALL {
            assert_eq!(Target::from_name(t.name()), Some(t));
        }
    }

    #[test]
    fn a_coverage_guided_xacro_input_resolves_its_includes_from_the_demo_package() {
        let path = format!(
            "{}/../fwdkin/tests/data/xacro/demo_description/urdf/demo.urdf.xacro",
            env!("CARGO_MANIFEST_DIR")
        );
        let demo = std::fs::read_to_string(path).unwrap();
        // Its `arm_macro.xacro` and `$(dirname)/common.xacro` are found there…
        assert_eq!(run(Target::Xacro, &demo, XACRO_SEED_PATH), Outcome::Loaded);
        // …and not from another folder.
        assert_eq!(
            run(Target::Xacro, &demo, "/nonexistent/x.xacro"),
            Outcome::Rejected
        );
        fuzz_one(Target::Xacro, demo.as_bytes());
    }

    /// A crash file of `crashes/` (the fuzzer's reproducers, kept as
    /// regression inputs once their bug is fixed).
    fn crash(name: &str) -> String {
        let path = format!("{}/crashes/{name}", env!("CARGO_MANIFEST_DIR"));
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
    }

    fn refused_on_one_line(target: Target, name: &str) {
        let outcome = run(target, &crash(name), "crashes/x");
        assert_eq!(outcome, Outcome::Rejected, "{name}");
    }

    #[test]
    fn ets_degree_sign_after_a_multibyte_character_is_an_error_not_a_panic() {
        refused_on_one_line(Target::Ets, "ets_degree_sign_after_multibyte_char.txt");
        assert_eq!(run(Target::Ets, "Rz(q1) Rx(90²°)", ""), Outcome::Rejected);
        // Still read: a degree sign after a number.
        assert_eq!(run(Target::Ets, "Rz(q1) Rx(90°)", ""), Outcome::Loaded);
    }

    #[test]
    fn symbolic_parse_of_deep_parentheses_is_an_error_not_a_stack_overflow() {
        assert_eq!(
            run(
                Target::Expr,
                &crash("symbolic_parse_deep_parentheses.txt"),
                ""
            ),
            Outcome::Rejected
        );
    }

    #[test]
    fn symbolic_parse_error_with_a_newline_in_the_token_is_one_line() {
        let input = crash("symbolic_parse_error_message_with_newline.txt");
        assert_eq!(run(Target::Expr, &input, ""), Outcome::Rejected);
    }

    /// Found by the coverage-guided `expr` target (a libFuzzer timeout): 951
    /// bytes of juxtaposed sums, powers and `s21`s that `SymbolicFk::parse`
    /// expanded for about 15 s of CPU (release build) before answering; the
    /// parse's work budget refuses it at once.
    #[test]
    fn symbolic_parse_of_a_short_product_of_sums_is_refused_within_its_work_budget() {
        let input = crash("symbolic_parse_slow_products_of_sums.txt");
        assert_eq!(run(Target::Expr, &input, ""), Outcome::Rejected);
        let fk = fwdkin::builtin::load("planar2r")
            .and_then(|m| fwdkin::symbolic::forward_kinematics(&m, "tool", &Default::default()))
            .unwrap();
        let e = fk.parse(&input).unwrap_err().to_string();
        assert!(e.contains("expands to too many terms"), "{e}");
    }

    #[test]
    fn xacro_deeply_nested_elements_are_an_error_not_a_stack_overflow() {
        refused_on_one_line(Target::Xacro, "xacro_deeply_nested_elements.xacro");
    }

    #[test]
    fn xacro_xml_error_with_a_newline_in_the_token_is_one_line() {
        refused_on_one_line(Target::Xacro, "xacro_error_message_with_newline.xacro");
    }

    #[test]
    fn mjcf_fromto_whose_length_overflows_is_refused_at_load() {
        refused_on_one_line(Target::Mjcf, "mjcf_fromto_overflow_exports_inf.xml");
        let e = mjcf::load_str(
            &crash("mjcf_fromto_overflow_exports_inf.xml"),
            Some("m.xml"),
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("m.xml:") && e.contains("fromto"), "{e}");
    }

    #[test]
    fn model_file_error_with_a_newline_in_the_token_is_one_line() {
        refused_on_one_line(
            Target::ModelFile,
            "model_file_error_message_with_newline.toml",
        );
    }

    #[test]
    fn model_file_name_with_xacro_syntax_is_refused_by_the_urdf_writer() {
        let text = crash("model_file_name_with_xacro_syntax_exports_unloadable_urdf.toml");
        let model = model_file::load_str(&text, "m.toml").unwrap();
        let e = fwdkin::export::urdf::to_urdf(&model)
            .unwrap_err()
            .to_string();
        assert!(e.contains("${x}") && e.contains("xacro"), "{e}");
        // And the fuzzer's contract holds: loaded, or refused — no finding.
        assert_eq!(run(Target::ModelFile, &text, ""), Outcome::Loaded);
    }
}
