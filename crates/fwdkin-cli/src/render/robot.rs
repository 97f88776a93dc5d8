//! The robot drawn at one configuration: links as a skeleton from joint
//! origin to joint origin, joints marked by type with their axes, every
//! frame as a red-green-blue triad (x, y, z) with its name.

use super::projection::{square_window, View};
use super::{err, with_backend, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// What a joint marker shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Revolute or continuous (or helical): a disc with its axis.
    Revolute,
    /// Prismatic: a square with its axis.
    Prismatic,
    /// Fixed (or any other): a small dot.
    Fixed,
}

/// One joint: where it is, its axis (unit, world), its kind.
#[derive(Clone, Debug)]
pub struct JointMark {
    /// Joint origin (world).
    pub position: [f64; 3],
    /// Unit axis (world).
    pub axis: [f64; 3],
    /// Marker kind.
    pub kind: JointKind,
}

/// A triad: a frame's origin, its axes (unit, world), and its name(s).
#[derive(Clone, Debug)]
pub struct Triad {
    /// Origin (world).
    pub origin: [f64; 3],
    /// x, y, z axes (world).
    pub axes: [[f64; 3]; 3],
    /// Names of the frames at this pose.
    pub label: String,
    /// Whether the label must be shown on a crowded tree (an end effector, the base).
    pub important: bool,
}

/// More triads than this and the picture thins them: shorter axes, a
/// smaller font, and labels only where they do not crowd each other.
const MANY_TRIADS: usize = 12;

/// Everything the robot picture shows.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Title.
    pub title: String,
    /// Rigid link segments.
    pub links: Vec<([f64; 3], [f64; 3])>,
    /// Prismatic travel (from the joint origin to the moved child).
    pub slides: Vec<([f64; 3], [f64; 3])>,
    /// Joints.
    pub joints: Vec<JointMark>,
    /// Frames.
    pub triads: Vec<Triad>,
}

/// Draws `scene` in `view` into `path` (.png or .svg).
pub fn draw_robot(path: &str, scene: &Scene, view: View) -> Result<(), String> {
    with_backend!(path, (1100, 1000), |root| draw(&root, scene, view))
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &Scene,
    view: View,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(err)?;
    let mut all: Vec<[f64; 3]> = scene.links.iter().flat_map(|&(a, b)| [a, b]).collect();
    all.extend(scene.slides.iter().flat_map(|&(a, b)| [a, b]));
    all.extend(scene.joints.iter().map(|j| j.position));
    all.extend(scene.triads.iter().map(|t| t.origin));
    let (lo, hi) = bounds(&all);
    let span = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max).max(0.2);
    let many = scene.triads.len() > MANY_TRIADS;
    let len = if many { 0.05 } else { 0.12 } * span;
    // Include the triads' tips in the window.
    for t in &scene.triads {
        for ax in t.axes {
            all.push(add(t.origin, ax, len));
        }
    }
    let window = square_window(all.iter().map(|&p| view.project(p)), 0.12);
    let (xt, yt) = view.axis_titles();
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("{} — {}", super::label(&scene.title), view.title()),
            (FONT, 28),
        )
        .margin(18)
        .margin_bottom(64)
        .x_label_area_size(if view == View::Iso { 0 } else { 52 })
        .y_label_area_size(if view == View::Iso { 0 } else { 72 })
        .build_cartesian_2d(window.0 .0..window.0 .1, window.1 .0..window.1 .1)
        .map_err(err)?;
    if view != View::Iso {
        super::draw_mesh(
            &mut chart,
            (xt, yt),
            (RGBColor(240, 240, 240), RGBColor(220, 220, 220)),
        )?;
    }
    let p = |x: [f64; 3]| view.project(x);
    let link_style = RGBColor(70, 70, 80).stroke_width(7);
    chart
        .draw_series(
            scene
                .links
                .iter()
                .map(|&(a, b)| PathElement::new(vec![p(a), p(b)], link_style)),
        )
        .map_err(err)?;
    let slide = RGBColor(140, 60, 170);
    chart
        .draw_series(
            scene
                .slides
                .iter()
                .map(|&(a, b)| PathElement::new(vec![p(a), p(b)], slide.stroke_width(11))),
        )
        .map_err(err)?;
    let orange = RGBColor(235, 130, 20);
    for j in &scene.joints {
        let (a, b) = (
            add(j.position, j.axis, -0.5 * len),
            add(j.position, j.axis, 0.5 * len),
        );
        let c = p(j.position);
        match j.kind {
            JointKind::Revolute => {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![p(a), p(b)],
                        orange.stroke_width(3),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Circle::new(c, 11, orange.filled())))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Circle::new(c, 11, BLACK.stroke_width(2))))
                    .map_err(err)?;
            }
            JointKind::Prismatic => {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![p(a), p(b)],
                        slide.stroke_width(3),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(c)
                            + Rectangle::new([(-10, -10), (10, 10)], slide.filled()),
                    ))
                    .map_err(err)?;
            }
            JointKind::Fixed => {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        c,
                        5,
                        RGBColor(120, 120, 120).filled(),
                    )))
                    .map_err(err)?;
            }
        }
    }
    let rgb = [
        RGBColor(220, 30, 30),
        RGBColor(20, 160, 40),
        RGBColor(30, 70, 230),
    ];
    let label = (FONT, if many { 13 } else { 18 }).into_font();
    // Which triads get a label: the important ones first; on a crowded tree
    // only where no other label is within 6% of the window, and only the
    // labelled triads are drawn, so the picture stays readable.
    let width = window.0 .1 - window.0 .0;
    let mut order: Vec<&Triad> = scene.triads.iter().collect();
    order.sort_by_key(|t| !t.important);
    let mut shown: Vec<(&Triad, i32)> = Vec::new();
    for t in order {
        let at = p(t.origin);
        let near = |tol: f64| {
            shown
                .iter()
                .filter(|(l, _)| {
                    let l = p(l.origin);
                    (l.0 - at.0).abs() < tol && (l.1 - at.1).abs() < tol
                })
                .count()
        };
        if many && near(0.06 * width) > 0 {
            continue;
        }
        // Frames at one origin but turned differently: stack their names.
        let below = near(1e-6 * width) as i32;
        shown.push((t, below));
    }
    let drawn: Vec<&Triad> = if many {
        shown.iter().map(|(t, _)| *t).collect()
    } else {
        scene.triads.iter().collect()
    };
    for t in drawn {
        // Draw the axis pointing away from the viewer first.
        let mut order = [0, 1, 2];
        order.sort_by(|&a, &b| view.depth(t.axes[a]).total_cmp(&view.depth(t.axes[b])));
        for k in order {
            let tip = add(t.origin, t.axes[k], len);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![p(t.origin), p(tip)],
                    rgb[k].stroke_width(if many { 2 } else { 3 }),
                )))
                .map_err(err)?;
        }
    }
    for (t, below) in shown {
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(p(t.origin))
                    + Text::new(super::label(&t.label), (8, 6 + 20 * below), label.clone()),
            ))
            .map_err(err)?;
    }
    legend(root, view)?;
    Ok(())
}

/// A key in the lower left: marker meanings, and for the 3D view the world axes.
fn legend<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, view: View) -> Result<(), String> {
    let (_, h) = root.dim_in_pixel();
    let y = h as i32 - 24;
    let style = (FONT, 18).into_font();
    let orange = RGBColor(235, 130, 20);
    let slide = RGBColor(140, 60, 170);
    root.draw(&Circle::new((30, y), 9, orange.filled()))
        .map_err(err)?;
    root.draw(&Text::new("revolute", (45, y - 9), style.clone()))
        .map_err(err)?;
    root.draw(&Rectangle::new(
        [(140, y - 9), (158, y + 9)],
        slide.filled(),
    ))
    .map_err(err)?;
    root.draw(&Text::new("prismatic", (166, y - 9), style.clone()))
        .map_err(err)?;
    root.draw(&Text::new(
        "frames: x red, y green, z blue",
        (275, y - 9),
        style.clone(),
    ))
    .map_err(err)?;
    if view == View::Iso {
        let o = (1000i32, h as i32 - 60);
        let rgb = [
            RGBColor(220, 30, 30),
            RGBColor(20, 160, 40),
            RGBColor(30, 70, 230),
        ];
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            let mut e = [0.0; 3];
            e[k] = 1.0;
            let (u, v) = view.project(e);
            let tip = (o.0 + (u * 50.0) as i32, o.1 - (v * 50.0) as i32);
            root.draw(&PathElement::new(vec![o, tip], rgb[k].stroke_width(3)))
                .map_err(err)?;
            root.draw(&Text::new(*name, (tip.0 + 3, tip.1 - 10), style.clone()))
                .map_err(err)?;
        }
    }
    Ok(())
}

fn add(a: [f64; 3], d: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]]
}

fn bounds(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [0.0f64; 3];
    let mut hi = [0.0f64; 3];
    for p in points {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    (lo, hi)
}
