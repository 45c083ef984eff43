//! OBJ reader: any bytes give a validated mesh or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();

fuzz_target!(|data: &[u8]| {
    let dir = DIR.get_or_init(|| tempfile::tempdir().unwrap());
    let path = dir.path().join("m.obj");
    std::fs::write(&path, data).unwrap();
    if let Ok((vertices, triangles)) = injury_sim::contact::geometry::read_mesh(&path) {
        let _ = injury_sim::contact::geometry::TriMeshSurface::new(&vertices, &triangles);
    }
});
