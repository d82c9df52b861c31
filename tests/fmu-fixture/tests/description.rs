//! The generated model description agrees with the variable table and the FMI rules.

use fmi2_export::xml::{documentation_html, model_description_xml};
use fmi2_export::Model;
use fmu_fixture::Fixture;
use model_description::{Causality, ModelDescription};

#[test]
fn generated_xml_parses_and_matches_the_table() {
    let spec = Fixture::spec();
    let xml = model_description_xml(spec);
    let md = ModelDescription::parse(&xml).expect("own XML parses");
    assert_eq!(md.guid, spec.guid);
    assert_eq!(md.model_variables.variables.len(), spec.variables.len());
    for (sv, def) in md.model_variables.variables.iter().zip(&spec.variables) {
        assert_eq!(sv.name, def.name);
        assert_eq!(sv.value_reference, def.vr);
    }
    // Outputs carry start values only when FMI allows it (initial="calculated" forbids one).
    let x = md.variable("x").unwrap();
    assert_eq!(x.causality, Causality::Output);
    assert_eq!(x.real.as_ref().unwrap().start, None);
    assert_eq!(md.variable("k").unwrap().real.as_ref().unwrap().start, Some(2.0));
    assert_eq!(
        md.feedthrough(),
        vec![
            ("y".to_string(), vec!["u".to_string()]),
            ("n_steps".to_string(), vec!["count_in".to_string()]),
            ("positive".to_string(), vec!["flag_in".to_string()]),
        ]
    );
    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    assert_eq!(outputs.len(), 5);
    let iu = &md.model_structure.initial_unknowns.as_ref().unwrap().unknowns;
    assert!(iu.iter().any(|u| md.by_index(u.index).unwrap().name == "twice_k"));
    let cs = md.co_simulation.unwrap();
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
}

#[test]
fn the_guid_fingerprints_the_whole_description() {
    let spec = Fixture::spec();
    assert_eq!(spec.guid.len(), 38);
    assert_eq!(spec.compute_guid(), spec.guid, "stable");
    let mut changed = spec.clone();
    changed.variables[0].description.to_mut().push('!');
    assert_ne!(changed.compute_guid(), spec.guid, "a description is part of the fingerprint");
    let mut changed = spec.clone();
    changed.info.default_stop += 1.0;
    assert_ne!(changed.compute_guid(), spec.guid, "so is the default experiment");
}

#[test]
fn initial_unknowns_depend_on_parameters_and_their_own_feedthrough_only() {
    let md = ModelDescription::parse(&model_description_xml(Fixture::spec())).unwrap();
    let index = |name: &str| {
        md.model_variables.variables.iter().position(|v| v.name == name).unwrap() as u32 + 1
    };
    let iu = &md.model_structure.initial_unknowns.as_ref().unwrap().unknowns;
    let deps =
        |name: &str| iu.iter().find(|u| u.index == index(name)).unwrap().dependencies.clone();
    let n_steps = deps("n_steps").unwrap();
    assert!(n_steps.contains(&index("count_in")) && n_steps.contains(&index("k")), "{n_steps:?}");
    assert!(!n_steps.contains(&index("u")), "{n_steps:?}");
    let x = deps("x").unwrap();
    assert!(x.contains(&index("x0")) && !x.contains(&index("u")), "x has no feedthrough: {x:?}");
}

#[test]
fn documentation_lists_every_variable() {
    let spec = Fixture::spec();
    let html = documentation_html(spec);
    for v in &spec.variables {
        assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} missing", v.name);
    }
    assert!(html.contains("Direct feedthrough from u"));
}
