//! How the results are read: the response quantities (HIC15, femur, tibia)
//! and their limits, the factor on the x axis (a padding scale if one
//! varies) and the lines (one per combination of the other varied factors —
//! one per speed in a speed × padding study).

use super::base::Value;
use super::plan::Run;
use super::spec::{Design, Spec, Target};
use super::table::Results;

/// A response quantity: the largest of the criteria columns starting with
/// `prefix` (e.g. the left and right femur), and its limits.
pub struct Response {
    /// File stem and the name in titles.
    pub file: &'static str,
    pub title: &'static str,
    pub prefix: &'static str,
    pub axis: &'static str,
    pub limits: &'static [(f64, &'static str)],
}

/// HIC15 with the limits the summary uses: 1000 (GTR 9 / UN R127 headform,
/// UN GTR 9 / UN R127; Euro NCAP PTP) and 700 (FMVSS 208 HIC15, §0 and §3).
pub const HIC15: Response = Response {
    file: "hic15",
    title: "HIC15",
    prefix: "HIC15",
    axis: "HIC15 (-)",
    limits: &[
        (1000.0, "HIC15 1000 (GTR 9 / UN R127)"),
        (700.0, "HIC15 700 (FMVSS 208)"),
    ],
};
/// Femur resultant force, worse side; 10 kN FMVSS 208 (FMVSS 208 S6.5).
pub const FEMUR: Response = Response {
    file: "femur",
    title: "femur force (worse side)",
    prefix: "femur force",
    axis: "femur force (kN)",
    limits: &[(10.0, "10 kN FMVSS 208 femur (reference)")],
};
/// Tibia index, worst cell; 1.3 UN R94 / Euro NCAP (UN R94; SAE J1727).
pub const TIBIA: Response = Response {
    file: "tibia",
    title: "tibia index (worst cell)",
    prefix: "tibia index",
    axis: "tibia index (-)",
    limits: &[(1.3, "1.3 UN R94 tibia index")],
};

impl Response {
    /// The quantity in run `index`: the largest finite value of its columns.
    pub fn value(&self, results: &Results, criteria: &[String], index: usize) -> Option<f64> {
        criteria
            .iter()
            .filter(|c| c.starts_with(self.prefix))
            .filter_map(|c| results.value(index, c))
            .filter(|x| x.is_finite())
            .reduce(f64::max)
    }
}

/// One line of a response plot: runs sharing the other factors' values.
pub struct Line {
    pub label: String,
    /// Plan indices, in increasing x.
    pub runs: Vec<usize>,
}

/// The x factor and the lines.
pub struct Layout {
    /// Index into `spec.factors`.
    pub x: usize,
    pub lines: Vec<Line>,
}

/// The factor on the x axis: the first varied padding scale, else the first
/// varied thickness, else the first varied numeric factor other than speed,
/// else speed; `None` when nothing numeric varies.
pub fn x_factor(spec: &Spec, plan: &[Run]) -> Option<usize> {
    let numeric = |i: usize| plan.iter().all(|r| matches!(r.values[i], Value::Number(_)));
    let varied: Vec<usize> = (0..spec.factors.len())
        .filter(|&i| spec.factors[i].varies() && numeric(i))
        .collect();
    let find =
        |p: &dyn Fn(&Target) -> bool| varied.iter().copied().find(|&i| p(&spec.factors[i].target));
    find(&|t| matches!(t, Target::Scale(_)))
        .or_else(|| find(&|t| matches!(t, Target::Thickness(_))))
        .or_else(|| find(&|t| *t != Target::Setting("speed")))
        .or_else(|| varied.first().copied())
}

/// The layout of the plots and the summary. In a factorial study each line
/// holds one combination of the other varied factors; in a Latin hypercube
/// (where every run differs) the lines are the speeds, if speed is a list.
pub fn layout(spec: &Spec, plan: &[Run]) -> Option<Layout> {
    let x = x_factor(spec, plan)?;
    let keys: Vec<usize> = (0..spec.factors.len())
        .filter(|&i| i != x && spec.factors[i].varies())
        .filter(|&i| match spec.design {
            Design::Factorial => true,
            Design::LatinHypercube { .. } => {
                spec.factors[i].target == Target::Setting("speed")
                    && matches!(spec.factors[i].levels, super::spec::Levels::Discrete(_))
            }
        })
        .collect();
    let mut lines: Vec<Line> = Vec::new();
    for run in plan {
        let parts: Vec<String> = keys
            .iter()
            .map(|&k| spec.factors[k].at(&run.values[k]))
            .collect();
        let label = if parts.is_empty() {
            "all runs".to_string()
        } else {
            parts.join(", ")
        };
        match lines.iter_mut().find(|l| l.label == label) {
            Some(l) => l.runs.push(run.index),
            None => lines.push(Line {
                label,
                runs: vec![run.index],
            }),
        }
    }
    let xv = |i: usize| match plan[i].values[x] {
        Value::Number(v) => v,
        Value::Text(_) => f64::NAN,
    };
    for l in &mut lines {
        l.runs
            .sort_by(|&a, &b| xv(a).total_cmp(&xv(b)).then(a.cmp(&b)));
    }
    Some(Layout { x, lines })
}

/// The number factor `f` takes in `run`.
pub fn number(run: &Run, f: usize) -> f64 {
    match run.values[f] {
        Value::Number(v) => v,
        Value::Text(_) => f64::NAN,
    }
}
