//! Occupant rigid-wall cases: the three-wheeler hits a rigid wall and the
//! seated Hybrid III 50th (driver or one of the rear passengers, with the
//! driver ahead of them) is thrown into the interior, unbelted or in a
//! retrofitted lap or lap + shoulder belt
//! (Mukherjee, Mohan & Gawade 2007). The run is in the vehicle frame: the crash pulse
//! is a uniform inertial field (DESIGN.md §5).
//!
//! An [`OccupantCase`] is the template of the case files
//! `cases/occupant_<seat>_<belt>_30.toml`: [`OccupantCase::to_toml`] writes
//! exactly those files, so `injury-sim occupant` and `injury-sim run` give
//! the same result.

use super::padding::Padding;
use super::pedestrian::MAX_SPEED_KMH;
use crate::signal::units::{infer_unit, scale, Quantity, STANDARD_GRAVITY};
use crate::signal::ChannelTable;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Default pulse duration, s: half-sine over 0.10 s (Mukherjee, Mohan & Gawade 2007:
/// the paper's "1.5 s" is read as a slipped decimal; ≈ 0.4 m of crush).
pub const DEFAULT_PULSE_DURATION_S: f64 = 0.10;
/// Pulse durations accepted, s: the sweep range of Mukherjee, Mohan & Gawade 2007
/// (0.06–0.15 s) with a margin.
pub const PULSE_DURATION_RANGE_S: (f64, f64) = (0.02, 0.5);
/// Default simulated time, s (Mukherjee, Mohan & Gawade 2007: "simulate ≥ 0.2 s").
pub const DEFAULT_DURATION_S: f64 = 0.2;
/// Integration step, s: the largest at which every criterion of ten of the
/// twelve seat × belt cases at 30 km/h is within 1 % of the 1.25e-6 s
/// answer (cases/studies/convergence_occupant.toml). The driver in a lap
/// belt decides it: neck compression 0.54 % off at 2.5e-6 s, 1.70 % at
/// 5e-6 s (the other nine converge at 5e-6 s). The unbelted driver and
/// centre passenger are not step-converged but start-sensitive: their
/// 2.5e-6 and 5e-6 s runs agree, the 1.25e-6 s run (which settles to a
/// rest state 1e-4 m/s² apart) takes another branch (tibia index 36 %,
/// HIC15 89 % apart) — a head or knee contact with a thin tube that
/// happens or not.
pub const TIME_STEP: f64 = 2.5e-6;
/// What the case files say of their time step (the convergence study).
pub const TIME_STEP_NOTE: &str =
    "converged: every criterion within 1 % of 1.25e-6 s; unbelted driver and centre passenger start-sensitive (cases/studies/convergence_occupant.toml)";
/// Longest run on a recorded vehicle motion, s (a lift, the shield strike
/// and a roll onto the side take 1-2 s).
pub const MAX_MOTION_DURATION_S: f64 = 5.0;
/// The settling of a case on a recorded motion: a cab held tilted (a run
/// started at the lift, 8.5° of roll) lets the passengers' forearms creep
/// for longer (3.6 s to rest at 8.5°, against 0.64 s level).
pub const MOTION_SETTLE_LINE: &str = "settle = { max_time = 5.0 }  # at rest on the seat before t = 0, the cab held still at the motion's first pose (tilted: slower)";
/// A measured pulse may differ from `--speed` by this fraction of Δv.
pub const SPEED_TOLERANCE: f64 = 0.05;
/// A data file every occupant case includes, relative to the data root (the
/// CLI finds the root by it).
pub const COMMON: &str = "cases/common/occupant_three_wheeler.toml";
/// The padding characteristic `--padding` uses (interior.toml).
pub const PADDING_CHARACTERISTIC: &str = "interior_padding";
/// Default thickness of that layer, m (interior.toml: the table's thickness).
pub const PADDING_THICKNESS_M: f64 = 0.05;
/// Interior surfaces `--padding` takes (interior.toml): the knee zones, the
/// head zones, then the other rigid parts an occupant can reach. Seat
/// cushions and backrests are foam already; the floor carries the feet.
pub const SURFACES: [&str; 24] = [
    "driver_knee_zone",
    "passenger_knee_zone",
    "dash_lower_edge",
    "windshield_inner",
    "windshield_frame_upper",
    "windshield_frame_lower",
    "windshield_pillar_left",
    "windshield_pillar_right",
    "roof_frame_front",
    "roof_hoop_middle",
    "roof_hoop_rear",
    "roof_rail_left",
    "roof_rail_right",
    "handlebar",
    "steering_column",
    "dashboard_top",
    "dash_edge",
    "grab_rail",
    "driver_seat_back",
    "partition_front_left",
    "partition_front_right",
    "footwell_front",
    "shield_inner_left",
    "shield_inner_right",
];

/// The name (channel and criterion prefix) of the driver in a passenger case.
pub const DRIVER: &str = "driver";
/// The cab's interior, shared by the dummies of a case, relative to the data root.
pub const INTERIOR: &str = "vehicle_geometry/three_wheeler/interior.toml";
/// Contacts of a passenger with the driver ahead, relative to the data root.
pub const PASSENGER_DRIVER_CONTACTS: &str = "cases/common/passenger_driver_contacts.toml";

/// A seat's files, relative to the data root: the seat (dummy, interior and
/// contacts) and the belt.
fn seat_files(seat: Seat, belt: Belt) -> Vec<String> {
    let seat = seat.file_name();
    let mut files = vec![format!("cases/common/seat_{seat}.toml")];
    match belt {
        Belt::None => {}
        Belt::Lap => files.push(format!(
            "vehicle_geometry/three_wheeler/belts/{seat}_lap.toml"
        )),
        Belt::LapShoulder => files.push(format!(
            "vehicle_geometry/three_wheeler/belts/{seat}_lap_shoulder.toml"
        )),
    }
    files
}

/// Where the occupant sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seat {
    Driver,
    PassengerLeft,
    PassengerCentre,
    PassengerRight,
}

impl Seat {
    /// All seats, in the order the case files list them.
    pub const ALL: [Seat; 4] = [
        Seat::Driver,
        Seat::PassengerLeft,
        Seat::PassengerCentre,
        Seat::PassengerRight,
    ];

    /// The command-line name, e.g. `passenger-left`.
    pub fn arg(self) -> &'static str {
        match self {
            Seat::Driver => "driver",
            Seat::PassengerLeft => "passenger-left",
            Seat::PassengerCentre => "passenger-centre",
            Seat::PassengerRight => "passenger-right",
        }
    }

    /// The ISO/TS 13499 seat position: the driver sits on the centreline
    /// in front (`2`, front middle, as a motorcycle rider), the passengers
    /// on the bench behind (`4`, `5`, `6`: 2nd row left, middle, right).
    pub fn iso_position(self) -> char {
        match self {
            Seat::Driver => '2',
            Seat::PassengerLeft => '4',
            Seat::PassengerCentre => '5',
            Seat::PassengerRight => '6',
        }
    }

    /// The name in file names, e.g. `passenger_left`.
    pub fn file_name(self) -> String {
        self.arg().replace('-', "_")
    }

    /// Parses a command-line name.
    pub fn parse(s: &str) -> Result<Seat, String> {
        Seat::ALL.into_iter().find(|x| x.arg() == s).ok_or_else(|| {
            let names: Vec<&str> = Seat::ALL.iter().map(|x| x.arg()).collect();
            format!("--seat {s}: unknown seat (seats: {})", names.join(", "))
        })
    }
}

/// The belt the occupant wears.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Belt {
    None,
    /// 2-point lap belt.
    Lap,
    /// 3-point lap and diagonal shoulder belt.
    LapShoulder,
}

impl Belt {
    /// All variants, in the order the case files list them.
    pub const ALL: [Belt; 3] = [Belt::None, Belt::Lap, Belt::LapShoulder];

    /// The command-line name, e.g. `lap-shoulder`.
    pub fn arg(self) -> &'static str {
        match self {
            Belt::None => "none",
            Belt::Lap => "lap",
            Belt::LapShoulder => "lap-shoulder",
        }
    }

    /// Parses a command-line name.
    pub fn parse(s: &str) -> Result<Belt, String> {
        Belt::ALL.into_iter().find(|x| x.arg() == s).ok_or_else(|| {
            let names: Vec<&str> = Belt::ALL.iter().map(|x| x.arg()).collect();
            format!("--belt {s}: unknown belt (belts: {})", names.join(", "))
        })
    }
}

/// The vehicle's deceleration in the crash.
#[derive(Debug, Clone, PartialEq)]
pub enum CrashPulse {
    /// Half-sine removing the whole impact speed (a rigid wall, no rebound)
    /// over `duration_s`.
    HalfSine { duration_s: f64 },
    /// A measured vehicle x acceleration: rows [t (s), ax (m/s²)] read from
    /// `source`.
    Measured {
        source: PathBuf,
        rows: Vec<[f64; 2]>,
    },
    /// The vehicle's recorded 6-DOF motion (`motion.csv` of `injury-sim
    /// manoeuvre`) moving the cab, from motion time `start_s` (None: the
    /// file's first time) on.
    Motion { file: PathBuf, start_s: Option<f64> },
}

impl CrashPulse {
    /// Reads a measured pulse from a CSV: the first column is time in s, the
    /// next the vehicle's x acceleration in g or m/s² (from its header unit,
    /// e.g. `ax (g)` or `accel_x_g`; negative in a frontal crash, SAE J211).
    /// Time must increase strictly; the error names the file, line and value.
    pub fn read_csv(path: &Path) -> Result<CrashPulse, String> {
        let table = ChannelTable::read(path, None).map_err(|e| e.to_string())?;
        let header = table.headers().get(1).ok_or_else(|| {
            format!(
                "{}: a pulse file needs a time column and an acceleration column",
                path.display()
            )
        })?;
        let unit = infer_unit(header).ok_or_else(|| {
            format!(
                "{}: column '{header}': no unit; write it as 'ax (g)' or 'ax (m/s2)'",
                path.display()
            )
        })?;
        let to_g = scale(
            &unit,
            Quantity::Acceleration,
            &path.display().to_string(),
            header,
        )
        .map_err(|e| e.to_string())?;
        let values = table.values(header).map_err(|e| e.to_string())?;
        let rows = table
            .time()
            .iter()
            .zip(values)
            .map(|(&t, &a)| [t, a * to_g * STANDARD_GRAVITY])
            .collect();
        Ok(CrashPulse::Measured {
            source: path.to_path_buf(),
            rows,
        })
    }

    /// Velocity the pulse removes, m/s (positive for a frontal deceleration).
    pub fn delta_v(&self, speed_ms: f64) -> f64 {
        match self {
            CrashPulse::HalfSine { .. } => speed_ms,
            CrashPulse::Measured { rows, .. } => -rows
                .windows(2)
                .map(|w| 0.5 * (w[0][1] + w[1][1]) * (w[1][0] - w[0][0]))
                .sum::<f64>(),
            CrashPulse::Motion { .. } => 0.0,
        }
    }
}

/// One occupant rigid-wall impact.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupantCase {
    /// Impact speed, km/h.
    pub speed_kmh: f64,
    pub seat: Seat,
    pub belt: Belt,
    pub pulse: CrashPulse,
    /// Interior surfaces given an `interior_padding` layer.
    pub padding: Vec<Padding>,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Integration step, s ([`TIME_STEP`] unless a convergence study varies it).
    pub time_step_s: f64,
}

impl OccupantCase {
    /// The standard case: half-sine pulse of the default duration, no padding.
    pub fn new(speed_kmh: f64, seat: Seat, belt: Belt) -> Self {
        OccupantCase {
            speed_kmh,
            seat,
            belt,
            pulse: CrashPulse::HalfSine {
                duration_s: DEFAULT_PULSE_DURATION_S,
            },
            padding: Vec::new(),
            duration_s: DEFAULT_DURATION_S,
            time_step_s: TIME_STEP,
        }
    }

    /// Checks the numbers; the error is one line naming the argument.
    pub fn check(&self) -> Result<(), String> {
        super::check_time_step(self.time_step_s)?;
        let s = self.speed_kmh;
        let motion = matches!(self.pulse, CrashPulse::Motion { .. });
        if !motion && !(s.is_finite() && s > 0.0 && s <= MAX_SPEED_KMH) {
            return Err(format!(
                "--speed {s}: must be above 0 and at most {MAX_SPEED_KMH} km/h (the three-wheeler's top speed is 55 km/h)"
            ));
        }
        match &self.pulse {
            CrashPulse::HalfSine { duration_s: t } => {
                let (lo, hi) = PULSE_DURATION_RANGE_S;
                if !(t.is_finite() && *t >= lo && *t <= hi) {
                    return Err(format!(
                        "--pulse-duration {t}: must be between {lo} and {hi} s (Mukherjee, Mohan & Gawade 2007 sweeps 0.06–0.15 s)"
                    ));
                }
            }
            CrashPulse::Measured { source, .. } => {
                let (dv, v) = (self.pulse.delta_v(s / 3.6), s / 3.6);
                if (dv - v).abs() > SPEED_TOLERANCE * v {
                    return Err(format!(
                        "--pulse {}: the pulse removes {:.1} km/h but --speed is {s} km/h (a frontal pulse is negative x acceleration)",
                        source.display(),
                        dv * 3.6
                    ));
                }
            }
            CrashPulse::Motion { .. } => {}
        }
        let d = self.duration_s;
        let longest = if motion { MAX_MOTION_DURATION_S } else { 1.0 };
        if !(d.is_finite() && d > 0.0 && d <= longest) {
            return Err(format!(
                "--duration {d}: must be above 0 and at most {longest} s"
            ));
        }
        for p in &self.padding {
            p.check(&SURFACES)?;
        }
        Ok(())
    }

    /// Report folder and case name, e.g. `occupant_driver_lap_shoulder_30`;
    /// variants of the standard cases add what differs.
    pub fn name(&self) -> String {
        if let CrashPulse::Motion { file, start_s } = &self.pulse {
            let mut n = format!(
                "occupant_{}_{}_motion",
                self.seat.file_name(),
                self.belt.arg().replace('-', "_")
            );
            if let Some(run) = file.parent().and_then(|d| d.file_name()) {
                let _ = write!(n, "_{}", run.to_string_lossy());
            }
            if let Some(t) = start_s {
                let _ = write!(n, "_from{t}s");
            }
            let _ = write!(n, "_{}s", self.duration_s);
            n.push_str(&super::padding::folder_suffix(&self.padding));
            return n;
        }
        let mut n = format!(
            "occupant_{}_{}_{}",
            self.seat.file_name(),
            self.belt.arg().replace('-', "_"),
            self.speed_kmh
        );
        match &self.pulse {
            CrashPulse::HalfSine { duration_s } if *duration_s != DEFAULT_PULSE_DURATION_S => {
                let _ = write!(n, "_pulse{duration_s}s");
            }
            CrashPulse::HalfSine { .. } => {}
            CrashPulse::Measured { source, .. } => {
                let stem = source.file_stem().unwrap_or_default().to_string_lossy();
                let _ = write!(n, "_pulse_{stem}");
            }
            CrashPulse::Motion { .. } => {}
        }
        if self.duration_s != DEFAULT_DURATION_S {
            let _ = write!(n, "_{}s", self.duration_s);
        }
        n.push_str(&super::padding::folder_suffix(&self.padding));
        n
    }

    /// The data files the case file includes, relative to the data root: a
    /// driver case the seat (dummy, interior and contacts) and the belt; a
    /// passenger case, whose dummies are [`OccupantCase::dummies`], the
    /// shared interior and the contacts between the passenger and the
    /// driver.
    pub fn includes(&self) -> Vec<String> {
        match self.seat {
            Seat::Driver => seat_files(self.seat, self.belt),
            _ => vec![INTERIOR.to_string(), PASSENGER_DRIVER_CONTACTS.to_string()],
        }
    }

    /// The dummies of a passenger case and their files: the passenger
    /// (unnamed, so its channels and criteria keep their names) and the
    /// driver in front, in the same belt (the vehicle is the thing tested: a
    /// belt retrofit fits every seat). A driver case has none.
    pub fn dummies(&self) -> Vec<(&'static str, Vec<String>)> {
        match self.seat {
            Seat::Driver => Vec::new(),
            seat => vec![
                ("", seat_files(seat, self.belt)),
                (DRIVER, seat_files(Seat::Driver, self.belt)),
            ],
        }
    }

    /// The case with a recorded motion's file named from the folder `dir`
    /// that will hold its case.toml (other cases unchanged).
    pub fn seen_from(&self, dir: &Path) -> Result<OccupantCase, String> {
        let mut case = self.clone();
        if let CrashPulse::Motion { file, .. } = &mut case.pulse {
            *file = PathBuf::from(super::run::include_path(file, dir)?);
        }
        Ok(case)
    }

    /// The case file. `root` is the data root (the folder holding `cases/`
    /// and `vehicle_geometry/`) as the case file will see it.
    pub fn to_toml(&self, root: &str) -> String {
        let v = self.speed_kmh / 3.6;
        let mut t = String::new();
        let what = match &self.pulse {
            CrashPulse::Motion { .. } => {
                "Occupant in the three-wheeler's cab on a recorded manoeuvre".into()
            }
            _ => format!(
                "Occupant rigid-wall impact: three-wheeler at {} km/h",
                self.speed_kmh
            ),
        };
        let _ = writeln!(
            t,
            "# {what}, Hybrid III 50th in the\n\
             # {} seat, belt: {} (Mukherjee, Mohan & Gawade 2007). Written by `injury-sim occupant`\n\
             # (src/cases/occupant.rs); `injury-sim run` on this file gives the same result.\n",
            self.seat.arg(),
            self.belt.arg()
        );
        let quoted = |files: &[String]| -> String {
            let q: Vec<String> = files.iter().map(|f| format!("\"{root}/{f}\"")).collect();
            q.join(", ")
        };
        let _ = writeln!(t, "include = [{}]\n", quoted(&self.includes()));
        for (name, files) in self.dummies() {
            let _ = match name {
                "" => writeln!(t, "[[dummy]]  # the passenger\ninclude = [{}]\n", quoted(&files)),
                _ => writeln!(
                    t,
                    "[[dummy]]  # ahead of the partition, belt: {}\nname = \"{name}\"\ninclude = [{}]\n",
                    self.belt.arg(),
                    quoted(&files)
                ),
            };
        }
        let _ = writeln!(
            t,
            "[simulation]\nend_time = {:?}\ntime_step = {:?}  # {TIME_STEP_NOTE}\n{}\n",
            self.duration_s,
            self.time_step_s,
            match self.pulse {
                CrashPulse::Motion { .. } => MOTION_SETTLE_LINE,
                _ => super::SETTLE_LINE,
            }
        );
        match &self.pulse {
            CrashPulse::HalfSine { duration_s } => {
                let _ = writeln!(
                    t,
                    "[pulse]  # rigid wall, no rebound: the vehicle loses {} km/h\n\
                     shape = \"half_sine\"\ndelta_v = [{:?}, 0.0, 0.0]\nduration = {duration_s:?}",
                    self.speed_kmh, -v
                );
            }
            CrashPulse::Measured { source, rows } => {
                let _ = writeln!(
                    t,
                    "[pulse]  # measured, from {}\nshape = \"table\"\ntable = [",
                    source.display()
                );
                for [time, a] in rows {
                    let _ = writeln!(t, "  [{time:?}, {a:?}, 0.0, 0.0],");
                }
                t.push_str("]\n");
            }
            CrashPulse::Motion { file, start_s } => {
                let _ = writeln!(
                    t,
                    "[vehicle_motion]  # the cab follows the vehicle's recorded 6-DOF motion (frame V)\nfile = {:?}",
                    file.to_string_lossy()
                );
                if let Some(s) = start_s {
                    let _ = writeln!(t, "start = {s:?}");
                }
            }
        }
        for p in &self.padding {
            t.push_str(&p.to_override(PADDING_CHARACTERISTIC));
        }
        t
    }
}
