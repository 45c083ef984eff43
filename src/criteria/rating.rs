//! Euro NCAP performance limits and points, and the pedestrian headform colour
//! bands (Euro NCAP AOP; UN GTR 9 / UN R127; Euro NCAP PTP). Status tags as in the
//! reference: [V] read in the source, [X] read in an open-source encoding,
//! [R] recalled from the primary document.

/// A higher (demanding) and a lower performance limit; lower values are better.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerformanceLimits {
    /// At or below: full points.
    pub higher: f64,
    /// At or above: zero points.
    pub lower: f64,
    /// Where the numbers come from.
    pub source: &'static str,
}

impl PerformanceLimits {
    /// Sliding scale: `max_points` at or better than `higher`, 0 at or worse
    /// than `lower`, linear between [V DYBBS8 reproduction of the protocol].
    pub fn points(&self, value: f64, max_points: f64) -> f64 {
        let f = ((self.lower - value) / (self.lower - self.higher)).clamp(0.0, 1.0);
        max_points * f
    }
}

/// Euro NCAP head HIC15: 500 / 700 [X pyisomme; R Euro NCAP AOP].
pub const HEAD_HIC15: PerformanceLimits = PerformanceLimits {
    higher: 500.0,
    lower: 700.0,
    source: "Euro NCAP AOP [X pyisomme]",
};
/// Euro NCAP head resultant 3 ms: 72 / 80 g [X pyisomme].
pub const HEAD_3MS: PerformanceLimits = PerformanceLimits {
    higher: 72.0,
    lower: 80.0,
    source: "Euro NCAP AOP [X pyisomme]",
};
/// Euro NCAP chest deflection, Hybrid III 50th: 22 / 42 mm [R Euro NCAP AOP].
pub const CHEST_DEFLECTION: PerformanceLimits = PerformanceLimits {
    higher: 22.0,
    lower: 42.0,
    source: "Euro NCAP AOP [R]",
};
/// Euro NCAP viscous criterion: 0.5 / 1.0 m/s [X pyisomme].
pub const VISCOUS_CRITERION: PerformanceLimits = PerformanceLimits {
    higher: 0.5,
    lower: 1.0,
    source: "Euro NCAP AOP [X pyisomme]",
};
/// Euro NCAP femur compression: 3.8 kN higher limit; the lower limit is the
/// duration corridor of [`super::femur::euro_ncap_corridor`], taken here at ≥ 10 ms.
pub const FEMUR_COMPRESSION: PerformanceLimits = PerformanceLimits {
    higher: 3800.0,
    lower: 7560.0,
    source: "Euro NCAP AOP [X pyisomme]",
};
/// Euro NCAP Hybrid III knee slider compressive displacement: 6 / 15 mm
/// (the lower limit the EEVC cruciate-ligament limit, also UN R94's) [X].
pub const KNEE_SLIDER: PerformanceLimits = PerformanceLimits {
    higher: 6.0,
    lower: 15.0,
    source: "Euro NCAP AOP [X]",
};
/// Euro NCAP Tibia Index: 0.4 / 1.3 [X pyisomme].
pub const TIBIA_INDEX: PerformanceLimits = PerformanceLimits {
    higher: 0.4,
    lower: 1.3,
    source: "Euro NCAP AOP [X pyisomme]",
};
/// Euro NCAP tibia compression: 2 / 8 kN [X pyisomme].
pub const TIBIA_COMPRESSION: PerformanceLimits = PerformanceLimits {
    higher: 2000.0,
    lower: 8000.0,
    source: "Euro NCAP AOP [X pyisomme]",
};

/// Colour of a result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Band {
    /// Best.
    Green,
    /// Second.
    Yellow,
    /// Third.
    Orange,
    /// Fourth.
    Brown,
    /// Worst.
    Red,
}

impl Band {
    /// Lower-case colour name.
    pub fn name(self) -> &'static str {
        match self {
            Band::Green => "green",
            Band::Yellow => "yellow",
            Band::Orange => "orange",
            Band::Brown => "brown",
            Band::Red => "red",
        }
    }

    /// Euro NCAP occupant colour of a region score out of `max_points`: green at
    /// full points, yellow ≥ 2/3, orange ≥ 1/3, brown > 0, red at 0 [R Euro NCAP AOP].
    pub fn from_points(points: f64, max_points: f64) -> Band {
        let f = points / max_points;
        if f >= 1.0 {
            Band::Green
        } else if f >= 2.0 / 3.0 {
            Band::Yellow
        } else if f >= 1.0 / 3.0 {
            Band::Orange
        } else if f > 0.0 {
            Band::Brown
        } else {
            Band::Red
        }
    }

    /// Euro NCAP pedestrian headform grid colour from HIC15: < 650 green,
    /// < 1000 yellow, < 1350 orange, < 1700 brown, else red; lower bounds
    /// inclusive (650 is yellow) [X crashmetrics; R Euro NCAP pedestrian protocol].
    pub fn headform(hic15: f64) -> Band {
        match hic15 {
            h if h < 650.0 => Band::Green,
            h if h < 1000.0 => Band::Yellow,
            h if h < 1350.0 => Band::Orange,
            h if h < 1700.0 => Band::Brown,
            _ => Band::Red,
        }
    }

    /// Points of a headform grid point of this colour: 1, 0.75, 0.5, 0.25, 0 [R].
    pub fn headform_points(self) -> f64 {
        match self {
            Band::Green => 1.0,
            Band::Yellow => 0.75,
            Band::Orange => 0.5,
            Band::Brown => 0.25,
            Band::Red => 0.0,
        }
    }
}
