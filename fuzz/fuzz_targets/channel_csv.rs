//! Channel CSV reader: any bytes give a table or an error; every column of
//! a table reads back as a signal or an error.
#![no_main]
use injury_sim::signal::ChannelTable;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(table) = ChannelTable::from_reader("fuzz.csv", data, None) {
        for name in table.headers().to_vec() {
            let _ = table.signal(&name, None);
            let _ = table.signal(&name, Some(1e-4));
        }
    }
});
