//! The response plots of a study: HIC15 against the x factor (a padding
//! scale) with one line per speed and the 1000/700 limits, femur and tibia
//! against the same, and a HIC15 heat map when two factors besides speed
//! vary (one panel per speed) or when exactly two vary.

use super::plan::Run;
use super::response::{layout, number, Layout, Response, FEMUR, HIC15, TIBIA};
use super::spec::{Design, Levels, Spec};
use super::table::Results;
use crate::report::{self, HeatMap, Plot};
use std::path::Path;

/// x-axis label of factor `f`: `frame scale (-)`, `speed (km/h)`.
fn axis(spec: &Spec, f: usize) -> String {
    let f = &spec.factors[f];
    match f.unit {
        "" => format!("{} (-)", f.name),
        u => format!("{} ({u})", f.name),
    }
}

fn response_plot(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    layout: &Layout,
    r: &Response,
) -> Plot {
    let criteria = results.criteria();
    let x = &spec.factors[layout.x];
    let mut p = Plot::new(
        &format!("{}: {} against {}", spec.base.kind(), r.title, x.name),
        &axis(spec, layout.x),
        r.axis,
    );
    for line in &layout.lines {
        let xs: Vec<f64> = line
            .runs
            .iter()
            .map(|&i| number(&plan[i], layout.x))
            .collect();
        let ys: Vec<f64> = line
            .runs
            .iter()
            .map(|&i| r.value(results, &criteria, i).unwrap_or(f64::NAN))
            .collect();
        p = p.series(&line.label, &xs, &ys);
    }
    r.limits.iter().fold(p, |p, (y, label)| p.limit(label, *y))
}

/// Writes hic15.png, femur_tibia.png and (when it applies) hic15_map.png
/// into `out`; returns what was written or why a plot was left out.
pub fn write(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    out: &Path,
) -> Result<Vec<String>, String> {
    let Some(layout) = layout(spec, plan) else {
        return Ok(vec!["plots: none (no numeric factor varies)".into()]);
    };
    let mut notes = Vec::new();
    let mut put = |name: &str, r: Result<Vec<u8>, report::ReportError>| match r {
        Ok(_) => notes.push(format!("plot: {}", out.join(name).display())),
        Err(e) => notes.push(format!("plot {name} left out: {e}")),
    };
    let hic = response_plot(spec, plan, results, &layout, &HIC15);
    put("hic15.png", report::write_png(&out.join("hic15.png"), &hic));
    let legs = [FEMUR, TIBIA].map(|r| response_plot(spec, plan, results, &layout, &r));
    put(
        "femur_tibia.png",
        report::write_grid_png(&out.join("femur_tibia.png"), &legs, 1),
    );
    match heat_maps(spec, plan, results, &layout) {
        Some(maps) => put(
            "hic15_map.png",
            report::write_heatmap_png(&out.join("hic15_map.png"), &maps, 1),
        ),
        None => notes.push(
            "heat map: none (it needs a factorial study varying two factors, besides speed)".into(),
        ),
    }
    Ok(notes)
}

/// HIC15 over the x factor and the one other varied factor (besides
/// speed), a panel per speed; or over the only two varied factors.
fn heat_maps(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    layout: &Layout,
) -> Option<Vec<HeatMap>> {
    if spec.design != Design::Factorial {
        return None;
    }
    let varied: Vec<usize> = (0..spec.factors.len())
        .filter(|&i| spec.factors[i].varies())
        .collect();
    let speed = varied
        .iter()
        .copied()
        .find(|&i| spec.factors[i].name == "speed");
    let (y, panel) = match (varied.len(), speed) {
        (2, _) => (varied.iter().copied().find(|&i| i != layout.x)?, None),
        (3, Some(s)) if s != layout.x => (
            varied.iter().copied().find(|&i| i != layout.x && i != s)?,
            Some(s),
        ),
        _ => return None,
    };
    let levels = |f: usize| -> Option<Vec<f64>> {
        let Levels::Discrete(v) = &spec.factors[f].levels else {
            return None;
        };
        let mut x: Vec<f64> = v
            .iter()
            .map(|v| match v {
                super::base::Value::Number(x) => Some(*x),
                super::base::Value::Text(_) => None,
            })
            .collect::<Option<_>>()?;
        x.sort_by(f64::total_cmp);
        x.dedup();
        Some(x)
    };
    let (xs, ys) = (levels(layout.x)?, levels(y)?);
    let criteria = results.criteria();
    let panels: Vec<Option<f64>> = match panel {
        Some(s) => levels(s)?.into_iter().map(Some).collect(),
        None => vec![None],
    };
    let maps = panels.into_iter().map(|p| {
        let mut values = vec![vec![f64::NAN; xs.len()]; ys.len()];
        for run in plan
            .iter()
            .filter(|r| p.is_none_or(|s| number(r, panel.unwrap_or(0)) == s))
        {
            let i = xs.iter().position(|&v| v == number(run, layout.x));
            let j = ys.iter().position(|&v| v == number(run, y));
            if let (Some(i), Some(j)) = (i, j) {
                values[j][i] = HIC15
                    .value(results, &criteria, run.index)
                    .unwrap_or(f64::NAN);
            }
        }
        let at = match (p, panel) {
            (Some(s), Some(f)) => {
                format!(" at {}", spec.factors[f].at(&super::base::Value::Number(s)))
            }
            _ => String::new(),
        };
        HeatMap {
            title: format!("{}: HIC15{at}", spec.base.kind()),
            x_label: axis(spec, layout.x),
            y_label: axis(spec, y),
            value_label: "HIC15 (-)".into(),
            x: xs.clone(),
            y: ys.clone(),
            values,
        }
    });
    Some(maps.collect())
}
