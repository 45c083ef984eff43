//! The adult headform's certification drop (UN R127 Annex 6 §3 / GTR 9
//! §8.3): dropped 376 mm onto a rigid plate, the peak resultant acceleration
//! (CFC 1000) must lie in 225–275 g. Its skin characteristic was calibrated
//! to the middle of that corridor (headform_adult.toml); this runs the drop
//! and gives the elastic Hertz closed form it was calibrated with.

use super::results::Table;
use crate::signal::{Cfc, Signal};
use std::path::Path;

/// Drop height, m (UN R127 Annex 6 §3: 376 ± 1 mm).
pub const DROP_HEIGHT_M: f64 = 0.376;
/// Certification corridor of the adult headform's peak resultant, g (UN R127 Annex 6 §3 / GTR 9 §8.3).
pub const CORRIDOR_G: (f64, f64) = (225.0, 275.0);
/// Standard gravity, m/s² (the drop case uses it, so v0 = √(2·g·h) exactly).
const G: f64 = 9.80665;

/// The drop case: the headform touching a rigid plate at the speed of the
/// 376 mm fall, √(2·g·h), without gravity — the closed form's set-up, and
/// the accelerometer then reads the contact force over the mass as a real
/// one does (with gravity on, the kinematic acceleration at the peak would
/// read 1 g less); `headform` is the data file as the case sees it.
pub fn drop_case(headform: &Path, radius: f64) -> String {
    format!(
        "# Certification drop of the adult headform (UN R127 Annex 6 §3 / GTR 9 §8.3):\n\
         # 376 mm onto a rigid plate. Written by src/cases/headform_drop.rs.\n\
         include = [{:?}]\n\n\
         [simulation]\nend_time = 0.02\ntime_step = 1e-6\ngravity = [0.0, 0.0, 0.0]\n\n\
         [override.joint.headform_free]\ninitial = [0.0, 0.0, {:?}]\nvelocity = [0.0, 0.0, {:?}]\n\n\
         [[surface]]\nname = \"plate\"\nshape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n\
         [[contact]]\nname = \"headform_plate\"\na = [\"headform\"]\nb = [\"plate\"]\n",
        headform.display().to_string(),
        radius,
        -drop_speed()
    )
}

/// Runs the drop in `dir` (writing `dir/case.toml`); the peak resultant
/// acceleration, g, CFC 1000.
pub fn simulate_drop(headform: &Path, radius: f64, dir: &Path) -> Result<f64, String> {
    let headform = std::path::absolute(headform).map_err(|e| e.to_string())?;
    let channels = super::run::simulate_case(&drop_case(&headform, radius), dir)?;
    let t = Table(&channels);
    let g = |axis: &str| -> Result<Signal, String> {
        Ok(t.filtered(&format!("head_{axis}"), Cfc::C1000)?
            .map(|a| a / G))
    };
    let a = Signal::resultant(&[g("ax")?, g("ay")?, g("az")?]).map_err(|e| e.to_string())?;
    Ok(a.values.iter().fold(0.0, |m: f64, &v| m.max(v)))
}

/// Peak acceleration, g, of a mass `m` (kg) striking a rigid flat at `v0`
/// (m/s) through an elastic Hertz contact F = K·δ^1.5 (Johnson 1985): at
/// the peak the energy ½·m·v0² = 0.4·K·δm^2.5 is all stored.
pub fn hertz_peak_g(k: f64, m: f64, v0: f64) -> f64 {
    let dm = (2.5 * 0.5 * m * v0 * v0 / k).powf(0.4);
    k * dm.powf(1.5) / (m * G)
}

/// Impact speed of the drop, m/s: √(2·g·h).
pub fn drop_speed() -> f64 {
    (2.0 * G * DROP_HEIGHT_M).sqrt()
}
