//! Writer tests: exact text, round trips, attribute rules.

use model_description::*;

#[test]
fn rich_description_is_valid() {
    let md = crate::common::rich();
    assert_eq!(md.validate(), Vec::<String>::new());
}

#[test]
fn rich_description_round_trips() {
    let md = crate::common::rich();
    let xml = md.to_xml().expect("writes");
    let back = ModelDescription::from_xml(&xml).unwrap_or_else(|e| panic!("{e}\n{xml}"));
    assert_eq!(back, md);
    // Writing again gives the same text.
    assert_eq!(back.to_xml().expect("writes"), xml);
}

#[test]
fn small_description_matches_snapshot() {
    let xml = crate::common::small().to_xml().expect("writes");
    let expected = include_str!("../expected/small.xml");
    if xml != expected {
        panic!("written XML differs from tests/expected/small.xml:\n{xml}");
    }
    assert_eq!(ModelDescription::from_xml(&xml), Ok(crate::common::small()));
}

#[test]
fn empty_dependencies_are_written_literally_and_none_is_omitted() {
    let mut md = crate::common::small();
    md.model_structure.outputs[0].dependencies = Some(vec![]);
    md.model_structure.outputs[0].dependencies_kind = Some(vec![]);
    md.model_structure.initial_unknowns[0].dependencies = None;
    let xml = md.to_xml().expect("writes");
    assert!(
        xml.contains(r#"<Unknown index="2" dependencies="" dependenciesKind=""/>"#),
        "{xml}"
    );
    assert!(
        xml.contains(
            r#"<InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>"#
        ),
        "{xml}"
    );
    let back = ModelDescription::from_xml(&xml).expect("reads");
    assert_eq!(back.model_structure.outputs[0].dependencies, Some(vec![]));
    assert_eq!(back.model_structure.outputs[0].dependencies_kind, Some(vec![]));
    assert_eq!(back.model_structure.initial_unknowns[0].dependencies, None);
    assert_eq!(back, md);
}

#[test]
fn empty_structure_lists_are_omitted() {
    let mut md = crate::common::small();
    md.model_structure.initial_unknowns.clear();
    let xml = md.to_xml().expect("writes");
    assert!(!xml.contains("Derivatives"), "{xml}");
    assert!(!xml.contains("InitialUnknowns"), "{xml}");
    assert!(xml.contains("<Outputs>"), "{xml}");
    // Without outputs the ModelStructure element stays, empty.
    let mut md = ModelDescription {
        model_name: "Empty".into(),
        guid: "g".into(),
        co_simulation: Some(CoSimulation {
            model_identifier: "empty".into(),
            ..Default::default()
        }),
        ..Default::default()
    };
    md.model_structure = ModelStructure::default();
    let xml = md.to_xml().expect("writes");
    assert!(xml.contains("<ModelStructure/>"), "{xml}");
    assert!(!xml.contains("Outputs"), "{xml}");
    assert_eq!(ModelDescription::from_xml(&xml), Ok(md));
}

#[test]
fn elements_follow_schema_order() {
    let xml = crate::common::rich().to_xml().expect("writes");
    let order = [
        "<fmiModelDescription",
        "<ModelExchange",
        "<CoSimulation",
        "<UnitDefinitions>",
        "<TypeDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<Derivatives>",
        "<InitialUnknowns>",
    ];
    let positions: Vec<usize> = order
        .iter()
        .map(|tag| xml.find(tag).unwrap_or_else(|| panic!("{tag} missing")))
        .collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{xml}");
}

#[test]
fn special_characters_are_escaped() {
    let xml = crate::common::rich().to_xml().expect("writes");
    assert!(
        xml.contains(r#"description="Rotor speed &lt;cmd&gt; &amp; &quot;quoted&quot; 'single'""#),
        "{xml}"
    );
    assert!(xml.contains(r#"name="rotor[1].omega""#), "{xml}");
    assert!(xml.contains("&#10;line two&#9;tab"), "{xml}");
    let back = ModelDescription::from_xml(&xml).expect("reads");
    assert_eq!(
        back.variable("label").map(|v| &v.kind),
        Some(&VariableKind::String {
            start: Some("quad <x> & \"y\"\nline two\ttab".into())
        })
    );
}

#[test]
fn capability_flags_are_always_written() {
    let xml = crate::common::small().to_xml().expect("writes");
    for flag in [
        "needsExecutionTool=\"false\"",
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canInterpolateInputs=\"false\"",
        "maxOutputDerivativeOrder=\"0\"",
        "canRunAsynchronuously=\"false\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "canNotUseMemoryManagementFunctions=\"false\"",
        "canGetAndSetFMUstate=\"false\"",
        "canSerializeFMUstate=\"false\"",
        "providesDirectionalDerivative=\"false\"",
    ] {
        assert!(xml.contains(flag), "{flag} missing in {xml}");
    }
}

#[test]
fn non_finite_reals_are_rejected() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut md = crate::common::small();
        if let VariableKind::Real(r) = &mut md.model_variables[2].kind {
            r.start = Some(bad);
        }
        let err = md.to_xml().expect_err("non-finite start");
        assert!(matches!(err, WriteError::NonFinite { attribute: "start", .. }), "{err}");
        assert!(err.to_string().contains("variable \"k\""), "{err}");

        let mut md = crate::common::small();
        md.default_experiment = Some(DefaultExperiment {
            tolerance: Some(bad),
            ..Default::default()
        });
        let err = md.to_xml().expect_err("non-finite tolerance");
        assert!(
            matches!(
                err,
                WriteError::NonFinite {
                    attribute: "tolerance",
                    ..
                }
            ),
            "{err}"
        );

        let mut md = crate::common::small();
        if let Some(b) = md.unit_definitions[0].base_unit.as_mut() {
            b.factor = bad;
        }
        assert!(md.to_xml().is_err());
    }
}

#[test]
fn control_characters_are_rejected() {
    let mut md = crate::common::small();
    md.model_variables[0].description = Some("bell\u{7}".into());
    let err = md.to_xml().expect_err("control character");
    assert!(
        matches!(
            err,
            WriteError::InvalidCharacter {
                attribute: "description",
                code: 7,
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn reals_round_trip_bit_exactly() {
    let values = [
        0.1,
        1.0 / 3.0,
        1e-9,
        -2.5e-300,
        1.7976931348623157e308,
        5e-324,
        123456.789,
        -0.0,
    ];
    let mut md = crate::common::small();
    for (i, value) in values.iter().enumerate() {
        let mut v = crate::common::var(&format!("p{i}"), 10 + i as u32, crate::common::real(None, Some(*value)));
        v.causality = Causality::Parameter;
        v.variability = Variability::Tunable;
        md.model_variables.push(v);
    }
    let xml = md.to_xml().expect("writes");
    assert!(xml.contains(r#"start="1e-9""#), "{xml}");
    let back = ModelDescription::from_xml(&xml).expect("reads");
    for (i, value) in values.iter().enumerate() {
        let Some(VariableKind::Real(r)) = back.variable(&format!("p{i}")).map(|v| &v.kind) else {
            panic!("p{i} missing");
        };
        assert_eq!(r.start.map(f64::to_bits), Some(value.to_bits()), "p{i}");
    }
}

#[test]
fn lookup_helpers() {
    let md = crate::common::rich();
    assert_eq!(md.variable("yaw").map(|v| v.value_reference), Some(7));
    assert_eq!(md.variable_index("yaw"), Some(8));
    assert_eq!(md.variable_by_index(8).map(|v| v.name.as_str()), Some("yaw"));
    assert!(md.variable_by_index(0).is_none());
    assert!(md.variable_by_index(14).is_none());
    assert!(md.variable("nope").is_none());
    assert_eq!(md.variable("mode").map(ScalarVariable::type_name), Some("Enumeration"));
    assert_eq!(md.variable("armed").map(ScalarVariable::type_name), Some("Boolean"));
    assert_eq!(
        md.variable("weight").and_then(ScalarVariable::effective_initial),
        Some(Initial::Calculated)
    );
}
