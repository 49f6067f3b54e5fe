//! Fuzz the case parser: any bytes must give a valid case or an error, never a panic.
//! Run (needs a nightly toolchain and cargo-fuzz):
//!   cargo install cargo-fuzz && cd fuzz && cargo +nightly fuzz run parse_case -- -max_total_time=120
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(case) = aerostab::model::parse_case(&text, "fuzz", &[]) {
        let _ = aerostab::model::Model::from_case(&case);
    }
});
