//! The derivation's steps: rotational kinematics, translational kinematics,
//! homogeneous transforms (with base and tool) and the operational vector,
//! each an equation between named quantities and their symbolic (and, at a
//! given configuration, numeric) values.

use super::math::{value, Math};
use super::notation::{group, Grouped, Notation};
use super::{Explanation, Options};
use crate::error::Result;
use crate::model::Model;
use crate::symbolic::{forward_kinematics, SymExpr, SymbolKind, SymbolicFk};

/// Prose with formulas in it.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Words (written by fwdkin).
    Text(String),
    /// A name from the model (a joint's, a frame's): escaped by every renderer.
    Name(String),
    /// A formula.
    Math(Math),
}

/// `lhs = rhs₁ = rhs₂ …`, with the value at the configuration when one is given.
#[derive(Clone, Debug, PartialEq)]
pub struct Equation {
    /// The quantity (`R₀₁`).
    pub lhs: Math,
    /// Its forms, in order (`R₀₁ R₁₂`, then the matrix).
    pub rhs: Vec<Math>,
    /// The numeric value at `q`.
    pub value: Option<Math>,
}

/// One item of a section.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A paragraph.
    Para(Vec<Inline>),
    /// An equation.
    Eq(Equation),
    /// A table (a DH table): a header row and rows of formulas.
    Table {
        /// The column heads (`θ_i`, `d_i`, …).
        header: Vec<Math>,
        /// The rows, one formula per cell.
        rows: Vec<Vec<Math>>,
    },
}

/// A section of the derivation.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    /// Its title.
    pub title: String,
    /// Its items.
    pub items: Vec<Item>,
}

/// The subscript of a transform between frames `a` and `b`: `01`, `9,10`.
pub fn sub(a: usize, b: usize) -> String {
    if a < 10 && b < 10 {
        format!("{a}{b}")
    } else {
        format!("{a},{b}")
    }
}

fn rot(fk: &SymbolicFk) -> Math {
    Math::Matrix(
        (0..3)
            .map(|i| {
                (0..3)
                    .map(|j| Math::Expr(fk.matrix[i][j].clone()))
                    .collect()
            })
            .collect(),
    )
}

fn column(v: &[SymExpr]) -> Math {
    Math::Matrix(v.iter().map(|e| vec![Math::Expr(e.clone())]).collect())
}

fn pos(fk: &SymbolicFk) -> [SymExpr; 3] {
    [0, 1, 2].map(|i| fk.matrix[i][3].clone())
}

fn hom(fk: &SymbolicFk) -> Math {
    Math::Matrix(
        (0..4)
            .map(|i| {
                (0..4)
                    .map(|j| Math::Expr(fk.matrix[i][j].clone()))
                    .collect()
            })
            .collect(),
    )
}

fn numbers(rows: Vec<Vec<f64>>) -> Math {
    Math::Matrix(
        rows.into_iter()
            .map(|r| r.into_iter().map(|v| Math::Num(value(v))).collect())
            .collect(),
    )
}

/// Everything the steps need to write values at `q`.
struct Ctx<'a> {
    values: Option<Vec<f64>>,
    max_terms: usize,
    notation: Notation,
    grouped: &'a Grouped,
}

impl Ctx<'_> {
    fn at(&self, fk: &SymbolicFk, rows: usize, cols: std::ops::Range<usize>) -> Option<Math> {
        let v = self.values.as_ref()?;
        Some(numbers(
            (0..rows)
                .map(|i| cols.clone().map(|j| fk.matrix[i][j].eval(v)).collect())
                .collect(),
        ))
    }

    fn at_vec(&self, e: &[SymExpr]) -> Option<Math> {
        let v = self.values.as_ref()?;
        Some(numbers(e.iter().map(|x| vec![x.eval(v)]).collect()))
    }

    fn long(&self, fk: &SymbolicFk, rows: usize, cols: usize) -> bool {
        (0..rows).any(|i| (0..cols).any(|j| fk.matrix[i][j].len() > self.max_terms))
    }

    /// The name of joint `i`'s transform: `A_i` in a DH table, else `T_{i-1,i}`.
    fn step_name(&self, i: usize) -> Math {
        match self.notation {
            Notation::StandardDh | Notation::ModifiedDh => Math::name("A", i.to_string()),
            _ => Math::name("T", sub(i - 1, i)),
        }
    }
}

fn is_identity(fk: &SymbolicFk) -> bool {
    (0..3).all(|i| {
        (0..4).all(|j| {
            let want = if i == j { 1.0 } else { 0.0 };
            fk.matrix[i][j].as_constant() == Some(want)
                || (want == 0.0 && fk.matrix[i][j].is_zero())
        })
    })
}

fn frame_sub(base: &str, i: usize, j: usize) -> Math {
    Math::name(base, sub(i, j))
}

/// `(p_{i-1,i})_{i-1}`.
fn p_in(i: usize) -> Math {
    Math::row(vec![
        Math::op("("),
        frame_sub("p", i - 1, i),
        Math::op(")"),
        Math::name("", (i - 1).to_string()),
    ])
}

fn text(s: &str) -> Inline {
    Inline::Text(s.into())
}

fn para(parts: Vec<Inline>) -> Item {
    Item::Para(parts)
}

fn eq(lhs: Math, rhs: Vec<Math>, value: Option<Math>) -> Item {
    Item::Eq(Equation { lhs, rhs, value })
}

fn vector_math(v: [f64; 3]) -> Math {
    Math::Matrix(
        v.iter()
            .map(|x| vec![Math::Num(super::math::number(*x))])
            .collect(),
    )
}

/// The derivation (see [`super::explain`]).
pub fn derive(model: &Model, frame: &str, options: &Options) -> Result<Explanation> {
    let fk = forward_kinematics(model, frame, &options.symbolic)?;
    let grouped = group(model, frame, &options.symbolic, options.notation)?;
    let values = match &options.q {
        Some(q) => {
            model.check_q(q)?;
            Some(fk.symbol_values(q, model.params())?)
        }
        None => None,
    };
    let ctx = Ctx {
        values,
        max_terms: options.max_terms.max(1),
        notation: grouped.notation,
        grouped: &grouped,
    };
    let n = grouped.links.len();
    let mut sections = vec![model_section(model, frame, &ctx, &fk)];
    // Cumulative products T_0i (without base and tool).
    let mut cumulative: Vec<SymbolicFk> = Vec::with_capacity(n);
    for (k, l) in grouped.links.iter().enumerate() {
        let t = match cumulative.last() {
            Some(prev) => prev.then(&l.transform),
            None => l.transform.clone(),
        };
        let _ = k;
        cumulative.push(t);
    }
    if ctx.notation.is_screw() {
        let body = ctx.notation == Notation::ScrewBody;
        let form = super::screw::screw_form(model, frame, body, &options.symbolic)?;
        sections.push(screw_axes(&ctx, &form));
        sections.push(screw_product(&ctx, &form, &fk));
    } else {
        sections.push(rotational(&ctx, &cumulative));
        sections.push(translational(&ctx, &cumulative));
        sections.push(homogeneous(&ctx, &cumulative, &fk));
    }
    if let Some(s) = operational(&ctx, &fk) {
        sections.push(s);
    }
    Ok(Explanation {
        model: model.name().to_string(),
        frame: frame.to_string(),
        notation: grouped.notation,
        sections,
        fk,
    })
}

fn model_section(model: &Model, frame: &str, ctx: &Ctx, fk: &SymbolicFk) -> Section {
    let g = ctx.grouped;
    let mut items = vec![para(vec![
        text("Model "),
        Inline::Name(model.name().into()),
        text(", frame "),
        Inline::Name(frame.into()),
        text(&format!(
            ", {} joints along the chain, written as {}.",
            g.links.len(),
            ctx.notation.describe()
        )),
    ])];
    if let Some(table) = dh_table(ctx) {
        items.push(table);
    }
    for (k, l) in g.links.iter().enumerate() {
        if ctx.notation.is_screw() {
            break; // the screw axes have their own section
        }
        let mut p = l.description.clone();
        if ctx.notation == Notation::Poe {
            p.push(text(", "));
            p.push(Inline::Math(Math::row(vec![
                Math::name("h", (k + 1).to_string()),
                Math::op("="),
                vector_math(l.axis),
            ])));
        }
        items.push(para(p));
    }
    // Symbols: joint variables and the abbreviations.
    let mut legend = vec![text("Joint variables: ")];
    for s in fk.symbols.list() {
        if let SymbolKind::Joint { variable, angular } = s.kind {
            if legend.len() > 1 {
                legend.push(text(", "));
            }
            legend.push(Inline::Math(Math::name("θ", (variable + 1).to_string())));
            legend.push(text(" = "));
            legend.push(Inline::Name(s.name.clone()));
            legend.push(text(if angular { " (rad)" } else { " (m)" }));
        }
    }
    legend.push(text(
        "; c1 = cos θ1, s12 = sin(θ1 + θ2), … abbreviate the sines and cosines of sums of joint angles.",
    ));
    items.push(para(legend));
    let params: Vec<_> = fk.symbols.params().collect();
    if !params.is_empty() {
        let mut p = vec![text("Parameters, kept as symbols (model values): ")];
        for (k, (_, s)) in params.iter().enumerate() {
            if k > 0 {
                p.push(text(", "));
            }
            p.push(Inline::Name(s.name.clone()));
            p.push(text(&match s.value {
                Some(v) => format!(" = {}", super::math::number(v)),
                None => " (no value)".into(),
            }));
        }
        items.push(para(p));
    }
    if let Some(q) = &ctx.values {
        let _ = q;
        items.push(para(vec![text(
            "Each step also shows its value at the given configuration (after \"at q:\").",
        )]));
    }
    Section {
        title: "Model and notation".into(),
        items,
    }
}

fn rotational(ctx: &Ctx, cumulative: &[SymbolicFk]) -> Section {
    let g = ctx.grouped;
    let mut items = vec![para(vec![
        text("Each frame's orientation follows from the previous one: "),
        Inline::Math(Math::row(vec![
            Math::name("E", "i"),
            Math::op("="),
            Math::name("E", "i−1"),
            Math::name("R", "i−1,i"),
        ])),
        text(", so "),
        Inline::Math(Math::row(vec![
            Math::name("R", format!("0{}", g.links.len())),
            Math::op("="),
            Math::name("R", "01"),
            Math::name("R", "12"),
            Math::op("⋯"),
        ])),
        text("."),
    ])];
    for (k, l) in g.links.iter().enumerate() {
        let i = k + 1;
        let mut rhs = Vec::new();
        if ctx.notation == Notation::Poe {
            rhs.push(if l.prismatic {
                Math::name("I", "")
            } else {
                Math::Power(
                    Box::new(Math::name("e", "")),
                    Box::new(Math::row(vec![
                        Math::name("ĥ", i.to_string()),
                        Math::name("θ", i.to_string()),
                    ])),
                )
            });
        }
        rhs.push(rot(&l.transform));
        items.push(eq(
            frame_sub("R", i - 1, i),
            rhs,
            ctx.at(&l.transform, 3, 0..3),
        ));
        if k > 0 {
            let t = &cumulative[k];
            let mut rhs = vec![Math::row(vec![
                frame_sub("R", 0, i - 1),
                frame_sub("R", i - 1, i),
            ])];
            if !ctx.long(t, 3, 3) {
                rhs.push(rot(t));
            }
            items.push(eq(frame_sub("R", 0, i), rhs, ctx.at(t, 3, 0..3)));
        }
    }
    Section {
        title: "Rotational kinematics".into(),
        items,
    }
}

fn translational(ctx: &Ctx, cumulative: &[SymbolicFk]) -> Section {
    let g = ctx.grouped;
    let n = g.links.len();
    let mut items = vec![para(vec![
        text("Each offset in its own frame, then all in frame 0: "),
        Inline::Math(Math::row(vec![
            Math::row(vec![
                Math::op("("),
                frame_sub("p", 0, n),
                Math::op(")"),
                Math::name("", "0"),
            ]),
            Math::op("="),
            p_in(1),
            Math::op("+"),
            frame_sub("R", 0, 1),
            p_in(2),
            Math::op("+"),
            Math::op("⋯"),
        ])),
        text("."),
    ])];
    for (k, l) in g.links.iter().enumerate() {
        let i = k + 1;
        let p = pos(&l.transform);
        let mut rhs = Vec::new();
        if ctx.notation == Notation::Poe && l.prismatic {
            rhs.push(Math::row(vec![
                frame_sub("p", i - 1, i),
                Math::op("+"),
                Math::name("ĥ", i.to_string()),
                Math::name("θ", i.to_string()),
            ]));
        }
        rhs.push(column(&p));
        items.push(eq(p_in(i), rhs, ctx.at_vec(&p)));
    }
    // The terms R_0,i-1 (p_{i-1,i})_{i-1}, in frame 0.
    let mut sum_parts = Vec::new();
    for (k, l) in g.links.iter().enumerate() {
        let i = k + 1;
        let p = pos(&l.transform);
        if p.iter().all(SymExpr::is_zero) {
            continue;
        }
        if !sum_parts.is_empty() {
            sum_parts.push(Math::op("+"));
        }
        if k == 0 {
            sum_parts.push(p_in(1));
            continue;
        }
        let r = &cumulative[k - 1];
        let term: Vec<SymExpr> = (0..3)
            .map(|row| {
                let mut e = SymExpr::zero();
                for (c, pc) in p.iter().enumerate() {
                    e.add_scaled(1.0, &(&r.matrix[row][c] * pc));
                }
                // Fold angle sums as the chain does: multiply by an identity.
                e
            })
            .collect();
        let mut holder = r.clone();
        for (row, e) in term.iter().enumerate() {
            holder.matrix[row][3] = e.clone();
        }
        // `then` with the identity folds the position column.
        let folded = identity_like(&holder).then(&holder);
        let term: Vec<SymExpr> = (0..3).map(|row| folded.matrix[row][3].clone()).collect();
        let name = Math::row(vec![frame_sub("R", 0, i - 1), p_in(i)]);
        sum_parts.push(name.clone());
        let long = term.iter().any(|e| e.len() > ctx.max_terms);
        let rhs = if long { vec![] } else { vec![column(&term)] };
        if !rhs.is_empty() {
            items.push(eq(name.clone(), rhs, ctx.at_vec(&term)));
        }
        // The running sum, as the POE procedure writes it:
        // (p_0i)_0 = (p_0,i-1)_0 + R_0,i-1 (p_{i-1,i})_{i-1}.
        if i < n {
            let so_far = pos(&cumulative[k]);
            let mut rhs = vec![Math::row(vec![p0(i - 1), Math::op("+"), name])];
            if !so_far.iter().any(|e| e.len() > ctx.max_terms) {
                rhs.push(column(&so_far));
            }
            items.push(eq(p0(i), rhs, ctx.at_vec(&so_far)));
        }
    }
    let total = &cumulative[n - 1];
    let p = pos(total);
    let mut rhs = vec![Math::row(sum_parts)];
    if !p.iter().any(|e| e.len() > ctx.max_terms * 3) {
        rhs.push(column(&p));
    }
    items.push(eq(
        Math::row(vec![
            Math::op("("),
            frame_sub("p", 0, n),
            Math::op(")"),
            Math::name("", "0"),
        ]),
        rhs,
        ctx.at_vec(&p),
    ));
    Section {
        title: "Translational kinematics".into(),
        items,
    }
}

/// `(p_0i)_0`.
fn p0(i: usize) -> Math {
    Math::row(vec![
        Math::op("("),
        frame_sub("p", 0, i),
        Math::op(")"),
        Math::name("", "0"),
    ])
}

/// The identity over the same symbols as `fk`.
fn identity_like(fk: &SymbolicFk) -> SymbolicFk {
    let mut out = fk.clone();
    for i in 0..4 {
        for j in 0..4 {
            out.matrix[i][j] = if i == j {
                SymExpr::constant(1.0)
            } else {
                SymExpr::zero()
            };
        }
    }
    out
}

fn entries_or_matrix(ctx: &Ctx, t: &SymbolicFk) -> Vec<Math> {
    if ctx.long(t, 3, 4) {
        vec![]
    } else {
        vec![hom(t)]
    }
}

fn homogeneous(ctx: &Ctx, cumulative: &[SymbolicFk], fk: &SymbolicFk) -> Section {
    let g = ctx.grouped;
    let n = g.links.len();
    let mut items = vec![para(vec![
        text("Each joint's homogeneous transform "),
        Inline::Math(Math::row(vec![
            ctx.step_name(1),
            Math::op("="),
            Math::Matrix(vec![
                vec![frame_sub("R", 0, 1), p_in(1)],
                vec![Math::Num("0".into()), Math::Num("1".into())],
            ]),
        ])),
        text(" and their product, frame by frame."),
    ])];
    for (k, l) in g.links.iter().enumerate() {
        let i = k + 1;
        let name = ctx.step_name(i);
        let lhs = if matches!(ctx.notation, Notation::StandardDh | Notation::ModifiedDh) {
            Math::row(vec![name, Math::op("="), frame_sub("T", i - 1, i)])
        } else {
            name
        };
        items.push(eq(
            lhs,
            vec![hom(&l.transform)],
            ctx.at(&l.transform, 4, 0..4),
        ));
    }
    // Cumulative products, bounded: once T_0i grows too long, a named
    // intermediate T_0k stands for it and T_ki is expanded from there.
    let mut k = 0usize; // T_0k is the named intermediate (0: none yet)
    for i in 2..=n {
        let t = &cumulative[i - 1];
        if k == 0 && !ctx.long(t, 3, 4) {
            let product = (1..=i).map(|s| ctx.step_name(s)).collect();
            items.push(eq(
                frame_sub("T", 0, i),
                vec![Math::row(product), hom(t)],
                ctx.at(t, 4, 0..4),
            ));
            continue;
        }
        if k == 0 {
            k = i - 1;
        }
        let product = |from: usize| {
            let mut p = g.links[from].transform.clone();
            for l in &g.links[from + 1..i] {
                p = p.then(&l.transform);
            }
            p
        };
        let mut partial = product(k);
        if ctx.long(&partial, 3, 4) && i - 1 > k {
            k = i - 1;
            partial = product(k);
        }
        let right = if i - k >= 2 {
            let names = (k + 1..=i).map(|s| ctx.step_name(s)).collect();
            let mut rhs = vec![Math::row(names)];
            if !ctx.long(&partial, 3, 4) {
                rhs.push(hom(&partial));
            }
            items.push(eq(frame_sub("T", k, i), rhs, ctx.at(&partial, 4, 0..4)));
            frame_sub("T", k, i)
        } else {
            ctx.step_name(i)
        };
        let rhs = vec![Math::row(vec![frame_sub("T", 0, k), right])];
        items.push(eq(frame_sub("T", 0, i), rhs, ctx.at(t, 4, 0..4)));
    }
    let t0n = &cumulative[n - 1];
    let base_id = is_identity(&g.base);
    let tool_id = is_identity(&g.tool);
    if ctx.long(t0n, 3, 4) {
        items.push(para(vec![text("Entry by entry, with T = [r p; 0 1]:")]));
        items.extend(entries(ctx, frame_sub("T", 0, n), t0n));
    }
    if !base_id || !tool_id {
        let mut product = Vec::new();
        if !base_id {
            items.push(eq(
                Math::name("T", "b0"),
                entries_or_matrix(ctx, &g.base),
                ctx.at(&g.base, 4, 0..4),
            ));
            product.push(Math::name("T", "b0"));
        }
        product.push(frame_sub("T", 0, n));
        if !tool_id {
            items.push(eq(
                Math::name("T", format!("{n}e")),
                entries_or_matrix(ctx, &g.tool),
                ctx.at(&g.tool, 4, 0..4),
            ));
            product.push(Math::name("T", format!("{n}e")));
        }
        let lhs = Math::name(
            "T",
            if base_id {
                "0e".to_string()
            } else {
                "be".to_string()
            },
        );
        let mut rhs = vec![Math::row(product)];
        rhs.extend(entries_or_matrix(ctx, fk));
        items.push(eq(lhs.clone(), rhs, ctx.at(fk, 4, 0..4)));
        if ctx.long(fk, 3, 4) {
            items.extend(entries(ctx, lhs, fk));
        }
    }
    Section {
        title: "Homogeneous transforms".into(),
        items,
    }
}

/// `r11 = …`, `px = …` one per line, for a pose too long for a grid.
fn entries(ctx: &Ctx, name: Math, t: &SymbolicFk) -> Vec<Item> {
    let mut out = Vec::new();
    for i in 0..3 {
        for j in 0..4 {
            let label = if j == 3 {
                Math::name(["p", "p", "p"][i], ["x", "y", "z"][i])
            } else {
                Math::name("r", format!("{}{}", i + 1, j + 1))
            };
            let value = ctx
                .values
                .as_ref()
                .map(|v| Math::Num(value(t.matrix[i][j].eval(v))));
            out.push(eq(label, vec![Math::Expr(t.matrix[i][j].clone())], value));
        }
    }
    let _ = name;
    out
}

fn operational(ctx: &Ctx, fk: &SymbolicFk) -> Option<Section> {
    let planar = fk.planar()?;
    let axes = ["x", "y", "z"];
    let (a, b) = ((planar.normal + 1) % 3, (planar.normal + 2) % 3);
    let mut angle = SymExpr::zero();
    for (s, k) in planar.angle.terms() {
        angle.add_scaled(k, &SymExpr::symbol(s));
    }
    if planar.angle.offset() != 0.0 {
        angle.add_scaled(planar.angle.offset(), &SymExpr::constant(1.0));
    }
    let x = [
        planar.position[0].clone(),
        planar.position[1].clone(),
        angle,
    ];
    let value = ctx.at_vec(&x);
    Some(Section {
        title: "Operational space".into(),
        items: vec![
            para(vec![text(&format!(
                "The frame moves in the {}{} plane: position and the angle about {}.",
                axes[a], axes[b], axes[planar.normal]
            ))]),
            eq(
                Math::name("x", ""),
                vec![
                    Math::Matrix(vec![
                        vec![Math::name("p", axes[a])],
                        vec![Math::name("p", axes[b])],
                        vec![Math::name("φ", "")],
                    ]),
                    column(&x),
                ],
                value,
            ),
        ],
    })
}

/// The DH table as Spong (standard) or Craig (modified) print it, parameters
/// as the model wrote them.
fn dh_table(ctx: &Ctx) -> Option<Item> {
    let modified = match ctx.notation {
        Notation::StandardDh => false,
        Notation::ModifiedDh => true,
        _ => return None,
    };
    let head = |b: &str, s: &str| Math::name(b, s);
    let header = if modified {
        vec![
            head("i", ""),
            head("α", "i−1"),
            head("a", "i−1"),
            head("θ", "i"),
            head("d", "i"),
            Math::Text("type".into()),
            Math::Text("offset".into()),
        ]
    } else {
        vec![
            head("i", ""),
            head("θ", "i"),
            head("d", "i"),
            head("a", "i"),
            head("α", "i"),
            Math::Text("type".into()),
            Math::Text("offset".into()),
        ]
    };
    let cell = |s: &str| Math::Num(s.to_string());
    let rows = ctx
        .grouped
        .links
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let zero = || Math::Num("0".into());
            let [theta, d, a, alpha] = l
                .dh_row
                .clone()
                .unwrap_or_else(|| [zero(), zero(), zero(), zero()]);
            let mut row = vec![cell(&(k + 1).to_string())];
            let order = if modified {
                [alpha, a, theta, d]
            } else {
                [theta, d, a, alpha]
            };
            row.extend(order);
            row.push(Math::Text(if l.prismatic { "P" } else { "R" }.into()));
            row.push(cell(&super::math::number(l.offset).replace('-', "−")));
            row
        })
        .collect();
    Some(Item::Table { header, rows })
}

/// `e^{[S_i]θ_i}` (or `[B_i]`).
fn exp_name(letter: &str, i: impl ToString) -> Math {
    let i = i.to_string();
    Math::Power(
        Box::new(Math::name("e", "")),
        Box::new(Math::row(vec![
            Math::op("["),
            Math::name(letter, i.clone()),
            Math::op("]"),
            Math::name("θ", i),
        ])),
    )
}

fn bracket(letter: &str, i: &str) -> Math {
    Math::row(vec![Math::op("["), Math::name(letter, i), Math::op("]")])
}

fn screw_axes(ctx: &Ctx, form: &super::screw::ScrewForm) -> Section {
    let letter = if form.body { "B" } else { "S" };
    let mut items = vec![para(vec![
        text(if form.body {
            "Each joint's screw axis B_i = (ω_i, v_i) = Ad_M⁻¹ S_i, in the end-effector frame at home (q = 0): "
        } else {
            "Each joint's screw axis S_i = (ω_i, v_i) at home (q = 0), in frame 0: "
        }),
        text("a revolute joint turns about the unit axis ω_i through a point q_i, so v_i = −ω_i × q_i; a prismatic one has ω_i = 0 and v_i its unit direction."),
    ])];
    for (k, a) in form.axes.iter().enumerate() {
        let i = k + 1;
        let six: Vec<SymExpr> = a.w.iter().chain(a.v.iter()).cloned().collect();
        items.push(eq(
            Math::row(vec![
                Math::name(letter, i.to_string()),
                Math::op("="),
                Math::Matrix(vec![
                    vec![Math::name("ω", i.to_string())],
                    vec![Math::name("v", i.to_string())],
                ]),
            ]),
            vec![column(&six)],
            // Numbers already, unless the model's parameters are kept as symbols.
            match six.iter().all(|e| e.is_zero() || e.as_constant().is_some()) {
                true => None,
                false => ctx.at_vec(&six),
            },
        ));
    }
    items.push(para(vec![text(
        "The home pose M: the frame in frame 0 when every joint is at zero.",
    )]));
    let numeric = form.home.matrix.iter().flatten();
    let numeric = numeric
        .clone()
        .all(|e| e.is_zero() || e.as_constant().is_some());
    items.push(eq(
        Math::name("M", ""),
        vec![hom(&form.home)],
        if numeric {
            None
        } else {
            ctx.at(&form.home, 4, 0..4)
        },
    ));
    Section {
        title: "Screw axes".into(),
        items,
    }
}

fn screw_product(ctx: &Ctx, form: &super::screw::ScrewForm, fk: &SymbolicFk) -> Section {
    let letter = if form.body { "B" } else { "S" };
    let n = form.axes.len();
    let i_ = "i";
    let general = Math::Matrix(vec![
        vec![
            Math::Power(
                Box::new(Math::name("e", "")),
                Box::new(Math::row(vec![bracket("ω", i_), Math::name("θ", i_)])),
            ),
            Math::row(vec![
                Math::op("("),
                Math::name("I", ""),
                Math::name("θ", i_),
                Math::op("+"),
                Math::op("("),
                Math::Num("1".into()),
                Math::op("−"),
                Math::Apply("cos".into(), Box::new(Math::name("θ", i_))),
                Math::op(")"),
                bracket("ω", i_),
                Math::op("+"),
                Math::op("("),
                Math::name("θ", i_),
                Math::op("−"),
                Math::Apply("sin".into(), Box::new(Math::name("θ", i_))),
                Math::op(")"),
                Math::Power(Box::new(bracket("ω", i_)), Box::new(Math::Num("2".into()))),
                Math::op(")"),
                Math::name("v", i_),
            ]),
        ],
        vec![Math::Num("0".into()), Math::Num("1".into())],
    ]);
    let rodrigues = Math::row(vec![
        Math::Power(
            Box::new(Math::name("e", "")),
            Box::new(Math::row(vec![bracket("ω", i_), Math::name("θ", i_)])),
        ),
        Math::op("="),
        Math::name("I", ""),
        Math::op("+"),
        Math::Apply("sin".into(), Box::new(Math::name("θ", i_))),
        bracket("ω", i_),
        Math::op("+"),
        Math::op("("),
        Math::Num("1".into()),
        Math::op("−"),
        Math::Apply("cos".into(), Box::new(Math::name("θ", i_))),
        Math::op(")"),
        Math::Power(Box::new(bracket("ω", i_)), Box::new(Math::Num("2".into()))),
    ]);
    let mut items = vec![para(vec![
        text("Each joint's exponential, a revolute joint's "),
        Inline::Math(Math::row(vec![
            exp_name(letter, i_),
            Math::op("="),
            general,
        ])),
        text(" with "),
        Inline::Math(rodrigues),
        text(" (Rodrigues); a prismatic joint's "),
        Inline::Math(Math::row(vec![
            exp_name(letter, i_),
            Math::op("="),
            Math::Matrix(vec![
                vec![
                    Math::name("I", ""),
                    Math::row(vec![Math::name("v", i_), Math::name("θ", i_)]),
                ],
                vec![Math::Num("0".into()), Math::Num("1".into())],
            ]),
        ])),
        text("."),
    ])];
    for (k, a) in form.axes.iter().enumerate() {
        items.push(eq(
            exp_name(letter, k + 1),
            vec![hom(&a.exp)],
            ctx.at(&a.exp, 4, 0..4),
        ));
    }
    // The running product, as Lynch & Park multiply it: from the left in the
    // space form (… then M), from M in the body form.
    let names = |upto: usize| -> Vec<Math> {
        let mut v: Vec<Math> = (1..=upto).map(|i| exp_name(letter, i)).collect();
        if form.body {
            v.insert(0, Math::name("M", ""));
        }
        v
    };
    let mut running = if form.body {
        form.home.clone()
    } else {
        identity_like(&form.home)
    };
    for (k, a) in form.axes.iter().enumerate() {
        running = running.then(&a.exp);
        let last = k + 1 == n;
        if k == 0 && !form.body || last {
            continue;
        }
        let rhs = match ctx.long(&running, 3, 4) {
            true if ctx.values.is_none() => continue, // nothing to show but its name
            true => vec![],
            false => vec![hom(&running)],
        };
        items.push(eq(Math::row(names(k + 1)), rhs, ctx.at(&running, 4, 0..4)));
    }
    let total = if form.body {
        running
    } else {
        running.then(&form.home)
    };
    let mut product = names(n);
    if !form.body {
        product.push(Math::name("M", ""));
    }
    let t = Math::row(vec![
        Math::name("T", ""),
        Math::op("("),
        Math::name("θ", ""),
        Math::op(")"),
    ]);
    let mut rhs = vec![Math::row(product)];
    rhs.extend(entries_or_matrix(ctx, &total));
    items.push(eq(t.clone(), rhs, ctx.at(&total, 4, 0..4)));
    if ctx.long(&total, 3, 4) {
        items.push(para(vec![text("Entry by entry, with T = [r p; 0 1]:")]));
        items.extend(entries(ctx, t.clone(), &total));
    }
    if !is_identity(&form.base) {
        items.push(eq(
            Math::name("T", "b0"),
            entries_or_matrix(ctx, &form.base),
            ctx.at(&form.base, 4, 0..4),
        ));
        let mut rhs = vec![Math::row(vec![Math::name("T", "b0"), t])];
        rhs.extend(entries_or_matrix(ctx, fk));
        items.push(eq(Math::name("T", "be"), rhs, ctx.at(fk, 4, 0..4)));
        if ctx.long(fk, 3, 4) {
            items.extend(entries(ctx, Math::name("T", "be"), fk));
        }
    }
    Section {
        title: "Product of exponentials".into(),
        items,
    }
}
