//! The terminal lines for a run whose energy balance error exceeds its limit
//! or whose plausibility verdict is "implausible" (the same rows rate it in
//! the report's summary).

use injury_sim::cases::plausibility;
use injury_sim::cases::results::ENERGY_BALANCE;
use injury_sim::report::SummaryRow;
use injury_sim::simulate::Channels;

/// Logs a warning when the energy balance row is exceeded, and one when
/// the run is implausible for another reason.
pub fn from_rows(rows: &[SummaryRow]) {
    // The energy reason has its own, more detailed line below.
    let other: Vec<&str> = plausibility::implausible(rows)
        .map(|why| {
            why.split("; ")
                .filter(|r| !r.starts_with(ENERGY_BALANCE))
                .collect()
        })
        .unwrap_or_default();
    if !other.is_empty() {
        log::warn!("implausible run: {}", other.join("; "));
    }
    if let Some(r) = rows.iter().find(|r| r.criterion == ENERGY_BALANCE) {
        if r.rating == "exceeded" {
            let at = r
                .t1_s
                .map_or(String::new(), |t| format!(" at t = {t:.4} s"));
            let why = match r.note.is_empty() {
                true => String::new(),
                false => format!(", {}", r.note),
            };
            log::warn!(
                "energy balance error {:.2} % of the energy in play (limit {:.0} %){at}{why}: the results may not be physical",
                r.value,
                r.limit.unwrap_or(0.0),
            );
        }
    }
}

/// The same for the channels of a plain run.
pub fn from_channels(channels: &Channels) {
    if let Ok(rows) = plausibility::rows(channels) {
        from_rows(&rows);
    }
}
