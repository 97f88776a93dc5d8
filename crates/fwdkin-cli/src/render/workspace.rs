//! Workspace pictures: the point cloud in three orthogonal projections and
//! a 3D view, coloured by a quantity; for a planar arm the cloud in its
//! plane, beside the joint-space rectangle of limits for a 2-joint arm.

use super::projection::{square_window, View};
use super::{colour, draw_mesh, err, tick, with_backend, Chart2d, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A point cloud to draw.
pub struct Cloud<'a> {
    /// Positions (world, m).
    pub points: &'a [[f64; 3]],
    /// The colour quantity of each point.
    pub values: &'a [f64],
    /// What the colour shows, with its unit.
    pub value_title: String,
    /// First title line.
    pub title: String,
    /// Second title line (the measured numbers).
    pub subtitle: String,
    /// For a planar workspace: the plane in which to draw it.
    pub plane: Option<PlaneAxes<'a>>,
}

/// A plane to draw in: its origin, in-plane unit axes, and their names.
#[derive(Clone, Copy, Debug)]
pub struct PlaneAxes<'a> {
    /// Origin (world).
    pub origin: [f64; 3],
    /// Horizontal axis of the picture.
    pub u: [f64; 3],
    /// Vertical axis of the picture.
    pub w: [f64; 3],
    /// Names of the two axes (`x`, `y`, ...).
    pub names: [&'a str; 2],
}

/// The joint-space side of a 2-joint planar arm's picture.
pub struct JointSpace<'a> {
    /// The two joint names.
    pub names: [String; 2],
    /// Their sampled ranges.
    pub ranges: [(f64, f64); 2],
    /// Joint values of each point of the cloud.
    pub q: &'a [[f64; 2]],
}

/// Draws `cloud` into `path` (.png or .svg).
pub fn draw_workspace(
    path: &str,
    cloud: &Cloud,
    joints: Option<&JointSpace>,
) -> Result<(), String> {
    let planar = cloud.plane.is_some();
    let size = if planar { (1600, 860) } else { (1600, 1560) };
    with_backend!(path, size, |root| draw(&root, cloud, joints))
}

const HEADER: u32 = 110;

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    cloud: &Cloud,
    joints: Option<&JointSpace>,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(err)?;
    let (w, _) = root.dim_in_pixel();
    let (header, body) = root.split_vertically(HEADER);
    header
        .draw(&Text::new(
            super::label(&cloud.title),
            (20, 14),
            (FONT, 32).into_font(),
        ))
        .map_err(err)?;
    header
        .draw(&Text::new(
            super::label(&cloud.subtitle),
            (20, 58),
            (FONT, 24).into_font().color(&RGBColor(60, 60, 60)),
        ))
        .map_err(err)?;
    let (lo, hi) = range(cloud.values);
    colour_bar(
        &header,
        w as i32 - 520,
        40,
        440,
        26,
        lo,
        hi,
        &cloud.value_title,
    )?;
    let t = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let radius = 2;

    if let Some(PlaneAxes {
        origin,
        u,
        w: w_axis,
        names,
    }) = cloud.plane
    {
        let local: Vec<(f64, f64)> = cloud
            .points
            .iter()
            .map(|p| {
                let d = [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]];
                (dot(d, u), dot(d, w_axis))
            })
            .collect();
        let mut order: Vec<usize> = (0..local.len()).collect();
        order.sort_by(|&a, &b| cloud.values[a].total_cmp(&cloud.values[b]));
        let image: Vec<(f64, f64, RGBColor)> = order
            .iter()
            .map(|&i| (local[i].0, local[i].1, colour(t(cloud.values[i]))))
            .collect();
        let panels = body.split_evenly((1, 2));
        let window = square_window(local.iter().copied(), 0.08);
        let titles = (format!("{} (m)", names[0]), format!("{} (m)", names[1]));
        // With a joint-space panel, the plane goes beside it.
        let plane_panel = match joints {
            Some(js) => {
                let pts: Vec<(f64, f64, RGBColor)> = order
                    .iter()
                    .map(|&i| (js.q[i][0], js.q[i][1], colour(t(cloud.values[i]))))
                    .collect();
                joint_panel(&panels[0], js, &pts, radius)?;
                &panels[1]
            }
            None => &panels[0],
        };
        scatter(
            plane_panel,
            "reachable set in the plane",
            (&titles.0, &titles.1),
            &image,
            window,
            radius,
            true,
        )?;
        return Ok(());
    }

    let panels = body.split_evenly((2, 2));
    for (panel, view) in panels.iter().zip([View::Xy, View::Xz, View::Yz, View::Iso]) {
        let mut order: Vec<usize> = (0..cloud.points.len()).collect();
        let depth: Vec<f64> = cloud.points.iter().map(|&p| view.depth(p)).collect();
        order.sort_by(|&a, &b| depth[a].total_cmp(&depth[b]));
        let pts: Vec<(f64, f64, RGBColor)> = order
            .iter()
            .map(|&i| {
                let (u, v) = view.project(cloud.points[i]);
                (u, v, colour(t(cloud.values[i])))
            })
            .collect();
        let window = square_window(pts.iter().map(|p| (p.0, p.1)), 0.08);
        let (xt, yt) = view.axis_titles();
        if view == View::Iso {
            iso_panel(panel, cloud.points, &pts, radius)?;
        } else {
            scatter(panel, view.title(), (xt, yt), &pts, window, radius, true)?;
        }
    }
    Ok(())
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn range(values: &[f64]) -> (f64, f64) {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if lo.is_finite() {
        (lo, hi)
    } else {
        (0.0, 1.0)
    }
}

/// A horizontal colour bar with its title and end values, in pixels of `area`.
#[allow(clippy::too_many_arguments)]
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    lo: f64,
    hi: f64,
    title: &str,
) -> Result<(), String> {
    let steps = 110;
    for k in 0..steps {
        let x0 = x + width * k / steps;
        let x1 = x + width * (k + 1) / steps;
        let c = colour(k as f64 / (steps - 1) as f64);
        area.draw(&Rectangle::new([(x0, y), (x1 + 1, y + height)], c.filled()))
            .map_err(err)?;
    }
    area.draw(&Rectangle::new(
        [(x, y), (x + width, y + height)],
        BLACK.stroke_width(1),
    ))
    .map_err(err)?;
    let style = (FONT, 20).into_font();
    area.draw(&Text::new(tick(lo), (x, y + height + 6), style.clone()))
        .map_err(err)?;
    let hi_text = tick(hi);
    area.draw(&Text::new(
        hi_text.clone(),
        (x + width - 11 * hi_text.len() as i32, y + height + 6),
        style.clone(),
    ))
    .map_err(err)?;
    area.draw(&Text::new(format!("colour: {title}"), (x, y - 28), style))
        .map_err(err)?;
    Ok(())
}

/// A labelled 2D chart of coloured points in a (square) window.
pub(super) fn scatter<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    (xt, yt): (&str, &str),
    pts: &[(f64, f64, RGBColor)],
    window: ((f64, f64), (f64, f64)),
    radius: i32,
    equal: bool,
) -> Result<(), String> {
    let window = if equal {
        equal_aspect(area, window)
    } else {
        window
    };
    let mut chart = panel_chart(area, title, window)?;
    draw_mesh(&mut chart, (xt, yt), GRID)?;
    draw_points(&mut chart, pts, radius)
}

/// The grid colours of the workspace panels: (light, bold).
const GRID: (RGBColor, RGBColor) = (RGBColor(238, 238, 238), RGBColor(215, 215, 215));

/// A panel's chart over `window`, captioned, in the layout [`equal_aspect`]
/// assumes (margins, label areas).
fn panel_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    window: ((f64, f64), (f64, f64)),
) -> Result<Chart2d<'a, DB>, String> {
    ChartBuilder::on(area)
        .caption(title, (FONT, 26))
        .margin(14)
        .x_label_area_size(52)
        .y_label_area_size(72)
        .build_cartesian_2d(window.0 .0..window.0 .1, window.1 .0..window.1 .1)
        .map_err(err)
}

/// The points as filled dots.
fn draw_points<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    pts: &[(f64, f64, RGBColor)],
    radius: i32,
) -> Result<(), String> {
    chart
        .draw_series(
            pts.iter()
                .map(|&(u, v, c)| Circle::new((u, v), radius, c.filled())),
        )
        .map_err(err)?;
    Ok(())
}

/// Widens the window along one axis so that a unit is as long on both axes.
fn equal_aspect<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    w: ((f64, f64), (f64, f64)),
) -> ((f64, f64), (f64, f64)) {
    let (pw, ph) = area.dim_in_pixel();
    // Pixels left for the plot after margins, label areas and caption.
    let pw = (pw as f64 - 2.0 * 14.0 - 72.0).max(10.0);
    let ph = (ph as f64 - 2.0 * 14.0 - 52.0 - 36.0).max(10.0);
    let ((u0, u1), (v0, v1)) = w;
    let (su, sv) = ((u1 - u0) / pw, (v1 - v0) / ph);
    if su > sv {
        let half = su * ph / 2.0;
        let c = (v0 + v1) / 2.0;
        ((u0, u1), (c - half, c + half))
    } else {
        let half = sv * pw / 2.0;
        let c = (u0 + u1) / 2.0;
        ((c - half, c + half), (v0, v1))
    }
}

/// The joint-space rectangle of limits with the samples inside it.
fn joint_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    js: &JointSpace,
    pts: &[(f64, f64, RGBColor)],
    radius: i32,
) -> Result<(), String> {
    let [(a0, a1), (b0, b1)] = js.ranges;
    let (ma, mb) = ((a1 - a0) * 0.06, (b1 - b0) * 0.06);
    let mut chart = panel_chart(
        area,
        "joint space: the rectangle of limits",
        ((a0 - ma, a1 + ma), (b0 - mb, b1 + mb)),
    )?;
    let (xt, yt) = (
        format!("{} (rad)", js.names[0]),
        format!("{} (rad)", js.names[1]),
    );
    draw_mesh(&mut chart, (&xt, &yt), GRID)?;
    draw_points(&mut chart, pts, radius)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(a0, b0), (a1, b0), (a1, b1), (a0, b1), (a0, b0)],
            BLACK.stroke_width(3),
        )))
        .map_err(err)?;
    Ok(())
}

/// The 3D view: points, the bounding box's edges, and its three labelled edges.
fn iso_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    world: &[[f64; 3]],
    pts: &[(f64, f64, RGBColor)],
    radius: i32,
) -> Result<(), String> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in world {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    if !lo[0].is_finite() {
        return Ok(());
    }
    let corner = |i: usize| {
        [
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    let corners: Vec<(f64, f64)> = (0..8).map(|i| View::Iso.project(corner(i))).collect();
    let window = equal_aspect(area, square_window(corners.iter().copied(), 0.1));
    let mut chart = panel_chart(area, "3D view (z up)", window)?;
    let edges: Vec<(usize, usize)> = (0..8)
        .flat_map(|i| {
            [1, 2, 4]
                .into_iter()
                .filter(move |&b| i & b == 0)
                .map(move |b| (i, i | b))
        })
        .collect();
    let grey = RGBColor(170, 170, 170);
    chart
        .draw_series(
            edges.iter().map(|&(a, b)| {
                PathElement::new(vec![corners[a], corners[b]], grey.stroke_width(1))
            }),
        )
        .map_err(err)?;
    // The camera looks from +x, −y, above: label the front-bottom edge (x),
    // the right-bottom edge (y) and the front-left vertical edge (z).
    let labelled = [
        (0usize, 1usize, 0usize, "x"),
        (1, 3, 1, "y"),
        (0, 4, 2, "z"),
    ];
    for &(a, b, _, _) in &labelled {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![corners[a], corners[b]],
                BLACK.stroke_width(2),
            )))
            .map_err(err)?;
    }
    draw_points(&mut chart, pts, radius)?;
    let style = (FONT, 20).into_font();
    let (du, dv) = (window.0 .1 - window.0 .0, window.1 .1 - window.1 .0);
    for (a, b, axis, name) in labelled {
        let mid = (
            (corners[a].0 + corners[b].0) / 2.0,
            (corners[a].1 + corners[b].1) / 2.0,
        );
        let text = format!("{name}: {} … {} m", tick(lo[axis]), tick(hi[axis]));
        let at = match name {
            "x" => (mid.0 - 0.22 * du, mid.1 - 0.02 * dv),
            "y" => (mid.0 + 0.02 * du, mid.1 - 0.02 * dv),
            _ => (mid.0 - 0.36 * du, mid.1),
        };
        chart
            .draw_series(std::iter::once(Text::new(text, at, style.clone())))
            .map_err(err)?;
    }
    Ok(())
}
