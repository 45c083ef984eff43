//! The Hybrid III 50th male model against the 49 CFR 572 Subpart E
//! certification corridors (49 CFR 572 Subpart E; NHTSA Hybrid III 50th data), the head
//! drop's response to the skin stiffness, and the model's mass and seated
//! dimensions.

use injury_sim::cases::certification::{self, Outcome, Test};
use injury_sim::model::{load_case, CaseFile};
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn run(test: Test) -> Outcome {
    certification::run(test, root()).unwrap_or_else(|e| panic!("{}: {e}", test.name()))
}

/// Asserts every corridor value of `test` passes, naming the ones that do not.
fn assert_passes(test: Test) -> Outcome {
    let o = run(test);
    let table = certification::write_summary(std::slice::from_ref(&o));
    assert!(o.pass(), "{} outside its corridors:\n{table}", test.name());
    o
}

#[test]
fn head_drop_inside_corridors() {
    assert_passes(Test::HeadDrop);
}

#[test]
fn neck_flexion_inside_corridors() {
    assert_passes(Test::NeckFlexion);
}

#[test]
fn neck_extension_inside_corridors() {
    assert_passes(Test::NeckExtension);
}

#[test]
fn thorax_impact_inside_corridors() {
    assert_passes(Test::ThoraxImpact);
}

#[test]
fn knee_impact_inside_corridors_and_loads_the_femur_in_compression() {
    let o = assert_passes(Test::KneeImpact);
    // J211: femur axial compression is negative; the probe pushes the knee
    // back along the femur, so the mid-femur cell must read a compression of
    // the order of the probe force.
    let probe = o.checks[0].measured;
    let femur = o.traces[1].y.iter().fold(0.0f64, |m, &v| m.min(v));
    assert!(femur < -0.5 * probe, "femur {femur} N vs probe {probe} N");
}

#[test]
fn hip_flexion_inside_corridors() {
    assert_passes(Test::HipFlexion);
}

/// The head-drop peak with the head skin forces scaled by `scale`.
fn head_drop_peak(scale: f64) -> f64 {
    let text = std::fs::read_to_string(Test::HeadDrop.case_file(root())).expect("case");
    let dummies = root().join("dummies").display().to_string();
    let text = text.replace("../../dummies", &dummies)
        + &format!("\n[override.characteristic.head_skin]\nscale = {scale}\n");
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("head_drop_{scale}.toml"));
    std::fs::write(&path, text).expect("write case");
    let o = certification::run_case(Test::HeadDrop, &path).expect("run");
    o.checks[0].measured
}

#[test]
fn stiffer_head_skin_raises_the_head_drop_peak_and_softer_lowers_it() {
    let (soft, base, stiff) = (
        head_drop_peak(0.8),
        head_drop_peak(1.0),
        head_drop_peak(1.2),
    );
    assert!(soft < base && base < stiff, "{soft} {base} {stiff} g");
    // A spring-mass impact scales the peak as √k: about ±10 % for ±20 %.
    assert!(
        stiff / base > 1.04 && base / soft > 1.04,
        "{soft} {base} {stiff} g"
    );
}

fn dummy() -> CaseFile {
    load_case(&root().join("dummies/hybrid3_50m.toml")).expect("dummy")
}

#[test]
fn total_mass_is_78_2_kg() {
    // 172.3 lb = 78.2 kg [V] NHTSA-H3 (NHTSA Hybrid III 50th data), ±0.5 kg (issue 5).
    let m: f64 = dummy().bodies.iter().map(|b| b.mass).sum();
    assert!((m - 78.2).abs() <= 0.5, "total mass {m} kg");
}

#[test]
fn seated_dimensions_within_one_percent() {
    let d = dummy();
    let body = |n: &str| d.bodies.iter().find(|b| b.name == n).expect(n);
    let joint = |n: &str| {
        let j = d.joints.iter().find(|j| j.name == n).expect(n);
        j.location.expect("joint location")
    };
    // World-aligned head and feet: their ellipsoids' top and bottom points.
    let (head, foot) = (body("head"), body("foot_l"));
    assert_eq!((head.rpy, foot.rpy), ([0.0; 3], [0.0; 3]));
    let (he, fe) = (&head.ellipsoids[0], &foot.ellipsoids[0]);
    let top = head.position[2] + he.center[2] + he.semi_axes[2];
    let sole = foot.position[2] + fe.center[2] - fe.semi_axes[2];
    let (hip, knee, shoulder) = (joint("hip_l"), joint("knee_l"), joint("shoulder_l"));
    // NHTSA Hybrid III 50th data: the seat surface is z = 0, the back line x = 0.
    let dims = [
        ("erect sitting height [V]", top, 0.884),
        ("H-point above seat [V]", hip[2], 0.086),
        ("H-point from back line [V]", hip[0], 0.137),
        ("knee pivot height above floor [R]", knee[2] - sole, 0.493),
        ("shoulder pivot height [R]", shoulder[2], 0.513),
        ("shoulder pivot from back line [R]", shoulder[0], 0.089),
    ];
    for (name, model, target) in dims {
        let err = (model - target).abs() / target;
        assert!(err <= 0.01, "{name}: model {model:.4} m vs {target} m");
    }
}
