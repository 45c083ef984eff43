//! Plots every case report draws the same way.

use crate::criteria::Hic;
use crate::report::Plot;
use crate::signal::Signal;

/// Sample times of a signal, s.
pub fn times(s: &Signal) -> Vec<f64> {
    (0..s.len()).map(|k| s.time(k)).collect()
}

/// Head resultant acceleration with the HIC15 and HIC36 windows shaded and
/// the 80 g 3 ms limit drawn.
pub fn head_plot(case: &str, head_g: &Signal, hic15: &Hic, hic36: &Hic) -> Plot {
    Plot::new(
        &format!("{case}: head resultant acceleration (CFC 1000)"),
        "time (s)",
        "acceleration (g)",
    )
    .series("head CG", &times(head_g), &head_g.values)
    .shade(
        &format!("HIC15 window ({:.0})", hic15.value),
        hic15.t1,
        hic15.t2,
    )
    .shade(
        &format!("HIC36 window ({:.0})", hic36.value),
        hic36.t1,
        hic36.t2,
    )
    .limit("80 g (3 ms limit, Euro NCAP)", 80.0)
}
