//! Reading SSP files that are correct: a minimal standard SSD, one as another tool writes it
//! (vendor annotations, geometry, hyphens, units), a lenient one, parameter bindings with
//! prefixes and mappings, and `.ssp` archives built here with the zip crate.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use tern_master::ssp::{
    self, ConnectorKind, ConnectorType, Endpoint, Flow, Implementation, LinearTransformation, LoadOptions, Value,
};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ssp")
}

/// A fresh, empty folder under the target's temporary folder.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("ssp-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn value(system: &ssp::SspSystem, component: Option<&str>, name: &str) -> Value {
    let found = system
        .effective_parameters()
        .into_iter()
        .find(|p| p.component.as_deref() == component && p.name == name);
    found
        .unwrap_or_else(|| panic!("no parameter {component:?} {name}"))
        .value
        .clone()
}

#[test]
fn the_description_can_cross_threads() {
    fn send_sync<T: Send + Sync + 'static>() {}
    send_sync::<ssp::SspSystem>();
    send_sync::<ssp::SspError>();
}

#[test]
fn minimal_standard_ssd_without_vendor_annotations() {
    let system = ssp::load(&fixtures().join("minimal.ssd")).unwrap();
    assert_eq!(system.name, "loop");
    assert_eq!(system.description_name, "minimal");
    assert_eq!(system.version, "1.0");
    assert!(system.warnings.is_empty(), "{:?}", system.warnings);
    assert_eq!(system.archive, None);
    assert_eq!(system.shown_file(), fixtures().join("minimal.ssd"));
    let exp = system.default_experiment.unwrap();
    assert_eq!((exp.start, exp.stop), (Some(0.0), Some(10.0)));

    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["plant", "ctrl"]);
    let plant = system.component("plant").unwrap();
    assert_eq!(plant.source, fixtures().join("resources/dummy.fmu"));
    assert_eq!(plant.source_uri, "resources/dummy.fmu");
    assert_eq!(plant.implementation, Implementation::Any);
    assert_eq!(plant.line, 8);
    let u = plant.connector("u").unwrap();
    assert_eq!(
        (u.kind, &u.ty, u.line),
        (ConnectorKind::Input, &Some(ConnectorType::Real { unit: None }), 10)
    );

    assert_eq!(system.connections.len(), 2);
    let c = &system.connections[0];
    assert_eq!(
        (c.start_element.as_deref(), c.start_connector.as_str()),
        (Some("plant"), "y")
    );
    assert_eq!(
        (c.end_element.as_deref(), c.end_connector.as_str()),
        (Some("ctrl"), "e")
    );
    assert_eq!((c.flow, c.transformation, c.line), (Flow::StartToEnd, None, 22));
    assert!(system.parameters.is_empty() && system.annotations.is_empty());
}

#[test]
fn ssd_written_by_another_tool_with_vendor_annotations_geometry_and_hyphens() {
    let system = ssp::load(&fixtures().join("vendor.ssd")).unwrap();
    assert_eq!(system.name, "quad-rig");
    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["my-plant", "rotor.1", "ctrl"]);
    assert_eq!(
        system.component("rotor.1").unwrap().implementation,
        Implementation::CoSimulation
    );
    assert_eq!(
        system.component("ctrl").unwrap().source,
        fixtures().join("resources/dummy.fmu")
    );
    let p1 = system.component("my-plant").unwrap().connector("p[1]").unwrap();
    assert_eq!(p1.ty.as_ref().and_then(ConnectorType::unit), Some("m"));
    assert_eq!(system.connector("ref x").unwrap().kind, ConnectorKind::Input);
    assert_eq!(system.units.len(), 4);
    assert_eq!(system.units[3].factor, 1000.0);
    assert_eq!(system.default_experiment.unwrap().stop, Some(5.0));

    // Written backwards (start is the input): the flow says so.
    let back = &system.connections[1];
    assert_eq!(back.flow, Flow::EndToStart);
    assert_eq!(
        back.source(),
        Endpoint {
            element: Some("rotor.1"),
            connector: "f"
        }
    );
    assert_eq!(
        back.target(),
        Endpoint {
            element: Some("my-plant"),
            connector: "thrust"
        }
    );
    // A system input feeding a component input, units "m" and "meter" declared equal.
    let from_system = &system.connections[3];
    assert_eq!(
        (from_system.start_element.as_deref(), from_system.flow),
        (None, Flow::StartToEnd)
    );
    // ssc:LinearTransformation from m to a km system output.
    let scaled = &system.connections[4];
    assert_eq!(
        scaled.transformation,
        Some(LinearTransformation {
            factor: 0.001,
            offset: 0.0
        })
    );
    assert_eq!(
        scaled.target(),
        Endpoint {
            element: None,
            connector: "altitude"
        }
    );

    // Annotations kept raw, with their type and line, never interpreted.
    let link = &system.connections[2].annotations;
    assert_eq!(link.len(), 2);
    assert_eq!(link[0].ty, "org.tern.link");
    assert_eq!(
        link[0].content,
        r#"<tern:Link xmlns:tern="urn:example:tern-link" delay="0.01" sampling="0.005"/>"#
    );
    assert_eq!(link[0].line, 81);
    assert_eq!(link[0].file, fixtures().join("vendor.ssd"));
    assert_eq!(
        link[1].content,
        r#"<x:Whatever xmlns:x="urn:example:x">text &amp; more</x:Whatever>"#
    );
    assert_eq!(system.annotations.len(), 1);
    let oms = &system.annotations[0];
    assert_eq!(oms.ty, "org.openmodelica");
    assert!(oms.content.trim().starts_with("<oms:Annotations>") && oms.content.contains("FixedStepMaster"));
    assert!(
        oms.namespaces
            .iter()
            .any(|(p, uri)| p == "oms" && uri.contains("OMSimulator"))
    );
    assert_eq!(system.component("my-plant").unwrap().annotations.len(), 1);

    // One system-level value names nothing: ignored with a warning at its line.
    assert_eq!(system.warnings.len(), 1, "{:?}", system.warnings);
    let w = &system.warnings[0];
    assert_eq!(
        (w.file.clone(), w.line),
        (fixtures().join("system-params.ssv"), Some(8))
    );
    assert!(w.message.contains("\"nobody.x\""), "{}", w.message);
}

#[test]
fn parameter_bindings_from_ssv_files_inline_sets_and_prefixes() {
    let system = ssp::load(&fixtures().join("vendor.ssd")).unwrap();
    // Component binding from params.ssv: all value types, enumeration resolved to its integer.
    assert_eq!(value(&system, Some("my-plant"), "n_rotors"), Value::Integer(4));
    assert_eq!(value(&system, Some("my-plant"), "ground_effect"), Value::Boolean(true));
    assert_eq!(value(&system, Some("my-plant"), "frame"), Value::String("NED".into()));
    assert_eq!(value(&system, Some("my-plant"), "mode"), Value::Integer(2));
    assert_eq!(value(&system, Some("my-plant"), "J[1,1]"), Value::Real(0.082));
    let m = system.parameters.iter().find(|p| p.name == "m").unwrap();
    assert_eq!((m.value.clone(), m.unit.as_deref()), (Value::Real(4.34), Some("kg")));
    assert_eq!((m.file.clone(), m.line), (fixtures().join("params.ssv"), 6));
    // System-level names are hierarchical: the component is split off, dots in names survive.
    assert_eq!(
        value(&system, Some("my-plant"), "m"),
        Value::Real(1.5),
        "system bindings win"
    );
    assert_eq!(value(&system, Some("rotor.1"), "k_f"), Value::Real(8.54858e-6));
    assert_eq!(value(&system, Some("rotor.1"), "tau.up"), Value::Real(0.0125));
    assert_eq!(
        value(&system, None, "gain"),
        Value::Real(2.0),
        "a parameter connector of the system"
    );
    // Inline set on the component, then gains.ssv bound at system level with prefix "ctrl.".
    assert_eq!(value(&system, Some("ctrl"), "kR"), Value::Real(8.81));
    assert_eq!(value(&system, Some("ctrl"), "kx"), Value::Real(16.0));
    assert_eq!(value(&system, Some("ctrl"), "kv"), Value::Real(5.6));
    let inline = system.parameters.iter().find(|p| p.name == "kR").unwrap();
    assert_eq!((inline.file.clone(), inline.line), (fixtures().join("vendor.ssd"), 66));
    // Both values for ctrl.kx are kept, in application order.
    let kx: Vec<&Value> = system
        .parameters
        .iter()
        .filter(|p| p.component.as_deref() == Some("ctrl") && p.name == "kx")
        .map(|p| &p.value)
        .collect();
    assert_eq!(kx, [&Value::Real(1.0), &Value::Real(16.0)]);
    assert_eq!(system.parameters_of("ctrl").count(), 3);

    let plant_binding = &system.component("my-plant").unwrap().parameter_bindings[0];
    assert_eq!(
        plant_binding.source.as_deref(),
        Some(fixtures().join("params.ssv").as_path())
    );
    assert_eq!((plant_binding.values, plant_binding.line), (6, 39));
    let sys_bindings = &system.parameter_bindings;
    assert_eq!(sys_bindings.len(), 2);
    assert_eq!(sys_bindings[1].prefix, "ctrl.");
}

#[test]
fn component_prefix_and_parameter_mappings() {
    let text = r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
  xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" name="p" version="1.0.1">
 <ssd:System name="s">
  <ssd:Elements>
   <ssd:Component name="plant" source="resources/dummy.fmu">
    <ssd:ParameterBindings>
     <ssd:ParameterBinding prefix="body.">
      <ssd:ParameterValues>
       <ssv:ParameterSet version="1.0" name="x">
        <ssv:Parameters><ssv:Parameter name="m"><ssv:Real value="2"/></ssv:Parameter></ssv:Parameters>
       </ssv:ParameterSet>
      </ssd:ParameterValues>
     </ssd:ParameterBinding>
     <ssd:ParameterBinding source="gains.ssv">
      <ssd:ParameterMapping source="rename.ssm"/>
     </ssd:ParameterBinding>
     <ssd:ParameterBinding>
      <ssd:ParameterValues>
       <ssv:ParameterSet version="1.0" name="flags">
        <ssv:Parameters>
         <ssv:Parameter name="on"><ssv:Boolean value="false"/></ssv:Parameter>
         <ssv:Parameter name="level"><ssv:Integer value="3"/></ssv:Parameter>
        </ssv:Parameters>
       </ssv:ParameterSet>
      </ssd:ParameterValues>
      <ssd:ParameterMapping>
       <ssm:ParameterMapping version="1.0">
        <ssm:MappingEntry source="on" target="enabled">
         <ssc:BooleanMappingTransformation><ssc:MapEntry source="false" target="true"/></ssc:BooleanMappingTransformation>
        </ssm:MappingEntry>
        <ssm:MappingEntry source="level" target="level">
         <ssc:IntegerMappingTransformation><ssc:MapEntry source="3" target="30"/></ssc:IntegerMappingTransformation>
        </ssm:MappingEntry>
       </ssm:ParameterMapping>
      </ssd:ParameterMapping>
     </ssd:ParameterBinding>
    </ssd:ParameterBindings>
   </ssd:Component>
  </ssd:Elements>
 </ssd:System>
</ssd:SystemStructureDescription>
"#;
    let system = ssp::parse_ssd(text, &fixtures().join("inline.ssd")).unwrap();
    assert!(
        system.warnings.is_empty(),
        "1.0.1 is a 1.x version: {:?}",
        system.warnings
    );
    assert_eq!(value(&system, Some("plant"), "body.m"), Value::Real(2.0));
    // rename.ssm maps kx to gains.position with factor 2 and offset 1; kv passes unchanged.
    assert_eq!(value(&system, Some("plant"), "gains.position"), Value::Real(33.0));
    assert_eq!(value(&system, Some("plant"), "kv"), Value::Real(5.6));
    assert_eq!(value(&system, Some("plant"), "enabled"), Value::Boolean(true));
    assert_eq!(value(&system, Some("plant"), "level"), Value::Integer(30));
    let binding = &system.component("plant").unwrap().parameter_bindings[1];
    assert_eq!(
        binding.mapping.as_deref(),
        Some(fixtures().join("rename.ssm").as_path())
    );
}

#[test]
fn a_byte_order_mark_does_not_shift_annotation_text() {
    let text = fs::read_to_string(fixtures().join("vendor.ssd")).unwrap();
    let system = ssp::parse_ssd(&format!("\u{feff}{text}"), &fixtures().join("vendor.ssd")).unwrap();
    assert!(system.connections[2].annotations[0].content.starts_with("<tern:Link "));
}

#[test]
fn lenient_reading_of_other_prefixes_versions_and_unknown_elements() {
    let system = ssp::load(&fixtures().join("lenient.ssd")).unwrap();
    assert_eq!(system.version, "2.0");
    assert_eq!(system.component("a b").unwrap().connectors.len(), 0);
    let c = &system.connections[0];
    // endElement="" is the system; the component declares no connectors, so any name goes,
    // and the system output tells the direction.
    assert_eq!((c.end_element.as_deref(), c.flow), (None, Flow::StartToEnd));
    let messages: Vec<String> = system.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(messages.len(), 3, "{messages:?}");
    assert!(
        messages[0].ends_with(
            "lenient.ssd:4: warning: SSP version \"2.0\" is not 1.x; read as SSP 1.0, unknown elements ignored"
        ),
        "{}",
        messages[0]
    );
    assert!(
        messages[1].contains(":22: warning: unknown element <FutureElement> in <System> ignored"),
        "{}",
        messages[1]
    );
    // The connection to the undeclared "a b".x is accepted, with a warning that others refuse it.
    assert!(
        messages[2].contains(":17: warning: connection to \"a b.x\": component \"a b\" declares no <ssd:Connector>s"),
        "{}",
        messages[2]
    );
}

/// Writes a zip archive `path` with the given `(name, bytes)` entries.
fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let mut zip = zip::ZipWriter::new(fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        zip.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

const ARCHIVE_SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="packed" version="1.0">
  <ssd:System name="packed">
    <ssd:Elements>
      <ssd:Component name="plant" source="resources/dummy.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/params.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;

fn archive_entries(ssd: &str) -> Vec<(&str, Vec<u8>)> {
    vec![
        ("SystemStructure.ssd", ssd.as_bytes().to_vec()),
        ("resources/dummy.fmu", b"PK not really an FMU".to_vec()),
        ("resources/params.ssv", fs::read(fixtures().join("params.ssv")).unwrap()),
    ]
}

fn make_archive(path: &Path, ssd: &str) {
    let entries = archive_entries(ssd);
    let refs: Vec<(&str, &[u8])> = entries.iter().map(|(n, b)| (*n, b.as_slice())).collect();
    write_zip(path, &refs);
}

#[test]
fn ssp_archive_unpacks_once_into_the_cache() {
    let dir = scratch("cache");
    let archive = dir.join("packed.ssp");
    make_archive(&archive, ARCHIVE_SSD);
    let cache = dir.join("cache");
    let options = LoadOptions {
        cache_dir: Some(cache.clone()),
        ..LoadOptions::default()
    };

    let system = ssp::load_with(&archive, &options).unwrap();
    assert_eq!(system.archive.as_deref(), Some(archive.as_path()));
    let plant = system.component("plant").unwrap();
    assert!(
        plant.source.starts_with(cache.join("ssp")),
        "{}",
        plant.source.display()
    );
    assert!(plant.source.ends_with("resources/dummy.fmu"));
    assert_eq!(fs::read(&plant.source).unwrap(), b"PK not really an FMU");
    assert_eq!(system.file, system.base_dir.join("SystemStructure.ssd"));
    assert_eq!(system.shown_file(), archive.join("SystemStructure.ssd"));
    assert_eq!(value(&system, Some("plant"), "m"), Value::Real(4.34));
    // Messages name the file inside the archive, not the cache folder.
    let m = system.parameters.iter().find(|p| p.name == "m").unwrap();
    assert_eq!(m.file, archive.join("resources/params.ssv"));

    // A second load reuses the unpacked folder; nothing temporary is left behind.
    let again = ssp::load_with(&archive, &options).unwrap();
    assert_eq!(again.base_dir, system.base_dir);
    let entries: Vec<_> = fs::read_dir(cache.join("ssp"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(entries.len(), 1, "{entries:?}");
    assert_eq!(ssp::unpack(&archive, &options).unwrap(), system.base_dir);

    // Another content, another folder.
    let other = dir.join("other.ssp");
    make_archive(&other, &ARCHIVE_SSD.replace("name=\"packed\">", "name=\"other\">"));
    let third = ssp::load_with(&other, &options).unwrap();
    assert_eq!(third.name, "other");
    assert_ne!(third.base_dir, system.base_dir);

    // The unpacked folder loads as it is.
    assert_eq!(ssp::load(&system.base_dir).unwrap().name, "packed");
}

#[test]
fn ssp_archive_into_a_given_folder_and_ssd_variants() {
    let dir = scratch("extract");
    let archive = dir.join("packed.ssp");
    let variant = ARCHIVE_SSD.replace("<ssd:System name=\"packed\">", "<ssd:System name=\"variant-b\">");
    let mut entries = archive_entries(ARCHIVE_SSD);
    entries.push(("VariantB.ssd", variant.into_bytes()));
    let refs: Vec<(&str, &[u8])> = entries.iter().map(|(n, b)| (*n, b.as_slice())).collect();
    write_zip(&archive, &refs);

    let target = dir.join("out/here");
    let options = LoadOptions {
        extract_to: Some(target.clone()),
        ..LoadOptions::default()
    };
    let system = ssp::load_with(&archive, &options).unwrap();
    assert_eq!(system.base_dir, target);
    assert!(target.join("resources/dummy.fmu").is_file());
    // Not into a folder that holds something.
    let err = ssp::load_with(&archive, &options).unwrap_err();
    assert!(err.message.contains("is not empty"), "{err}");

    let options = LoadOptions {
        ssd_name: Some("VariantB.ssd".into()),
        cache_dir: Some(dir.join("cache")),
        ..LoadOptions::default()
    };
    assert_eq!(ssp::load_with(&archive, &options).unwrap().name, "variant-b");
    let options = LoadOptions {
        ssd_name: Some("Nope.ssd".into()),
        ..options
    };
    let err = ssp::load_with(&archive, &options).unwrap_err();
    assert_eq!(err.file, archive);
    assert!(
        err.message
            .contains("no Nope.ssd at its root (it has SystemStructure.ssd, VariantB.ssd)"),
        "{err}"
    );
}
