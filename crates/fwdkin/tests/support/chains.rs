//! Generated chains shared by the library's and the CLI's tests (the CLI's
//! support module includes this file by path).

/// A model file of a general DH chain of `n` revolute joints (a = 0.3,
/// d = 0.1, twists alternating 0.7 and π/2): from 20 joints on, past the
/// expansion bound of symbolic FK.
pub fn skew_dh_chain_toml(n: usize) -> String {
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let alpha = if i % 2 == 1 {
                "1.5707963267948966"
            } else {
                "0.7"
            };
            format!("  {{ type = \"revolute\", theta = 0.0, d = 0.1, a = 0.3, alpha = {alpha} }}")
        })
        .collect();
    format!("[dh]\njoints = [\n{}\n]\n", rows.join(",\n"))
}
