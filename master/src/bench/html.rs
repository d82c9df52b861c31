//! `report.html`: the report as one self-contained page (no network, no script): the
//! leaderboard, the indicators side by side, and per scenario the gait cycle against the
//! intention and the interaction torque, as SVG figures embedded as `data:` images.

use super::indicators;
use super::output::{self, HEADLINE};
use super::runner::{Outcome, Plan, Run};
use super::suite::Suite;
use exo_conventions::JOINTS;
use std::fmt::Write as _;

const W: f64 = 520.0;
const H: f64 = 260.0;
const PAD: f64 = 44.0;
const COLORS: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// An `<img>` of an SVG document, base64-encoded in a `data:` URI.
fn img(svg: &str, alt: &str) -> String {
    format!(
        "<img alt=\"{}\" src=\"data:image/svg+xml;base64,{}\">",
        esc(alt),
        base64(svg.as_bytes())
    )
}

fn base64(data: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(data.len().div_ceil(3) * 4);
    for c in data.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for (k, shift) in [18, 12, 6, 0].iter().enumerate() {
            out.push(if k <= c.len() { T[(n >> shift & 63) as usize] as char } else { '=' });
        }
    }
    out
}

/// The frame of a figure: title, axes from (x0, y0) to (x1, y1) mapped onto the plot area;
/// returns the SVG opening and the mapping.
fn frame(
    title: &str,
    x: [f64; 2],
    y: [f64; 2],
    ylabel: &str,
) -> (String, impl Fn(f64, f64) -> (f64, f64)) {
    let (sx, sy) =
        ((W - 1.5 * PAD) / (x[1] - x[0]).max(1e-12), (H - 2.0 * PAD) / (y[1] - y[0]).max(1e-12));
    let map = move |a: f64, b: f64| (PAD + (a - x[0]) * sx, H - PAD - (b - y[0]) * sy);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" font-family=\"sans-serif\" font-size=\"11\">\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/><text x=\"{}\" y=\"16\" text-anchor=\"middle\" font-size=\"13\">{}</text>\
         <line x1=\"{PAD}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/><line x1=\"{PAD}\" y1=\"{PAD}\" x2=\"{PAD}\" y2=\"{}\" stroke=\"black\"/>\
         <text x=\"12\" y=\"{}\" transform=\"rotate(-90 12 {})\" text-anchor=\"middle\">{}</text>",
        W / 2.0, esc(title), H - PAD, W - PAD / 2.0, H - PAD, H - PAD, H / 2.0, H / 2.0, esc(ylabel)
    );
    for k in 0..=4 {
        let v = y[0] + (y[1] - y[0]) * k as f64 / 4.0;
        let (_, py) = map(x[0], v);
        let _ = write!(
            s,
            "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            PAD - 4.0,
            py + 4.0,
            short(v)
        );
    }
    (s, map)
}

fn short(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else if v.abs() >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

fn bounds(values: impl Iterator<Item = f64>) -> [f64; 2] {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if lo.is_finite() {
        [lo, if hi > lo { hi } else { lo + 1.0 }]
    } else {
        [0.0, 1.0]
    }
}

/// A line plot over the gait cycle (percent); each series with the color of its controller's
/// index (`None`: dashed black, the intention).
fn lines(title: &str, ylabel: &str, series: &[(String, Vec<f64>, Option<usize>)]) -> String {
    let y = bounds(series.iter().flat_map(|s| s.1.iter().copied()));
    let (mut s, map) = frame(title, [0.0, 100.0], y, ylabel);
    for (i, (name, v, who)) in series.iter().enumerate() {
        let pts: Vec<String> = v
            .iter()
            .enumerate()
            .map(|(b, &q)| {
                let (px, py) = map(100.0 * b as f64 / v.len() as f64, q);
                format!("{px:.1},{py:.1}")
            })
            .collect();
        let (color, dash) = match who {
            None => ("black", " stroke-dasharray=\"5,3\""),
            Some(k) => (COLORS[k % 10], ""),
        };
        let _ = write!(
            s,
            "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"1.5\"{dash} points=\"{}\"/>",
            pts.join(" ")
        );
        let _ = write!(
            s,
            "<text x=\"{}\" y=\"{}\" fill=\"{color}\">{}</text>",
            W - 150.0,
            PAD + 12.0 * i as f64,
            esc(name)
        );
    }
    s + "<text x=\"280\" y=\"252\" text-anchor=\"middle\">gait cycle (%)</text></svg>"
}

/// A bar chart, one bar per label (a missing value draws no bar and says so).
fn bars(title: &str, ylabel: &str, items: &[(String, Option<f64>)]) -> String {
    let y = bounds(items.iter().filter_map(|i| i.1).chain([0.0]));
    let (mut s, map) = frame(title, [0.0, items.len() as f64], y, ylabel);
    for (i, (label, v)) in items.iter().enumerate() {
        let (x0, base) = map(i as f64 + 0.15, 0f64.max(y[0]));
        let (xc, yl) = (map(i as f64 + 0.5, 0.0).0, H - PAD + 12.0);
        let _ = write!(
            s,
            "<text x=\"{xc:.1}\" y=\"{yl}\" text-anchor=\"end\" font-size=\"10\" \
             transform=\"rotate(-25 {xc:.1} {yl})\">{}</text>",
            esc(label)
        );
        match v {
            Some(v) => {
                let (x1, top) = map(i as f64 + 0.85, *v);
                let (yt, h) = (top.min(base), (top - base).abs());
                let _ = write!(s, "<rect x=\"{x0:.1}\" y=\"{yt:.1}\" width=\"{:.1}\" height=\"{h:.1}\" fill=\"{}\"/>", x1 - x0, COLORS[i % 10]);
            }
            None => {
                let _ = write!(s, "<text x=\"{x0:.1}\" y=\"{:.1}\">n/a</text>", base - 4.0);
            }
        }
    }
    s + "</svg>"
}

/// The first successful run of `controller` in `scenario`.
fn first_ok<'a>(plan: &Plan, outcomes: &'a [Outcome], ci: usize, si: usize) -> Option<&'a Outcome> {
    let mut runs = plan.runs.iter().zip(outcomes);
    runs.find(|(r, o): &(&Run, &Outcome)| {
        r.controller == ci && r.scenario == si && o.error.is_none()
    })
    .map(|x| x.1)
}

/// The mean of indicator `name` over controller `ci`'s successful runs.
fn mean_of(plan: &Plan, outcomes: &[Outcome], ci: usize, name: &str) -> Option<f64> {
    let k = indicators::names().iter().position(|n| n == name)?;
    let v: Vec<f64> = plan
        .runs
        .iter()
        .zip(outcomes)
        .filter(|(r, o)| r.controller == ci && o.error.is_none())
        .filter_map(|(_, o)| o.scores.values[k])
        .collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Per scenario: the right hip and knee cycles of each controller against the intention, and
/// the RMS interaction torque of each controller.
fn scenario_section(suite: &Suite, plan: &Plan, outcomes: &[Outcome], si: usize) -> String {
    let s = &suite.scenarios[si];
    let mut o =
        format!("<h2 id=\"{}\">{}</h2><p>{}</p>", esc(&s.name), esc(&s.name), esc(&s.description));
    for j in [0, 1] {
        let runs = suite.controllers.iter().enumerate().filter_map(|(ci, c)| {
            Some((ci, c, first_ok(plan, outcomes, ci, si)?.cycles.as_ref()?))
        });
        let runs: Vec<_> = runs.collect();
        let Some((_, _, first)) = runs.first() else { continue };
        let deg = |v: &Vec<f64>| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
        let mut series = vec![("intended".to_string(), deg(&first.reference[j]), None)];
        series.extend(
            runs.iter().map(|(ci, c, cy)| (c.name.clone(), deg(&cy.measured[j]), Some(*ci))),
        );
        o += &img(
            &lines(&format!("{}: {} over the gait cycle", s.name, JOINTS[j]), "deg", &series),
            &format!("{} {}", s.name, JOINTS[j]),
        );
    }
    let names = indicators::names();
    let k = names.iter().position(|n| n == "rms_tau_int").unwrap_or(0);
    let items: Vec<(String, Option<f64>)> = suite
        .controllers
        .iter()
        .enumerate()
        .map(|(ci, c)| {
            (c.name.clone(), first_ok(plan, outcomes, ci, si).and_then(|o| o.scores.values[k]))
        })
        .collect();
    o + &img(
        &bars(&format!("{}: total RMS τ_int", s.name), "N·m", &items),
        &format!("{} tau_int", s.name),
    )
}

/// `report.html`.
pub fn report_html(suite: &Suite, plan: &Plan, outcomes: &[Outcome]) -> String {
    let md_table = output::leaderboard(suite, plan, outcomes);
    let mut o = format!(
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Benchmark {}</title>\
         <style>body{{font-family:sans-serif;margin:2em;max-width:1100px}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:2px 6px;text-align:right}}img{{margin:4px}}.wide{{overflow-x:auto;font-size:12px}}</style></head><body>\
         <h1>Benchmark <code>{}</code></h1><p>{} runs. Indicators and their definitions: docs/benchmark.md.</p><h2>Leaderboard</h2><div class=\"wide\">{}</div>",
        esc(&suite.name), esc(&suite.name), outcomes.len(), md_to_html(&md_table)
    );
    o += "<h2>The indicators side by side</h2>";
    for (name, unit, _) in HEADLINE {
        let items: Vec<(String, Option<f64>)> = suite
            .controllers
            .iter()
            .enumerate()
            .map(|(ci, c)| (c.name.clone(), mean_of(plan, outcomes, ci, name)))
            .collect();
        o += &img(&bars(name, unit, &items), name);
    }
    for si in 0..suite.scenarios.len() {
        o += &scenario_section(suite, plan, outcomes, si);
    }
    o + "</body></html>\n"
}

/// A Markdown table (header, separator, rows) as an HTML table.
fn md_to_html(md: &str) -> String {
    let mut o = String::from("<table>");
    for (i, line) in md.lines().enumerate().filter(|(i, _)| *i != 1) {
        let tag = if i == 0 { "th" } else { "td" };
        let cells: Vec<String> = line
            .trim_matches('|')
            .split('|')
            .map(|c| format!("<{tag}>{}</{tag}>", esc(c.trim())))
            .collect();
        let _ = write!(o, "<tr>{}</tr>", cells.concat());
    }
    o + "</table>"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_of_known_texts() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"<svg/>"), "PHN2Zy8+");
    }

    #[test]
    fn figures_are_svg_with_one_mark_per_item() {
        let b = bars("t", "N·m", &[("a".into(), Some(2.0)), ("b".into(), None)]);
        assert!(b.starts_with("<svg") && b.ends_with("</svg>"));
        assert_eq!(b.matches("<rect").count(), 2, "the background and one bar");
        assert!(b.contains("n/a"));
        let l = lines(
            "t",
            "deg",
            &[("intended".into(), vec![0.0, 1.0], None), ("x".into(), vec![1.0, 0.0], Some(0))],
        );
        assert_eq!(l.matches("<polyline").count(), 2);
        assert_eq!(
            md_to_html("| a | b |\n|---|---|\n| 1 | 2 |\n"),
            "<table><tr><th>a</th><th>b</th></tr><tr><td>1</td><td>2</td></tr></table>"
        );
    }
}
