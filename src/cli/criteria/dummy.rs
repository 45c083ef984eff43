//! The standard channels of a dummy (`--dummy`, `--position`): the codes
//! the ISO-MME export writes for it (`report::iso_mme::dummies`), any test
//! object, the position given or any.

use super::select::Picker;
use clap::ValueEnum;
use injury_sim::cases::occupant::Seat;
use injury_sim::criteria::report::CriteriaInput;
use injury_sim::report::iso_mme::dummies::{Dummy, HYBRID_III_50M, PEDESTRIAN_50M};
use injury_sim::signal::{ChannelSource, IsoPattern, Quantity};

/// The dummies of `--dummy`.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum DummyArg {
    /// Hybrid III 50th male (type code H3).
    #[value(name = "hybrid3-50")]
    Hybrid3_50,
    /// 50th percentile male pedestrian (type code VH, human body model).
    #[value(name = "pedestrian-50")]
    Pedestrian50,
}

/// The seats of `--position` (ISO/TS 13499 position character).
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum PositionArg {
    /// The three-wheeler driver, front middle (`2`).
    Driver,
    /// Rear bench left (`4`).
    PassengerLeft,
    /// Rear bench middle (`5`).
    PassengerCentre,
    /// Rear bench right (`6`).
    PassengerRight,
    /// Front left (`1`), a car's driver.
    FrontLeft,
    /// Front right (`3`).
    FrontRight,
}

impl PositionArg {
    pub(super) fn iso(self) -> char {
        match self {
            PositionArg::Driver => Seat::Driver.iso_position(),
            PositionArg::PassengerLeft => Seat::PassengerLeft.iso_position(),
            PositionArg::PassengerCentre => Seat::PassengerCentre.iso_position(),
            PositionArg::PassengerRight => Seat::PassengerRight.iso_position(),
            PositionArg::FrontLeft => '1',
            PositionArg::FrontRight => '3',
        }
    }
}

impl Picker<'_> {
    /// The standard channels of `dummy` at `position` (any when `None`):
    /// head acceleration, upper neck Fx Fz My, chest acceleration and
    /// deflection, each femur's Fz, each tibia cell's Mx My Fz, and the
    /// knee sliders and head angular velocity when the test has them.
    pub(super) fn dummy_set(
        &self,
        dummy: DummyArg,
        position: Option<char>,
        accel_unit: Option<&str>,
    ) -> Result<CriteriaInput, String> {
        if !self.is_iso() {
            return Err(format!(
                "{}: --dummy needs an ISO-MME test (folder or .mme file)",
                self.file
            ));
        }
        let d: &Dummy = match dummy {
            DummyArg::Hybrid3_50 => &HYBRID_III_50M,
            DummyArg::Pedestrian50 => &PEDESTRIAN_50M,
        };
        let pos = position.unwrap_or('?');
        let code = |loc: &str, what: &str| format!("?{pos}{loc}{}{what}?", d.type_code);
        let at = |sensor: &str, what: &[&str]| {
            let loc = d.location(sensor)?;
            Some(what.iter().map(|w| code(loc, w)).collect::<Vec<_>>())
        };
        let mut input = CriteriaInput::default();
        let (force, moment) = (Quantity::Force, Quantity::Moment);
        if let Some(c) = at("head", &["ACX", "ACY", "ACZ"]) {
            input.head = Some(self.components("head", &c, Quantity::Acceleration, accel_unit)?);
        }
        if let Some(c) = at("chest", &["ACX", "ACY", "ACZ"]) {
            input.chest = Some(self.components("chest", &c, Quantity::Acceleration, accel_unit)?);
        }
        // Any fine location: Euro NCAP files write the deflection as CHST0003.
        let chest_any = |c: Vec<String>| -> Vec<String> {
            c.iter()
                .map(|c| c.replacen("CHST0000", "CHST????", 1))
                .collect()
        };
        if let Some(c) = at("chest_deflection", &["DSX"]).map(chest_any) {
            let g = self.fixed("chest deflection", "", &c, &[Quantity::Length])?;
            input.chest_deflection = Some(g);
        }
        if let Some(c) = at("neck_upper", &["FOX", "FOZ", "MOY"]) {
            input.neck = Some(self.fixed("neck", "", &c, &[force, force, moment])?);
        }
        for sensor in d.sensors.iter().filter(|s| s.starts_with("femur")) {
            let c = at(sensor, &["FOZ"]).unwrap_or_default();
            input
                .femur
                .push(self.fixed("femur", &part(sensor), &c, &[force])?);
        }
        let cells = d
            .sensors
            .iter()
            .filter(|s| s.starts_with("tibia_upper") || s.starts_with("tibia_lower"));
        for sensor in cells {
            let c = at(sensor, &["MOX", "MOY", "FOZ"]).unwrap_or_default();
            let q = [moment, moment, force];
            input
                .tibia
                .push(self.fixed("tibia", &part(sensor), &c, &q)?);
        }
        let indexed = |c: &String| match (self.source, IsoPattern::parse(c)) {
            (ChannelSource::IsoMme(test), Ok(p)) => test.select(&p).is_ok(),
            _ => false,
        };
        // The Hybrid III knee sliders, when the test has them (the export does not).
        if d.type_code == HYBRID_III_50M.type_code {
            for (loc, side) in [("KNSLLE00", "left"), ("KNSLRI00", "right")] {
                let c = [code(loc, "DSX")];
                if indexed(&c[0]) {
                    input
                        .knee
                        .push(self.fixed("knee slider", side, &c, &[Quantity::Length])?);
                }
            }
        }
        let av = at("head", &["AVX", "AVY", "AVZ"]).unwrap_or_default();
        let has_av = !av.is_empty() && av.iter().all(indexed);
        if has_av {
            let q = [Quantity::AngularVelocity; 3];
            input.bric = Some(self.fixed("head angular velocity", "", &av, &q)?);
        }
        Ok(input)
    }
}

/// "upper left" of `tibia_upper_l`, "left" of `femur_left`.
fn part(sensor: &str) -> String {
    let words: Vec<&str> = sensor
        .split('_')
        .skip(1)
        .map(|w| match w {
            "l" => "left",
            "r" => "right",
            w => w,
        })
        .collect();
    words.join(" ")
}
