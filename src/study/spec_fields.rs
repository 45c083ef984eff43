//! The fields of a study file: the design, a factor's levels (a value, a
//! list or a range) and the `[padding.ZONE]` tables, each checked with a
//! one-line error naming the field.

use super::base::{Base, Value};
use super::spec::{Design, Factor, Levels, Target, Zone, MAX_RUNS};

pub(super) fn design(
    table: &toml::Table,
    b: &impl Fn(&str, String) -> String,
) -> Result<Design, String> {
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
pub(super) fn levels(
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
pub(super) fn zones(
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
