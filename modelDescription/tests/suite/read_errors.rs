//! Reader rejections: each must point at the right line and attribute.

use model_description::{ModelDescription, ReadError};

/// A valid description with one element per line (line numbers in comments).
const BASE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

/// `BASE` with 1-based line `n` replaced by `text` (which may span lines).
fn with_line(n: usize, text: &str) -> String {
    let mut lines: Vec<&str> = BASE.lines().collect();
    assert!(n >= 1 && n <= lines.len(), "no line {n}");
    lines[n - 1] = text;
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

/// Reads `xml`, expecting an error at `line` in `element` about `attribute`
/// whose message contains `needle`.
fn rejects(xml: &str, line: usize, element: &str, attribute: Option<&str>, needle: &str) -> ReadError {
    let err = match ModelDescription::from_xml(xml) {
        Ok(_) => panic!("accepted, expected an error at line {line}:\n{xml}"),
        Err(e) => e,
    };
    assert_eq!(err.line, line, "wrong line: {err}");
    assert_eq!(err.element, element, "wrong element: {err}");
    assert_eq!(err.attribute.as_deref(), attribute, "wrong attribute: {err}");
    assert!(err.message.contains(needle), "message lacks {needle:?}: {err}");
    assert!(err.path.is_none());
    err
}

#[test]
fn base_is_valid() {
    let md = ModelDescription::from_xml(BASE).expect("valid");
    assert_eq!(md.model_variables.len(), 3);
    assert!(md.validate().is_empty(), "{:?}", md.validate());
}

#[test]
fn missing_required_root_attributes() {
    for (attribute, line) in [
        ("fmiVersion", r#"<fmiModelDescription modelName="M" guid="{g}">"#),
        ("modelName", r#"<fmiModelDescription fmiVersion="2.0" guid="{g}">"#),
        ("guid", r#"<fmiModelDescription fmiVersion="2.0" modelName="M">"#),
    ] {
        rejects(
            &with_line(2, line),
            2,
            "fmiModelDescription",
            Some(attribute),
            "required attribute is missing",
        );
    }
}

#[test]
fn missing_model_identifier() {
    rejects(
        &with_line(3, r#"  <CoSimulation canHandleVariableCommunicationStepSize="true"/>"#),
        3,
        "CoSimulation",
        Some("modelIdentifier"),
        "required attribute is missing",
    );
}

#[test]
fn missing_variable_name_and_value_reference() {
    rejects(
        &with_line(5, r#"    <ScalarVariable valueReference="0" causality="input">"#),
        5,
        "ScalarVariable",
        Some("name"),
        "required attribute is missing",
    );
    rejects(
        &with_line(5, r#"    <ScalarVariable name="u" causality="input">"#),
        5,
        "ScalarVariable",
        Some("valueReference"),
        "required attribute is missing",
    );
}

#[test]
fn missing_unknown_index() {
    rejects(
        &with_line(17, r#"      <Unknown dependencies=""/>"#),
        17,
        "Unknown",
        Some("index"),
        "required attribute is missing",
    );
}

#[test]
fn fmi_version_must_be_2() {
    for version in ["3.0", "1.0", "2", ""] {
        let line = format!(r#"<fmiModelDescription fmiVersion="{version}" modelName="M" guid="{{g}}">"#);
        rejects(
            &with_line(2, &line),
            2,
            "fmiModelDescription",
            Some("fmiVersion"),
            "is not an FMI 2.x version",
        );
    }
    // 2.0.x maintenance releases are fine.
    let line = r#"<fmiModelDescription fmiVersion="2.0.4" modelName="M" guid="{g}">"#;
    assert!(ModelDescription::from_xml(&with_line(2, line)).is_ok());
}

#[test]
fn non_numeric_real_has_line_column_and_display() {
    let err = rejects(
        &with_line(6, r#"      <Real start="abc"/>"#),
        6,
        "Real",
        Some("start"),
        "is not a number",
    );
    assert_eq!(err.column, 13, "column of 'start'");
    assert_eq!(
        err.to_string(),
        r#"modelDescription.xml:6: element <Real> attribute 'start': "abc" is not a number"#
    );
}

#[test]
fn other_malformed_numbers() {
    let cases = [
        (
            5,
            r#"    <ScalarVariable name="u" valueReference="-1" causality="input">"#,
            "ScalarVariable",
            "valueReference",
            "not an unsigned",
        ),
        (
            5,
            r#"    <ScalarVariable name="u" valueReference="0x10" causality="input">"#,
            "ScalarVariable",
            "valueReference",
            "not an unsigned",
        ),
        (
            6,
            r#"      <Real start="0" min="1,5"/>"#,
            "Real",
            "min",
            "is not a number",
        ),
        (
            6,
            r#"      <Real start="NaN"/>"#,
            "Real",
            "start",
            "not a finite number",
        ),
        (
            6,
            r#"      <Real start="1e999"/>"#,
            "Real",
            "start",
            "not a finite number",
        ),
        (
            6,
            r#"      <Integer start="1.5"/>"#,
            "Integer",
            "start",
            "not a 32-bit integer",
        ),
        (
            6,
            r#"      <Integer start="3000000000"/>"#,
            "Integer",
            "start",
            "not a 32-bit integer",
        ),
        (
            6,
            r#"      <Boolean start="yes"/>"#,
            "Boolean",
            "start",
            "not a boolean",
        ),
        (
            6,
            r#"      <Real start="0" derivative="x"/>"#,
            "Real",
            "derivative",
            "not an unsigned",
        ),
        (
            17,
            r#"      <Unknown index="two"/>"#,
            "Unknown",
            "index",
            "not an unsigned",
        ),
        (
            17,
            r#"      <Unknown index="2" dependencies="1 a"/>"#,
            "Unknown",
            "dependencies",
            "\"a\"",
        ),
        (
            3,
            r#"  <CoSimulation modelIdentifier="m" canInterpolateInputs="maybe"/>"#,
            "CoSimulation",
            "canInterpolateInputs",
            "not a boolean",
        ),
    ];
    for (line, text, element, attribute, needle) in cases {
        rejects(&with_line(line, text), line, element, Some(attribute), needle);
    }
}

#[test]
fn unknown_enumeration_values() {
    let err = rejects(
        &with_line(5, r#"    <ScalarVariable name="u" valueReference="0" causality="foo">"#),
        5,
        "ScalarVariable",
        Some("causality"),
        "\"foo\" is not a valid causality",
    );
    assert!(err.message.contains("calculatedParameter"), "{err}");
    rejects(
        &with_line(
            8,
            r#"    <ScalarVariable name="y" valueReference="1" causality="output" variability="sometimes">"#,
        ),
        8,
        "ScalarVariable",
        Some("variability"),
        "\"sometimes\" is not a valid variability",
    );
    rejects(
        &with_line(
            8,
            r#"    <ScalarVariable name="y" valueReference="1" causality="output" initial="maybe">"#,
        ),
        8,
        "ScalarVariable",
        Some("initial"),
        "\"maybe\" is not a valid initial",
    );
    rejects(
        &with_line(
            17,
            r#"      <Unknown index="2" dependencies="1" dependenciesKind="sometimes"/>"#,
        ),
        17,
        "Unknown",
        Some("dependenciesKind"),
        "\"sometimes\" is not a valid dependency kind",
    );
}

#[test]
fn attribute_on_a_later_line_of_a_multi_line_tag() {
    let tag = "    <ScalarVariable\n      name=\"u\"\n      valueReference=\"0\"\n      causality=\"foo\">";
    let err = rejects(
        &with_line(5, tag),
        8,
        "ScalarVariable",
        Some("causality"),
        "is not a valid causality",
    );
    assert_eq!(err.column, 7);
}

#[test]
fn variable_without_type_element() {
    rejects(
        &with_line(6, "      <Annotations><Tool name=\"x\"/></Annotations>"),
        5,
        "ScalarVariable",
        None,
        "has no type element",
    );
    rejects(
        &with_line(6, "      <Real start=\"0\"/><Integer start=\"0\"/>"),
        6,
        "Integer",
        None,
        "already has a <Real> type element",
    );
}

#[test]
fn enumeration_needs_declared_type() {
    rejects(
        &with_line(12, r#"      <Enumeration start="1"/>"#),
        12,
        "Enumeration",
        Some("declaredType"),
        "required attribute is missing",
    );
    rejects(
        &with_line(12, r#"      <Enumeration declaredType="Nope" start="1"/>"#),
        12,
        "Enumeration",
        Some("declaredType"),
        "not defined in TypeDefinitions",
    );
}

#[test]
fn illegal_causality_variability_combination() {
    rejects(
        &with_line(
            11,
            r#"    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="continuous">"#,
        ),
        11,
        "ScalarVariable",
        Some("variability"),
        "causality=\"parameter\" with variability=\"continuous\" is not allowed",
    );
    // Without a variability attribute the default (continuous) is to blame.
    rejects(
        &with_line(
            11,
            r#"    <ScalarVariable name="k" valueReference="2" causality="parameter">"#,
        ),
        11,
        "ScalarVariable",
        Some("variability"),
        "is not allowed",
    );
    rejects(
        &with_line(
            5,
            r#"    <ScalarVariable name="u" valueReference="0" causality="input" variability="constant">"#,
        ),
        5,
        "ScalarVariable",
        Some("variability"),
        "causality=\"input\" with variability=\"constant\"",
    );
}

#[test]
fn continuous_only_for_real() {
    rejects(
        &with_line(6, r#"      <Integer start="0"/>"#),
        5,
        "ScalarVariable",
        Some("variability"),
        "Integer variables cannot be continuous",
    );
}

#[test]
fn illegal_initial() {
    rejects(
        &with_line(
            11,
            r#"    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed" initial="calculated">"#,
        ),
        11,
        "ScalarVariable",
        Some("initial"),
        "initial=\"calculated\" is not allowed for causality=\"parameter\"",
    );
    rejects(
        &with_line(
            5,
            r#"    <ScalarVariable name="u" valueReference="0" causality="input" initial="exact">"#,
        ),
        5,
        "ScalarVariable",
        Some("initial"),
        "expected no initial attribute",
    );
}

#[test]
fn start_required() {
    let err = rejects(
        &with_line(6, "      <Real/>"),
        6,
        "Real",
        Some("start"),
        "a Real with causality=\"input\" needs a start value",
    );
    assert_eq!(
        err.to_string(),
        "modelDescription.xml:6: element <Real> attribute 'start': a Real with causality=\"input\" needs a start value"
    );
    rejects(
        &with_line(12, "      <Real/>"),
        12,
        "Real",
        Some("start"),
        "causality=\"parameter\"",
    );
    rejects(
        &with_line(
            8,
            r#"    <ScalarVariable name="y" valueReference="1" causality="output" initial="approx">"#,
        ),
        9,
        "Real",
        Some("start"),
        "initial=\"approx\" needs a start value",
    );
}

#[test]
fn start_forbidden_when_calculated() {
    rejects(
        &with_line(9, r#"      <Real start="1"/>"#),
        9,
        "Real",
        Some("start"),
        "initial=\"calculated\" must not have a start value",
    );
}

#[test]
fn model_structure_index_out_of_range() {
    for index in ["0", "4", "4294967295"] {
        rejects(
            &with_line(17, &format!(r#"      <Unknown index="{index}"/>"#)),
            17,
            "Unknown",
            Some("index"),
            "out of range 1..=3",
        );
    }
    rejects(
        &with_line(20, r#"      <Unknown index="2" dependencies="1 9"/>"#),
        20,
        "Unknown",
        Some("dependencies"),
        "index 9 is out of range",
    );
}

#[test]
fn outputs_entry_must_be_an_output() {
    rejects(
        &with_line(17, r#"      <Unknown index="1"/>"#),
        17,
        "Unknown",
        Some("index"),
        "causality is \"input\", not \"output\"",
    );
}

#[test]
fn dependencies_kind_must_match_dependencies() {
    rejects(
        &with_line(
            17,
            r#"      <Unknown index="2" dependencies="1" dependenciesKind="dependent fixed"/>"#,
        ),
        17,
        "Unknown",
        Some("dependenciesKind"),
        "has 2 entries but dependencies has 1",
    );
    rejects(
        &with_line(17, r#"      <Unknown index="2" dependenciesKind="dependent"/>"#),
        17,
        "Unknown",
        Some("dependenciesKind"),
        "without dependencies",
    );
}

#[test]
fn duplicate_variable_names() {
    rejects(
        &with_line(
            11,
            r#"    <ScalarVariable name="u" valueReference="2" causality="parameter" variability="fixed">"#,
        ),
        11,
        "ScalarVariable",
        Some("name"),
        "duplicate variable name (also index 1)",
    );
}

#[test]
fn malformed_xml() {
    let err = ModelDescription::from_xml(&with_line(10, "    </ScalarVariabl>")).expect_err("mismatched end tag");
    assert_eq!(err.line, 10, "{err}");
    assert!(err.message.contains("ScalarVariabl"), "{err}");

    let err = ModelDescription::from_xml(&with_line(6, r#"      <Real start="0" start="1"/>"#))
        .expect_err("duplicate attribute");
    assert_eq!(err.line, 6, "{err}");
    assert_eq!(err.element, "Real", "{err}");

    let err = ModelDescription::from_xml(&with_line(6, r#"      <Real start="&bogus;"/>"#)).expect_err("entity");
    assert_eq!(err.line, 6, "{err}");

    let truncated = &BASE[..BASE.find("</ModelStructure>").expect("present")];
    let err = ModelDescription::from_xml(truncated).expect_err("truncated");
    assert!(err.line > 0, "{err}");

    let err = ModelDescription::from_xml("").expect_err("empty");
    assert!(err.message.contains("no root element"), "{err}");
}

#[test]
fn wrong_root_and_missing_sections() {
    let xml = BASE.replace("fmiModelDescription", "fmiModelDescriptio");
    rejects(
        &xml,
        2,
        "fmiModelDescriptio",
        None,
        "root element must be <fmiModelDescription>",
    );

    let xml = BASE.replace("  <CoSimulation modelIdentifier=\"m\"/>\n", "");
    rejects(
        &xml,
        2,
        "fmiModelDescription",
        None,
        "neither <ModelExchange> nor <CoSimulation>",
    );

    let start = BASE.find("  <ModelStructure>").expect("present");
    let end = BASE.find("</fmiModelDescription>").expect("present");
    let xml = format!("{}{}", &BASE[..start], &BASE[end..]);
    rejects(&xml, 2, "fmiModelDescription", None, "<ModelStructure> is missing");

    let xml = with_line(
        3,
        "  <CoSimulation modelIdentifier=\"m\"/><CoSimulation modelIdentifier=\"n\"/>",
    );
    rejects(&xml, 3, "CoSimulation", None, "may appear only once");
}

#[test]
fn positions_survive_bom_and_crlf() {
    let xml = with_line(6, r#"      <Real start="abc"/>"#).replace('\n', "\r\n");
    let xml = format!("\u{feff}{xml}");
    let err = rejects(&xml, 6, "Real", Some("start"), "is not a number");
    assert_eq!(err.column, 13);
}

#[test]
fn from_path_reports_the_path() {
    let dir = std::env::temp_dir().join(format!("model-description-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");

    let bad = dir.join("modelDescription.xml");
    std::fs::write(&bad, with_line(6, r#"      <Real start="abc"/>"#)).expect("write");
    let err = ModelDescription::from_path(&bad).expect_err("bad number");
    assert_eq!(err.path.as_deref(), Some(bad.as_path()));
    assert_eq!(err.line, 6);
    assert!(
        err.to_string()
            .starts_with(&format!("{}:6: element <Real>", bad.display())),
        "{err}"
    );

    let good = dir.join("good.xml");
    std::fs::write(&good, BASE).expect("write");
    assert!(ModelDescription::from_path(&good).is_ok());

    let latin1 = dir.join("latin1.xml");
    let mut bytes = with_line(
        5,
        "    <ScalarVariable name=\"u\u{e9}\" valueReference=\"0\" causality=\"input\">",
    )
    .into_bytes();
    // Replace the UTF-8 'é' by its Latin-1 byte.
    let at = bytes.windows(2).position(|w| w == [0xc3, 0xa9]).expect("present");
    bytes.splice(at..at + 2, [0xe9]);
    std::fs::write(&latin1, bytes).expect("write");
    let err = ModelDescription::from_path(&latin1).expect_err("not UTF-8");
    assert_eq!(err.line, 5, "{err}");
    assert!(err.message.contains("UTF-8"), "{err}");

    let missing = dir.join("missing.xml");
    let err = ModelDescription::from_path(&missing).expect_err("missing");
    assert_eq!(err.path.as_deref(), Some(missing.as_path()));
    assert_eq!(err.line, 0);
    assert!(
        err.to_string()
            .starts_with(&format!("{}: cannot read file", missing.display())),
        "{err}"
    );

    std::fs::remove_dir_all(&dir).expect("cleanup");
}

/// Reads `xml`, expecting a well-formedness error at `line` whose message names the rule.
fn not_well_formed(xml: &str, line: usize, rule: &str) {
    let err = ModelDescription::from_xml(xml).expect_err("accepted XML that is not well-formed");
    assert_eq!(err.line, line, "wrong line: {err}");
    assert!(err.message.contains("not well-formed XML"), "{err}");
    assert!(err.message.contains(rule), "message lacks {rule:?}: {err}");
}

/// What a conforming XML parser refuses, the reader refuses too, naming the line and the rule
/// (issue #13: lxml and the other tools' parsers refuse these files).
#[test]
fn xml_that_is_not_well_formed_is_refused() {
    not_well_formed(
        &with_line(
            3,
            "  <!-- generated by tool --flag -->\n  <CoSimulation modelIdentifier=\"m\"/>",
        ),
        3,
        "--",
    );
    not_well_formed(&with_line(7, "    </ScalarVariabl>"), 7, "ScalarVariabl");
    not_well_formed(&with_line(6, "      <Real start=\"0\">"), 7, "expected `</Real>`");
    let unclosed = &BASE[..BASE.rfind("</fmiModelDescription>").expect("present")];
    not_well_formed(unclosed, 2, "<fmiModelDescription> is not closed");
    not_well_formed(
        &with_line(
            5,
            "    <ScalarVariable name=\"u&#1;\" valueReference=\"0\" causality=\"input\">",
        ),
        5,
        "U+0001",
    );
    not_well_formed(
        &with_line(
            5,
            "    <ScalarVariable name=\"a<b\" valueReference=\"0\" causality=\"input\">",
        ),
        5,
        "'<'",
    );
    not_well_formed(&with_line(4, "  <ModelVariables>&#0;"), 4, "character reference");
    not_well_formed(&with_line(4, "  <ModelVariables>&nbsp;"), 4, "undefined entity");
    not_well_formed(&with_line(4, "  <ModelVariables>\u{1}"), 4, "U+0001");
    not_well_formed(&format!("{BASE}<fmiModelDescription/>\n"), 24, "second root");
    not_well_formed(&format!("junk\n{BASE}"), 1, "text before the root");
    not_well_formed(&format!("{BASE}junk\n"), 24, "text after the root");
    not_well_formed(&format!("\n{BASE}"), 2, "XML declaration");
    // Content quirks stay accepted: comments (without "--"), a DOCTYPE-free entity reference
    // in an attribute, CDATA and processing instructions inside the root.
    let quirks = with_line(4, "  <ModelVariables><!-- a - b --><?pi x?><![CDATA[ x ]]>&amp;&#x41;");
    ModelDescription::from_xml(&quirks).expect("well-formed quirks are accepted");
}
