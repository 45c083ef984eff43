//! The plausibility verdict every case run ends with: checks that each
//! have a physical basis (DECISIONS.md, plausible-1) — the energy balance,
//! every contact pair's deepest deflection against the sourced range of its
//! characteristic (beyond it the force is extrapolated: bottomed out), the
//! head's peak acceleration against what the forces its characteristics can
//! deliver within their tables give its mass, and finite channels.

use super::results::{energy_balance, Table, ENERGY_BALANCE};
use crate::report::SummaryRow;
use crate::simulate::peaks::RunPeaks;
use crate::simulate::Channels;

/// Criterion of the verdict row in summary.csv.
pub const PLAUSIBILITY: &str = "plausibility";

/// Share of a characteristic's sourced range a deflection may pass its end
/// by and still count as within it: tables are given to two or three
/// significant figures, so their last point is not known closer than this.
pub const TABLE_END_TOLERANCE: f64 = 0.01;

/// Share by which the head's peak acceleration may exceed its bound (the
/// bound adds peaks of different instants, so it is never tight; this only
/// absorbs rounding).
pub const ACCELERATION_TOLERANCE: f64 = 0.01;

/// Body whose acceleration is checked against its contacts: the head, whose
/// only other load path is the neck (the chest and pelvis are also loaded by
/// belts and several joints; their bound would need every one of them).
pub const CHECKED_BODY: &str = "head";

const G: f64 = 9.80665;

/// The energy balance row and the verdict row (`plausibility`: rating
/// `plausible` or `implausible`, the reasons in the note, the value the
/// number of reasons).
pub fn rows(channels: &Channels) -> Result<Vec<SummaryRow>, String> {
    let energy = energy_balance(&Table(channels))?;
    let mut reasons = Vec::new();
    if energy.rating == "exceeded" {
        reasons.push(format!(
            "{ENERGY_BALANCE} {:.2} % (limit {:.0} %)",
            energy.value,
            energy.limit.unwrap_or(0.0)
        ));
    }
    reasons.extend(not_finite(channels));
    reasons.extend(bottomed(&channels.peaks));
    let (head, head_reason) = head_check(&channels.peaks);
    reasons.extend(head_reason);
    let note = match reasons.is_empty() {
        true => summary(&energy, &channels.peaks, head),
        false => reasons.join("; "),
    };
    let verdict = SummaryRow::new(PLAUSIBILITY, reasons.len() as f64, "")
        .protocol(PLAUSIBILITY)
        .rating(if reasons.is_empty() {
            "plausible"
        } else {
            "implausible"
        })
        .note(&note);
    Ok(vec![energy, verdict])
}

/// The reasons of an implausible verdict row, or None for a plausible run.
pub fn implausible(rows: &[SummaryRow]) -> Option<&str> {
    rows.iter()
        .find(|r| r.criterion == PLAUSIBILITY && r.rating == "implausible")
        .map(|r| r.note.as_str())
}

/// The first non-finite value of every channel that has one.
fn not_finite(channels: &Channels) -> Vec<String> {
    let mut out = Vec::new();
    for (k, name) in channels.names.iter().enumerate() {
        if let Some(row) = channels.rows.iter().find(|r| !r[k].is_finite()) {
            out.push(format!("{name} is {} at t = {:.4} s", row[k], row[0]));
        }
    }
    out
}

/// Every pair whose deflection passed the end of its characteristic's
/// sourced range (beyond the tolerance).
fn bottomed(peaks: &RunPeaks) -> Vec<String> {
    peaks
        .contacts
        .iter()
        .filter(|c| c.peak.deflection > c.peak.sourced * (1.0 + TABLE_END_TOLERANCE))
        .map(|c| {
            format!(
                "'{}' on '{}' bottomed out: {:.1} mm deflection, its characteristic is sourced to {:.1} mm (the force beyond is extrapolated)",
                c.a,
                c.b,
                1000.0 * c.peak.deflection,
                1000.0 * c.peak.sourced
            )
        })
        .collect()
}

/// The head's peak acceleration and its bound, g, and the reason when it
/// exceeds it. Newton's law on the head: m·a = contact forces + neck force,
/// each contact force bounded by what its characteristic delivers within its
/// tables (the smaller of its peak and its cap), the neck by its peak.
fn head_check(peaks: &RunPeaks) -> (Option<(f64, f64)>, Option<String>) {
    let Some(i) = peaks.bodies.iter().position(|b| b.name == CHECKED_BODY) else {
        return (None, None);
    };
    let head = &peaks.bodies[i];
    let contacts: f64 = peaks
        .contacts
        .iter()
        .filter(|c| c.body == Some(i))
        .map(|c| c.peak.normal.min(c.cap))
        .sum();
    let joints = head.joint_force
        + head
            .children
            .iter()
            .map(|&c| peaks.bodies[c].joint_force)
            .sum::<f64>();
    let bound = (contacts + joints) / head.mass / G;
    let a = head.acceleration / G;
    let reason = (a > bound * (1.0 + ACCELERATION_TOLERANCE)).then(|| {
        format!("head acceleration {a:.0} g above the {bound:.0} g that its neck and the struck characteristics within their tables can give it")
    });
    (Some((a, bound)), reason)
}

/// The note of a plausible run: the margins of its checks.
fn summary(energy: &SummaryRow, peaks: &RunPeaks, head: Option<(f64, f64)>) -> String {
    let mut parts = vec![format!("energy balance error {:.2} %", energy.value)];
    let deepest = peaks
        .contacts
        .iter()
        .filter(|c| c.peak.sourced.is_finite() && c.peak.deflection > 0.0)
        .max_by(|x, y| {
            (x.peak.deflection / x.peak.sourced).total_cmp(&(y.peak.deflection / y.peak.sourced))
        });
    if let Some(c) = deepest {
        parts.push(format!(
            "deepest contact '{}' on '{}' at {:.0} % of its sourced range",
            c.a,
            c.b,
            100.0 * c.peak.deflection / c.peak.sourced
        ));
    }
    if let Some((a, bound)) = head {
        parts.push(format!("head {a:.0} g of {bound:.0} g deliverable"));
    }
    if peaks.contacts.is_empty() && peaks.bodies.is_empty() {
        parts.push("no contact or body peaks (channels read from a file)".into());
    }
    parts.join("; ")
}
