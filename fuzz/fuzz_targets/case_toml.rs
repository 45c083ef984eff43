//! Case TOML loader: any bytes give a case or an error, never a panic or hang.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();

fuzz_target!(|data: &[u8]| {
    let dir = DIR.get_or_init(|| tempfile::tempdir().unwrap());
    let path = dir.path().join("case.toml");
    std::fs::write(&path, data).unwrap();
    let _ = injury_sim::model::load_case(&path);
});
