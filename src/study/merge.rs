//! `injury-sim study merge DIR...`: joins the study.csv of shards (or of
//! any runs of one study) into one study folder with its plots and summary.

use super::plan::{plan, Run};
use super::spec::Spec;
use super::table::{self, Results};
use super::BASES;
use std::path::Path;

/// Reads the shard folders `dirs` — all of one study file (their study.toml
/// copies must be identical) — and writes the joined study into `out`.
/// Returns the spec, the plan and the results (to print from).
pub fn merge(dirs: &[&Path], out: &Path) -> Result<(Spec, Vec<Run>, Results), String> {
    let first = dirs
        .first()
        .ok_or("study merge: name the shard folders to join")?;
    let copy = first.join("study.toml");
    let text = std::fs::read_to_string(&copy)
        .map_err(|e| format!("{}: cannot read: {e}", copy.display()))?;
    let spec = Spec::parse(&copy, &text, BASES)?;
    let plan = plan(&spec);
    let mut joined = Results::default();
    for dir in dirs {
        let other = dir.join("study.toml");
        match std::fs::read_to_string(&other) {
            Ok(t) if t == text => {}
            Ok(_) => {
                return Err(format!(
                    "{}: differs from {}: the folders hold different studies",
                    other.display(),
                    copy.display()
                ))
            }
            Err(e) => return Err(format!("{}: cannot read: {e}", other.display())),
        }
        let part = table::read(dir, &spec, &plan)?;
        for (i, record) in part.records {
            match joined.records.get(&i) {
                Some(seen) if *seen != record => {
                    return Err(format!(
                        "{}: run {i} differs from the same run in another folder",
                        dir.join("study.csv").display()
                    ));
                }
                _ => {
                    joined.records.insert(i, record);
                }
            }
        }
        joined.wall_s.extend(part.wall_s);
    }
    super::keep_study_file(&spec, out)?;
    table::write(out, &spec, &plan, &joined)?;
    Ok((spec, plan, joined))
}
