//! Which channels `criteria` takes from a test: the options' columns, codes
//! and code patterns, or a dummy's standard set, each with how it is to be
//! filtered (the filter-class letter of its code, `--cfc`, `--no-filter`).

use super::dummy::PositionArg;
use super::{AccelUnit, Args};
use injury_sim::criteria::report::{ChannelGroup, CriteriaInput, Filtering};
use injury_sim::criteria::DurationMode;
use injury_sim::signal::{
    Cfc, ChannelSource, FilterState, IsoCode, IsoPattern, Quantity, Selected, SignalError,
};
use std::cell::Cell;

/// The channels to evaluate in `source`, as the options name them.
pub fn input(source: &ChannelSource, args: &Args) -> Result<CriteriaInput, String> {
    let file = source.path();
    let cfc = args
        .cfc
        .iter()
        .map(|s| parse_cfc(s).map(|(ch, c)| (ch, c, Cell::new(false))))
        .collect::<Result<Vec<_>, _>>()?;
    let accel_unit = args.accel_unit.map(|u| match u {
        AccelUnit::G => "g",
        AccelUnit::Ms2 => "m/s2",
    });
    let p = Picker {
        source,
        file: &file,
        cfc,
    };
    let mut input = match args.dummy {
        Some(d) => p.dummy_set(d, args.position.map(PositionArg::iso), accel_unit)?,
        None => CriteriaInput::default(),
    };
    let acc = Quantity::Acceleration;
    if !args.head_accel.is_empty() {
        input.head = Some(p.components("head", &args.head_accel, acc, accel_unit)?);
    }
    if !args.chest_accel.is_empty() {
        input.chest = Some(p.components("chest", &args.chest_accel, acc, accel_unit)?);
    }
    if let Some(d) = &args.chest_deflection {
        let d = std::slice::from_ref(d);
        input.chest_deflection = Some(p.fixed("--chest-deflection", "", d, &[Quantity::Length])?);
    }
    if !args.neck.is_empty() {
        let q = [Quantity::Force, Quantity::Force, Quantity::Moment];
        input.neck = Some(p.fixed("--neck", "", &args.neck, &q)?);
    }
    if !args.femur_force.is_empty() {
        input.femur = p.each("--femur-force", &args.femur_force, Quantity::Force)?;
    }
    if !args.knee_slider.is_empty() {
        input.knee = p.each("--knee-slider", &args.knee_slider, Quantity::Length)?;
    }
    if !args.tibia.is_empty() {
        let q = [Quantity::Moment, Quantity::Moment, Quantity::Force];
        input.tibia = vec![p.fixed("--tibia", "", &args.tibia, &q)?];
    }
    if !args.legform.is_empty() {
        let q = [Quantity::Acceleration, Quantity::Angle, Quantity::Length];
        input.legform = Some(p.fixed("--legform", "", &args.legform, &q)?);
    }
    if !args.head_angular_velocity.is_empty() {
        let q = [Quantity::AngularVelocity; 3];
        let w = &args.head_angular_velocity;
        input.bric = Some(p.fixed("--head-angular-velocity", "", w, &q)?);
    }
    if let Some((ch, _, _)) = p.cfc.iter().find(|(_, _, used)| !used.get()) {
        return Err(format!("{file}: --cfc {ch}: no selected channel matches"));
    }
    let none = input.head.is_none()
        && input.chest.is_none()
        && input.chest_deflection.is_none()
        && input.neck.is_none()
        && input.femur.is_empty()
        && input.tibia.is_empty()
        && input.knee.is_empty()
        && input.legform.is_none()
        && input.bric.is_none();
    if none {
        return Err(format!("{file}: no channels selected; use --dummy, --head-accel, --chest-accel, --chest-deflection, --neck, --femur-force, --knee-slider, --tibia, --legform or --head-angular-velocity"));
    }
    input.filter = !args.no_filter;
    input.femur_mode = match args.femur_continuous {
        true => DurationMode::Continuous,
        false => DurationMode::Cumulative,
    };
    input.tibia_compression_only = args.tibia_compression_only;
    Ok(input)
}

/// `CH=CLASS` of `--cfc`.
fn parse_cfc(s: &str) -> Result<(String, Cfc), String> {
    let bad = || format!("--cfc {s}: expected CHANNEL=CLASS with CLASS 1000, 600, 180 or 60");
    let (ch, class) = s.rsplit_once('=').ok_or_else(bad)?;
    let cfc = match class.trim() {
        "1000" => Cfc::C1000,
        "600" => Cfc::C600,
        "180" => Cfc::C180,
        "60" => Cfc::C60,
        _ => return Err(bad()),
    };
    Ok((ch.trim().to_string(), cfc))
}

/// Selects channels of one test and records which `--cfc` entries applied.
pub(super) struct Picker<'a> {
    pub(super) source: &'a ChannelSource,
    pub(super) file: &'a str,
    cfc: Vec<(String, Cfc, Cell<bool>)>,
}

impl Picker<'_> {
    /// An accelerometer group: every channel the specs match, the x, y, z
    /// components in that order (a resultant channel only when no
    /// component matched). Warns when fewer than three axes remain.
    pub(super) fn components(
        &self,
        region: &str,
        specs: &[String],
        quantity: Quantity,
        unit: Option<&str>,
    ) -> Result<ChannelGroup, String> {
        let mut found: Vec<Selected> = Vec::new();
        for spec in specs {
            for s in self.source.select(spec, quantity, unit).map_err(msg)? {
                if !found.iter().any(|f| f.name == s.name) {
                    found.push(s);
                }
            }
        }
        if found.iter().any(|s| s.direction != Some('R')) {
            found.retain(|s| s.direction != Some('R'));
        }
        found.sort_by_key(|s| "XYZ".find(s.direction.unwrap_or(' ')).unwrap_or(3));
        if found.len() > 3 {
            let names = names(&found);
            return Err(format!(
                "{}: {region} acceleration: {} channels match ({names}); at most three components",
                self.file,
                found.len()
            ));
        }
        let resultant = found.len() == 1 && found[0].direction == Some('R');
        if found.len() < 3 && !resultant {
            log::warn!(
                "{}: {region} acceleration from {} axis/axes ({}): a resultant of fewer than three axes is not the criterion's resultant",
                self.file,
                found.len(),
                names(&found)
            );
        }
        self.group(region, "", found)
    }

    /// One single-channel group per spec (femurs, knees), told apart by
    /// their channel names when there are several.
    fn each(
        &self,
        option: &str,
        specs: &[String],
        quantity: Quantity,
    ) -> Result<Vec<ChannelGroup>, String> {
        let several = specs.len() > 1;
        (specs.iter())
            .map(|f| {
                let part = if several { f.as_str() } else { "" };
                self.fixed(option, part, std::slice::from_ref(f), &[quantity])
            })
            .collect()
    }

    /// A group of one channel per quantity in `quantities`, one spec each;
    /// for three quantities a single spec may match the x, y and z channels.
    pub(super) fn fixed(
        &self,
        option: &str,
        part: &str,
        specs: &[String],
        quantities: &[Quantity],
    ) -> Result<ChannelGroup, String> {
        let region = option.trim_start_matches("--").replace('-', " ");
        let n = quantities.len();
        let found = if specs.len() == 1 && n == 3 && self.is_iso() {
            let found = self.source.select(&specs[0], quantities[0], None);
            let mut found = found.map_err(msg)?;
            found.retain(|s| s.direction != Some('R'));
            found.sort_by_key(|s| "XYZ".find(s.direction.unwrap_or(' ')).unwrap_or(3));
            let dirs: String = found.iter().filter_map(|s| s.direction).collect();
            if dirs != "XYZ" {
                return Err(format!(
                    "{}: {option} {}: needs one x, y and z channel, matches {}",
                    self.file,
                    specs[0],
                    names(&found)
                ));
            }
            found
        } else if specs.len() != n {
            return Err(format!(
                "{}: {option} takes {n} channel(s), got {}: {}",
                self.file,
                specs.len(),
                specs.join(",")
            ));
        } else {
            specs
                .iter()
                .zip(quantities)
                .map(|(s, q)| self.source.select_one(s, *q, None).map_err(msg))
                .collect::<Result<Vec<_>, _>>()?
        };
        self.group(&region, part, found)
    }

    pub(super) fn is_iso(&self) -> bool {
        matches!(self.source, ChannelSource::IsoMme(_))
    }

    /// The group of `found`, each channel's filtering from its code's
    /// filter class and the `--cfc` entries that match it.
    fn group(
        &self,
        region: &str,
        part: &str,
        found: Vec<Selected>,
    ) -> Result<ChannelGroup, String> {
        let filtering = found
            .iter()
            .map(|s| {
                let over = self.cfc.iter().find(|(ch, _, _)| self.names_channel(ch, &s.name));
                match (s.state, over) {
                    (FilterState::Filtered(c), Some((ch, _, _))) => Err(format!(
                        "{}: --cfc {ch}: channel {} is already filtered at CFC {}; --cfc applies to raw channels",
                        self.file,
                        s.name,
                        c.hz()
                    )),
                    (FilterState::Filtered(c), None) => Ok(Filtering::Prefiltered(c)),
                    (_, Some((_, c, used))) => {
                        used.set(true);
                        Ok(Filtering::At(*c))
                    }
                    (_, None) => Ok(Filtering::Raw),
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let label = match part {
            "" => format!("{region} ({})", names(&found)),
            p => format!("{region} {p} ({})", names(&found)),
        };
        Ok(ChannelGroup {
            label,
            part: part.to_string(),
            signals: found.into_iter().map(|s| s.signal).collect(),
            filtering,
        })
    }

    /// True when `--cfc`'s channel `ch` names `name`: a code pattern
    /// matching the code, or the same column.
    fn names_channel(&self, ch: &str, name: &str) -> bool {
        match (IsoPattern::parse(ch), IsoCode::parse(name)) {
            (Ok(p), Ok(code)) if self.is_iso() => p.matches(&code),
            _ => ch == name,
        }
    }
}

pub(super) fn names(found: &[Selected]) -> String {
    let names: Vec<&str> = found.iter().map(|s| s.name.as_str()).collect();
    names.join(", ")
}

fn msg(e: SignalError) -> String {
    e.to_string()
}
