//! Shared builders for the integration tests.

#![allow(dead_code)]

use model_description::*;

/// A variable with the given type element; causality/variability local/continuous.
pub fn var(name: &str, value_reference: u32, kind: VariableKind) -> ScalarVariable {
    ScalarVariable {
        name: name.to_owned(),
        value_reference,
        description: None,
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: None,
        can_handle_multiple_set_per_time_instant: None,
        kind,
    }
}

/// A Real type element with a unit and optional start.
pub fn real(unit: Option<&str>, start: Option<f64>) -> VariableKind {
    VariableKind::Real(RealAttributes {
        unit: unit.map(str::to_owned),
        start,
        ..Default::default()
    })
}

fn with(
    mut v: ScalarVariable,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> ScalarVariable {
    v.causality = causality;
    v.variability = variability;
    v.initial = initial;
    v
}

fn unknown(index: u32, deps: Option<Vec<u32>>, kinds: Option<Vec<DependencyKind>>) -> Unknown {
    Unknown {
        index,
        dependencies: deps,
        dependencies_kind: kinds,
    }
}

/// A description using every feature of the data model, valid per
/// [`ModelDescription::validate`].
pub fn rich() -> ModelDescription {
    use Causality as C;
    use Variability as V;

    let mut rad = si_unit("rad").expect("known unit");
    rad.display_units.push(DisplayUnit {
        name: "deg".into(),
        factor: 180.0 / std::f64::consts::PI,
        offset: 0.0,
    });
    let mut degc = si_unit("degC").expect("known unit");
    degc.display_units.push(DisplayUnit {
        name: "degF".into(),
        factor: 1.8,
        offset: 32.0,
    });

    let mut time = var("time", 0, real(Some("s"), None));
    time.causality = C::Independent;
    time.description = Some("Simulation time".into());

    let mut omega = with(
        var("rotor[1].omega", 1, real(Some("rad/s"), Some(0.0))),
        C::Input,
        V::Continuous,
        None,
    );
    omega.can_handle_multiple_set_per_time_instant = Some(false);
    omega.description = Some("Rotor speed <cmd> & \"quoted\" 'single'".into());

    let mass = with(
        var(
            "m",
            2,
            VariableKind::Real(RealAttributes {
                quantity: Some("Mass".into()),
                unit: Some("kg".into()),
                min: Some(1e-9),
                max: Some(1e6),
                start: Some(1.5),
                ..Default::default()
            }),
        ),
        C::Parameter,
        V::Fixed,
        Some(Initial::Exact),
    );
    let k_t = with(
        var("kT", 3, real(Some("N.s2/rad2"), Some(1.1e-5))),
        C::Parameter,
        V::Tunable,
        None,
    );
    let weight = with(
        var("weight", 4, real(Some("N"), None)),
        C::CalculatedParameter,
        V::Fixed,
        None,
    );
    let z = with(
        var(
            "body.z",
            5,
            VariableKind::Real(RealAttributes {
                declared_type: Some("Position".into()),
                start: Some(-0.1),
                nominal: Some(10.0),
                ..Default::default()
            }),
        ),
        C::Local,
        V::Continuous,
        Some(Initial::Exact),
    );
    // The derivative of body.z (index 6).
    let vz = with(
        var(
            "der(body.z)",
            6,
            VariableKind::Real(RealAttributes {
                unit: Some("m/s".into()),
                derivative: Some(6),
                ..Default::default()
            }),
        ),
        C::Local,
        V::Continuous,
        None,
    );
    let yaw = with(
        var(
            "yaw",
            7,
            VariableKind::Real(RealAttributes {
                unit: Some("rad".into()),
                display_unit: Some("deg".into()),
                relative_quantity: Some(false),
                unbounded: Some(true),
                reinit: Some(true),
                start: Some(0.25),
                ..Default::default()
            }),
        ),
        C::Output,
        V::Continuous,
        Some(Initial::Approx),
    );
    let count = with(
        var(
            "count",
            0,
            VariableKind::Integer(IntegerAttributes {
                declared_type: Some("Count".into()),
                quantity: Some("Number".into()),
                min: Some(-3),
                max: Some(i32::MAX),
                start: Some(i32::MIN + 1),
            }),
        ),
        C::Parameter,
        V::Tunable,
        None,
    );
    let armed = with(
        var("armed", 0, VariableKind::Boolean { start: Some(true) }),
        C::Input,
        V::Discrete,
        None,
    );
    let label = with(
        var(
            "label",
            0,
            VariableKind::String {
                start: Some("quad <x> & \"y\"\nline two\ttab".into()),
            },
        ),
        C::Parameter,
        V::Fixed,
        None,
    );
    let mode = with(
        var(
            "mode",
            1,
            VariableKind::Enumeration(EnumerationAttributes {
                declared_type: "FlightMode".into(),
                quantity: None,
                min: Some(1),
                max: Some(3),
                start: Some(2),
            }),
        ),
        C::Output,
        V::Discrete,
        Some(Initial::Exact),
    );
    let temperature = with(
        var("T", 8, real(Some("degC"), Some(20.0))),
        C::Output,
        V::Constant,
        None,
    );

    let model_variables = vec![
        time,        // 1
        omega,       // 2
        mass,        // 3
        k_t,         // 4
        weight,      // 5
        z,           // 6
        vz,          // 7
        yaw,         // 8
        count,       // 9
        armed,       // 10
        label,       // 11
        mode,        // 12
        temperature, // 13
    ];

    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Tern.Quadrotor".into(),
        guid: "{5f2c1c1e-9b7a-4f61-a1a6-0d1a1e0c0001}".into(),
        description: Some("A quadrotor & its <plant>".into()),
        author: Some("Tern".into()),
        version: Some("0.1.0".into()),
        copyright: Some("(c) 2025".into()),
        license: Some("MIT OR Apache-2.0".into()),
        generation_tool: Some("tern fmu-export".into()),
        generation_date_and_time: Some("2025-01-02T03:04:05Z".into()),
        variable_naming_convention: Some(NamingConvention::Structured),
        number_of_event_indicators: Some(0),
        model_exchange: Some(ModelExchange {
            model_identifier: "quadrotor".into(),
            completed_integrator_step_not_needed: true,
            ..Default::default()
        }),
        co_simulation: Some(CoSimulation {
            model_identifier: "quadrotor".into(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        }),
        unit_definitions: vec![
            si_unit("s").expect("known"),
            si_unit("rad/s").expect("known"),
            si_unit("kg").expect("known"),
            si_unit("N.s2/rad2").expect("known"),
            si_unit("N").expect("known"),
            si_unit("m").expect("known"),
            si_unit("m/s").expect("known"),
            rad,
            degc,
            si_unit("rpm").expect("known"),
            Unit {
                name: "bare".into(),
                base_unit: None,
                display_units: Vec::new(),
            },
        ],
        type_definitions: vec![
            SimpleType {
                name: "Position".into(),
                description: Some("A length".into()),
                kind: SimpleTypeKind::Real(RealType {
                    quantity: Some("Length".into()),
                    unit: Some("m".into()),
                    min: Some(-1e3),
                    max: Some(1e3),
                    ..Default::default()
                }),
            },
            SimpleType {
                name: "Count".into(),
                description: None,
                kind: SimpleTypeKind::Integer(IntegerType {
                    quantity: None,
                    min: Some(0),
                    max: Some(100),
                }),
            },
            SimpleType {
                name: "Flag".into(),
                description: None,
                kind: SimpleTypeKind::Boolean,
            },
            SimpleType {
                name: "Text".into(),
                description: None,
                kind: SimpleTypeKind::String,
            },
            SimpleType {
                name: "FlightMode".into(),
                description: Some("Autopilot mode".into()),
                kind: SimpleTypeKind::Enumeration(EnumerationType {
                    quantity: Some("Mode".into()),
                    items: vec![
                        EnumerationItem {
                            name: "idle".into(),
                            value: 1,
                            description: Some("motors off".into()),
                        },
                        EnumerationItem {
                            name: "hover".into(),
                            value: 2,
                            description: None,
                        },
                        EnumerationItem {
                            name: "land".into(),
                            value: 3,
                            description: None,
                        },
                    ],
                }),
            },
        ],
        log_categories: vec![
            LogCategory {
                name: "logStatusError".into(),
                description: Some("Errors".into()),
            },
            LogCategory {
                name: "logAll".into(),
                description: None,
            },
        ],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(10.0),
            tolerance: Some(1e-6),
            step_size: Some(0.001),
        }),
        model_variables,
        model_structure: ModelStructure {
            outputs: vec![
                unknown(
                    8,
                    Some(vec![6, 2]),
                    Some(vec![DependencyKind::Dependent, DependencyKind::Fixed]),
                ),
                unknown(12, Some(vec![]), Some(vec![])),
                unknown(13, None, None),
            ],
            derivatives: vec![unknown(7, Some(vec![2, 3, 4]), None)],
            initial_unknowns: vec![
                unknown(5, Some(vec![3]), None),
                unknown(7, Some(vec![2, 3, 4, 6]), None),
                unknown(8, Some(vec![]), None),
            ],
        },
    }
}

/// A small description for the exact-text snapshot.
pub fn small() -> ModelDescription {
    let mut u = var("u", 0, real(Some("m"), Some(0.0)));
    u.causality = Causality::Input;
    let mut y = var("y", 1, real(Some("m"), None));
    y.causality = Causality::Output;
    y.description = Some("R[1,2] < 1 & \"ok\"".into());
    let mut k = var("k", 2, real(None, Some(1e-9)));
    k.causality = Causality::Parameter;
    k.variability = Variability::Fixed;
    ModelDescription {
        model_name: "Gain".into(),
        guid: "{00000000-0000-0000-0000-000000000001}".into(),
        generation_tool: Some("tern".into()),
        co_simulation: Some(CoSimulation {
            model_identifier: "gain".into(),
            can_handle_variable_communication_step_size: true,
            ..Default::default()
        }),
        unit_definitions: vec![si_unit("m").expect("known"), si_unit("rpm").expect("known")],
        default_experiment: Some(DefaultExperiment {
            stop_time: Some(1.0),
            step_size: Some(0.01),
            ..Default::default()
        }),
        model_variables: vec![u, y, k],
        model_structure: ModelStructure {
            outputs: vec![Unknown {
                index: 2,
                dependencies: Some(vec![1]),
                dependencies_kind: Some(vec![DependencyKind::Constant]),
            }],
            derivatives: Vec::new(),
            initial_unknowns: vec![Unknown {
                index: 2,
                dependencies: Some(vec![]),
                dependencies_kind: None,
            }],
        },
        ..Default::default()
    }
}
