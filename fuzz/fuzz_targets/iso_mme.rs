//! ISO-MME reader: the input is split at 0xFF bytes into the test header
//! (`t.mme`), the channel index (`Channel/t.chn`) and channel files
//! (`Channel/t.001`, …); opening the folder and reading every indexed
//! channel gives signals or errors.
#![no_main]
use injury_sim::signal::IsoMmeTest;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let dir = tempfile::tempdir().unwrap();
    let channel = dir.path().join("Channel");
    std::fs::create_dir(&channel).unwrap();
    let mut parts = data.split(|&b| b == 0xFF);
    std::fs::write(dir.path().join("t.mme"), parts.next().unwrap_or_default()).unwrap();
    std::fs::write(channel.join("t.chn"), parts.next().unwrap_or_default()).unwrap();
    for (i, part) in parts.take(8).enumerate() {
        std::fs::write(channel.join(format!("t.{:03}", i + 1)), part).unwrap();
    }
    if let Ok(test) = IsoMmeTest::open(dir.path()) {
        let codes: Vec<String> = test.codes().map(str::to_string).collect();
        for code in codes {
            let _ = test.channel(&code);
        }
    }
});
