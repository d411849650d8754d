//! Every refusal of the SSP reader, each with its file, line and element asserted.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use tern_master::ssp::{self, Flow, LoadOptions, SspError};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ssp")
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("ssp-err-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" name="t" version="1.0">
<ssd:System name="s">
"#;
const TAIL: &str = "</ssd:System>\n</ssd:SystemStructureDescription>\n";

/// Lines 4-16 of every system built by [`with_connections`]; connections start at line 18.
const ELEMENTS: &str = r#"<ssd:Elements>
<ssd:Component name="plant" source="resources/dummy.fmu"><ssd:Connectors>
<ssd:Connector name="u" kind="input"><ssc:Real unit="N"/></ssd:Connector>
<ssd:Connector name="y" kind="output"><ssc:Real unit="m"/></ssd:Connector>
<ssd:Connector name="n" kind="output"><ssc:Integer/></ssd:Connector>
</ssd:Connectors></ssd:Component>
<ssd:Component name="ctrl" source="resources/dummy.fmu"><ssd:Connectors>
<ssd:Connector name="e" kind="input"><ssc:Real unit="m"/></ssd:Connector>
<ssd:Connector name="u" kind="output"><ssc:Real unit="N"/></ssd:Connector>
<ssd:Connector name="k" kind="input"><ssc:Real unit="km"/></ssd:Connector>
</ssd:Connectors></ssd:Component>
<ssd:Component name="free" source="resources/dummy.fmu"/>
</ssd:Elements>
"#;

/// Units for the unit checks: "km" and "m" are the same dimension.
const UNITS: &str = r#"<ssd:Units>
<ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
<ssc:Unit name="km"><ssc:BaseUnit m="1" factor="1000"/></ssc:Unit>
</ssd:Units>
"#;

/// A system with [`ELEMENTS`] and the given connections, one per line from line 18.
fn with_connections(connections: &[&str]) -> String {
    let mut s = format!("{HEAD}{ELEMENTS}<ssd:Connections>\n");
    for c in connections {
        s.push_str(c);
        s.push('\n');
    }
    s.push_str("</ssd:Connections>\n</ssd:System>\n");
    s.push_str(UNITS);
    s.push_str("</ssd:SystemStructureDescription>\n");
    s
}

/// A system whose `body` starts at line 4.
fn with_body(body: &str) -> String {
    format!("{HEAD}{body}{TAIL}")
}

fn parse(text: &str) -> Result<ssp::SspSystem, SspError> {
    ssp::parse_ssd(text, &fixtures().join("system.ssd"))
}

#[track_caller]
fn refused(text: &str) -> SspError {
    match parse(text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

/// Asserts the error's line and that its message contains `needle`.
#[track_caller]
fn assert_error(text: &str, line: u32, element: Option<&str>, needle: &str) -> SspError {
    let e = refused(text);
    assert_eq!(e.line, Some(line), "{e}");
    assert_eq!(e.element.as_deref(), element, "{e}");
    assert!(e.message.contains(needle), "{e}\nexpected to contain: {needle}");
    e
}

fn connection(start: &str, end: &str) -> String {
    let attrs = |side: &str, at: &str| match at.split_once('.') {
        Some((el, c)) => format!("{side}Element=\"{el}\" {side}Connector=\"{c}\""),
        None => format!("{side}Connector=\"{at}\""),
    };
    format!("<ssd:Connection {} {}/>", attrs("start", start), attrs("end", end))
}

#[test]
fn the_error_format_names_file_line_element_and_names() {
    let e = refused(&with_connections(&[&connection("plant.y", "ctrl2.e")]));
    assert_eq!(
        e.to_string(),
        format!(
            "{}:18: <ssd:Connection>: endElement \"ctrl2\" is not a component of the system",
            fixtures().join("system.ssd").display()
        )
    );
    assert_eq!(e.file, fixtures().join("system.ssd"));
}

#[test]
fn not_xml_and_wrong_roots() {
    let e = assert_error("this is not XML at all", 1, None, "not well-formed XML");
    assert!(e.message.contains("outside the root"), "{e}");
    assert_error(
        &format!("{HEAD}<ssd:Elements>\n</ssd:System>\n"),
        5,
        None,
        "not well-formed XML",
    );
    assert_error(&format!("{HEAD}<ssd:Elements>\n"), 5, None, "never closed");
    assert_error("", 1, None, "no root element");
    assert_error(
        "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\"/>\n",
        2,
        Some("<fmiModelDescription>"),
        "wrong root element: expected <ssd:SystemStructureDescription>",
    );
    assert_error(
        "<SystemStructureDescription name=\"x\" version=\"1.0\"/>",
        1,
        Some("<SystemStructureDescription>"),
        "found <SystemStructureDescription> in no namespace",
    );
    let ssv = "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"/>";
    assert_error(
        ssv,
        1,
        Some("<ssv:ParameterSet>"),
        "in namespace \"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"",
    );
    assert_error(
        &format!("{HEAD}<x:Foo/>\n{TAIL}"),
        4,
        None,
        "prefix \"x\" is not declared",
    );
    let no_system = HEAD.replace("<ssd:System name=\"s\">\n", "</ssd:SystemStructureDescription>\n");
    assert_error(
        &no_system,
        2,
        Some("<ssd:SystemStructureDescription>"),
        "no <ssd:System>",
    );
}

#[test]
fn missing_required_attributes() {
    let root = HEAD.replace(" name=\"t\"", "");
    assert_error(
        &format!("{root}{TAIL}"),
        2,
        Some("<ssd:SystemStructureDescription>"),
        "missing required attribute \"name\"",
    );
    let system = HEAD.replace("<ssd:System name=\"s\">", "<ssd:System>");
    assert_error(
        &format!("{system}{TAIL}"),
        3,
        Some("<ssd:System>"),
        "missing required attribute \"name\"",
    );
    let elements = |c: &str| format!("<ssd:Elements>\n{c}\n</ssd:Elements>\n");
    assert_error(
        &with_body(&elements("<ssd:Component name=\"plant\"/>")),
        5,
        Some("<ssd:Component>"),
        "missing required attribute \"source\"",
    );
    assert_error(
        &with_body(&elements("<ssd:Component source=\"resources/dummy.fmu\"/>")),
        5,
        Some("<ssd:Component>"),
        "missing required attribute \"name\"",
    );
    assert_error(
        &with_body(&elements("<ssd:Component name=\"\" source=\"resources/dummy.fmu\"/>")),
        5,
        Some("<ssd:Component>"),
        "attribute \"name\" is empty",
    );
    assert_error(
        &with_connections(&["<ssd:Connection startElement=\"plant\" endElement=\"ctrl\" endConnector=\"e\"/>"]),
        18,
        Some("<ssd:Connection>"),
        "missing required attribute \"startConnector\"",
    );
    assert_error(
        &with_connections(&["<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\"/>"]),
        18,
        Some("<ssd:Connection>"),
        "missing required attribute \"endConnector\"",
    );
    assert_error(
        &with_body("<ssd:Connectors>\n<ssd:Connector name=\"x\"/>\n</ssd:Connectors>\n"),
        5,
        Some("<ssd:Connector>"),
        "missing required attribute \"kind\"",
    );
    assert_error(
        &with_body("<ssd:Connectors>\n<ssd:Connector name=\"x\" kind=\"sideways\"/>\n</ssd:Connectors>\n"),
        5,
        Some("<ssd:Connector>"),
        "kind=\"sideways\" is not one of input, output",
    );
    assert_error(
        &with_body("<ssd:Annotations>\n<ssc:Annotation><x/></ssc:Annotation>\n</ssd:Annotations>\n"),
        5,
        Some("<ssc:Annotation>"),
        "missing required attribute \"type\"",
    );
}

#[test]
fn connections_to_unknown_elements_and_connectors() {
    assert_error(
        &with_connections(&[&connection("plant.y", "ctrl.e"), &connection("plant.y", "ctrl2.e")]),
        19,
        Some("<ssd:Connection>"),
        "endElement \"ctrl2\" is not a component of the system",
    );
    assert_error(
        &with_connections(&[&connection("nobody.y", "ctrl.e")]),
        18,
        Some("<ssd:Connection>"),
        "startElement \"nobody\" is not a component of the system",
    );
    assert_error(
        &with_connections(&[&connection("plant.q", "ctrl.e")]),
        18,
        Some("<ssd:Connection>"),
        "startConnector \"q\" is not a connector of component \"plant\"",
    );
    assert_error(
        &with_connections(&[&connection("plant.y", "out")]),
        18,
        Some("<ssd:Connection>"),
        "endConnector \"out\" is not a connector of the system",
    );
    // A component without declared connectors takes any connector name (the FMU decides).
    let ok = parse(&with_connections(&[&connection("free.anything", "ctrl.e")])).unwrap();
    assert_eq!(ok.connections[0].flow, Flow::StartToEnd);
    let unknown = parse(&with_connections(&[&connection("free.a", "free.b")])).unwrap();
    assert_eq!(unknown.connections[0].flow, Flow::Unknown);
}

#[test]
fn duplicate_names() {
    let body = "<ssd:Elements>\n<ssd:Component name=\"p-1\" source=\"resources/dummy.fmu\"/>\n<ssd:Component name=\"p-1\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        6,
        Some("<ssd:Component>"),
        "duplicate component name \"p-1\" (first at line 5)",
    );
    let body = "<ssd:Connectors>\n<ssd:Connector name=\"x\" kind=\"input\"/>\n<ssd:Connector name=\"x\" kind=\"output\"/>\n</ssd:Connectors>\n";
    assert_error(
        &with_body(body),
        6,
        Some("<ssd:Connector>"),
        "duplicate connector name \"x\" (first at line 5)",
    );
}

#[test]
fn directions_must_fit() {
    assert_error(
        &with_connections(&[&connection("plant.u", "ctrl.e")]),
        18,
        Some("<ssd:Connection>"),
        "cannot connect input \"plant.u\" to input \"ctrl.e\": both ends receive values",
    );
    assert_error(
        &with_connections(&[&connection("plant.y", "ctrl.u")]),
        18,
        Some("<ssd:Connection>"),
        "cannot connect output \"plant.y\" to output \"ctrl.u\": both ends send values",
    );
    // A system input sends into the system: connecting it to a component output is wrong.
    let body = format!(
        "<ssd:Connectors>\n<ssd:Connector name=\"in\" kind=\"input\"/>\n</ssd:Connectors>\n{ELEMENTS}<ssd:Connections>\n{}\n</ssd:Connections>\n",
        connection("in", "plant.y")
    );
    assert_error(
        &with_body(&body),
        21,
        Some("<ssd:Connection>"),
        "cannot connect system input \"in\" to output \"plant.y\": both ends send values",
    );
}

#[test]
fn types_and_units_must_agree() {
    assert_error(
        &with_connections(&[&connection("plant.n", "ctrl.e")]),
        18,
        Some("<ssd:Connection>"),
        "type mismatch: output \"plant.n\" is Integer, input \"ctrl.e\" is Real",
    );
    // Written backwards: still named source first.
    assert_error(
        &with_connections(&[&connection("ctrl.e", "plant.n")]),
        18,
        Some("<ssd:Connection>"),
        "type mismatch: output \"plant.n\" is Integer, input \"ctrl.e\" is Real",
    );
    assert_error(
        &with_connections(&[&connection("plant.y", "ctrl.k")]),
        18,
        Some("<ssd:Connection>"),
        "unit mismatch: output \"plant.y\" is in \"m\", input \"ctrl.k\" is in \"km\" (add <ssc:LinearTransformation factor=\"0.001\" offset=\"0\"/>)",
    );
    // With a transformation, or with unit conversion suppressed, the units may differ.
    let scaled = "<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\" endConnector=\"k\"><ssc:LinearTransformation factor=\"0.001\"/></ssd:Connection>";
    assert!(parse(&with_connections(&[scaled])).is_ok());
    let raw = "<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\" endConnector=\"k\" suppressUnitConversion=\"true\"/>";
    assert!(parse(&with_connections(&[raw])).unwrap().connections[0].suppress_unit_conversion);
    let on_integer = "<ssd:Connection startElement=\"plant\" startConnector=\"n\" endElement=\"free\" endConnector=\"k\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>";
    assert_error(
        &with_connections(&[on_integer]),
        18,
        Some("<ssd:Connection>"),
        "LinearTransformation needs Real connectors, not Integer",
    );
}

#[test]
fn an_input_is_fed_once() {
    assert_error(
        &with_connections(&[&connection("plant.y", "ctrl.e"), &connection("free.x", "ctrl.e")]),
        19,
        Some("<ssd:Connection>"),
        "input \"ctrl.e\" is already connected at line 18",
    );
    // An output may feed many inputs.
    assert!(
        parse(&with_connections(&[
            &connection("ctrl.u", "plant.u"),
            &connection("ctrl.u", "free.u")
        ]))
        .is_ok()
    );
}

#[test]
fn transformations_other_than_linear_are_refused() {
    let map = "<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\" endConnector=\"e\"><ssc:BooleanMappingTransformation><ssc:MapEntry source=\"true\" target=\"false\"/></ssc:BooleanMappingTransformation></ssd:Connection>";
    assert_error(
        &with_connections(&[map]),
        18,
        Some("<ssc:BooleanMappingTransformation>"),
        "BooleanMappingTransformation is not supported yet; only LinearTransformation is",
    );
    let map = "<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\" endConnector=\"e\"><ssc:MapTransformation/></ssd:Connection>";
    assert_error(
        &with_connections(&[map]),
        18,
        Some("<ssc:MapTransformation>"),
        "MapTransformation is not supported yet",
    );
    let bad = "<ssd:Connection startElement=\"plant\" startConnector=\"y\" endElement=\"ctrl\" endConnector=\"e\"><ssc:LinearTransformation factor=\"fast\"/></ssd:Connection>";
    assert_error(
        &with_connections(&[bad]),
        18,
        Some("<ssc:LinearTransformation>"),
        "factor=\"fast\" is not a number",
    );
}

#[test]
fn missing_files() {
    let body = "<ssd:Elements>\n<ssd:Component name=\"plant\" source=\"resources/missing.fmu\"/>\n</ssd:Elements>\n";
    let e = assert_error(
        &with_body(body),
        5,
        Some("<ssd:Component>"),
        "FMU \"resources/missing.fmu\" not found: ",
    );
    assert!(e.message.ends_with("fixtures/ssp/resources/missing.fmu"), "{e}");
    let body = "<ssd:ParameterBindings>\n<ssd:ParameterBinding source=\"nope.ssv\"/>\n</ssd:ParameterBindings>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:ParameterBinding>"),
        "parameter file \"nope.ssv\" not found",
    );
    let body = "<ssd:Elements>\n<ssd:Component name=\"p\" source=\"http://example.com/p.fmu\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:Component>"),
        "the URI scheme \"http:\" is not supported",
    );
}

#[test]
fn unsupported_structures_say_so() {
    let body = "<ssd:Elements>\n<ssd:Component name=\"a\" source=\"resources/dummy.fmu\"/>\n<ssd:System name=\"inner\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        6,
        Some("<ssd:System>"),
        "nested systems are not supported yet (\"inner\")",
    );
    let body = "<ssd:Elements>\n<ssd:Component name=\"sub\" type=\"application/x-ssp-package\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:Component>"),
        "nested systems are not supported yet",
    );
    let body = "<ssd:Elements>\n<ssd:Component name=\"m\" type=\"text/x-python\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:Component>"),
        "only FMUs (application/x-fmu-sharedlibrary) are supported",
    );
    let body = "<ssd:Elements>\n<ssd:Component name=\"m\" implementation=\"ModelExchange\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:Component>"),
        "implementation=\"ModelExchange\" is not supported",
    );
    let body = format!(
        "{}<ssd:SignalDictionaryReference name=\"bus\" dictionary=\"d\"/>\n</ssd:Elements>\n<ssd:Connections>\n{}\n</ssd:Connections>\n",
        ELEMENTS.trim_end().trim_end_matches("</ssd:Elements>"),
        connection("plant.y", "bus.y")
    );
    assert_error(
        &with_body(&body),
        19,
        Some("<ssd:Connection>"),
        "connections through signal dictionaries are not supported yet",
    );
    let body = "<ssd:ParameterBindings>\n<ssd:ParameterBinding source=\"gains.ssv\" sourceBase=\"component\"/>\n</ssd:ParameterBindings>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssd:ParameterBinding>"),
        "sourceBase=\"component\"",
    );
    let body = "<ssd:Connectors>\n<ssd:Connector name=\"blob\" kind=\"input\"><ssc:Binary/></ssd:Connector>\n</ssd:Connectors>\n";
    assert_error(
        &with_body(body),
        5,
        Some("<ssc:Binary>"),
        "Binary connectors are not supported",
    );
}

#[test]
fn default_experiment_must_make_sense() {
    let text = with_body("").replace(
        "</ssd:SystemStructureDescription>",
        "<ssd:DefaultExperiment startTime=\"2\" stopTime=\"1\"/>\n</ssd:SystemStructureDescription>",
    );
    assert_error(
        &text,
        5,
        Some("<ssd:DefaultExperiment>"),
        "stopTime 1 is before startTime 2",
    );
}

#[test]
fn errors_inside_parameter_files_name_that_file_and_line() {
    let dir = scratch("ssv");
    fs::copy(fixtures().join("resources/dummy.fmu"), dir.join("dummy.fmu")).unwrap();
    let ssd = with_body(
        "<ssd:Elements>\n<ssd:Component name=\"plant\" source=\"dummy.fmu\"><ssd:ParameterBindings>\n<ssd:ParameterBinding source=\"bad.ssv\"/>\n</ssd:ParameterBindings></ssd:Component>\n</ssd:Elements>\n",
    );
    fs::write(dir.join("system.ssd"), &ssd).unwrap();
    let cases: [(&str, u32, &str); 6] = [
        (
            "<ssv:Parameter name=\"m\"><ssv:Real value=\"heavy\"/></ssv:Parameter>",
            4,
            "parameter \"m\": value=\"heavy\" is not a number",
        ),
        (
            "<ssv:Parameter name=\"n\"><ssv:Integer value=\"3000000000\"/></ssv:Parameter>",
            4,
            "is not a 32-bit integer",
        ),
        (
            "<ssv:Parameter name=\"b\"><ssv:Boolean value=\"yes\"/></ssv:Parameter>",
            4,
            "is not true or false",
        ),
        (
            "<ssv:Parameter><ssv:Real value=\"1\"/></ssv:Parameter>",
            3,
            "missing required attribute \"name\"",
        ),
        (
            "<ssv:Parameter name=\"e\"><ssv:Enumeration value=\"Nope\"/></ssv:Parameter>",
            4,
            "enumeration item \"Nope\" is not declared",
        ),
        ("<ssv:Parameter name=\"x\"/>", 3, "parameter \"x\" has no value"),
    ];
    for (parameter, line, needle) in cases {
        let ssv = format!(
            "<?xml version=\"1.0\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"bad\"><ssv:Parameters>\n{}\n</ssv:Parameters></ssv:ParameterSet>\n",
            parameter.replace("><ssv:", ">\n<ssv:")
        );
        fs::write(dir.join("bad.ssv"), ssv).unwrap();
        let e = ssp::load(&dir.join("system.ssd")).unwrap_err();
        assert_eq!((e.file.clone(), e.line), (dir.join("bad.ssv"), Some(line)), "{e}");
        assert!(e.message.contains(needle), "{e}");
    }
    fs::write(dir.join("bad.ssv"), "<ssv:ParameterSet").unwrap();
    let e = ssp::load(&dir.join("system.ssd")).unwrap_err();
    assert_eq!(e.file, dir.join("bad.ssv"));
    assert!(e.message.contains("not well-formed XML"), "{e}");
}

fn write_zip(path: &Path, entries: &[(&str, &[u8])], symlink: Option<(&str, &str)>) {
    let mut zip = zip::ZipWriter::new(fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        zip.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
        zip.write_all(bytes).unwrap();
    }
    if let Some((name, target)) = symlink {
        zip.add_symlink(name, target, zip::write::SimpleFileOptions::default())
            .unwrap();
    }
    zip.finish().unwrap();
}

#[test]
fn archives_that_escape_their_folder_or_lack_files_are_refused() {
    let dir = scratch("zip");
    let cache = dir.join("cache");
    let options = LoadOptions {
        cache_dir: Some(cache.clone()),
        ..LoadOptions::default()
    };
    let ssd = with_body("<ssd:Elements>\n<ssd:Component name=\"p\" source=\"resources/p.fmu\"/>\n</ssd:Elements>\n");

    // Zip slip: nothing may be written outside the unpack folder.
    let evil = dir.join("evil.ssp");
    write_zip(
        &evil,
        &[("SystemStructure.ssd", ssd.as_bytes()), ("../../escaped.txt", b"x")],
        None,
    );
    let e = ssp::load_with(&evil, &options).unwrap_err();
    assert_eq!(e.file, evil);
    assert!(
        e.message
            .contains("entry \"../../escaped.txt\" would be written outside"),
        "{e}"
    );
    assert!(!dir.join("escaped.txt").exists() && !cache.join("escaped.txt").exists());
    let leftovers: Vec<_> = fs::read_dir(cache.join("ssp")).unwrap().flatten().collect();
    assert!(leftovers.is_empty(), "temporary folder left behind: {leftovers:?}");

    let link = dir.join("link.ssp");
    write_zip(
        &link,
        &[("SystemStructure.ssd", ssd.as_bytes())],
        Some(("resources/p.fmu", "/etc/passwd")),
    );
    let e = ssp::load_with(&link, &options).unwrap_err();
    assert!(e.message.contains("is a symbolic link"), "{e}");

    // An FMU source that is not in the archive, named by archive and entry.
    let missing = dir.join("missing.ssp");
    write_zip(&missing, &[("SystemStructure.ssd", ssd.as_bytes())], None);
    let e = ssp::load_with(&missing, &options).unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "{}:5: <ssd:Component>: FMU \"resources/p.fmu\" is not in the archive",
            missing.join("SystemStructure.ssd").display()
        )
    );
    // Sources may not leave the archive either.
    let outside = dir.join("outside.ssp");
    let ssd = ssd.replace("resources/p.fmu", "../outside.fmu");
    write_zip(&outside, &[("SystemStructure.ssd", ssd.as_bytes())], None);
    let e = ssp::load_with(&outside, &options).unwrap_err();
    assert!(
        e.message.contains("\"../outside.fmu\" points outside the SSP archive"),
        "{e}"
    );

    let empty = dir.join("empty.ssp");
    write_zip(&empty, &[("readme.txt", b"hi")], None);
    let e = ssp::load_with(&empty, &options).unwrap_err();
    assert_eq!(
        e.to_string(),
        format!("{}: archive has no SystemStructure.ssd at its root", empty.display())
    );
    let not_zip = dir.join("plain.ssp");
    fs::write(&not_zip, "hello").unwrap();
    assert!(
        ssp::load_with(&not_zip, &options)
            .unwrap_err()
            .message
            .contains("not an SSP archive")
    );
    let e = ssp::load(&dir.join("absent.ssd")).unwrap_err();
    assert_eq!((e.line, e.element.clone()), (None, None));
    assert!(e.to_string().contains("absent.ssd: cannot read"), "{e}");
}

/// What a conforming XML parser refuses, the reader refuses too, with the line and the rule
/// (issue #13: `tern fleet` once wrote `--vehicles` into a comment; lxml, ecos and libcosim
/// refused the file while tern read it).
#[test]
fn xml_that_is_not_well_formed_is_refused_naming_the_rule() {
    let elements = "<ssd:Elements>\n<ssd:Component name=\"plant\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n";
    let cases: [(String, u32, &str); 12] = [
        (with_body("<!-- scripts/fleet --vehicles 5 -->\n"), 4, "--"),
        (
            with_body("<ssd:Elements>\n</ssd:Element>\n"),
            5,
            "expected `</ssd:Elements>`",
        ),
        (format!("{HEAD}{elements}"), 7, "<ssd:System> (line 3) is never closed"),
        (with_body("<ssd:Elements>&#1;</ssd:Elements>\n"), 4, "U+0001"),
        (
            with_body("<ssd:Elements>&#xZZ;</ssd:Elements>\n"),
            4,
            "bad character reference",
        ),
        (
            with_body("<ssd:Elements>&nbsp;</ssd:Elements>\n"),
            4,
            "undefined entity &nbsp;",
        ),
        (with_body("<ssd:Elements>\u{1}</ssd:Elements>\n"), 4, "U+0001"),
        (
            with_body("<ssd:Elements a=\"x<y\"/>\n"),
            4,
            "'<' is not allowed in an attribute value",
        ),
        (format!("{}<other/>\n", with_body(elements)), 9, "more than one root"),
        (format!("junk\n{}", with_body(elements)), 1, "text outside the root"),
        (format!("\n{}", with_body(elements)), 2, "XML declaration"),
        (
            with_body("<ssd:Elements>\n<!-- trailing hyphen --->\n</ssd:Elements>\n"),
            5,
            "--",
        ),
    ];
    for (text, line, rule) in &cases {
        let e = refused(text);
        assert_eq!(e.line, Some(*line), "{e}\n{text}");
        assert!(e.message.contains("not well-formed XML"), "{e}");
        assert!(e.message.contains(rule), "{e}\nexpected to name: {rule}");
    }
    // Well-formed content quirks stay accepted: comments, a processing instruction, CDATA and
    // predefined or character references inside the root.
    let quirks = with_body(
        "<!-- a - b --><?pi x?>\n<ssd:Elements><![CDATA[ x ]]>&amp;&#x41;\n<ssd:Component name=\"plant\" source=\"resources/dummy.fmu\"/>\n</ssd:Elements>\n",
    );
    parse(&quirks).expect("well-formed quirks are accepted");
}

/// A connection to a component that declares no connectors is resolved from the FMU (as
/// before), with a warning naming the line: other tools refuse such a file.
#[test]
fn a_connection_to_undeclared_connectors_is_accepted_with_a_warning() {
    let text = with_connections(&[&connection("plant.y", "free.u"), &connection("free.y", "ctrl.e")]);
    let system = parse(&text).expect("accepted");
    let w: Vec<_> = system
        .warnings
        .iter()
        .filter(|w| w.message.contains("declares no <ssd:Connector>s"))
        .collect();
    assert_eq!(w.len(), 1, "one warning per component: {:?}", system.warnings);
    assert_eq!(w[0].line, Some(18), "{}", w[0]);
    assert!(
        w[0].message.contains("\"free.u\"") && w[0].message.contains("other tools"),
        "{}",
        w[0]
    );
    let declared = with_connections(&[&connection("plant.y", "ctrl.e")]);
    assert!(parse(&declared).expect("accepted").warnings.is_empty());
}
