use model_description::{Causality, Error, ModelDescription, VarType};

const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BouncingBall" guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}" numberOfEventIndicators="1">
  <CoSimulation modelIdentifier="BouncingBall" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <LogCategories><Category name="logEvents" description="Log events"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="1e-2"/>
  <VendorAnnotations><Tool name="x"><anything/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" initial="exact"><Real unit="m" start="1"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed"><Integer start="4"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="4" causality="parameter" variability="tunable"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="file" valueReference="5" causality="parameter" variability="fixed"><String start="a.txt"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="3"/></Outputs>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn parses_a_third_party_description_and_skips_what_it_does_not_model() {
    let md = ModelDescription::parse(SAMPLE).expect("parses");
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.co_simulation.as_ref().unwrap().model_identifier, "BouncingBall");
    assert_eq!(md.co_simulation.as_ref().unwrap().can_get_and_set_fmu_state, Some(true));
    assert_eq!(md.default_experiment.as_ref().unwrap().step_size, Some(0.01));
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), 6);
    assert_eq!(vars[1].unit(), Some("m"));
    assert_eq!(vars[1].causality, Causality::Output);
    assert_eq!(vars[3].var_type(), Some(VarType::Integer));
    assert_eq!(vars[5].start_text().as_deref(), Some("a.txt"));
    assert_eq!(md.feedthrough(), vec![("h".to_string(), vec!["u".to_string()])]);
    let iu = &md.model_structure.initial_unknowns.as_ref().unwrap().unknowns[0];
    assert_eq!(iu.dependencies, None);
}

#[test]
fn round_trips_through_its_own_writer() {
    let md = ModelDescription::parse(SAMPLE).unwrap();
    let xml = md.to_xml().unwrap();
    let again = ModelDescription::parse(&xml).unwrap();
    // Unit definitions keep only names, so compare everything else.
    assert_eq!(again.model_variables, md.model_variables);
    assert_eq!(again.model_structure, md.model_structure);
    assert_eq!(again.co_simulation, md.co_simulation);
    assert_eq!(again.guid, md.guid);
}

#[test]
fn malformed_xml_reports_the_line() {
    let broken = SAMPLE.replace(
        "<Real unit=\"m\" start=\"1\"/></ScalarVariable>",
        "<Real unit=\"m\" start=\"1\"></ScalarVariable>",
    );
    let err = ModelDescription::parse(&broken).unwrap_err();
    assert_eq!(err.line(), Some(12), "{err}");
    assert!(err.to_string().contains("line 12"), "{err}");
}

#[test]
fn truncated_document_is_an_error() {
    let cut = &SAMPLE[..SAMPLE.len() / 2];
    assert!(matches!(ModelDescription::parse(cut), Err(Error::Xml { .. })));
}

#[test]
fn out_of_range_structure_index_is_rejected() {
    let bad = SAMPLE.replace("<Unknown index=\"2\" dependencies=\"3\"/>", "<Unknown index=\"9\"/>");
    let err = ModelDescription::parse(&bad).unwrap_err();
    assert!(err.to_string().contains("index 9"), "{err}");
}

#[test]
fn missing_required_attribute_is_a_schema_error() {
    let bad = SAMPLE.replace(" guid=\"{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}\"", "");
    let err = ModelDescription::parse(&bad).unwrap_err();
    assert!(matches!(err, Error::Schema { .. }), "{err}");
    assert!(err.to_string().contains("guid"), "{err}");
}

#[test]
fn duplicate_names_are_rejected() {
    let bad = SAMPLE.replace("name=\"u\"", "name=\"h\"");
    let err = ModelDescription::parse(&bad).unwrap_err();
    assert!(err.to_string().contains("appears twice"), "{err}");
}
