//! DH tables written out: as a TOML model file (`[dh]` or `[mdh]`) that
//! fwdkin loads back, and as the aligned text table.

use super::numbers::{
    text_angle, text_number, toml_number, toml_pose_table, toml_string, toml_tidy,
};
use crate::description::{Convention, DhTable};
use crate::expr::Expr;
use crate::model::JointType;
use crate::pose::Pose;

fn value(e: &Expr, table: &DhTable) -> f64 {
    // Derived tables are numeric; a symbolic one takes its parameter values.
    e.eval(&table.params).unwrap_or(f64::NAN)
}

/// The table as a TOML model file. Every row names its joint and gives
/// `type, theta, d, a, alpha, offset`, with `flip` and `limits` where set;
/// `[base]` and `[tool]` follow when they are not the identity.
///
/// ```
/// use fwdkin::description::{Convention, DhRow, DhTable};
/// let t = DhTable::new("2r", Convention::Standard,
///     vec![DhRow::revolute(0.0, 1.0, 0.0), DhRow::revolute(0.0, 1.0, 0.0)]);
/// let text = fwdkin::export::dh::to_toml(&t);
/// assert!(text.contains("[dh]") && text.contains("a = 1.0"));
/// ```
pub fn to_toml(table: &DhTable) -> String {
    let mut out = String::new();
    out.push_str(&format!("name = {}\n", toml_string(&table.name)));
    out.push_str(match table.convention {
        Convention::Standard => {
            "\n# standard DH (Spong, Siciliano): A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)\n[dh]\n"
        }
        Convention::Modified => {
            "\n# modified DH (Craig): A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta) Tz(d)\n[mdh]\n"
        }
    });
    out.push_str("joints = [\n");
    for (k, row) in table.rows.iter().enumerate() {
        let name = row.name.clone().unwrap_or_else(|| format!("q{}", k + 1));
        let mut fields = vec![
            format!("name = {}", toml_string(&name)),
            format!(
                "type = \"{}\"",
                if row.joint_type == JointType::Prismatic {
                    "prismatic"
                } else {
                    "revolute"
                }
            ),
            format!("theta = {}", toml_tidy(value(&row.theta, table))),
            format!("d = {}", toml_tidy(value(&row.d, table))),
            format!("a = {}", toml_tidy(value(&row.a, table))),
            format!("alpha = {}", toml_tidy(value(&row.alpha, table))),
            format!("offset = {}", toml_tidy(row.offset)),
        ];
        if row.flip {
            fields.push("flip = true".into());
        }
        if let Some(l) = row.limits {
            fields.push(format!(
                "limits = [{}, {}]",
                toml_number(l.lower),
                toml_number(l.upper)
            ));
        }
        out.push_str(&format!("  {{ {} }},\n", fields.join(", ")));
    }
    out.push_str("]\n");
    for (header, t) in [("base", &table.base), ("tool", &table.tool)] {
        if t.value.max_abs_diff(&Pose::IDENTITY) > 0.0 {
            out.push('\n');
            out.push_str(&toml_pose_table(header, &t.value));
        }
    }
    out
}

/// The table as people read it: one aligned line per joint with
/// `i, joint, θ, d, a, α, type, offset` (the joint variable shown as `q<i>`
/// in its column), then the base and tool transforms.
pub fn to_text(table: &DhTable) -> String {
    let header = ["i", "joint", "θ", "d", "a", "α", "type", "offset"];
    let mut lines: Vec<[String; 8]> = vec![header.map(String::from)];
    for (k, row) in table.rows.iter().enumerate() {
        let i = k + 1;
        let prismatic = row.joint_type == JointType::Prismatic;
        let q = if row.flip {
            format!("-q{i}")
        } else {
            format!("q{i}")
        };
        let theta = if prismatic {
            text_angle(value(&row.theta, table))
        } else {
            q.clone()
        };
        let d = if prismatic {
            q
        } else {
            text_number(value(&row.d, table))
        };
        let offset = if prismatic {
            text_number(row.offset)
        } else {
            text_angle(row.offset)
        };
        lines.push([
            i.to_string(),
            row.name.clone().unwrap_or_else(|| format!("q{i}")),
            theta,
            d,
            text_number(value(&row.a, table)),
            text_angle(value(&row.alpha, table)),
            if prismatic { "prismatic" } else { "revolute" }.into(),
            offset,
        ]);
    }
    let mut widths = [0usize; 8];
    for l in &lines {
        for (w, c) in widths.iter_mut().zip(l) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut out = format!(
        "{}: {} DH table ({})\n",
        table.name,
        match table.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        },
        match table.convention {
            Convention::Standard => "A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)",
            Convention::Modified =>
                "A_i = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i); row i holds a_{i-1}, α_{i-1}",
        }
    );
    for l in &lines {
        let cells: Vec<String> = l
            .iter()
            .zip(widths)
            .enumerate()
            .map(|(c, (s, w))| {
                let pad = w - s.chars().count();
                if c == 0 {
                    format!("{}{s}", " ".repeat(pad))
                } else {
                    format!("{s}{}", " ".repeat(pad))
                }
            })
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    for (name, t) in [("base T_b0", &table.base), ("tool T_ne", &table.tool)] {
        out.push_str(&format!("{name}:\n"));
        out.push_str(&pose_text(&t.value));
    }
    out
}

/// A pose as three aligned rows `[r r r | t]`.
pub fn pose_text(p: &Pose) -> String {
    let m = p.to_matrix();
    let cells: Vec<Vec<String>> = m[..3]
        .iter()
        .map(|r| r.iter().map(|x| text_number(*x)).collect())
        .collect();
    let w = cells.iter().flatten().map(|s| s.len()).max().unwrap_or(1);
    let mut out = String::new();
    for r in &cells {
        out.push_str(&format!(
            "  [{:>w$} {:>w$} {:>w$} | {:>w$}]\n",
            r[0], r[1], r[2], r[3]
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::DhRow;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn text_table_aligns_and_names_the_variable_column() {
        let mut rows = vec![
            DhRow::revolute(0.3, 0.0, FRAC_PI_2),
            DhRow::prismatic(-FRAC_PI_2, 0.0, 0.0).with_offset(0.1),
        ];
        rows[0].name = Some("waist".into());
        rows[1].flip = true;
        let t = DhTable::new("arm", Convention::Standard, rows);
        let text = to_text(&t);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[1], "i  joint  θ     d    a  α    type       offset");
        assert_eq!(lines[2], "1  waist  q1    0.3  0  π/2  revolute   0");
        assert_eq!(lines[3], "2  q2     -π/2  -q2  0  0    prismatic  0.1");
        assert!(text.contains("tool T_ne:\n  [1 0 0 | 0]"), "{text}");
    }

    #[test]
    fn toml_rows_carry_every_column() {
        let t = DhTable::new(
            "arm",
            Convention::Modified,
            vec![DhRow::revolute(0.3, 0.0, FRAC_PI_2).with_limits(-1.0, 2.0)],
        );
        let text = to_toml(&t);
        assert!(text.contains("[mdh]"), "{text}");
        assert!(
            text.contains(
                "{ name = \"q1\", type = \"revolute\", theta = 0.0, d = 0.3, a = 0.0, \
                 alpha = 1.5707963267948966, offset = 0.0, limits = [-1.0, 2.0] }"
            ),
            "{text}"
        );
        assert!(!text.contains("[base]"));
    }
}
