//! The plan: the runs of a study in a fixed order (full factorial, or a
//! Latin hypercube from a seeded PRNG), and the slices of it that shards run.

use super::base::Value;
use super::spec::{Design, Levels, Spec};

/// One planned run: its place in the plan and a value per factor.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub index: usize,
    pub values: Vec<Value>,
}

/// Every run of `spec`, in plan order. Factorial: the last factor varies
/// fastest. Latin hypercube: see [`latin_hypercube`].
pub fn plan(spec: &Spec) -> Vec<Run> {
    let values = match spec.design {
        Design::Factorial => factorial(spec),
        Design::LatinHypercube { samples, seed } => latin_hypercube(spec, samples, seed),
    };
    values
        .into_iter()
        .enumerate()
        .map(|(index, values)| Run { index, values })
        .collect()
}

fn factorial(spec: &Spec) -> Vec<Vec<Value>> {
    let mut rows = vec![Vec::new()];
    for f in &spec.factors {
        let Levels::Discrete(levels) = &f.levels else {
            unreachable!("Spec::parse accepts continuous ranges only in a Latin hypercube")
        };
        rows = rows
            .into_iter()
            .flat_map(|row| {
                levels.iter().map(move |v| {
                    let mut r = row.clone();
                    r.push(v.clone());
                    r
                })
            })
            .collect();
    }
    rows
}

/// `samples` points: for each varied factor in turn, the strata
/// `0..samples` are shuffled (Fisher–Yates) and point `k` takes
/// `u = (stratum + r) / samples` with `r` uniform in [0, 1) — a continuous
/// range maps `u` onto `from..to`, a list takes level `⌊u·len⌋`. One
/// PCG-64 stream (`oorandom::Rand64`, value-stable) seeded by `seed` draws
/// everything, so a seed gives the same plan on any machine.
fn latin_hypercube(spec: &Spec, samples: usize, seed: u64) -> Vec<Vec<Value>> {
    let mut rng = oorandom::Rand64::new(u128::from(seed));
    let mut rows = vec![Vec::with_capacity(spec.factors.len()); samples];
    for f in &spec.factors {
        if let Levels::Discrete(v) = &f.levels {
            if v.len() == 1 {
                rows.iter_mut().for_each(|r| r.push(v[0].clone()));
                continue;
            }
        }
        let mut strata: Vec<usize> = (0..samples).collect();
        for i in (1..samples).rev() {
            let j = rng.rand_range(0..(i as u64 + 1)) as usize;
            strata.swap(i, j);
        }
        for (row, stratum) in rows.iter_mut().zip(strata) {
            let u = (stratum as f64 + rng.rand_float()) / samples as f64;
            row.push(match &f.levels {
                Levels::Continuous { from, to } => Value::Number(from + (to - from) * u),
                Levels::Discrete(v) => v[((u * v.len() as f64) as usize).min(v.len() - 1)].clone(),
            });
        }
    }
    rows
}

/// Shard `i` of `n` (1-based): the runs whose plan index is `i − 1` modulo
/// `n`, so each shard gets every speed and padding level alike.
pub fn shard(runs: Vec<Run>, i: usize, n: usize) -> Vec<Run> {
    runs.into_iter().filter(|r| r.index % n == i - 1).collect()
}

/// Parses `I/N` (1 ≤ I ≤ N).
pub fn parse_shard(arg: &str) -> Result<(usize, usize), String> {
    let bad = || format!("--shard {arg}: expected I/N with 1 ≤ I ≤ N, e.g. 2/4");
    let (i, n) = arg.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if i == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}
