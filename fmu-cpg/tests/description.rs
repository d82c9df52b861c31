//! The committed modelDescription.xml is the one the variable table generates.

#[test]
fn committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
    let committed = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let generated = fmi2_export::xml::model_description_xml(fmu_cpg::variables::spec());
    assert!(
        committed == generated,
        "{path} is stale: run `cargo run -p xtask -- describe` (or regenerate it from the table) and commit it"
    );
}

#[test]
fn every_variable_has_a_description_and_every_real_a_unit() {
    for v in &fmu_cpg::variables::spec().variables {
        assert!(!v.description.is_empty(), "{} has no description", v.name);
        if matches!(v.start, fmi2_export::Value::Real(_)) {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
}
