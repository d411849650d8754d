//! `--plot out.png|out.svg`: the recorded series against time, one panel per unit.

use std::path::Path;

use plotters::prelude::*;

use tern_master::observer::{Column, Observer, ObserverError};
use tern_master::time::Ticks;

/// Fonts tried for axis labels, in order; without any, the plot has no text.
const FONT_PATHS: [&str; 4] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/Library/Fonts/Arial.ttf",
];

fn register_font() -> bool {
    static DONE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *DONE.get_or_init(|| {
        for p in FONT_PATHS {
            if let Ok(bytes) = std::fs::read(p) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return true;
                }
            }
        }
        false
    })
}

/// Collects the series to plot while the run goes on.
#[derive(Debug, Default)]
pub struct PlotCollector {
    /// One entry per panel: the patterns of the series drawn in it (comma-separated on
    /// the command line). Empty: every recorded output, one panel per unit.
    panels: Vec<Vec<String>>,
    /// Indices into the recorded columns, their columns, and their panel.
    pub picked: Vec<(usize, Column, usize)>,
    /// Times [s].
    pub times: Vec<f64>,
    /// `series[k]` belongs to `picked[k]`.
    pub series: Vec<Vec<f64>>,
}

const MAX_SERIES: usize = 24;

impl PlotCollector {
    /// One panel per entry of `panels`, each a comma-separated list of patterns; with no
    /// panels, all recorded outputs grouped by unit.
    pub fn new(panels: Vec<String>) -> Self {
        let panels = panels
            .iter()
            .map(|p| {
                p.split(',')
                    .map(|s| s.trim().to_owned())
                    .filter(|s| !s.is_empty())
                    .collect()
            })
            .collect();
        PlotCollector {
            panels,
            ..Default::default()
        }
    }
}

impl Observer for PlotCollector {
    fn start(&mut self, columns: &[Column]) -> Result<(), ObserverError> {
        use tern_master::slave::{Causality, VariableType};
        let mut units: Vec<String> = Vec::new();
        for (i, c) in columns.iter().enumerate() {
            if c.variable_type != VariableType::Real || self.picked.len() >= MAX_SERIES {
                continue;
            }
            let panel = if self.panels.is_empty() {
                if c.causality != Causality::Output {
                    continue;
                }
                let u = c.unit.clone().unwrap_or_else(|| "1".into());
                match units.iter().position(|x| *x == u) {
                    Some(k) => k,
                    None => {
                        units.push(u);
                        units.len() - 1
                    }
                }
            } else {
                match self
                    .panels
                    .iter()
                    .position(|ps| ps.iter().any(|p| tern_master::observer::glob_match(p, &c.name)))
                {
                    Some(k) => k,
                    None => continue,
                }
            };
            self.picked.push((i, c.clone(), panel));
        }
        self.series = vec![Vec::new(); self.picked.len()];
        Ok(())
    }
    fn row(&mut self, time: Ticks, values: &[f64]) -> Result<(), ObserverError> {
        self.times.push(time.as_secs_f64());
        for (k, (i, _, _)) in self.picked.iter().enumerate() {
            self.series[k].push(values[*i]);
        }
        Ok(())
    }
    fn finish(&mut self, _error: Option<&str>) -> Result<(), ObserverError> {
        Ok(())
    }
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    if hi - lo < 1e-12 * (1.0 + lo.abs()) {
        return (lo - 1.0, hi + 1.0);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Draws the collected series into `path` (`.png` or `.svg`), one panel per unit, with a
/// title. Returns an error message naming the file.
pub fn draw(c: &PlotCollector, path: &Path, title: &str) -> Result<(), String> {
    if c.picked.is_empty() {
        return Err(format!(
            "{}: nothing to plot (no recorded Real variable matches the plot patterns)",
            path.display()
        ));
    }
    let text = register_font();
    // Panel labels: the units of the series in each panel.
    let n_panels = c.picked.iter().map(|p| p.2 + 1).max().unwrap_or(1);
    let mut units: Vec<String> = vec![String::new(); n_panels];
    for (_, col, panel) in &c.picked {
        let u = col.unit.clone().unwrap_or_else(|| "1".into());
        if !units[*panel].split(", ").any(|x| x == u) {
            if !units[*panel].is_empty() {
                units[*panel].push_str(", ");
            }
            units[*panel].push_str(&u);
        }
    }
    let h = 260 * units.len() as u32 + 60;
    let size = (1100, h.max(400));
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let res = match ext.as_str() {
        "svg" => draw_on(SVGBackend::new(path, size).into_drawing_area(), c, &units, title, text),
        "png" => draw_on(
            BitMapBackend::new(path, size).into_drawing_area(),
            c,
            &units,
            title,
            text,
        ),
        _ => return Err(format!("{}: plot files must end in .png or .svg", path.display())),
    };
    res.map_err(|e| format!("{}: {e}", path.display()))
}

fn draw_on<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    c: &PlotCollector,
    units: &[String],
    title: &str,
    text: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: &dyn std::fmt::Display| x.to_string();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let root = if text {
        root.titled(title, ("sans-serif", 22)).map_err(|x| e(&x))?
    } else {
        root
    };
    let panels = root.split_evenly((units.len(), 1));
    let (t0, t1) = range(c.times.iter().copied());
    let t1 = if c.times.len() > 1 {
        c.times[c.times.len() - 1]
    } else {
        t1
    };
    let t0 = c.times.first().copied().unwrap_or(t0);
    let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
    for (index, (panel, unit)) in panels.iter().zip(units).enumerate() {
        let members: Vec<usize> = (0..c.picked.len()).filter(|&k| c.picked[k].2 == index).collect();
        let (y0, y1) = range(members.iter().flat_map(|&k| c.series[k].iter().copied()));
        let mut b = ChartBuilder::on(panel);
        b.margin(8);
        if text {
            b.x_label_area_size(32).y_label_area_size(70);
        }
        let mut chart = b.build_cartesian_2d(t0..t1, y0..y1).map_err(|x| e(&x))?;
        let mut mesh = chart.configure_mesh();
        mesh.light_line_style(RGBColor(235, 235, 235));
        if text {
            mesh.x_desc("time [s]").y_desc(format!("[{unit}]"));
        } else {
            mesh.disable_x_axis().disable_y_axis();
        }
        mesh.draw().map_err(|x| e(&x))?;
        for &k in &members {
            let color = Palette99::pick(k).to_rgba();
            let pts = c
                .times
                .iter()
                .copied()
                .zip(c.series[k].iter().copied())
                .filter(|(_, y)| y.is_finite());
            let s = chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(|x| e(&x))?;
            if text {
                let name = c.picked[k].1.name.clone();
                s.label(name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
            }
        }
        if text {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK.mix(0.3))
                .position(SeriesLabelPosition::UpperRight)
                .label_font(("sans-serif", 14))
                .draw()
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))
}

/// A fleet result (CSV of `tern run`) as two panels: the trajectories `auv<i>.p[1..2]` in the
/// horizontal plane (east to the right, north up) and the path-parameter disagreement
/// `max_i,j |ctrl<i>.varpi - ctrl<j>.varpi|` against time. PNG or SVG by the extension.
pub fn draw_fleet(csv: &Path, out: &Path) -> Result<(), String> {
    let table = tern_master::input_table::InputTable::read(csv)?;
    let col = |name: &str| table.names.iter().position(|n| n == name);
    let mut tracks: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    let mut varpi: Vec<usize> = Vec::new();
    for i in 1.. {
        let (Some(n), Some(e)) = (col(&format!("auv{i}.p[1]")), col(&format!("auv{i}.p[2]"))) else {
            break;
        };
        tracks.push((format!("auv{i}"), table.rows.iter().map(|r| (r[e], r[n])).collect()));
        if let Some(v) = col(&format!("ctrl{i}.varpi")) {
            varpi.push(v);
        }
    }
    if tracks.is_empty() {
        return Err(format!(
            "{}: no auv1.p[1], auv1.p[2] columns (record 'auv*.p[*]')",
            csv.display()
        ));
    }
    let spread: Vec<(f64, f64)> = table
        .times
        .iter()
        .zip(&table.rows)
        .map(|(t, r)| {
            let (lo, hi) = varpi.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
                (lo.min(r[k]), hi.max(r[k]))
            });
            (*t, if varpi.is_empty() { 0.0 } else { hi - lo })
        })
        .collect();
    let text = register_font();
    let size = (1100, 1000);
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let r = match ext.as_str() {
        "svg" => fleet_on(SVGBackend::new(out, size).into_drawing_area(), &tracks, &spread, text),
        "png" => fleet_on(
            BitMapBackend::new(out, size).into_drawing_area(),
            &tracks,
            &spread,
            text,
        ),
        _ => return Err(format!("{}: plot files must end in .png or .svg", out.display())),
    };
    r.map_err(|e| format!("{}: {e}", out.display()))
}

fn fleet_on<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    tracks: &[(String, Vec<(f64, f64)>)],
    spread: &[(f64, f64)],
    text: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: &dyn std::fmt::Display| x.to_string();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (top, bottom) = root.split_vertically(650);
    let (x0, x1) = range(tracks.iter().flat_map(|t| t.1.iter().map(|p| p.0)));
    let (y0, y1) = range(tracks.iter().flat_map(|t| t.1.iter().map(|p| p.1)));
    let panels: [(&DrawingArea<DB, plotters::coord::Shift>, &str); 2] = [(&top, "trajectories"), (&bottom, "spread")];
    for (area, what) in panels {
        let mut b = ChartBuilder::on(area);
        b.margin(10);
        if text {
            b.x_label_area_size(34).y_label_area_size(60).caption(
                if what == "trajectories" {
                    "fleet trajectories (horizontal plane)"
                } else {
                    "path-parameter disagreement max |varpi_i - varpi_j|"
                },
                ("sans-serif", 18),
            );
        }
        if what == "trajectories" {
            let mut chart = b.build_cartesian_2d(x0..x1, y0..y1).map_err(|x| e(&x))?;
            let mut mesh = chart.configure_mesh();
            if text {
                mesh.x_desc("east [m]").y_desc("north [m]");
            }
            mesh.draw().map_err(|x| e(&x))?;
            for (k, (name, pts)) in tracks.iter().enumerate() {
                let color = Palette99::pick(k).to_rgba();
                let s = chart
                    .draw_series(LineSeries::new(
                        pts.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()),
                        color.stroke_width(2),
                    ))
                    .map_err(|x| e(&x))?;
                if text && tracks.len() <= MAX_SERIES {
                    s.label(name.clone())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
                }
            }
            if text && tracks.len() <= MAX_SERIES {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK.mix(0.3))
                    .label_font(("sans-serif", 13))
                    .draw()
                    .map_err(|x| e(&x))?;
            }
        } else {
            let (t0, t1) = range(spread.iter().map(|p| p.0));
            let (s0, s1) = range(spread.iter().map(|p| p.1));
            let mut chart = b.build_cartesian_2d(t0..t1, s0.min(0.0)..s1).map_err(|x| e(&x))?;
            let mut mesh = chart.configure_mesh();
            if text {
                mesh.x_desc("time [s]").y_desc("[path units]");
            }
            mesh.draw().map_err(|x| e(&x))?;
            chart
                .draw_series(LineSeries::new(spread.iter().copied(), BLUE.stroke_width(2)))
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))
}
