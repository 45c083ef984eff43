//! Study TOML loader and its plan: any text gives a plan or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|text: &str| {
    let path = std::path::Path::new("fuzz.toml");
    if let Ok(spec) = injury_sim::study::Spec::parse(path, text, injury_sim::study::BASES) {
        let runs = injury_sim::study::plan(&spec);
        assert_eq!(runs.len(), spec.run_count());
    }
});
