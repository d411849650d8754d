//! Files in the style of other tools' exports parse, and survive a
//! write / read cycle.

use std::path::PathBuf;

use model_description::*;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn read(name: &str) -> ModelDescription {
    let md = ModelDescription::from_path(fixture(name)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(md.validate(), Vec::<String>::new(), "{name}");
    // What we read, we can write and read back unchanged.
    let xml = md.to_xml().unwrap_or_else(|e| panic!("{name}: {e}"));
    let back = ModelDescription::from_xml(&xml).unwrap_or_else(|e| panic!("{name}: {e}\n{xml}"));
    assert_eq!(back, md, "{name}");
    md
}

fn real(md: &ModelDescription, name: &str) -> RealAttributes {
    match md.variable(name).map(|v| &v.kind) {
        Some(VariableKind::Real(r)) => r.clone(),
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn openmodelica_style_with_bom_and_crlf() {
    let bytes = std::fs::read(fixture("openmodelica_pendulum.xml")).expect("fixture");
    assert!(bytes.starts_with(b"\xef\xbb\xbf<?xml"), "fixture must keep its BOM");
    assert!(bytes.windows(2).any(|w| w == b"\r\n"), "fixture must keep CRLF");

    let md = read("openmodelica_pendulum.xml");
    assert_eq!(md.model_name, "Tern.Examples.Pendulum");
    assert_eq!(md.variable_naming_convention, Some(NamingConvention::Structured));
    assert_eq!(md.number_of_event_indicators, Some(1));
    assert_eq!(
        md.generation_tool.as_deref(),
        Some("OpenModelica Compiler OMCompiler v1.22.1")
    );

    let me = md.model_exchange.as_ref().expect("ModelExchange");
    assert_eq!(me.model_identifier, "Tern_Examples_Pendulum");
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(!cs.can_run_asynchronuously);

    assert_eq!(md.unit_definitions.len(), 8);
    let rad = md.unit("rad").expect("rad");
    assert_eq!(rad.display_units[0].name, "deg");
    assert_eq!(rad.display_units[0].factor, 57.29577951308232);
    let nm = md.unit("N.m").and_then(|u| u.base_unit).expect("N.m");
    assert_eq!((nm.kg, nm.m, nm.s), (1, 2, -2));
    assert_eq!(Some(nm), si_unit("N.m").and_then(|u| u.base_unit));

    let init = md.simple_type("Modelica.Blocks.Types.Init").expect("type");
    let SimpleTypeKind::Enumeration(e) = &init.kind else {
        panic!("not an enumeration: {init:?}");
    };
    assert_eq!(e.items.len(), 4);
    assert_eq!(e.items[2].name, "InitialState");
    assert_eq!(e.items[2].value, 3);
    assert_eq!(
        e.items[0].description.as_deref(),
        Some("No initialization (start values are used as guess values with fixed=false)")
    );

    assert_eq!(md.log_categories.len(), 3);
    let de = md.default_experiment.expect("DefaultExperiment");
    assert_eq!(de.tolerance, Some(1e-6));
    assert_eq!(de.step_size, Some(0.002));

    assert_eq!(md.model_variables.len(), 13);
    let tau = md.variable("tau").expect("tau");
    assert_eq!(tau.causality, Causality::Input);
    assert_eq!(tau.can_handle_multiple_set_per_time_instant, Some(true));
    assert_eq!(tau.description.as_deref(), Some("Motor torque <= tau_max"));
    assert_eq!(
        md.variable("L").and_then(|v| v.description.as_deref()),
        Some("Length & lever arm")
    );
    assert_eq!(real(&md, "der(w)").derivative, Some(2));
    assert_eq!(
        real(&md, "phi").declared_type.as_deref(),
        Some("Modelica.Units.SI.Angle")
    );
    assert_eq!(
        md.variable("initType").map(|v| &v.kind),
        Some(&VariableKind::Enumeration(EnumerationAttributes {
            declared_type: "Modelica.Blocks.Types.Init".into(),
            start: Some(3),
            ..Default::default()
        }))
    );
    assert_eq!(
        md.variable("J").map(|v| v.causality),
        Some(Causality::CalculatedParameter)
    );

    let ms = &md.model_structure;
    assert_eq!(ms.outputs.len(), 2);
    assert_eq!(ms.derivatives.len(), 2);
    assert_eq!(ms.derivatives[1].dependencies, Some(vec![1, 5]));
    assert_eq!(
        ms.derivatives[1].dependencies_kind,
        Some(vec![DependencyKind::Dependent, DependencyKind::Dependent])
    );
    assert_eq!(ms.initial_unknowns.len(), 5);
}

#[test]
fn dymola_style_with_vendor_annotations_and_aliases() {
    let md = read("dymola_drivetrain.xml");
    assert_eq!(md.model_name, "Tern.Drivetrain");

    // Flags absent in the file take their defaults.
    let me = md.model_exchange.as_ref().expect("ModelExchange");
    assert!(me.can_get_and_set_fmu_state && me.provides_directional_derivative);
    assert!(!me.completed_integrator_step_not_needed && !me.needs_execution_tool);
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.max_output_derivative_order, 1);
    assert!(cs.can_interpolate_inputs);
    assert!(!cs.can_be_instantiated_only_once_per_process);

    let v = md.unit("V").and_then(|u| u.base_unit).expect("V");
    assert_eq!(Some(v), si_unit("V").and_then(|u| u.base_unit));
    let degc = md.unit("degC").and_then(|u| u.base_unit).expect("degC");
    assert_eq!((degc.k, degc.offset), (1, 273.15));

    // Causality / variability absent: local / continuous.
    let phi = md.variable("motor.phi").expect("phi");
    assert_eq!(
        (phi.causality, phi.variability),
        (Causality::Local, Variability::Continuous)
    );
    assert_eq!(phi.initial, Some(Initial::Exact));
    let tau = md.variable("motor.tau").expect("tau");
    assert_eq!(tau.effective_initial(), Some(Initial::Calculated));

    // Aliases share a value reference.
    let vr = |name: &str| md.variable(name).map(|v| v.value_reference);
    assert_eq!(vr("w"), Some(33554433));
    assert_eq!(vr("der(motor.phi)"), vr("w"));
    assert_eq!(vr("motor.w"), vr("w"));
    assert_eq!(vr("u"), Some(352321536));

    assert_eq!(
        md.variable("enable").map(|v| &v.kind),
        Some(&VariableKind::Boolean { start: Some(true) })
    );
    assert_eq!(
        md.variable("label").map(|v| &v.kind),
        Some(&VariableKind::String {
            start: Some("motor \"A\"".into())
        })
    );
    assert_eq!(md.variable("events").map(ScalarVariable::type_name), Some("Integer"));
    assert_eq!(
        real(&md, "motor.J").declared_type.as_deref(),
        Some("Modelica.SIunits.Inertia")
    );
    assert_eq!(real(&md, "w").display_unit.as_deref(), Some("rev/min"));

    let ms = &md.model_structure;
    assert_eq!(ms.outputs[0].dependencies_kind, Some(vec![DependencyKind::Constant]));
    assert_eq!(
        ms.derivatives[1].dependencies_kind,
        Some(vec![
            DependencyKind::Dependent,
            DependencyKind::Dependent,
            DependencyKind::Fixed
        ])
    );
    assert_eq!(ms.initial_unknowns[2].dependencies, Some(vec![1, 2, 4, 5, 8]));
    assert_eq!(ms.initial_unknowns[2].dependencies_kind, None);
}

#[test]
fn pythonfmu_style_without_encoding_or_units() {
    let md = read("pythonfmu_pid.xml");
    assert_eq!(md.model_name, "PidController");
    assert_eq!(md.author.as_deref(), Some("Tern"));
    assert_eq!(md.version.as_deref(), Some("0.1"));
    assert!(md.model_exchange.is_none());
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert!(cs.needs_execution_tool);
    assert!(cs.can_not_use_memory_management_functions);
    assert!(md.unit_definitions.is_empty());
    assert!(md.type_definitions.is_empty());
    assert_eq!(md.model_variables.len(), 8);
    assert_eq!(md.variable_index("saturated"), Some(7));
    assert_eq!(
        md.variable("windup").map(|v| &v.kind),
        Some(&VariableKind::Boolean { start: Some(false) })
    );
    assert!(md.model_structure.derivatives.is_empty());
    assert!(md.model_structure.initial_unknowns.is_empty());
}

#[test]
fn vendor_content_everywhere_is_skipped() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<?some-processing instruction?>
<!DOCTYPE fmiModelDescription>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g" vendor:flag="1" xmlns:vendor="urn:x">
  <!-- comment -->
  <CoSimulation modelIdentifier="m" vendorFlag="true"><SourceFiles><File name="a.c"/></SourceFiles></CoSimulation>
  <UnknownElement><Deep a="b"/></UnknownElement>
  <VendorAnnotations><Tool name="t"><Anything x="y">text &amp; more</Anything></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" clockIndex="3">
      <Annotations><Tool name="t"><Real start="not a number"/></Tool></Annotations>
      <Real vendorAttr="?"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" vendor="z"/></Outputs>
    <InitialUnknowns><Unknown index="1"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>"#;
    let md = ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(md.model_variables.len(), 1);
    assert_eq!(md.variable("x").map(ScalarVariable::type_name), Some("Real"));
    assert!(md.validate().is_empty(), "{:?}", md.validate());
}

#[test]
fn tolerated_problems_are_only_reported_by_validate() {
    // An undefined unit, an output missing from Outputs and an incomplete
    // InitialUnknowns list are accepted on read.
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output"><Real unit="furlong"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
    let md = ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{e}"));
    let problems = md.validate();
    assert_eq!(problems.len(), 3, "{problems:?}");
    assert!(problems[0].contains("unit \"furlong\" is not defined"), "{problems:?}");
    assert!(
        problems[1].contains("not listed in ModelStructure/Outputs"),
        "{problems:?}"
    );
    assert!(
        problems[2].contains("not listed in ModelStructure/InitialUnknowns"),
        "{problems:?}"
    );
}
