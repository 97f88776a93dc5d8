//! clap value parsers for numeric options: a value outside its domain is a
//! usage error naming the option (`invalid value '0' for '--configs <N>':
//! must be at least 1`), before any model is loaded.

/// A whole number ≥ 1 (`--configs`, `--reps`, `--samples`).
pub fn at_least_one(s: &str) -> Result<usize, String> {
    let n: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a whole number ≥ 1, got '{s}'"))?;
    if n == 0 {
        return Err("must be at least 1".into());
    }
    Ok(n)
}

/// [`at_least_one`] as a `u64`.
pub fn at_least_one_u64(s: &str) -> Result<u64, String> {
    at_least_one(s).map(|n| n as u64)
}

/// The most worker threads `--threads` accepts: starting a million threads
/// takes seconds before it fails.
pub const MAX_THREADS: usize = 1024;

/// A thread count in `1..=MAX_THREADS`.
pub fn threads(s: &str) -> Result<usize, String> {
    let n = at_least_one(s)?;
    if n > MAX_THREADS {
        return Err(format!("at most {MAX_THREADS}"));
    }
    Ok(n)
}

/// A finite number (NaN and ±inf refused).
fn finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(format!("expected a finite number, got '{s}'")),
    }
}

/// A finite number ≥ 0 (`convert --tolerance`).
pub fn non_negative(s: &str) -> Result<f64, String> {
    let x = finite(s)?;
    if x < 0.0 {
        return Err("expected a finite number ≥ 0".into());
    }
    Ok(x)
}

/// The right-angle snapping tolerance of `symbolic` and `explain`, in
/// `[0, 0.5)` rad (half a radian would snap angles that are not right).
pub fn snap_tolerance(s: &str) -> Result<f64, String> {
    let x = finite(s)?;
    if !(0.0..0.5).contains(&x) {
        return Err("expected a tolerance in [0, 0.5) rad".into());
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_refuse_zero_negatives_and_words() {
        assert_eq!(at_least_one("3"), Ok(3));
        assert!(at_least_one("0").unwrap_err().contains("at least 1"));
        assert!(at_least_one("-1").is_err() && at_least_one("many").is_err());
        assert_eq!(threads("1024"), Ok(1024));
        assert!(threads("1025").unwrap_err().contains("at most 1024"));
    }

    #[test]
    fn reals_refuse_nan_infinity_and_out_of_range() {
        assert_eq!(non_negative("1e-9"), Ok(1e-9));
        for bad in ["nan", "inf", "-inf", "-1", "1e999"] {
            assert!(non_negative(bad).is_err(), "{bad}");
        }
        assert_eq!(snap_tolerance("0"), Ok(0.0));
        assert!(snap_tolerance("0.5").is_err() && snap_tolerance("NaN").is_err());
    }
}
