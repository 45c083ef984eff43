//! `injury-sim certify [TEST...] [--out DIR]`: run the Part 572 Subpart E
//! certification tests of the Hybrid III 50th male model and judge them.

use clap::builder::PossibleValue;
use clap::{Args as ClapArgs, ValueEnum};
use injury_sim::cases::certification::{self, Test};
use std::path::{Path, PathBuf};
use std::sync::LazyLock;

/// A file of the certification cases, by which the data root is found.
const PROBE: &str = "cases/certification/head_drop.toml";

/// Arguments of `injury-sim certify`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Tests to run; all when none is given.
    #[arg(value_enum)]
    tests: Vec<TestArg>,
    /// Output folder (default: reports/certification); one sub-folder per test.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Data root holding cases/certification (default: found as for every
    /// command: $INJURY_SIM_DATA, the working folder, the source tree).
    #[arg(long)]
    root: Option<PathBuf>,
}

/// A test as a command-line value: named by [`Test::name`], described by
/// [`Test::regulation`] (the library's own table, not a copy of it).
#[derive(Clone, Copy, Debug)]
struct TestArg(Test);

impl ValueEnum for TestArg {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: LazyLock<[TestArg; Test::ALL.len()]> = LazyLock::new(|| Test::ALL.map(TestArg));
        &*ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()).help(self.0.regulation()))
    }
}

/// Runs the tests, prints the pass/fail table and writes the CSV and PNG files; the
/// error names the failed tests.
pub fn execute(args: Args) -> Result<(), String> {
    let tests = if args.tests.is_empty() {
        Test::ALL.to_vec()
    } else {
        args.tests.into_iter().map(|t| t.0).collect()
    };
    let root = match args.root {
        Some(root) => root,
        None => super::data_root::data_root(PROBE)?,
    };
    if !root.join(PROBE).is_file() {
        return Err(format!(
            "--root {}: no {PROBE} there (give the data root, the folder holding cases/)",
            root.display()
        ));
    }
    let out = args
        .out
        .unwrap_or_else(|| Path::new("reports").join("certification"));
    let mut outcomes = Vec::new();
    let mut failed = Vec::new();
    for test in tests {
        match certification::run(test, &root) {
            Ok(o) => {
                super::report_folder::write_whole(&out.join(test.name()), |dir| {
                    certification::write_outputs(&o, dir).map_err(|e| e.to_string())
                })?;
                if !o.pass() {
                    failed.push(test.name().to_string());
                }
                outcomes.push(o);
            }
            Err(e) => {
                log::error!("{}: {e}", test.name());
                failed.push(test.name().to_string());
            }
        }
    }
    print!("{}", certification::write_summary(&outcomes));
    log::info!("results in {}", out.display());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("certification failed: {}", failed.join(", ")))
    }
}
