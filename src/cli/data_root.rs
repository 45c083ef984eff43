//! Finding the folder that holds the shared case data (`cases/common/...`).

use std::path::PathBuf;

/// The folder holding `marker` (a path relative to the data root, e.g.
/// `cases/common/pedestrian_three_wheeler.toml`): $INJURY_SIM_DATA, the
/// working directory, or the source tree this binary was built from.
pub fn data_root(marker: &str) -> Result<PathBuf, String> {
    let candidates = [
        std::env::var_os("INJURY_SIM_DATA").map(PathBuf::from),
        Some(PathBuf::from(".")),
        Some(PathBuf::from(env!("CARGO_MANIFEST_DIR"))),
    ];
    for c in candidates.into_iter().flatten() {
        if c.join(marker).is_file() {
            return std::path::absolute(&c).map_err(|e| e.to_string());
        }
    }
    Err(format!(
        "cannot find {marker}: run from the injury-sim folder or set INJURY_SIM_DATA"
    ))
}
