//! The dummies injury-sim exports to ISO-MME, and where each of their
//! sensors sits in ISO/TS 13499 terms: main location and two fine locations
//! per sensor name, the dummy's type code as the third fine location, and the
//! SAE J211-1 channel class of each kind of channel.

use crate::signal::Cfc;

/// A dummy model: its name, ISO/TS 13499 type code, default test object and
/// position, and the sensors that tell it apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dummy {
    /// In words, e.g. "Hybrid III 50th male".
    pub name: &'static str,
    /// Fine location 3 of every channel (`H3`, `VH`).
    pub type_code: &'static str,
    /// Test object (`1`: vehicle 1; `D`: dummy) and position (`0`: undefined).
    pub placement: [char; 2],
    /// Sensor names all present in a case that carries this dummy.
    pub marks: &'static [&'static str],
    /// Every sensor of the dummy that has an ISO location.
    pub sensors: &'static [&'static str],
}

/// The Hybrid III 50th male of `dummies/hybrid3_50m.toml`, told apart by its
/// upper neck load cell. Test object vehicle 1; the seat position is set by
/// the occupant case (undefined, `0`, otherwise).
pub const HYBRID_III_50M: Dummy = Dummy {
    name: "Hybrid III 50th male",
    type_code: "H3",
    placement: ['1', '0'],
    marks: &["neck_upper", "femur_left", "femur_right"],
    sensors: &[
        "head",
        "neck_upper",
        "chest",
        "chest_deflection",
        "pelvis",
        "femur_left",
        "femur_right",
        "tibia_upper_left",
        "tibia_upper_right",
        "tibia_lower_left",
        "tibia_lower_right",
    ],
};

/// The 50th-percentile male pedestrian of `dummies/pedestrian_50m.toml`, told
/// apart by its knee joints: a human body model, not a hardware dummy, so its
/// type code is ISO/TS 13499's `VH` (50th percentile human male); test object
/// `D` (the dummy itself), position undefined.
pub const PEDESTRIAN_50M: Dummy = Dummy {
    name: "50th percentile male pedestrian (human body model)",
    type_code: "VH",
    placement: ['D', '0'],
    marks: &["knee_left", "knee_right", "femur_left", "femur_right"],
    sensors: &[
        "head",
        "head_cg",
        "pelvis_cg",
        "femur_left",
        "femur_right",
        "tibia_upper_left",
        "tibia_upper_right",
        "tibia_lower_left",
        "tibia_lower_right",
    ],
};

/// Sensor name (the naming scheme every dummy shares) → ISO/TS 13499 main
/// location and fine locations 1 and 2 (8 characters).
const LOCATIONS: &[(&str, &str)] = &[
    ("head", "HEAD0000"),
    ("head_cg", "HEAD0000"),
    ("neck_upper", "NECKUP00"),
    ("chest", "CHST0000"),
    ("chest_deflection", "CHST0000"),
    ("pelvis", "PELV0000"),
    ("pelvis_cg", "PELV0000"),
    ("h_point", "HPNT0000"),
    ("femur_left", "FEMRLE00"),
    ("femur_right", "FEMRRI00"),
    ("tibia_upper_left", "TIBILEUP"),
    ("tibia_upper_right", "TIBIRIUP"),
    ("tibia_lower_left", "TIBILELO"),
    ("tibia_lower_right", "TIBIRILO"),
];

impl Dummy {
    /// The dummy a case carries, recognised among the sensor `names`; none
    /// when no dummy's marks are all there.
    pub fn recognise(names: &[&str]) -> Option<&'static Dummy> {
        [&HYBRID_III_50M, &PEDESTRIAN_50M]
            .into_iter()
            .find(|d| d.marks.iter().all(|m| names.contains(m)))
    }

    /// The ISO location of the dummy's sensor `name`; none when the dummy
    /// has no such sensor.
    pub fn location(&self, name: &str) -> Option<&'static str> {
        self.sensors
            .contains(&name)
            .then(|| location(name))
            .flatten()
    }
}

/// The 8-character ISO location of the sensor named `name`, if it is a dummy
/// location.
pub fn location(name: &str) -> Option<&'static str> {
    LOCATIONS.iter().find(|(s, _)| *s == name).map(|(_, l)| *l)
}

/// The SAE J211-1 channel class of a dummy channel, by main location and
/// physical dimension: head and pelvis acceleration and neck forces CFC
/// 1000; neck moments, femur and tibia loads CFC 600; chest acceleration
/// and deflection and tibia acceleration CFC 180; head angular velocity CFC
/// 60 (the class BrIC filters each component at, Takhounts et al. 2013) and
/// angular acceleration the same [E: the class of the velocity it is the
/// derivative of; no class of its own found]. Positions (`DS` outside the
/// chest) stay unfiltered.
pub fn channel_class(location: &str, dimension: &str) -> Option<Cfc> {
    match (&location[..4], dimension) {
        ("HEAD" | "PELV", "AC") | ("NECK", "FO") => Some(Cfc::C1000),
        ("NECK", "MO") | ("FEMR" | "TIBI", "FO" | "MO") => Some(Cfc::C600),
        ("CHST", "AC" | "DS") | ("TIBI", "AC") => Some(Cfc::C180),
        ("HEAD", "AV" | "AA") => Some(Cfc::C60),
        _ => None,
    }
}

/// The ISO/TS 13499 filter-class letter of a channel class.
pub fn filter_class(cfc: Cfc) -> char {
    match cfc {
        Cfc::C1000 => 'A',
        Cfc::C600 => 'B',
        Cfc::C180 => 'C',
        Cfc::C60 => 'D',
    }
}
