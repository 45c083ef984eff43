//! `injury-sim criteria`: injury criteria of CSV channel files and ISO-MME
//! tests, channels named by column, ISO code or code pattern, or by a
//! dummy's standard set; rated by one protocol (`--protocol`, default FMVSS
//! 208); one row per test as a table, JSON or CSV.

mod dummy;
mod output;
mod select;

use clap::{Args as ClapArgs, ValueEnum};
use injury_sim::criteria::{compute_report, Protocol};
use injury_sim::signal::ChannelSource;
use std::path::PathBuf;

/// Arguments of `injury-sim criteria`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// CSV files of channels (time in s, named columns) or ISO-MME tests
    /// (folder or .mme file); one row per test.
    #[arg(required = true, value_name = "FILE")]
    files: Vec<PathBuf>,
    /// ISO-MME: take the dummy's standard channels (head, neck, chest,
    /// deflection, femurs, tibia cells; knee sliders and head angular velocity when present).
    #[arg(long, value_enum)]
    dummy: Option<dummy::DummyArg>,
    /// Seat of the dummy in the ISO code (default: any; an error when a test holds several).
    #[arg(long, value_enum, requires = "dummy")]
    position: Option<dummy::PositionArg>,
    /// Head acceleration: columns, ISO codes or patterns (`?` any character), filtered one by one, then the resultant.
    #[arg(long, value_delimiter = ',', value_name = "CH[,CH,CH]")]
    head_accel: Vec<String>,
    /// Unit of the acceleration channels whose header states none (default g); an error when a header says otherwise.
    #[arg(long, value_enum)]
    accel_unit: Option<AccelUnit>,
    /// Thoracic spine acceleration channel(s).
    #[arg(long, value_delimiter = ',', value_name = "CH[,CH,CH]")]
    chest_accel: Vec<String>,
    /// Chest deflection (m unless the header says mm; negative in compression, SAE J211): peak and VC.
    #[arg(long, value_name = "CH")]
    chest_deflection: Option<String>,
    /// Upper-neck Fx, Fz, My: Nij (Hybrid III 50th, FMVSS 208), peak tension, compression and shear.
    #[arg(long, value_delimiter = ',', value_name = "FX,FZ,MY")]
    neck: Vec<String>,
    /// Femur axial force channel(s), one femur each (N unless the header says kN; compression negative).
    #[arg(long, value_delimiter = ',', value_name = "CH[,CH]")]
    femur_force: Vec<String>,
    /// Hybrid III knee slider displacement channel(s), one knee each (m unless the header says mm; negative in compression).
    #[arg(long, value_delimiter = ',', value_name = "CH[,CH]")]
    knee_slider: Vec<String>,
    /// Tibia moment and force channels of one load cell.
    #[arg(long, value_delimiter = ',', value_name = "MX,MY,FZ")]
    tibia: Vec<String>,
    /// Pedestrian legform: upper tibia acceleration, knee bending angle (deg), knee shear displacement (m).
    #[arg(long, value_delimiter = ',', value_name = "ACCEL,BENDING,SHEAR")]
    legform: Vec<String>,
    /// Head angular velocity about x, y, z (rad/s unless the header says deg/s), or one pattern matching the three: BrIC.
    #[arg(long, value_delimiter = ',', value_name = "WX,WY,WZ")]
    head_angular_velocity: Vec<String>,
    /// Filter a raw channel at this class instead of its criterion's, e.g. `--cfc 12NECKUP00H3FOZ?=600`.
    #[arg(long, value_name = "CH=CLASS")]
    cfc: Vec<String>,
    /// Time column in seconds (default: the first column).
    #[arg(long, value_name = "NAME")]
    time_column: Option<String>,
    /// Use the channels as given (no CFC filtering).
    #[arg(long)]
    no_filter: bool,
    /// Resample irregular CSV samples onto a uniform grid of this interval (s).
    #[arg(long, value_name = "DT")]
    resample: Option<f64>,
    /// Femur corridor on the longest continuous exceedance instead of the cumulative time.
    #[arg(long)]
    femur_continuous: bool,
    /// Tibia Index only while the tibia is in compression.
    #[arg(long)]
    tibia_compression_only: bool,
    /// Protocol whose limits rate the criteria; one per run, never mixed
    /// (values it sets no limit for are listed without one).
    #[arg(long, value_enum, default_value_t = ProtocolArg::Fmvss208)]
    protocol: ProtocolArg,
    /// Output format; every format holds the same rows and columns.
    #[arg(long, value_enum, default_value_t = output::Format::Table)]
    format: output::Format,
}

/// The protocols of `--protocol`.
#[derive(ValueEnum, Clone, Copy, Debug)]
enum ProtocolArg {
    /// FMVSS 208 occupant limits: HIC15 700, HIC36 1000, chest 3 ms 60 g, deflection 63 mm, Nij 1, neck 4170/4000 N, femur axial 10 kN.
    Fmvss208,
    /// Euro NCAP adult occupant sliding scales: HIC15, head 3 ms, chest deflection, VC, femur, Tibia Index, tibia compression.
    EuroNcapFrontal,
    /// UN GTR 9 / UN R127 pedestrian: headform HIC15 1000 (1700 on a relaxation zone), legform 170 g, 19°, 6 mm.
    Gtr9Pedestrian,
}

impl From<ProtocolArg> for Protocol {
    fn from(p: ProtocolArg) -> Self {
        match p {
            ProtocolArg::Fmvss208 => Protocol::Fmvss208,
            ProtocolArg::EuroNcapFrontal => Protocol::EuroNcapFrontal,
            ProtocolArg::Gtr9Pedestrian => Protocol::Gtr9Pedestrian,
        }
    }
}

/// Acceleration unit of the input channels.
#[derive(ValueEnum, Clone, Copy, Debug)]
enum AccelUnit {
    /// Standard gravity.
    G,
    /// Metres per second squared.
    #[value(name = "m/s2")]
    Ms2,
}

/// Runs the command.
pub fn execute(args: Args) -> Result<(), String> {
    let protocol = Protocol::from(args.protocol);
    let mut tests = Vec::new();
    for path in &args.files {
        let file = path.display().to_string();
        let source = ChannelSource::open(path, args.time_column.as_deref(), args.resample)
            .map_err(|e| e.to_string())?;
        let input = select::input(&source, &args)?;
        let report = compute_report(&input).map_err(|e| format!("{file}: {e}"))?;
        tests.push((file, report.rows(protocol)));
    }
    output::print(args.format, protocol, &tests)
}
