//! The study file: which base case, which design, the factors and the
//! padding zones — read and checked before any run, with one-line errors
//! naming the file, the field and the value.

use super::base::{Base, Point, Value, BASES};
use super::spec_fields::{design, levels, zones};
use crate::cases::padding::Padding;
use std::path::{Path, PathBuf};

/// Most runs a study may plan (a typo in a range should not start a week of work).
pub const MAX_RUNS: usize = 100_000;

/// How the plan is drawn from the factors.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Every combination of the levels.
    Factorial,
    /// `samples` points, each factor's range cut into `samples` strata and
    /// each stratum used once, drawn with a PRNG seeded by `seed`.
    LatinHypercube { samples: usize, seed: u64 },
}

/// The values a factor takes.
#[derive(Debug, Clone, PartialEq)]
pub enum Levels {
    /// Listed values, or a range with `steps` evenly spaced values.
    Discrete(Vec<Value>),
    /// A range without steps: any value in `from..to` (Latin hypercube only).
    Continuous { from: f64, to: f64 },
}

/// What a factor sets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// A base-case factor (`[factors]`).
    Setting(&'static str),
    /// The force scale of padding zone `i`.
    Scale(usize),
    /// The thickness of padding zone `i`, mm.
    Thickness(usize),
}

/// One factor of the study (a single value holds a setting fixed).
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// Its field in the study file, e.g. `factors.speed`, `padding.frame.scale`.
    pub field: String,
    /// Its name in plots and messages: `speed`, `frame scale`, `frame thickness`.
    pub name: String,
    /// Unit of its numbers, e.g. `km/h`, `mm`; "" for none.
    pub unit: &'static str,
    pub target: Target,
    pub levels: Levels,
}

impl Factor {
    /// Its study.csv column, with the unit: `speed (km/h)`, `frame scale`.
    pub fn column(&self) -> String {
        match self.unit {
            "" => self.name.clone(),
            u => format!("{} ({u})", self.name),
        }
    }

    /// `speed 30 km/h`, `frame scale 0.5`: the factor at value `v`.
    pub fn at(&self, v: &Value) -> String {
        match self.unit {
            "" => format!("{} {v}", self.name),
            u => format!("{} {v} {u}", self.name),
        }
    }

    /// Whether the study varies it (more than one level).
    pub fn varies(&self) -> bool {
        !matches!(&self.levels, Levels::Discrete(v) if v.len() == 1)
    }
}

/// A padding zone: surfaces padded alike.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    pub name: String,
    pub surfaces: Vec<String>,
}

/// A checked study file.
pub struct Spec {
    pub path: PathBuf,
    /// The file's text (a resumed or merged study must come from the same text).
    pub text: String,
    pub base: &'static dyn Base,
    pub design: Design,
    /// In plan order: base-case factors in the base's order, then each zone's
    /// scale and thickness (zones by name); the last varies fastest.
    pub factors: Vec<Factor>,
    pub zones: Vec<Zone>,
}

/// `file: field: why`.
fn bad(path: &Path, field: &str, why: impl std::fmt::Display) -> String {
    format!("{}: {field}: {why}", path.display())
}

impl Spec {
    /// Reads and checks a study file against the base cases in [`BASES`].
    pub fn read(path: &Path) -> Result<Spec, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        Spec::parse(path, &text, BASES)
    }

    /// Parses and checks study `text` (from `path`, for messages) against `bases`.
    pub fn parse(path: &Path, text: &str, bases: &[&'static dyn Base]) -> Result<Spec, String> {
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            let why = e.message().trim().replace('\n', " ");
            bad(path, "TOML", why)
        })?;
        let b = |field: &str, why: String| bad(path, field, why);
        for key in table.keys() {
            if !["base", "design", "samples", "seed", "factors", "padding"].contains(&key.as_str())
            {
                return Err(b(
                    key,
                    "unknown key (keys: base, design, samples, seed, factors, padding)".into(),
                ));
            }
        }
        let kinds: Vec<&str> = bases.iter().map(|b| b.kind()).collect();
        let base_name = table.get("base").and_then(|v| v.as_str()).ok_or_else(|| {
            b(
                "base",
                format!("missing; name the base case ({})", kinds.join(", ")),
            )
        })?;
        let base = *bases
            .iter()
            .find(|b| b.kind() == base_name)
            .ok_or_else(|| {
                b(
                    "base",
                    format!("'{base_name}' is not a base case ({})", kinds.join(", ")),
                )
            })?;
        let design = design(&table, &b)?;
        let mut factors = Vec::new();
        let empty = toml::Table::new();
        let given = match table.get("factors") {
            None => &empty,
            Some(v) => v
                .as_table()
                .ok_or_else(|| b("factors", "must be a table".into()))?,
        };
        for name in given.keys() {
            if base.factors().iter().all(|f| f.name != name) {
                let field = format!("factors.{name}");
                let known: Vec<&str> = base.factors().iter().map(|f| f.name).collect();
                return Err(match bases.iter().find(|o| o.factors().iter().any(|f| f.name == name)) {
                    Some(other) => b(&field, format!("applies to the {} base case, not to {base_name} (its factors: {}, and [padding.ZONE] scale and thickness)", other.kind(), known.join(", "))),
                    None => b(&field, format!("unknown factor (the {base_name} factors: {}, and [padding.ZONE] scale and thickness)", known.join(", "))),
                });
            }
        }
        for def in base.factors() {
            if let Some(v) = given.get(def.name) {
                let field = format!("factors.{}", def.name);
                let levels = levels(v, def.words, &design, &|why| b(&field, why))?;
                factors.push(Factor {
                    field,
                    name: def.name.into(),
                    unit: def.unit,
                    target: Target::Setting(def.name),
                    levels,
                });
            }
        }
        let zones = zones(&table, base, &design, &mut factors, &b)?;
        let spec = Spec {
            path: path.to_path_buf(),
            text: text.to_string(),
            base,
            design,
            factors,
            zones,
        };
        let runs = spec.run_count();
        if runs > MAX_RUNS {
            return Err(b(
                "factors",
                format!("{runs} runs planned; at most {MAX_RUNS}"),
            ));
        }
        Ok(spec)
    }

    /// How many runs the plan holds.
    pub fn run_count(&self) -> usize {
        match self.design {
            Design::LatinHypercube { samples, .. } => samples,
            Design::Factorial => self
                .factors
                .iter()
                .map(|f| match &f.levels {
                    Levels::Discrete(v) => v.len(),
                    Levels::Continuous { .. } => 1,
                })
                .fold(1usize, |a, n| a.saturating_mul(n)),
        }
    }

    /// The base-case settings and padding of a run with `values` (one per factor).
    pub fn point(&self, values: &[Value]) -> Point {
        let mut point = Point::default();
        let mut layers: Vec<(Option<f64>, Option<f64>)> = vec![(None, None); self.zones.len()];
        for (f, v) in self.factors.iter().zip(values) {
            let x = match v {
                Value::Number(x) => Some(*x),
                Value::Text(_) => None,
            };
            match f.target {
                Target::Setting(name) => point.settings.push((name, v.clone())),
                Target::Scale(z) => layers[z].0 = x,
                Target::Thickness(z) => layers[z].1 = x.map(|mm| mm / 1000.0),
            }
        }
        for (zone, (scale, thickness)) in self.zones.iter().zip(layers) {
            for surface in &zone.surfaces {
                point.padding.push(Padding {
                    surface: surface.clone(),
                    scale: scale.unwrap_or(f64::NAN),
                    thickness_m: thickness.unwrap_or(self.base.padding_thickness_m()),
                });
            }
        }
        point
    }

    /// `speed 30 km/h, frame scale 0.5, …` of a run, for messages.
    pub fn describe(&self, values: &[Value]) -> String {
        let parts: Vec<String> = self
            .factors
            .iter()
            .zip(values)
            .map(|(f, v)| f.at(v))
            .collect();
        parts.join(", ")
    }
}
