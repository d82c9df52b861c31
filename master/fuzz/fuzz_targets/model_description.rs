//! modelDescription.xml reading (the shared model-description crate plus the master's
//! conversion and checks) on arbitrary bytes: a value or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(m) = cosim_master::modeldesc::ModelInfo::parse(text, "fuzz.xml") {
        let _ = m.check_cosimulation("fuzz.fmu");
        for u in m.outputs.iter().chain(&m.initial_unknowns) {
            assert!(u.index < m.variables.len());
            for d in u.dependencies.iter().flatten() {
                assert!(*d < m.variables.len());
            }
        }
    }
});
