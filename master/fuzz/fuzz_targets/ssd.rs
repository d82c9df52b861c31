//! The SSD reader on arbitrary bytes: it must return a value or an error, never panic. Inputs
//! that parse are also checked against the invariants the rest of the master relies on.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let base = std::path::Path::new("/nonexistent-fuzz-base");
    match cosim_master::ssp::parse_ssd(text, "fuzz.ssd", base) {
        Ok(s) => {
            for c in &s.connections {
                assert!(!c.start_element.is_empty() && !c.end_element.is_empty());
            }
            // Whatever was read can be written back when it is flat and fully typed.
            if s.step_size.is_some() && s.stop_time.is_some() {
                let _ = cosim_master::ssp::writer::ssd_xml(&s);
            }
        }
        Err(e) => {
            // Messages name the document.
            assert!(
                e.to_string().contains("fuzz.ssd") || matches!(e, cosim_master::Error::Io { .. })
            );
        }
    }
});
