//! The one renderer of the CLI: workspace point clouds and robot skeletons,
//! as PNG or SVG, with plotters and the embedded DejaVu Sans font (no system
//! fonts needed).
//!
//! Everything is drawn on 2D charts: the three orthogonal projections XY, XZ
//! and YZ have labelled axes in metres and equal scales; the 3D view is an
//! oblique projection of our own (camera at azimuth −45°, elevation ~30°)
//! with its bounding box and labelled edges.

mod projection;
mod robot;
mod workspace;

pub use projection::View;
pub use robot::{draw_robot, JointKind, JointMark, Scene, Triad};
pub use workspace::{draw_workspace, Cloud, JointSpace, PlaneAxes};

use plotters::prelude::*;
use std::sync::Once;

/// The font family every text uses.
pub const FONT: &str = "sans-serif";
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers the embedded font with plotters (once per process).
pub fn init_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is compiled in and known to parse; a failure would only
        // drop the text, so it is not worth an error path.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES);
    });
}

/// Picture formats, from the file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// A PNG bitmap.
    Png,
    /// An SVG drawing.
    Svg,
}

impl ImageFormat {
    /// The format of `path` by its extension (`.png` or `.svg`).
    pub fn of(path: &str) -> Result<ImageFormat, String> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".png") {
            Ok(ImageFormat::Png)
        } else if lower.ends_with(".svg") {
            Ok(ImageFormat::Svg)
        } else {
            Err(format!(
                "picture '{path}': expected a .png or .svg file name"
            ))
        }
    }
}

/// Text for a picture (a title, a frame's name): control and layout
/// characters shown as `\u{HEX}` (XML 1.0 forbids most controls even
/// escaped; plotters escapes `& < > " '` itself).
pub fn label(text: &str) -> String {
    fwdkin::escape::terminal_text(text)
}

/// Fails with one clean line (`cannot write out/: is a directory`) when the
/// picture cannot be written to `path`, before any drawing: plotters would
/// report it only at the end, as a nested backend error.
pub fn check_writable(path: &str) -> Result<(), String> {
    if std::path::Path::new(path).is_dir() {
        return Err(format!("cannot write {path}: is a directory"));
    }
    std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map(drop)
        .map_err(|e| format!("cannot write {path}: {}", fwdkin::error::io_reason(&e)))
}

/// A drawing error as a command error.
pub fn err<E: std::fmt::Display>(e: E) -> String {
    format!("cannot draw the picture: {e}")
}

/// Runs `draw` on a PNG or SVG backend of `size` pixels writing `path`.
macro_rules! with_backend {
    ($path:expr, $size:expr, |$root:ident| $body:expr) => {{
        let path: &str = $path;
        $crate::render::check_writable(path)?;
        $crate::render::init_font();
        match $crate::render::ImageFormat::of(path)? {
            $crate::render::ImageFormat::Png => {
                let $root = plotters::prelude::BitMapBackend::new(path, $size).into_drawing_area();
                $body?;
                $root.present().map_err($crate::render::err)
            }
            $crate::render::ImageFormat::Svg => {
                // Drawn into memory and written once, checked: plotters' own
                // SVG file writer drops the error of its final flush.
                let mut svg = String::new();
                {
                    let $root = plotters::prelude::SVGBackend::with_string(&mut svg, $size)
                        .into_drawing_area();
                    $body?;
                    $root.present().map_err($crate::render::err)?;
                }
                $crate::common::write_file(path, svg.as_bytes())
            }
        }
    }};
}
pub(crate) use with_backend;

/// A 2D chart in world units (m or rad on both axes).
pub type Chart2d<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The grid with axis titles and short tick labels; `grid` = (light, bold)
/// line colours.
pub fn draw_mesh<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    (xt, yt): (&str, &str),
    grid: (RGBColor, RGBColor),
) -> Result<(), String> {
    chart
        .configure_mesh()
        .x_desc(xt)
        .y_desc(yt)
        .label_style((FONT, 18))
        .axis_desc_style((FONT, 20))
        .x_label_formatter(&|x| tick(*x))
        .y_label_formatter(&|y| tick(*y))
        .light_line_style(grid.0)
        .bold_line_style(grid.1)
        .draw()
        .map_err(err)
}

/// A viridis-like colour for `t` in `[0, 1]` (dark blue → green → yellow).
pub fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 6] = [
        (68.0, 1.0, 84.0),
        (65.0, 68.0, 135.0),
        (42.0, 120.0, 142.0),
        (34.0, 168.0, 132.0),
        (122.0, 209.0, 81.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A number for an axis label: few digits, no trailing zeros.
pub fn tick(x: f64) -> String {
    let s = format!("{x:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picture_format_comes_from_the_extension() {
        assert_eq!(ImageFormat::of("a/b.PNG"), Ok(ImageFormat::Png));
        assert_eq!(ImageFormat::of("w.svg"), Ok(ImageFormat::Svg));
        let e = ImageFormat::of("w.jpg").unwrap_err();
        assert_eq!(e, "picture 'w.jpg': expected a .png or .svg file name");
    }

    #[test]
    fn colour_map_runs_from_dark_blue_to_yellow() {
        assert_eq!(colour(0.0), RGBColor(68, 1, 84));
        assert_eq!(colour(1.0), RGBColor(253, 231, 37));
        assert_eq!(colour(-3.0), colour(0.0));
        assert_eq!(colour(f64::NAN), colour(0.0));
    }

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(0.5), "0.5");
        assert_eq!(tick(-0.0001), "0");
        assert_eq!(tick(2.0), "2");
        assert_eq!(tick(1.234567), "1.23");
    }
}
