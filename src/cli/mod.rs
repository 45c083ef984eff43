//! Sub-commands. Each file parses one command's arguments and calls the library.

pub mod certify;
pub mod criteria;
mod data_root;
mod energy_warning;
pub mod export;
pub mod headform;
pub mod manoeuvre;
mod manoeuvre_map;
pub mod occupant;
pub mod pedestrian;
mod report_folder;
pub mod run;
pub mod schema;
pub mod study;
mod verbosity;

use clap::{CommandFactory, Parser, Subcommand};

/// injury-sim: occupant and pedestrian crash injury simulator.
#[derive(Parser, Debug)]
#[command(name = "injury-sim", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    verbosity: verbosity::Verbosity,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a case file and write its channels.
    Run(run::Args),
    /// Compute injury criteria from CSV channel files or ISO-MME tests (simulated or measured).
    Criteria(criteria::Args),
    /// Three-wheeler front striking the standing 50th pedestrian; writes reports/<case>/.
    Pedestrian(pedestrian::Args),
    /// Three-wheeler rigid-wall crash with a seated Hybrid III 50th; writes reports/<case>/.
    Occupant(occupant::Args),
    /// Run the Part 572 Hybrid III certification tests and judge them.
    Certify(certify::Args),
    /// Three-wheeler rollover manoeuvres (SIS, J-turn, RER), lift-speed search, Table 3, calibration.
    Manoeuvre(manoeuvre::Args),
    /// Adult headform (GTR 9) fired at a grid over a vehicle front: HIC15 map; writes reports/headform_<vehicle>_<speed>/.
    Headform(headform::Args),
    /// Parametric study over a base case (padding, speed, ...): study.csv, plots, summary.
    Study(study::Args),
    /// Export a report folder's dummy channels as an ISO-MME test (ISO/TS 13499).
    Export(export::Args),
    /// Print the JSON Schema of case or study files (docs/case.schema.json, docs/study.schema.json).
    Schema(schema::Args),
    /// Print the shell completion script, e.g. `injury-sim completions bash > ~/.local/share/bash-completion/completions/injury-sim`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
}

/// Why the program stops with an error: the one-line message and the exit code.
pub struct Failure {
    /// The message, without the leading `error: `.
    pub message: String,
    /// 2 for a usage error (clap's), 1 for any other.
    pub code: u8,
}

/// Parses the arguments, sets the logger of `--quiet`/`--verbose` and runs
/// the command. `--help` and `--version` print and exit here.
pub fn main() -> Result<(), Failure> {
    let cli = Cli::try_parse().map_err(usage_error)?;
    cli.verbosity
        .init()
        .map_err(|message| Failure { message, code: 2 })?;
    execute(cli).map_err(|message| Failure { message, code: 1 })
}

/// A clap error as one line (its message and the allowed values, without
/// the usage and the `--help` hint); help and version requests print and exit.
fn usage_error(e: clap::Error) -> Failure {
    use clap::error::ErrorKind;
    if !e.use_stderr() || e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        e.exit();
    }
    let text = e.render().to_string();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
        })
        .collect();
    Failure {
        message: lines.join(" ").trim_start_matches("error: ").to_string(),
        code: u8::try_from(e.exit_code()).unwrap_or(2),
    }
}

/// Checks that the command-line enum `A` names its values as the library
/// names `all`, its counterparts, in the same order, and maps each onto its own.
#[cfg(test)]
fn assert_names<A, L>(all: &[L], name: fn(L) -> &'static str)
where
    A: clap::ValueEnum + Copy,
    L: From<A> + Copy,
{
    let variants = A::value_variants();
    let clap: Vec<String> = variants
        .iter()
        .map(|a| a.to_possible_value().unwrap().get_name().to_string())
        .collect();
    let mapped: Vec<&str> = variants.iter().map(|a| name(L::from(*a))).collect();
    let library: Vec<&str> = all.iter().map(|l| name(*l)).collect();
    assert_eq!(clap, mapped);
    assert_eq!(clap, library);
}

/// Runs the parsed command; the error is the one-line message to print.
fn execute(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Run(args) => run::execute(args),
        Command::Criteria(args) => criteria::execute(args),
        Command::Pedestrian(args) => pedestrian::execute(args),
        Command::Occupant(args) => occupant::execute(args),
        Command::Certify(args) => certify::execute(args),
        Command::Study(args) => study::execute(args),
        Command::Manoeuvre(args) => manoeuvre::execute(args),
        Command::Headform(args) => headform::execute(args),
        Command::Export(args) => export::execute(args),
        Command::Schema(args) => schema::execute(args),
        Command::Completions { shell } => {
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "injury-sim",
                &mut std::io::stdout(),
            );
            Ok(())
        }
    }
}
