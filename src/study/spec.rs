//! The study file: which base case, which design, the factors and the
//! padding zones — read and checked before any run, with one-line errors
//! naming the file, the field and the value.

use super::base::{Base, Point, Value, BASES};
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

fn design(table: &toml::Table, b: &impl Fn(&str, String) -> String) -> Result<Design, String> {
    let whole = |key: &str| -> Result<Option<u64>, String> {
        match table.get(key) {
            None => Ok(None),
            Some(toml::Value::Integer(n)) if *n >= 0 => Ok(Some(*n as u64)),
            Some(v) => Err(b(key, format!("{v}: must be a whole number ≥ 0"))),
        }
    };
    let (samples, seed) = (whole("samples")?, whole("seed")?);
    match table.get("design").map(|v| v.as_str()) {
        None | Some(Some("factorial")) => match (samples, seed) {
            (None, None) => Ok(Design::Factorial),
            _ => Err(b(
                "samples",
                "samples and seed belong to design = \"latin_hypercube\"".into(),
            )),
        },
        Some(Some("latin_hypercube")) => {
            let samples = samples.ok_or_else(|| {
                b(
                    "samples",
                    "missing: a Latin hypercube needs the number of samples".into(),
                )
            })?;
            if samples == 0 {
                return Err(b("samples", "0: the plan would be empty".into()));
            }
            let seed = seed.ok_or_else(|| {
                b(
                    "seed",
                    "missing: a Latin hypercube needs a fixed seed".into(),
                )
            })?;
            Ok(Design::LatinHypercube {
                samples: samples.min(MAX_RUNS as u64 + 1) as usize,
                seed,
            })
        }
        Some(v) => Err(b(
            "design",
            format!(
                "{}: must be \"factorial\" or \"latin_hypercube\"",
                v.unwrap_or("?")
            ),
        )),
    }
}

/// The levels of one factor: a value, a list, or `{ from, to, steps }`.
fn levels(
    v: &toml::Value,
    words: &[&str],
    design: &Design,
    b: &dyn Fn(String) -> String,
) -> Result<Levels, String> {
    let one = |v: &toml::Value| -> Result<Value, String> {
        let value = match v {
            toml::Value::Integer(n) => Value::Number(*n as f64),
            toml::Value::Float(x) if x.is_finite() => Value::Number(*x),
            toml::Value::String(s) => Value::Text(s.clone()),
            other => {
                return Err(b(format!(
                    "{other}: expected a number, a word, a list or {{ from, to, steps }}"
                )))
            }
        };
        match (&value, words.is_empty()) {
            (Value::Number(_), true) => Ok(value),
            (Value::Text(s), false) if words.contains(&s.as_str()) => Ok(value),
            (_, true) => Err(b(format!("{value}: must be a number"))),
            (_, false) => Err(b(format!("{value}: must be one of {}", words.join(", ")))),
        }
    };
    match v {
        toml::Value::Array(items) if items.is_empty() => Err(b("[]: the list is empty".into())),
        toml::Value::Array(items) => Ok(Levels::Discrete(
            items.iter().map(one).collect::<Result<_, _>>()?,
        )),
        toml::Value::Table(t) => range(t, words, design, b),
        single => Ok(Levels::Discrete(vec![one(single)?])),
    }
}

fn range(
    t: &toml::Table,
    words: &[&str],
    design: &Design,
    b: &dyn Fn(String) -> String,
) -> Result<Levels, String> {
    if !words.is_empty() {
        return Err(b(format!(
            "a word factor takes a list of {}, not a range",
            words.join(", ")
        )));
    }
    if let Some(k) = t
        .keys()
        .find(|k| !["from", "to", "steps"].contains(&k.as_str()))
    {
        return Err(b(format!("'{k}': a range has from, to and steps")));
    }
    let num = |k: &str| match t.get(k) {
        Some(toml::Value::Integer(n)) => Ok(*n as f64),
        Some(toml::Value::Float(x)) if x.is_finite() => Ok(*x),
        Some(v) => Err(b(format!("{k} = {v}: must be a number"))),
        None => Err(b(format!("the range needs '{k}'"))),
    };
    let (from, to) = (num("from")?, num("to")?);
    if to <= from {
        return Err(b(format!(
            "from {from} to {to}: the range is empty (to must be above from)"
        )));
    }
    match t.get("steps") {
        Some(toml::Value::Integer(n)) if *n >= 2 && (*n as usize) <= MAX_RUNS => {
            let n = *n as usize;
            let at = |k: usize| if k == n - 1 { to } else { from + (to - from) * k as f64 / (n - 1) as f64 };
            Ok(Levels::Discrete((0..n).map(|k| Value::Number(at(k))).collect()))
        }
        Some(v) => Err(b(format!("steps = {v}: a range needs at least 2 steps (the ends are included)"))),
        None if matches!(design, Design::Factorial) => Err(b(format!(
            "from {from} to {to} without steps: a factorial design needs steps (or use design = \"latin_hypercube\")"
        ))),
        None => Ok(Levels::Continuous { from, to }),
    }
}

/// Reads `[padding.ZONE]` tables: surfaces, scale (required), thickness (mm).
fn zones(
    table: &toml::Table,
    base: &dyn Base,
    design: &Design,
    factors: &mut Vec<Factor>,
    b: &impl Fn(&str, String) -> String,
) -> Result<Vec<Zone>, String> {
    let Some(padding) = table.get("padding") else {
        return Ok(Vec::new());
    };
    let padding = padding
        .as_table()
        .ok_or_else(|| b("padding", "must hold [padding.ZONE] tables".into()))?;
    let mut zones: Vec<Zone> = Vec::new();
    for (name, zone) in padding {
        let field = |k: &str| format!("padding.{name}.{k}");
        let zone = zone.as_table().ok_or_else(|| {
            b(
                &format!("padding.{name}"),
                "must be a table with surfaces, scale and thickness".into(),
            )
        })?;
        if let Some(k) = zone
            .keys()
            .find(|k| !["surfaces", "scale", "thickness"].contains(&k.as_str()))
        {
            return Err(b(
                &field(k),
                "unknown key (a zone has surfaces, scale and thickness in mm)".into(),
            ));
        }
        let list = zone
            .get("surfaces")
            .and_then(|v| v.as_array())
            .filter(|a| !a.is_empty());
        let list = list.ok_or_else(|| {
            b(
                &field("surfaces"),
                "missing or empty: list the surfaces this zone pads".into(),
            )
        })?;
        let mut surfaces = Vec::new();
        for s in list {
            let s = s
                .as_str()
                .ok_or_else(|| b(&field("surfaces"), format!("{s}: must be a surface name")))?;
            if !base.surfaces().contains(&s) {
                return Err(b(
                    &field("surfaces"),
                    format!(
                        "'{s}' is not a surface of the {} base case (surfaces: {})",
                        base.kind(),
                        base.surfaces().join(", ")
                    ),
                ));
            }
            let taken = zones.iter().find(|z| z.surfaces.iter().any(|t| t == s));
            if let Some(other) = taken
                .map(|z| z.name.as_str())
                .or(surfaces.contains(&s.to_string()).then_some(name.as_str()))
            {
                return Err(b(
                    &field("surfaces"),
                    format!("'{s}' is already padded by zone '{other}'"),
                ));
            }
            surfaces.push(s.to_string());
        }
        let i = zones.len();
        let scale = zone.get("scale").ok_or_else(|| {
            b(
                &field("scale"),
                "missing: the zone's force scale (1 = the padding's table)".into(),
            )
        })?;
        let f = field("scale");
        let levels_scale = levels(scale, &[], design, &|why| b(&f, why))?;
        factors.push(Factor {
            field: f.clone(),
            name: format!("{name} scale"),
            unit: "",
            target: Target::Scale(i),
            levels: levels_scale,
        });
        if let Some(t) = zone.get("thickness") {
            let f = field("thickness");
            let levels_t = levels(t, &[], design, &|why| b(&f, why))?;
            factors.push(Factor {
                field: f.clone(),
                name: format!("{name} thickness"),
                unit: "mm",
                target: Target::Thickness(i),
                levels: levels_t,
            });
        }
        zones.push(Zone {
            name: name.clone(),
            surfaces,
        });
    }
    Ok(zones)
}
