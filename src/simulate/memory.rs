//! The memory a run's output rows take, checked against a limit before the
//! run starts (a typing error in `end_time` or `output_rate` would
//! otherwise grow the process until the machine runs out).

use super::column_names;
use crate::assemble::System;
use crate::model::{CaseFile, ModelError};
use std::path::Path;

/// Most bytes of output rows a run may hold in memory unless forced
/// (`injury-sim run --force`): 8 GiB, a third of a 24 GiB workstation.
pub const MEMORY_LIMIT: f64 = 8.0 * 1024.0 * 1024.0 * 1024.0;

/// Bytes the channel rows of `system`'s run take: one row per output
/// sample (at `output_rate`, not per step), each an 8-byte value per
/// column plus its vector header.
pub fn output_bytes(system: &System) -> f64 {
    rows(system) * (column_names(system).len() * 8 + ROW_HEADER) as f64
}

/// Bytes of a row's vector header (pointer, capacity, length).
const ROW_HEADER: usize = std::mem::size_of::<Vec<f64>>();

/// Output samples of a run: the first at t = 0, then one every `output_every` steps.
fn rows(system: &System) -> f64 {
    let run = &system.run;
    ((run.end_time / run.time_step).round() / run.output_every as f64).floor() + 1.0
}

/// Refuses a run of `system` (assembled from `case`) whose output rows
/// would take more than `limit` bytes; the error names the file of the
/// case's `[simulation]` table.
pub fn check_memory(system: &System, case: &CaseFile, limit: f64) -> Result<(), ModelError> {
    let bytes = output_bytes(system);
    if bytes <= limit {
        return Ok(());
    }
    let (file, rate) = case
        .simulation
        .as_ref()
        .map_or((Path::new("case"), f64::NAN), |s| {
            (s.file.as_path(), s.output_rate)
        });
    let gib = |b: f64| b / (1024.0 * 1024.0 * 1024.0);
    Err(ModelError::invalid(
        file,
        "simulation.output_rate",
        rate,
        format!(
            "end_time × output_rate = {:.4e} rows of {} columns (8 B each, plus {ROW_HEADER} B a row) = {:.3} GiB, more than the {} GiB limit (lower end_time or output_rate, or run with --force)",
            rows(system),
            column_names(system).len(),
            gib(bytes),
            gib(limit)
        ),
    ))
}
