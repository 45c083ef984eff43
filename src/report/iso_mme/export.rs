//! From a report folder (`channels.csv` + `channels.json`) to an ISO-MME
//! test: each dummy channel raw, filtered at its SAE J211-1 class, and the
//! resultant of each filtered accelerometer triple.

use super::dummies::filter_class;
use super::write::{write_test, MmeChannel};
use crate::report::channel_info::{cfc_of, ChannelList};
use crate::signal::{CfcFilter, ChannelTable, IsoCode, Signal, SignalError};
use std::path::{Path, PathBuf};

/// Why a report folder could not be exported.
#[derive(Debug, thiserror::Error)]
pub enum IsoMmeError {
    /// channels.csv cannot be read or has a bad value.
    #[error(transparent)]
    Channels(#[from] SignalError),
    /// channels.json cannot be read or parsed.
    #[error("{}: {message}", path.display())]
    Description { path: PathBuf, message: String },
    /// channels.json names a code, class or column channels.csv does not fit.
    #[error("{}: channel '{name}': {message}", path.display())]
    Channel {
        path: PathBuf,
        name: String,
        message: String,
    },
    /// No channel of a known dummy in the folder.
    #[error("{}: no channel has an ISO code (no Hybrid III 50th or pedestrian dummy sensors in the case)", path.display())]
    NoDummyChannels { path: PathBuf },
    /// The export could not be written.
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// ISO-MME spelling of the SI units of channels.csv.
fn iso_unit(unit: &str) -> Option<&'static str> {
    match unit {
        "m/s2" => Some("m/(s*s)"),
        "N" => Some("N"),
        "N.m" => Some("Nm"),
        "m" => Some("m"),
        "rad/s" => Some("rad/s"),
        "rad/s2" => Some("rad/(s*s)"),
        _ => None,
    }
}

/// Exports `report` (a folder with channels.csv and channels.json) as the
/// ISO-MME test `dir/NAME.mme` …, NAME the report folder's name; returns
/// the number of channels written.
pub fn export_report(report: &Path, dir: &Path) -> Result<usize, IsoMmeError> {
    let json_path = report.join("channels.json");
    let table = ChannelTable::read(&report.join("channels.csv"), None)?;
    let text = std::fs::read_to_string(&json_path).map_err(|e| IsoMmeError::Description {
        path: json_path.clone(),
        message: format!("cannot read: {e}"),
    })?;
    let list: ChannelList = serde_json::from_str(&text).map_err(|e| IsoMmeError::Description {
        path: json_path.clone(),
        message: format!("not a channel list: {e}"),
    })?;
    let (t0, dt) = grid(table.time(), table.path())?;
    let fail = |name: &str, message: String| IsoMmeError::Channel {
        path: json_path.clone(),
        name: name.to_string(),
        message,
    };
    let mut out = Vec::new();
    for c in &list.channels {
        let Some(iso) = &c.iso else { continue };
        let code = IsoCode::parse(&iso.code).map_err(|e| fail(&c.name, e.to_string()))?;
        let unit = iso_unit(&c.unit).ok_or_else(|| {
            fail(
                &c.name,
                format!("unit '{}' has no ISO-MME spelling", c.unit),
            )
        })?;
        let values = table
            .values(&c.name)?
            .iter()
            .map(|v| v * iso.scale)
            .collect();
        let raw = Signal::new(t0, dt, values);
        // A resultant goes out raw; its filtered copy is recombined from
        // the filtered components below.
        let class = c.cfc.filter(|_| c.resultant_of.is_none());
        if let Some(class) = class {
            let cfc = cfc_of(class)
                .ok_or_else(|| fail(&c.name, format!("CFC {class} is not an SAE J211-1 class")))?;
            let filtered = CfcFilter::new(cfc)
                .apply(&raw)
                .map_err(|e| fail(&c.name, e.to_string()))?;
            out.push(channel(code, &format!("{} raw", c.name), unit, None, raw));
            out.push(channel(
                code.with_filter_class(filter_class(cfc)),
                &format!("{} CFC {class}", c.name),
                unit,
                Some(class),
                filtered,
            ));
        } else {
            out.push(channel(code, &format!("{} raw", c.name), unit, None, raw));
        }
    }
    if out.is_empty() {
        return Err(IsoMmeError::NoDummyChannels { path: json_path });
    }
    let resultants = resultants(&out);
    out.extend(resultants);
    let name = test_name(report);
    let title = format!(
        "injury-sim report {name} ({})",
        list.dummy.as_deref().unwrap_or("dummy")
    );
    write_test(dir, &name, &title, &out).map_err(|source| IsoMmeError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    Ok(out.len())
}

fn channel(
    code: IsoCode,
    name: &str,
    unit: &'static str,
    cfc: Option<u32>,
    signal: Signal,
) -> MmeChannel {
    MmeChannel {
        code,
        name: name.to_string(),
        unit,
        cfc,
        signal,
    }
}

/// The resultant of every filtered acceleration, angular velocity and
/// angular acceleration whose X, Y and Z are all there (SAE J211-1:
/// components filtered first, then combined).
fn resultants(channels: &[MmeChannel]) -> Vec<MmeChannel> {
    let mut out = Vec::new();
    for x in channels.iter().filter(|c| {
        ["AC", "AV", "AA"].contains(&c.code.dimension())
            && c.code.direction() == 'X'
            && c.cfc.is_some()
    }) {
        let find = |d: char| channels.iter().find(|c| c.code == x.code.with_direction(d));
        if let (Some(y), Some(z)) = (find('Y'), find('Z')) {
            if let Ok(r) =
                Signal::resultant(&[x.signal.clone(), y.signal.clone(), z.signal.clone()])
            {
                let name = x.name.replacen("x ", "r ", 1);
                out.push(channel(x.code.with_direction('R'), &name, x.unit, x.cfc, r));
            }
        }
    }
    out
}

/// Start and interval of the uniform time axis `t` (checked to 1e-6 of a
/// sample); the interval is rounded to 12 significant digits, so 1e-4 s
/// stays 1e-4 s.
fn grid(t: &[f64], path: &str) -> Result<(f64, f64), IsoMmeError> {
    let n = t.len();
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    let dt: f64 = format!("{dt:.11e}").parse().unwrap_or(dt);
    match t.iter().enumerate().find(|(k, &tk)| (tk - (t[0] + *k as f64 * dt)).abs() > 1e-6 * dt) {
        None => Ok((t[0], dt)),
        Some((k, tk)) => Err(IsoMmeError::Channels(SignalError::Malformed {
            path: path.to_string(),
            line: k as u64 + 2,
            message: format!("time {tk} s is off the uniform grid of {dt} s from {} s; ISO-MME needs uniform sampling", t[0]),
        })),
    }
}

/// The test name: the report folder's name, with characters outside
/// `[A-Za-z0-9_-]` replaced by `_`.
fn test_name(report: &Path) -> String {
    let raw = std::fs::canonicalize(report)
        .ok()
        .and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .unwrap_or_else(|| "injury_sim".into());
    raw.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}
