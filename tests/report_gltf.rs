//! kinematics.glb: a well-formed binary glTF 2.0 file (header, chunks, one
//! node and mesh per surface, one animation sample per snapshot) that the
//! Khronos glTF validator accepts without errors. The validator step is
//! skipped, with a message, when node or the npm package `gltf-validator`
//! is missing (`.ci/run` installs both).

use std::path::Path;
use std::process::Command;

const VALIDATE: &str = r#"
const validator = require('gltf-validator');
const bytes = new Uint8Array(require('fs').readFileSync(process.argv[2]));
validator.validateBytes(bytes).then(
  (r) => console.log(JSON.stringify({errors: r.issues.numErrors, warnings: r.issues.numWarnings, messages: r.issues.messages})),
  (e) => { console.error(String(e)); process.exit(2); });
"#;

fn u32_at(b: &[u8], at: usize) -> usize {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap()) as usize
}

/// The global npm module folder, when node and npm are installed.
fn node_modules() -> Option<String> {
    Command::new("node").arg("--version").output().ok()?;
    let out = Command::new("npm").args(["root", "-g"]).output().ok()?;
    let root = String::from_utf8(out.stdout).ok()?.trim().to_string();
    Path::new(&root)
        .join("gltf-validator")
        .is_dir()
        .then_some(root)
}

#[test]
fn kinematics_glb_is_valid_gltf_with_a_node_per_surface_and_a_sample_per_snapshot() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ped");
    let status = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "pedestrian",
            "--speed",
            "20",
            "--offset",
            "0",
            "--duration",
            "0.08",
            "--out",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let glb = std::fs::read(out.join("kinematics.glb")).unwrap();
    assert_eq!(&glb[0..4], b"glTF");
    assert_eq!(u32_at(&glb, 4), 2, "version");
    assert_eq!(u32_at(&glb, 8), glb.len(), "total length");
    let json_len = u32_at(&glb, 12);
    assert_eq!(&glb[16..20], b"JSON");
    let doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    assert_eq!(&glb[bin_at + 4..bin_at + 8], b"BIN\0");
    assert!(u32_at(&glb, bin_at) >= doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize);
    // One mesh per surface, one node each plus the z-up root.
    let meshes = doc["meshes"].as_array().unwrap().len();
    assert_eq!(doc["nodes"].as_array().unwrap().len(), meshes + 1);
    assert!(meshes > 30, "{meshes} surfaces");
    // One animation sample per recorded millisecond: 0, 1, …, 80 ms.
    let rows = std::fs::read_to_string(out.join("channels.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    let end: f64 = {
        let text = std::fs::read_to_string(out.join("channels.csv")).unwrap();
        text.lines()
            .last()
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let animation = &doc["animations"][0];
    let input = animation["samplers"][0]["input"].as_u64().unwrap() as usize;
    let samples = doc["accessors"][input]["count"].as_u64().unwrap() as f64;
    assert!(
        (samples - (end / 0.001).floor() - 1.0).abs() < 0.5,
        "{samples} samples to {end} s ({rows} rows)"
    );
    assert!((doc["accessors"][input]["max"][0].as_f64().unwrap() - end).abs() < 1e-3);

    let Some(modules) = node_modules() else {
        println!("SKIPPED glTF validation: node or the npm package gltf-validator not found (.ci/run installs them)");
        return;
    };
    let script = dir.path().join("validate.js");
    std::fs::write(&script, VALIDATE).unwrap();
    let run = Command::new("node")
        .env("NODE_PATH", modules)
        .arg(&script)
        .arg(out.join("kinematics.glb"))
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(report["errors"], 0, "{report}");
    assert_eq!(report["warnings"], 0, "{report}");
}
