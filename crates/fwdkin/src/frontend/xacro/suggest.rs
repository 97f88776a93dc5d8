//! "Did you mean ...?": the closest known name to a misspelt one.

/// The name in `known` closest to `name` by edit distance (case differences
/// count half), if it is close enough to be a likely typo: at most a third
/// of the name's length, at least one edit (only a change of case for
/// names shorter than 3 characters).
pub fn suggest<'a, S: AsRef<str> + 'a>(
    name: &str,
    known: impl Iterator<Item = &'a S>,
) -> Option<String> {
    // One edit turns any short name into any other: for them only case counts.
    let len = name.chars().count();
    let limit = if len < 3 { 1 } else { (len / 3).max(1) * 2 };
    let mut best: Option<(usize, String)> = None;
    for k in known {
        let k = k.as_ref();
        if k == name {
            continue;
        }
        let d = distance(name, k);
        if d <= limit && best.as_ref().is_none_or(|(bd, _)| d < *bd) {
            best = Some((d, k.to_string()));
        }
    }
    best.map(|(_, k)| k)
}

/// Edit distance (with swaps of neighbours) in half-steps: a change of case
/// only costs 1, any other edit 2.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = 2 * i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = 2 * j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let sub = if a[i - 1] == b[j - 1] {
                0
            } else if a[i - 1].to_lowercase().eq(b[j - 1].to_lowercase()) {
                1
            } else {
                2
            };
            let mut best = (d[i - 1][j - 1] + sub)
                .min(d[i - 1][j] + 2)
                .min(d[i][j - 1] + 2);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 2);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_intended_joint_name() {
        let known = ["Left_index_q1", "Left_index_q2", "Right_index_q1"];
        assert_eq!(
            suggest("left_index_q1", known.iter()).as_deref(),
            Some("Left_index_q1")
        );
        assert_eq!(
            suggest("Left_indx_q2", known.iter()).as_deref(),
            Some("Left_index_q2")
        );
        assert_eq!(suggest("shoulder", known.iter()), None);
        assert_eq!(
            suggest("plam", ["palm", "arm"].iter()).as_deref(),
            Some("palm")
        );
    }
}
