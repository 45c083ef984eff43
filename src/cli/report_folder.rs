//! Every command writes its report folder whole (see
//! [`injury_sim::report::folder`]).

use injury_sim::report::folder::StagedFolder;
use std::path::Path;

/// Runs `work` on a staging folder for `out`, then puts that folder in
/// `out`'s place — also when `work` fails part-way, so what it computed is
/// kept. Its messages name `out`, not the staging folder. When `work` fails
/// before writing anything, `out` is left as it was.
pub fn write_whole<T>(
    out: &Path,
    work: impl FnOnce(&Path) -> Result<T, String>,
) -> Result<T, String> {
    let staged = StagedFolder::begin(out).map_err(|e| e.to_string())?;
    let staging = staged.path().display().to_string();
    let result = work(staged.path()).map_err(|e| e.replace(&staging, &out.display().to_string()));
    if result.is_err() && staged.is_empty() {
        staged.discard();
        return result;
    }
    staged.publish().map_err(|e| e.to_string())?;
    result
}
