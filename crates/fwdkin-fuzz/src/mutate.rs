//! Mutations of a seed: byte flips, tokens of the format's dictionary
//! inserted or deleted, splices of two seeds, truncation, deep nesting, huge
//! numbers and hostile names. Input `index` of a run with seed `seed` depends
//! on nothing else, so one input is made again from `(seed, index)` alone.

use crate::seeds::Seed;
use crate::targets::Target;
use fwdkin::random::Rng;

/// The generator of input `index` of the run seeded with `seed`: the
/// library's one generator, on the stream it derives from the two (so
/// neighbouring indices give unrelated streams).
pub fn rng_for(seed: u64, index: u64) -> Rng {
    Rng::stream(seed, index)
}

/// Uniform in `0..n` (0 when `n` is 0).
fn below(rng: &mut Rng, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// Fragments shared by the XML formats (one list with the URDF test's, in
/// crates/fwdkin/tests/data/fuzz).
const XML: &[&str] = include!("../../fwdkin/tests/data/fuzz/xml_tokens.rs");

/// URDF elements and attribute values (one list with the URDF test's).
const URDF: &[&str] = include!("../../fwdkin/tests/data/fuzz/urdf_tokens.rs");

/// MJCF elements and attributes.
const MJCF: &[&str] = &[
    "<mujoco model=\"m\">",
    "</mujoco>",
    "<worldbody>",
    "</worldbody>",
    "<body name=\"b\">",
    "<body name=\"b\" pos=\"0 0 1\" quat=\"0 0 0 0\">",
    "</body>",
    "<joint name=\"j\" type=\"hinge\" axis=\"0 0 1\"/>",
    "<joint type=\"slide\"/>",
    "<joint type=\"ball\"/>",
    "<freejoint/>",
    "<joint range=\"-1e308 1e308\"/>",
    "<compiler angle=\"degree\" eulerseq=\"xyz\"/>",
    "<compiler angle=\"radian\"/>",
    "<default>",
    "</default>",
    "<default class=\"c\">",
    "childclass=\"c\"",
    "class=\"c\"",
    "<include file=\"include_leaf.xml\"/>",
    "<site name=\"s\"/>",
    "euler=\"90 0 0\"",
    "axisangle=\"0 0 1 90\"",
    "xyaxes=\"1 0 0 0 1 0\"",
    "zaxis=\"0 0 0\"",
    "<equality><joint joint1=\"j\" joint2=\"k\"/></equality>",
    "<geom type=\"box\" size=\"1 1 1\"/>",
];

/// xacro directives.
const XACRO: &[&str] = &[
    "<xacro:property name=\"p\" value=\"1\"/>",
    "${p}",
    "${p*2}",
    "${pi/2}",
    "${1/0}",
    "${p ** 1000}",
    "${[1,2][5]}",
    "<xacro:macro name=\"m\" params=\"a b:=1 *blk\">",
    "</xacro:macro>",
    "<xacro:m a=\"1\"/>",
    "<xacro:insert_block name=\"blk\"/>",
    "<xacro:if value=\"${p}\">",
    "</xacro:if>",
    "<xacro:unless value=\"0\">",
    "</xacro:unless>",
    "<xacro:arg name=\"a\" default=\"1\"/>",
    "$(arg a)",
    "$(find p)",
    "$(dirname)",
    "$(eval 1+1)",
    "<xacro:include filename=\"missing.xacro\"/>",
    "xmlns:xacro=\"http://www.ros.org/wiki/xacro\"",
    "<xacro:element xacro:name=\"link\"/>",
    "<xacro:attribute name=\"n\" value=\"v\"/>",
];

/// TOML model-file syntax and keys.
const TOML: &[&str] = &[
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    "=",
    ",",
    "\"",
    "'''",
    "\n",
    "#",
    "name = \"x\"\n",
    "[params]\n",
    "[dh]\n",
    "[mdh]\n",
    "[poe]\n",
    "[screw]\n",
    "[tool]\n",
    "[base]\n",
    "joints = [",
    "ets = \"Rz(q1)\"\n",
    "type = \"revolute\"",
    "type = \"prismatic\"",
    "theta = 0.0",
    "d = \"l1\"",
    "a = 1e308",
    "alpha = \"pi/2\"",
    "limits = [-1, 1]",
    "limits = [\"-pi\", \"pi\"]",
    "offset = nan",
    "inf",
    "-inf",
    "nan",
    "1e999",
    "0x10",
    "1_000",
    "true",
    "\"1/0\"",
    "l1 = 0.4\n",
    "xyz = [0, 0, 1]",
    "rpy = [0, 0, 0]",
    "axis = [0, 0, 0]",
    "[[configurations]]\n",
];

/// ETS terms and operators.
const ETS: &[&str] = &[
    "Rz(q1)",
    "Rx(q2)",
    "Ty(q3)",
    "tz(-q1)",
    "Rz(q0)",
    "Tx(l1)",
    "Rx(-90°)",
    "Ry(pi/2)",
    "Tz(1e308)",
    "Tx(1e999)",
    "Rz(nan)",
    "Tx(-(l1))",
    "(",
    ")",
    "*",
    "⊕",
    " ",
    "q",
    "°",
    "-",
    "+",
    "/",
    "pi",
    "Qx(",
    "RZ(",
    "q18446744073709551616",
    "q99999999999",
];

/// Expression operators and atoms.
const EXPR: &[&str] = &[
    "(", ")", "+", "-", "*", "/", "^", "^2", "²", "·", "pi", "l1", "d_3", "θ1", "q1", "q2", "cos(",
    "sin(", "sqrt(", "c1", "s12", "°", "1e308", "1e-320", ".", "e", "0", "-0", "1e999", " ", "_",
    "é",
];

/// Names a model file should not be able to trip on.
const HOSTILE_NAMES: &[&str] = &[
    "",
    " ",
    "a\"b",
    "a'b",
    "a<b>",
    "a&b",
    "--",
    "a\nb",
    "a\u{0}b",
    "é",
    "名前",
    "\u{202e}x",
    "${x}",
    "$(find p)",
    "../../x",
    "tool",
    "world",
    "link0",
    "q1",
    "base",
    "fn",
    "\\",
    "#",
    "a]]b",
    "=",
    "{{",
    "*/",
    "\"\"\"",
];

/// Numbers at the edges of f64 and of the parsers.
const HUGE_NUMBERS: &[&str] = &[
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "-1e309",
    "1e-320",
    "5e-324",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "18446744073709551616",
    "99999999999999999999999999999999",
    "0.000000000000000000000000000001",
    "-0",
    "+0",
    "1e+",
    "0x1p3",
    "1_0",
    "1..2",
    "١",
];

/// The dictionary of a target: the tokens the mutations insert.
pub fn dictionary(target: Target) -> Vec<&'static str> {
    let own: &[&str] = match target {
        Target::Urdf => URDF,
        Target::Mjcf => MJCF,
        Target::Xacro => XACRO,
        Target::ModelFile => TOML,
        Target::Ets => ETS,
        Target::Expr => EXPR,
    };
    let mut d = own.to_vec();
    match target {
        Target::Urdf | Target::Mjcf => d.extend(XML),
        Target::Xacro => {
            d.extend(XML);
            d.extend(URDF);
        }
        Target::Ets => d.extend(EXPR),
        _ => {}
    }
    d
}

/// The dictionary of `target` in libFuzzer's format (`-dict=FILE`): one
/// quoted token a line, `\\`, `\"` and bytes outside printable ASCII
/// escaped as `\xNN`.
pub fn libfuzzer_dictionary(target: Target) -> String {
    let mut out = String::new();
    for token in dictionary(target) {
        out.push('"');
        for &b in token.as_bytes() {
            match b {
                b'"' | b'\\' => {
                    out.push('\\');
                    out.push(b as char);
                }
                b' '..=b'~' => out.push(b as char),
                _ => out.push_str(&format!("\\x{b:02X}")),
            }
        }
        out.push_str("\"\n");
    }
    out
}

/// The opening and closing text of one level of nesting in the target's syntax.
fn nesting(target: Target, rng: &mut Rng) -> (&'static str, &'static str) {
    const XML_LEVELS: [(&str, &str); 3] = [
        ("<a>", "</a>"),
        ("<body>", "</body>"),
        ("<xacro:if value=\"1\">", "</xacro:if>"),
    ];
    match target {
        Target::Urdf | Target::Mjcf | Target::Xacro => XML_LEVELS[below(rng, 3)],
        Target::ModelFile => [("[", "]"), ("{a=", "}")][below(rng, 2)],
        Target::Ets | Target::Expr => [("(", ")"), ("-", ""), ("-(", ")")][below(rng, 3)],
    }
}

/// A position in `v` of one of `bytes`, tried a few times.
fn find_byte(rng: &mut Rng, v: &[u8], pred: impl Fn(u8) -> bool) -> Option<usize> {
    if v.is_empty() {
        return None;
    }
    (0..24).map(|_| below(rng, v.len())).find(|&p| pred(v[p]))
}

/// The span of the number (digits, sign, `.`, `e`) around position `at`.
fn number_span(v: &[u8], at: usize) -> (usize, usize) {
    let in_number = |b: u8| b.is_ascii_digit() || b == b'.' || b == b'e' || b == b'-' || b == b'+';
    let mut a = at;
    while a > 0 && in_number(v[a - 1]) {
        a -= 1;
    }
    let mut b = at;
    while b < v.len() && in_number(v[b]) {
        b += 1;
    }
    (a, b)
}

/// The deepest nesting a mutation makes by default.
pub const MAX_NESTING: usize = 100_000;

/// Input `index` of the run: a seed chosen by the generator, mutated one to
/// eight times, nesting at most `max_nesting` levels deep in one mutation.
/// Returns the input and the seed's index.
pub fn input(
    target: Target,
    seeds: &[Seed],
    seed: u64,
    index: u64,
    max_nesting: usize,
) -> (String, usize) {
    let mut rng = rng_for(seed, index);
    let which = below(&mut rng, seeds.len());
    let mut v = seeds[which].text.as_bytes().to_vec();
    let dict = dictionary(target);
    let rounds = 1 + below(&mut rng, 4) * (1 + below(&mut rng, 2));
    for _ in 0..rounds {
        mutate_once(target, &dict, seeds, &mut rng, &mut v, max_nesting);
    }
    // Every parser takes text: invalid UTF-8 is replaced (the file readers
    // refuse it before a parser sees it).
    (String::from_utf8_lossy(&v).into_owned(), which)
}

/// One mutation of `v`.
fn mutate_once(
    target: Target,
    dict: &[&str],
    seeds: &[Seed],
    rng: &mut Rng,
    v: &mut Vec<u8>,
    max_nesting: usize,
) {
    let n = v.len();
    match below(rng, 12) {
        // Byte flips: one bit, or a random byte.
        0 => {
            if n > 0 {
                let at = below(rng, n);
                if rng.next_u64() & 1 == 0 {
                    v[at] ^= 1 << below(rng, 8);
                } else {
                    v[at] = rng.next_u64() as u8;
                }
            }
        }
        // A dictionary token inserted.
        1 | 2 => {
            let at = below(rng, n + 1);
            let t = dict[below(rng, dict.len())].as_bytes();
            v.splice(at..at, t.iter().copied());
        }
        // A dictionary token deleted where it occurs.
        3 => {
            let t = dict[below(rng, dict.len())].as_bytes();
            if let Some(p) = v.windows(t.len().max(1)).position(|w| w == t) {
                v.drain(p..p + t.len());
            }
        }
        // A span deleted.
        4 => {
            let a = below(rng, n + 1);
            let b = (a + below(rng, 64)).min(n);
            v.drain(a..b);
        }
        // Truncation.
        5 => v.truncate(below(rng, n + 1)),
        // Splicing: a span of another seed (or of this one: duplicated elements).
        6 => {
            let other = seeds[below(rng, seeds.len())].text.as_bytes();
            let a = below(rng, other.len() + 1);
            let b = (a + below(rng, 512)).min(other.len());
            let at = below(rng, n + 1);
            v.splice(at..at, other[a..b].iter().copied());
        }
        // Deep nesting, up to 10⁵ levels (or `max_nesting`).
        7 => {
            let depth = [10, 200, 5_000, MAX_NESTING][below(rng, 4)].min(max_nesting);
            let (open, close) = nesting(target, rng);
            let a = below(rng, n + 1);
            let b = a + below(rng, (n - a).min(64) + 1);
            let mut piece = open.repeat(depth).into_bytes();
            piece.extend_from_slice(&v[a..b]);
            piece.extend(close.repeat(depth).into_bytes());
            v.splice(a..b, piece);
        }
        // A number replaced by a huge, tiny or non-finite one.
        8 => {
            if let Some(p) = find_byte(rng, v, |b| b.is_ascii_digit()) {
                let (a, b) = number_span(v, p);
                let t = HUGE_NUMBERS[below(rng, HUGE_NUMBERS.len())].as_bytes();
                v.splice(a..b, t.iter().copied());
            }
        }
        // A quoted value (a name) replaced by a hostile one, or a very long one.
        9 => {
            if let Some(p) = find_byte(rng, v, |b| b == b'"') {
                if let Some(len) = v[p + 1..].iter().position(|&b| b == b'"') {
                    let name = if below(rng, 8) == 0 {
                        "n".repeat(1 + below(rng, 100_000))
                    } else {
                        HOSTILE_NAMES[below(rng, HOSTILE_NAMES.len())].to_string()
                    };
                    v.splice(p + 1..p + 1 + len, name.into_bytes());
                }
            }
        }
        // A digit swapped for another character.
        10 => {
            if let Some(p) = find_byte(rng, v, |b| b.is_ascii_digit()) {
                v[p] = b"0123456789.-+eE x"[below(rng, 17)];
            }
        }
        // A span repeated many times (long chains, many joints).
        _ => {
            let a = below(rng, n + 1);
            let b = (a + below(rng, 200)).min(n);
            let piece = v[a..b].repeat(1 + below(rng, 64));
            let at = below(rng, n + 1);
            v.splice(at..at, piece);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seeds() -> Vec<Seed> {
        ["Rz(q1) Tx(0.5)", "Tz(l1) Rx(q1) Ry(q2)"]
            .map(|t| Seed {
                path: "t".into(),
                text: t.into(),
            })
            .to_vec()
    }

    #[test]
    fn the_libfuzzer_dictionary_escapes_quotes_and_bytes_outside_ascii() {
        let d = libfuzzer_dictionary(Target::Urdf);
        assert_eq!(d.lines().count(), dictionary(Target::Urdf).len());
        // `<robot name="x">`, `é` (C3 A9 in UTF-8), a newline, NUL.
        for line in [
            r#""<robot name=\"x\">""#,
            r#""\xC3\xA9""#,
            r#""\x0A""#,
            r#""\x00""#,
        ] {
            assert!(d.lines().any(|l| l == line), "{line} not in\n{d}");
        }
        assert!(d
            .lines()
            .all(|l| l.len() >= 2 && l.starts_with('"') && l.ends_with('"')));
    }

    #[test]
    fn an_input_is_made_again_from_seed_and_index_alone() {
        let s = seeds();
        let a: Vec<_> = (0..50)
            .map(|i| input(Target::Ets, &s, 7, i, MAX_NESTING))
            .collect();
        let b: Vec<_> = (0..50)
            .rev()
            .map(|i| input(Target::Ets, &s, 7, i, MAX_NESTING))
            .collect();
        assert!(a.iter().eq(b.iter().rev()));
        // And the inputs differ from each other and from the seeds.
        let distinct: std::collections::BTreeSet<_> = a.iter().map(|x| &x.0).collect();
        assert!(distinct.len() > 40, "{}", distinct.len());
    }

    #[test]
    fn neighbouring_indices_give_unrelated_streams() {
        let mut a = rng_for(1, 0);
        let mut b = rng_for(1, 1);
        let (a1, a2) = (a.next_u64(), a.next_u64());
        let b1 = b.next_u64();
        assert_ne!(a1, b1);
        assert_ne!(a2, b1);
    }
}
