//! A student's expression for one entry of the pose, checked against the
//! model's: exactly where both have the symbolic back end's form, else (and
//! to confirm a difference of form) numerically at random configurations,
//! with a configuration where they differ and, when the difference is that
//! simple, the missing or extra term, the wrong sign or the swapped sine
//! and cosine.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::random::Rng;
use crate::symbolic::{Factor, Monomial, SymExpr, SymbolKind, SymbolicFk, Trig};

/// How the answer was compared.
#[derive(Clone, Debug, PartialEq)]
pub enum Comparison {
    /// As symbolic expressions, simplified: the difference is exactly 0 (or not).
    Exact,
    /// Numerically, at this many random configurations (the answer has no
    /// exact form here, or its form differs from the model's and the values
    /// decide).
    Numeric {
        /// Configurations tried.
        samples: usize,
    },
}

/// What is wrong, when it is simple.
#[derive(Clone, Debug, PartialEq)]
pub enum Difference {
    /// The model has this term and the answer does not.
    MissingTerm(String),
    /// The answer has this term and the model does not.
    ExtraTerm(String),
    /// The answer is the model's with the opposite sign.
    Sign,
    /// This term of the model has the opposite sign in the answer.
    TermSign(String),
    /// The answer has sines where the model has cosines, and the reverse.
    SwappedSinCos,
    /// The difference `model − answer`, when it is short.
    Other(String),
}

impl Difference {
    /// A hint for the student.
    pub fn hint(&self) -> String {
        match self {
            Difference::MissingTerm(t) => format!("missing term {t}"),
            Difference::ExtraTerm(t) => format!("extra term {t}"),
            Difference::Sign => "wrong sign: the answer is the negative of the model's".into(),
            Difference::TermSign(t) => format!("wrong sign of the term {t}"),
            Difference::SwappedSinCos => "sine and cosine swapped".into(),
            Difference::Other(d) => format!("model − answer = {d}"),
        }
    }
}

/// Equal or not, and where not.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The answer equals the model's entry.
    Equal,
    /// It differs.
    Differs {
        /// A configuration where it differs (SI units, in `q` order).
        q: Vec<f64>,
        /// The model's value there.
        expected: f64,
        /// The answer's value there.
        got: f64,
        /// The difference, when it is simple.
        difference: Option<Difference>,
    },
}

/// The result of checking one answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The entry checked (`px`, `r11`, `phi`).
    pub entry: String,
    /// The answer as given.
    pub answer: String,
    /// The model's entry in the output's notation.
    pub model: String,
    /// The result.
    pub verdict: Verdict,
    /// How it was decided.
    pub comparison: Comparison,
}

/// Random configurations tried in a numeric comparison.
pub const SAMPLES: usize = 64;

/// The model's expression for `entry`: `r11`…`r33`, `px`/`py`/`pz`, or the
/// planar `x`, `y`, `phi`.
fn target(fk: &SymbolicFk, entry: &str) -> Result<SymExpr> {
    let e = entry.trim().to_ascii_lowercase();
    let bytes = e.as_bytes();
    if bytes.len() == 3 && bytes[0] == b'r' {
        let (i, j) = (bytes[1].wrapping_sub(b'1'), bytes[2].wrapping_sub(b'1'));
        if i < 3 && j < 3 {
            return Ok(fk.matrix[i as usize][j as usize].clone());
        }
    }
    match e.as_str() {
        "px" => return Ok(fk.matrix[0][3].clone()),
        "py" => return Ok(fk.matrix[1][3].clone()),
        "pz" => return Ok(fk.matrix[2][3].clone()),
        _ => {}
    }
    if matches!(e.as_str(), "x" | "y" | "phi" | "φ") {
        let Some(planar) = fk.planar() else {
            return Err(Error::unsupported(
                format!("'{entry}'"),
                "the frame does not move in a plane, so there is no operational vector x = [p; φ]; check r11…r33, px, py, pz",
            ));
        };
        return Ok(match e.as_str() {
            "x" => planar.position[0].clone(),
            "y" => planar.position[1].clone(),
            _ => {
                let mut a = SymExpr::zero();
                for (s, k) in planar.angle.terms() {
                    a.add_scaled(k, &SymExpr::symbol(s));
                }
                if planar.angle.offset() != 0.0 {
                    a.add_scaled(planar.angle.offset(), &SymExpr::constant(1.0));
                }
                a
            }
        });
    }
    Err(Error::UnknownName {
        kind: "entry",
        name: entry.to_string(),
        expected: ["r11…r33", "px", "py", "pz", "x, y, phi of a planar chain"]
            .map(String::from)
            .to_vec(),
    })
}

/// Swaps every sine for a cosine and back.
fn swap_trig(e: &SymExpr) -> SymExpr {
    let mut out = SymExpr::zero();
    for (m, k) in e.terms() {
        let mut mm = Monomial::one();
        for (f, p) in m.factors() {
            let f = match f {
                Factor::Trig(a, t) => Factor::Trig(a.clone(), t.other()),
                f => f.clone(),
            };
            mm = mm.mul(&Monomial::power(f, *p));
        }
        out.add_term(k, mm);
    }
    // Re-canonicalise sines and cosines of negated angles.
    let mut canon = SymExpr::constant(0.0);
    for (m, k) in out.terms() {
        let mut t = SymExpr::constant(k);
        for (f, p) in m.factors() {
            let x = match f {
                Factor::Trig(a, Trig::Cos) => SymExpr::cos(a),
                Factor::Trig(a, Trig::Sin) => SymExpr::sin(a),
                Factor::Symbol(s) => SymExpr::symbol(*s),
            };
            for _ in 0..*p {
                t = &t * &x;
            }
        }
        canon = &canon + &t;
    }
    canon.simplified()
}

fn one_term(e: &SymExpr) -> Option<(Monomial, f64)> {
    let mut t = e.terms();
    let first = t.next()?;
    t.next().is_none().then(|| (first.0.clone(), first.1))
}

fn term_text(fk: &SymbolicFk, m: &Monomial, k: f64) -> String {
    fk.expr_text(&SymExpr::term(k, m.clone()))
}

/// The simple difference between `model` and `answer`, if there is one.
fn diagnose(fk: &SymbolicFk, model: &SymExpr, answer: &SymExpr) -> Option<Difference> {
    let d = (model - answer).simplified();
    if !model.is_zero() && (model + answer).simplified().is_zero() {
        return Some(Difference::Sign);
    }
    if !answer.is_zero() && (model - &swap_trig(answer)).simplified().is_zero() {
        return Some(Difference::SwappedSinCos);
    }
    if let Some((m, k)) = one_term(&d) {
        let in_model = model.coefficient(&m);
        let in_answer = answer.coefficient(&m);
        if in_model != 0.0 && (in_answer + in_model).abs() <= 1e-12 * in_model.abs() {
            return Some(Difference::TermSign(term_text(fk, &m, in_model)));
        }
        if in_model != 0.0 && in_answer == 0.0 {
            return Some(Difference::MissingTerm(term_text(fk, &m, k)));
        }
        if in_model == 0.0 && in_answer != 0.0 {
            return Some(Difference::ExtraTerm(term_text(fk, &m, -k)));
        }
    }
    // One term of the model with sine and cosine swapped in the answer.
    let terms: Vec<(Monomial, f64)> = d.terms().map(|(m, k)| (m.clone(), k)).collect();
    if terms.len() == 2 {
        for (a, b) in [(0, 1), (1, 0)] {
            let (ma, ka) = &terms[a];
            let (mb, kb) = &terms[b];
            let want = swap_trig(&SymExpr::term(*ka, ma.clone()));
            if model.coefficient(ma) != 0.0
                && (&want - &SymExpr::term(-kb, mb.clone()))
                    .simplified()
                    .is_zero()
            {
                return Some(Difference::Other(format!(
                    "sine and cosine swapped in the term {}",
                    term_text(fk, ma, *ka)
                )));
            }
        }
    }
    (d.len() <= 3).then(|| Difference::Other(fk.expr_text(&d)))
}

/// Random symbol values: joints within their limits (or ±π, ±1 m), parameters
/// at their model values (a parameter without one in [0.5, 1.5]).
fn sample(model: &Model, fk: &SymbolicFk, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let q: Vec<f64> = model
        .variables()
        .iter()
        .map(|v| {
            let (lo, hi) = match v.limits {
                Some(l) if l.lower.is_finite() && l.upper.is_finite() && l.upper > l.lower => {
                    (l.lower, l.upper)
                }
                _ if v.angular => (-std::f64::consts::PI, std::f64::consts::PI),
                _ => (-1.0, 1.0),
            };
            // Three decimals, so that the configuration reported reproduces.
            let x = ((lo + (hi - lo) * rng.next_f64()) * 1e3).round() / 1e3;
            x.clamp(lo, hi)
        })
        .collect();
    let values = fk
        .symbols
        .list()
        .iter()
        .map(|s| match s.kind {
            SymbolKind::Joint { variable, .. } => q[variable],
            SymbolKind::Param => s.value.unwrap_or_else(|| 0.5 + rng.next_f64()),
        })
        .collect();
    (q, values)
}

/// Checks `spec` (`"px = l1*c1 + l2*c12"`) against `fk`, the closed form of
/// a frame of `model`.
///
/// ```
/// use fwdkin::explain::{check, Verdict};
/// use fwdkin::symbolic::{forward_kinematics, Options};
/// let model = fwdkin::builtin::load("planar2r").unwrap();
/// let fk = forward_kinematics(&model, "tool", &Options::default()).unwrap();
/// let ok = check(&model, &fk, "px = cos(q1) + c1c2 - s1s2").unwrap();
/// assert_eq!(ok.verdict, Verdict::Equal);
/// let wrong = check(&model, &fk, "px = c1").unwrap();
/// assert!(matches!(wrong.verdict, Verdict::Differs { .. }));
/// ```
///
/// Errors for a spec without `=`, an unknown entry, or an answer that does
/// not parse (the error names the column).
pub fn check(model: &Model, fk: &SymbolicFk, spec: &str) -> Result<Check> {
    let Some((entry, answer)) = spec.split_once('=') else {
        return Err(Error::InvalidArgument {
            argument: format!("the check '{spec}'"),
            reason: "expected ENTRY = EXPRESSION, e.g. 'px = l1*c1 + l2*c12'".into(),
        });
    };
    let want = target(fk, entry)?;
    let lead = answer.len() - answer.trim_start().len();
    let before = spec[..entry.len() + 1 + lead].chars().count();
    let answer = answer.trim();
    // Columns count in the whole spec, as the user typed it.
    let at = |e: Error| match e {
        Error::Parse { location, message } => Error::InvalidArgument {
            argument: format!("the check '{spec}'"),
            reason: format!("column {}: {message}", location.column + before),
        },
        e => e,
    };
    let exact = fk.parse(answer);
    let model_text = fk.expr_text(&want);
    let mut rng = Rng::new(0x5eed_f00d);
    // Numerically: the first random configuration where the values differ.
    let numeric = |rng: &mut Rng| -> Result<Option<(Vec<f64>, f64, f64)>> {
        for _ in 0..SAMPLES {
            let (q, values) = sample(model, fk, rng);
            let expected = want.eval(&values);
            let got = fk.eval_text(answer, &values).map_err(at)?;
            let scale = 1.0 + expected.abs().max(got.abs());
            // A NaN (sqrt of a negative) is a difference too.
            let same = (expected - got).abs() <= 1e-9 * scale;
            if !same {
                return Ok(Some((q, expected, got)));
            }
        }
        Ok(None)
    };
    let entry = entry.trim().to_string();
    let (verdict, comparison) = match exact {
        Ok(got) if (&want - &got).simplified().is_zero() => (Verdict::Equal, Comparison::Exact),
        Ok(got) => match numeric(&mut rng)? {
            // The forms differ but the values agree: an identity the
            // simplifier does not know (c1² − s1² = cos 2θ1).
            None => (Verdict::Equal, Comparison::Numeric { samples: SAMPLES }),
            Some((q, expected, v)) => (
                Verdict::Differs {
                    q,
                    expected,
                    got: v,
                    difference: diagnose(fk, &want, &got),
                },
                Comparison::Exact,
            ),
        },
        Err(exact_error) => {
            // No exact form: it must at least evaluate.
            let values = sample(model, fk, &mut rng.clone()).1;
            if fk.eval_text(answer, &values).is_err() {
                return Err(at(exact_error));
            }
            match numeric(&mut rng)? {
                None => (Verdict::Equal, Comparison::Numeric { samples: SAMPLES }),
                Some((q, expected, got)) => (
                    Verdict::Differs {
                        q,
                        expected,
                        got,
                        difference: None,
                    },
                    Comparison::Numeric { samples: SAMPLES },
                ),
            }
        }
    };
    Ok(Check {
        entry,
        answer: answer.to_string(),
        model: model_text,
        verdict,
        comparison,
    })
}
