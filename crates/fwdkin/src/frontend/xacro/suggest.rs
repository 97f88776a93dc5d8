//! "Did you mean ...?": the closest known name to a misspelt one.

/// The most edits (in half-steps: a change of case is 1, any other edit 2)
/// between a name and a suggestion, whatever the name's length: a longer
/// name with more differences is no typo, and the bound keeps the distance
/// linear in the names' length (a 10⁵-character name costs 10⁵ × 25 steps,
/// not 10¹⁰).
const MAX_HALF_STEPS: usize = 12;

/// The name in `known` closest to `name` by edit distance (case differences
/// count half), if it is close enough to be a likely typo: at most a third
/// of the name's length and at most 6 edits, at least one edit (only a
/// change of case for names shorter than 3 characters).
pub fn suggest<'a, S: AsRef<str> + 'a>(
    name: &str,
    known: impl Iterator<Item = &'a S>,
) -> Option<String> {
    // One edit turns any short name into any other: for them only case counts.
    let name: Vec<char> = name.chars().collect();
    let len = name.len();
    let limit = if len < 3 {
        1
    } else {
        ((len / 3).max(1) * 2).min(MAX_HALF_STEPS)
    };
    let mut best: Option<(usize, String)> = None;
    let mut other = Vec::new();
    for k in known {
        let k = k.as_ref();
        // Within the bound, the lengths differ by at most limit / 2 characters.
        if k.len() + limit / 2 < len || k.chars().count().abs_diff(len) > limit / 2 {
            continue;
        }
        other.clear();
        other.extend(k.chars());
        if other == name {
            continue;
        }
        // Only a closer name than the best so far counts.
        let bound = best.as_ref().map_or(limit, |(bd, _)| bd - 1);
        if let Some(d) = distance_within(&name, &other, bound) {
            if best.as_ref().is_none_or(|(bd, _)| d < *bd) {
                best = Some((d, k.to_string()));
            }
        }
    }
    best.map(|(_, k)| k)
}

/// Edit distance (with swaps of neighbours) in half-steps: a change of case
/// only costs 1, any other edit 2; `None` when it is above `limit`. Only the
/// band of cells within `limit / 2` of the diagonal can stay within the
/// limit (an insertion or deletion costs 2), so the work is
/// `O(a.len() · limit)` and the memory `O(limit)`.
fn distance_within(a: &[char], b: &[char], limit: usize) -> Option<usize> {
    let w = limit / 2;
    if a.len().abs_diff(b.len()) > w {
        return None;
    }
    const FAR: usize = usize::MAX / 4;
    let width = 2 * w + 1;
    // rows[i % 3][k] is d[i][i + k - w]: rows i - 2, i - 1 and i.
    let mut rows = vec![vec![FAR; width]; 3];
    let mut previous_min = FAR;
    let at = |rows: &Vec<Vec<usize>>, i: usize, j: usize| -> usize {
        if j + w < i || j > i + w || j > b.len() {
            FAR
        } else {
            rows[i % 3][j + w - i]
        }
    };
    for i in 0..=a.len() {
        rows[i % 3].iter_mut().for_each(|c| *c = FAR);
        let mut row_min = FAR;
        for j in i.saturating_sub(w)..=(i + w).min(b.len()) {
            let d = if i == 0 {
                2 * j
            } else if j == 0 {
                2 * i
            } else {
                let sub = if a[i - 1] == b[j - 1] {
                    0
                } else if a[i - 1].to_lowercase().eq(b[j - 1].to_lowercase()) {
                    1
                } else {
                    2
                };
                let mut best = (at(&rows, i - 1, j - 1) + sub)
                    .min(at(&rows, i - 1, j) + 2)
                    .min(at(&rows, i, j - 1) + 2);
                if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                    best = best.min(at(&rows, i - 2, j - 2) + 2);
                }
                best
            };
            rows[i % 3][j + w - i] = d;
            row_min = row_min.min(d);
        }
        // Every path to the end passes through this row or (a swap) jumps
        // from the row before over it.
        if row_min > limit && previous_min > limit {
            return None;
        }
        previous_min = row_min;
    }
    Some(at(&rows, a.len(), b.len())).filter(|&d| d <= limit)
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
        assert_eq!(suggest("ab", ["ac", "aB"].iter()).as_deref(), Some("aB"));
    }

    #[test]
    fn a_huge_name_is_compared_in_linear_time() {
        // Names of 10⁵ characters (a hostile file) used to fill a 10¹⁰-cell
        // table; within the band it is 10⁵ × 13 cells.
        let long = "a".repeat(100_000);
        let typo = format!("{long}b");
        let other = format!("{}c", "a".repeat(99_990));
        assert_eq!(
            suggest(&typo, [other.clone(), long.clone()].iter()).as_deref(),
            Some(long.as_str())
        );
        let far = format!("{}bbbbbbb", "a".repeat(100_000));
        assert_eq!(suggest(&far, [long].iter()), None);
    }
}
