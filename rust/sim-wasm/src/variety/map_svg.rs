//! The map as an SVG picture (README figures, `npm run map -- --svg`): one
//! square per cell of the first two axes, coloured by its elite's fitness
//! (dark: the first batch's lowest, bright: the map's best), a white ring on
//! cells whose elite is solved; a third axis, if any, is folded in by
//! showing the fittest elite over it. Plain text, no dependencies.

use super::archive::Archive;
use std::fmt::Write as _;

const CELL_PX: f64 = 28.0;
const MARGIN_PX: f64 = 56.0;

/// The SVG text of `archive`, fitness counted above `floor`, titled `title`.
pub fn map_svg(archive: &Archive, floor: f64, title: &str) -> String {
    let spec = archive.spec();
    let (ax, ay) = (&spec.axes[0], &spec.axes[1]);
    let mut best: Vec<Option<(f64, bool)>> = vec![None; ax.bins * ay.bins];
    for (cell, e) in archive.cells().iter().enumerate() {
        let Some(e) = e else { continue };
        let bins = spec.bins_of(cell);
        let slot = &mut best[bins[0] * ay.bins + bins[1]];
        if slot.is_none_or(|(f, _)| e.fitness > f) {
            *slot = Some((e.fitness, e.solved()));
        }
    }
    let top = best.iter().flatten().map(|(f, _)| *f).fold(floor, f64::max);
    let legend = format!("colour: fitness (dark {floor:.2}, bright {top:.2}); ring: solved");
    // Wide enough for the grid, the title and the legend (sans-serif glyphs
    // average about 0.6 of the font size), so no text is cut off.
    let text_w = |chars: usize, font_px: f64| MARGIN_PX + 0.6 * font_px * chars as f64 + 8.0;
    let (w, h) = (
        (MARGIN_PX * 1.5 + CELL_PX * ax.bins as f64)
            .max(text_w(title.chars().count(), 13.0))
            .max(text_w(legend.chars().count(), 11.0))
            .ceil(),
        MARGIN_PX * 2.0 + CELL_PX * ay.bins as f64,
    );
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r##"<rect width="{w}" height="{h}" fill="#111"/>"##);
    let _ = writeln!(
        s,
        r##"<text x="{}" y="18" fill="#eee" font-size="13">{}</text>"##,
        MARGIN_PX,
        escape(title)
    );
    for bx in 0..ax.bins {
        for by in 0..ay.bins {
            let x = MARGIN_PX + CELL_PX * bx as f64;
            let y = MARGIN_PX * 0.6 + CELL_PX * (ay.bins - 1 - by) as f64;
            match best[bx * ay.bins + by] {
                None => {
                    let _ = writeln!(
                        s,
                        r##"<rect x="{x}" y="{y}" width="{c}" height="{c}" fill="#222" stroke="#111"/>"##,
                        c = CELL_PX
                    );
                }
                Some((f, solved)) => {
                    let t = if top > floor {
                        ((f - floor) / (top - floor)).clamp(0.0, 1.0)
                    } else {
                        1.0
                    };
                    let _ = writeln!(
                        s,
                        r##"<rect x="{x}" y="{y}" width="{c}" height="{c}" fill="{}" stroke="#111"><title>{f:.3}</title></rect>"##,
                        colour(t),
                        c = CELL_PX
                    );
                    if solved {
                        let _ = writeln!(
                            s,
                            r##"<circle cx="{}" cy="{}" r="{}" fill="none" stroke="#fff" stroke-width="2"/>"##,
                            x + CELL_PX / 2.0,
                            y + CELL_PX / 2.0,
                            CELL_PX * 0.3
                        );
                    }
                }
            }
        }
    }
    let base = MARGIN_PX * 0.6 + CELL_PX * ay.bins as f64;
    let _ = writeln!(
        s,
        r##"<text x="{}" y="{}" fill="#ccc">{} {} … {}</text>"##,
        MARGIN_PX,
        base + 18.0,
        escape(&ax.name),
        ax.min,
        ax.max
    );
    let _ = writeln!(
        s,
        r##"<text x="14" y="{}" fill="#ccc" transform="rotate(-90 14 {})">{} {} … {}</text>"##,
        base,
        base,
        escape(&ay.name),
        ay.min,
        ay.max
    );
    let _ = writeln!(
        s,
        r##"<text x="{}" y="{}" fill="#999">{legend}</text>"##,
        MARGIN_PX,
        base + 36.0
    );
    s.push_str("</svg>\n");
    s
}

/// A dark-blue → teal → yellow ramp at `t` (0…1), as `#rrggbb`.
fn colour(t: f64) -> String {
    let stops = [
        (0.0, [40.0, 30.0, 90.0]),
        (0.5, [30.0, 150.0, 140.0]),
        (1.0, [250.0, 230.0, 60.0]),
    ];
    let (i, f) = if t <= 0.5 {
        (0, t / 0.5)
    } else {
        (1, (t - 0.5) / 0.5)
    };
    let (a, b) = (stops[i].1, stops[i + 1].1);
    let c: Vec<u8> = (0..3)
        .map(|k| (a[k] + (b[k] - a[k]) * f).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
