//! Numbers in MJCF attributes, as MuJoCo writes them: whitespace-separated
//! decimals (`1e-08`, `.5`, `-3`); `nan`, `inf` and anything that is not a
//! complete decimal number are errors pointing at the token.

use super::source::{At, Attr, Files};
use crate::error::Result;
use crate::frontend::xml::{parse_number, tokens};

/// The attribute's numbers; exactly `count` of them, or `min..=count` when
/// `min < count` (MuJoCo's `size`, for instance, takes 1 to 3).
pub(super) fn numbers(
    files: &Files,
    a: &Attr,
    what: &str,
    min: usize,
    count: usize,
) -> Result<Vec<f64>> {
    let mut out = Vec::with_capacity(count.min(16));
    for (start, tok) in tokens(&a.value) {
        let at = At {
            file: a.at.file,
            offset: a.at.offset + start,
        };
        let v =
            parse_number(tok).map_err(|m| files.error(at, format!("{what}: {}: {m}", a.name)))?;
        out.push(v);
    }
    if out.len() < min || out.len() > count {
        let needs = if min == count {
            format!("{count} number{}", if count == 1 { "" } else { "s" })
        } else {
            format!("{min} to {count} numbers")
        };
        return Err(files.error(
            a.at,
            format!("{what}: {} needs {needs}, got {}", a.name, out.len()),
        ));
    }
    Ok(out)
}

/// Exactly `N` numbers.
pub(super) fn fixed<const N: usize>(files: &Files, a: &Attr, what: &str) -> Result<[f64; N]> {
    let v = numbers(files, a, what, N, N)?;
    let mut out = [0.0; N];
    out.copy_from_slice(&v);
    Ok(out)
}

/// `true`/`false` (MuJoCo's boolean attributes).
pub(super) fn boolean(files: &Files, a: &Attr, what: &str) -> Result<bool> {
    match a.value.trim() {
        "true" => Ok(true),
        "false" => Ok(false),
        v => Err(files.error(
            a.at,
            format!("{what}: {}: '{v}' is neither 'true' nor 'false'", a.name),
        )),
    }
}
