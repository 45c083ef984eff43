//! Injury risk curves (Prasad & Mertz 1985; NHTSA NCAP 2008). Φ is the standard
//! normal CDF. Force arguments in kN, deflection in mm.

/// Standard normal CDF Φ(x), Hart's (1968) double-precision rational
/// approximation as given by G. West, "Better approximations to cumulative
/// normal functions" (2005); absolute error below 1e-14.
pub fn normal_cdf(x: f64) -> f64 {
    let z = x.abs();
    let tail = if z > 37.0 {
        0.0
    } else if z < 7.071_067_811_865_47 {
        let num = [
            3.526_249_659_989_11e-2,
            0.700_383_064_443_688,
            6.373_962_203_531_65,
            33.912_866_078_383,
            112.079_291_497_871,
            221.213_596_169_931,
            220.206_867_912_376,
        ];
        let den = [
            8.838_834_764_831_84e-2,
            1.755_667_163_182_64,
            16.064_177_579_207,
            86.780_732_202_946_1,
            296.564_248_779_674,
            637.333_633_378_831,
            793.826_512_519_948,
            440.413_735_824_752,
        ];
        let horner = |c: &[f64]| c.iter().fold(0.0, |acc, &k| acc * z + k);
        (-z * z / 2.0).exp() * horner(&num) / horner(&den)
    } else {
        let cf = z + 1.0 / (z + 2.0 / (z + 3.0 / (z + 4.0 / (z + 0.65))));
        (-z * z / 2.0).exp() / cf / 2.506_628_274_631
    };
    if x > 0.0 {
        1.0 - tail
    } else {
        tail
    }
}

fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + x.exp())
}

/// NHTSA NCAP (2011+) head AIS3+ risk: Φ((ln HIC15 − 7.45231)/0.73998)
/// [X pyisomme; R NHTSA NCAP Federal Register notice, July 2008].
pub fn head_ais3_nhtsa(hic15: f64) -> f64 {
    if hic15 <= 0.0 {
        return 0.0;
    }
    normal_cdf((hic15.ln() - 7.45231) / 0.73998)
}

/// Prasad & Mertz (1985, SAE 851246) AIS ≥ 4 head risk:
/// 1/(1 + exp(4.9 + 200/HIC − 0.00351·HIC)) [R]. Fitted to HIC without a 15 ms cap.
pub fn head_ais4_prasad_mertz(hic: f64) -> f64 {
    if hic <= 0.0 {
        return 0.0;
    }
    logistic(4.9 + 200.0 / hic - 0.00351 * hic)
}

/// NHTSA NCAP knee-thigh-hip AIS2+ risk from peak femur force (kN):
/// 1/(1 + exp(5.7949 − 0.5196·F)) [X pyisomme; R Kuppa 2001].
pub fn femur_kth_ais2(force_kn: f64) -> f64 {
    logistic(5.7949 - 0.5196 * force_kn)
}

/// NHTSA NCAP neck AIS3+ risk from Nij: 1/(1 + exp(3.2269 − 1.9688·Nij)) [X pyisomme].
pub fn neck_nij_ais3(nij: f64) -> f64 {
    logistic(3.2269 - 1.9688 * nij)
}

/// NHTSA NCAP neck AIS3+ risk from peak tension or compression (kN):
/// 1/(1 + exp(10.9745 − 2.375·F)) [X pyisomme].
pub fn neck_force_ais3(force_kn: f64) -> f64 {
    logistic(10.9745 - 2.375 * force_kn)
}

/// Hybrid III 50th chest AIS3+ risk from deflection (mm):
/// 1/(1 + exp(10.5456 − 1.568·D^0.4612)) [X pyisomme].
pub fn chest_deflection_ais3(deflection_mm: f64) -> f64 {
    logistic(10.5456 - 1.568 * deflection_mm.max(0.0).powf(0.4612))
}

/// Combined risk 1 − Π(1 − pᵢ) (NHTSA NCAP) [R].
pub fn combined(risks: &[f64]) -> f64 {
    1.0 - risks.iter().map(|p| 1.0 - p).product::<f64>()
}
