//! The system structure: components, connections, start values; and its validation.
//!
//! A variable is addressed as `component.variable`. Component names may not contain `.`, so
//! `quad.p[1]` and `ctrl.a.b` split at the FIRST dot (variable names may contain dots).
//!
//! [`System::resolve`] checks the whole structure and turns names into indices and value
//! references once, so that nothing is looked up by name while the simulation runs.

use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

use thiserror::Error;

use crate::link::LinkSpec;
use crate::slave::{Causality, SlaveDescription, SlaveFactory, Value, ValueReference, VariableType};

/// `y_to = factor * y_from + offset`, applied to a Real connection (SSP LinearTransformation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTransformation {
    /// Multiplier.
    pub factor: f64,
    /// Added after multiplication.
    pub offset: f64,
}

impl LinearTransformation {
    /// The identity (factor 1, offset 0).
    pub const IDENTITY: LinearTransformation = LinearTransformation {
        factor: 1.0,
        offset: 0.0,
    };

    /// Builds a transformation.
    pub fn new(factor: f64, offset: f64) -> Self {
        LinearTransformation { factor, offset }
    }

    /// Whether this is exactly the identity.
    pub fn is_identity(&self) -> bool {
        self.factor == 1.0 && self.offset == 0.0
    }

    /// Applies the transformation.
    #[inline]
    pub fn apply(&self, x: f64) -> f64 {
        if self.is_identity() {
            x
        } else {
            self.factor * x + self.offset
        }
    }
}

impl Default for LinearTransformation {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// One end of a connection, by name.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Endpoint {
    /// Component name.
    pub component: String,
    /// Variable name.
    pub variable: String,
}

impl Endpoint {
    /// Builds an endpoint.
    pub fn new(component: impl Into<String>, variable: impl Into<String>) -> Self {
        Endpoint {
            component: component.into(),
            variable: variable.into(),
        }
    }

    /// Parses `component.variable`, splitting at the first dot.
    pub fn parse(text: &str) -> Result<Endpoint, SystemError> {
        match text.split_once('.') {
            Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok(Endpoint::new(c, v)),
            _ => Err(SystemError::BadEndpoint(text.to_string())),
        }
    }
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// A connection from an output to an input.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// The source (an output).
    pub from: Endpoint,
    /// The destination (an input).
    pub to: Endpoint,
    /// Applied to Real values on the way.
    pub transform: LinearTransformation,
    /// A communication link (delay, sampling, loss, switching; see [`crate::link`]).
    pub link: Option<LinkSpec>,
}

/// A component: a named instance of a model.
#[derive(Clone)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// Creates the instance.
    pub factory: Arc<dyn SlaveFactory>,
    /// The component's communication step as a multiple of the base step (multi-rate); 1 by
    /// default.
    pub step_multiple: u32,
    /// Parameters and start values, applied before initialization mode, in this order.
    pub start_values: Vec<(String, Value)>,
}

impl fmt::Debug for Component {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Component")
            .field("name", &self.name)
            .field("model", &self.factory.description().model_name)
            .field("step_multiple", &self.step_multiple)
            .field("start_values", &self.start_values)
            .finish()
    }
}

/// Everything wrong a system structure can be, each naming the variables involved.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SystemError {
    /// Two components with the same name.
    #[error("component '{0}' is defined twice")]
    DuplicateComponent(String),
    /// A component name that is empty or contains a dot.
    #[error("component name '{0}' is invalid: it must be non-empty and contain no '.'")]
    InvalidComponentName(String),
    /// Not of the form `component.variable`.
    #[error("'{0}' is not of the form component.variable")]
    BadEndpoint(String),
    /// The component does not exist.
    #[error("{context}: there is no component '{component}'")]
    UnknownComponent {
        /// Where it was referenced (a connection, a start value).
        context: String,
        /// The missing component.
        component: String,
    },
    /// The component has no such variable.
    #[error("{context}: component '{component}' (model '{model}') has no variable '{variable}'")]
    UnknownVariable {
        /// Where it was referenced.
        context: String,
        /// The component.
        component: String,
        /// Its model.
        model: String,
        /// The missing variable.
        variable: String,
    },
    /// The two ends have different types.
    #[error("connection {from} -> {to}: type mismatch, {from} is {from_type} but {to} is {to_type}")]
    TypeMismatch {
        /// Source.
        from: String,
        /// Destination.
        to: String,
        /// Source type.
        from_type: VariableType,
        /// Destination type.
        to_type: VariableType,
    },
    /// The source is not an output.
    #[error(
        "connection {from} -> {to}: the source {from} is {causality}, but a connection must start \
         at an output"
    )]
    SourceNotOutput {
        /// Source.
        from: String,
        /// Destination.
        to: String,
        /// The source's causality.
        causality: Causality,
    },
    /// The destination is not an input.
    #[error(
        "connection {from} -> {to}: the destination {to} is {causality}, but a connection must end \
         at an input"
    )]
    DestinationNotInput {
        /// Source.
        from: String,
        /// Destination.
        to: String,
        /// The destination's causality.
        causality: Causality,
    },
    /// One input fed by two connections.
    #[error("input {input} is connected twice: from {first} and from {second}")]
    InputConnectedTwice {
        /// The input.
        input: String,
        /// First source.
        first: String,
        /// Second source.
        second: String,
    },
    /// A non-identity transformation on a non-Real connection.
    #[error(
        "connection {from} -> {to}: a linear transformation (factor {factor}, offset {offset}) \
         needs Real variables, not {variable_type}"
    )]
    TransformOnNonReal {
        /// Source.
        from: String,
        /// Destination.
        to: String,
        /// The connection's type.
        variable_type: VariableType,
        /// Factor.
        factor: f64,
        /// Offset.
        offset: f64,
    },
    /// A non-finite transformation.
    #[error("connection {from} -> {to}: factor {factor} and offset {offset} must be finite")]
    TransformNotFinite {
        /// Source.
        from: String,
        /// Destination.
        to: String,
        /// Factor.
        factor: f64,
        /// Offset.
        offset: f64,
    },
    /// A start value of the wrong type.
    #[error("start value for {variable}: {variable} is {expected}, the value given is {given}")]
    StartValueType {
        /// `component.variable`.
        variable: String,
        /// The variable's type.
        expected: VariableType,
        /// The value's type.
        given: VariableType,
    },
    /// A start value for a variable that cannot be set.
    #[error("start value for {variable}: a variable of causality {causality} cannot be set")]
    StartValueNotSettable {
        /// `component.variable`.
        variable: String,
        /// Its causality.
        causality: Causality,
    },
    /// Step multiple zero.
    #[error("component '{0}': the step multiple must be at least 1")]
    ZeroStepMultiple(String),
    /// Empty system.
    #[error("the system has no components")]
    Empty,
    /// A link that cannot be used.
    #[error("{}connection {connection}: link: {message}", if origin.is_empty() { String::new() } else { format!("{origin}: ") })]
    Link {
        /// `from -> to`.
        connection: String,
        /// Where the link is declared (`file:line`), may be empty.
        origin: String,
        /// What is wrong.
        message: String,
    },
}

/// A co-simulation system under construction.
#[derive(Debug, Clone, Default)]
pub struct System {
    components: Vec<Component>,
    connections: Vec<Connection>,
}

impl System {
    /// An empty system.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a component; names must be unique and non-empty (SSP allows any characters,
    /// dots and hyphens included).
    pub fn add_component(
        &mut self,
        name: impl Into<String>,
        factory: Arc<dyn SlaveFactory>,
    ) -> Result<&mut Component, SystemError> {
        let name = name.into();
        if name.is_empty() {
            return Err(SystemError::InvalidComponentName(name));
        }
        if self.components.iter().any(|c| c.name == name) {
            return Err(SystemError::DuplicateComponent(name));
        }
        self.components.push(Component {
            name,
            factory,
            step_multiple: 1,
            start_values: Vec::new(),
        });
        Ok(self.components.last_mut().expect("just pushed"))
    }

    fn component_mut(&mut self, name: &str, context: &str) -> Result<&mut Component, SystemError> {
        self.components
            .iter_mut()
            .find(|c| c.name == name)
            .ok_or_else(|| SystemError::UnknownComponent {
                context: context.to_string(),
                component: name.to_string(),
            })
    }

    /// Sets a component's step as a multiple of the base step (multi-rate).
    pub fn set_step_multiple(&mut self, component: &str, multiple: u32) -> Result<(), SystemError> {
        if multiple == 0 {
            return Err(SystemError::ZeroStepMultiple(component.to_string()));
        }
        self.component_mut(component, "step multiple")?.step_multiple = multiple;
        Ok(())
    }

    /// Sets a parameter or start value, applied before initialization mode. Checked by
    /// [`System::resolve`].
    pub fn set_start_value(&mut self, component: &str, variable: &str, value: Value) -> Result<(), SystemError> {
        let context = format!("start value for {component}.{variable}");
        self.component_mut(component, &context)?
            .start_values
            .push((variable.to_string(), value));
        Ok(())
    }

    /// Connects `from` (`comp.output`) to `to` (`comp.input`) without transformation.
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), SystemError> {
        self.connect_with(from, to, LinearTransformation::IDENTITY)
    }

    /// Connects with a linear transformation `to = factor * from + offset`.
    pub fn connect_with(&mut self, from: &str, to: &str, transform: LinearTransformation) -> Result<(), SystemError> {
        self.connections.push(Connection {
            from: Endpoint::parse(from)?,
            to: Endpoint::parse(to)?,
            transform,
            link: None,
        });
        Ok(())
    }

    /// Connects `from` to `to` through a communication link (see [`crate::link`]).
    pub fn connect_linked(&mut self, from: &str, to: &str, link: LinkSpec) -> Result<(), SystemError> {
        self.connect_with(from, to, LinearTransformation::IDENTITY)?;
        if let Some(c) = self.connections.last_mut() {
            c.link = Some(link);
        }
        Ok(())
    }

    /// Connects two endpoints given as (component, variable) pairs: no parsing, so names
    /// may contain dots.
    pub fn connect_endpoints(
        &mut self,
        from: Endpoint,
        to: Endpoint,
        transform: LinearTransformation,
    ) -> &mut Connection {
        self.connections.push(Connection {
            from,
            to,
            transform,
            link: None,
        });
        self.connections.last_mut().expect("just pushed")
    }

    /// The components, in declaration order.
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// The connections, in declaration order.
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    /// Validates the structure and resolves every name once.
    pub fn resolve(&self) -> Result<ResolvedSystem, SystemError> {
        if self.components.is_empty() {
            return Err(SystemError::Empty);
        }
        let index: HashMap<&str, usize> = self
            .components
            .iter()
            .enumerate()
            .map(|(i, c)| (c.name.as_str(), i))
            .collect();
        let descriptions: Vec<&SlaveDescription> = self.components.iter().map(|c| c.factory.description()).collect();

        let lookup = |e: &Endpoint, context: &str| -> Result<VarId, SystemError> {
            let &component = index
                .get(e.component.as_str())
                .ok_or_else(|| SystemError::UnknownComponent {
                    context: context.to_string(),
                    component: e.component.clone(),
                })?;
            let d = descriptions[component];
            let variable = d.find(&e.variable).ok_or_else(|| SystemError::UnknownVariable {
                context: context.to_string(),
                component: e.component.clone(),
                model: d.model_name.clone(),
                variable: e.variable.clone(),
            })?;
            Ok(VarId { component, variable })
        };

        let mut connections = Vec::with_capacity(self.connections.len());
        let mut fed_by: HashMap<VarId, usize> = HashMap::new();
        for (ci, c) in self.connections.iter().enumerate() {
            let context = format!("connection {} -> {}", c.from, c.to);
            let from = lookup(&c.from, &context)?;
            let to = lookup(&c.to, &context)?;
            let fv = &descriptions[from.component].variables[from.variable];
            let tv = &descriptions[to.component].variables[to.variable];
            let (f, t) = (c.from.to_string(), c.to.to_string());
            if fv.causality != Causality::Output {
                return Err(SystemError::SourceNotOutput {
                    from: f,
                    to: t,
                    causality: fv.causality,
                });
            }
            if tv.causality != Causality::Input {
                return Err(SystemError::DestinationNotInput {
                    from: f,
                    to: t,
                    causality: tv.causality,
                });
            }
            if fv.variable_type != tv.variable_type {
                return Err(SystemError::TypeMismatch {
                    from: f,
                    to: t,
                    from_type: fv.variable_type,
                    to_type: tv.variable_type,
                });
            }
            let LinearTransformation { factor, offset } = c.transform;
            if !factor.is_finite() || !offset.is_finite() {
                return Err(SystemError::TransformNotFinite {
                    from: f,
                    to: t,
                    factor,
                    offset,
                });
            }
            if fv.variable_type != VariableType::Real && !c.transform.is_identity() {
                return Err(SystemError::TransformOnNonReal {
                    from: f,
                    to: t,
                    variable_type: fv.variable_type,
                    factor,
                    offset,
                });
            }
            if let Some(&first) = fed_by.get(&to) {
                return Err(SystemError::InputConnectedTwice {
                    input: t,
                    first: self.connections[first].from.to_string(),
                    second: f,
                });
            }
            fed_by.insert(to, ci);
            connections.push(ResolvedConnection {
                from,
                to,
                variable_type: fv.variable_type,
                transform: c.transform,
                delayed: c.link.as_ref().is_some_and(|l| !l.is_instantaneous()),
            });
        }
        let links = self.resolve_links(&lookup, &descriptions, &mut fed_by)?;

        let mut components = Vec::with_capacity(self.components.len());
        for (i, c) in self.components.iter().enumerate() {
            let d = descriptions[i];
            let mut start_values = Vec::with_capacity(c.start_values.len());
            for (name, value) in &c.start_values {
                let full = format!("{}.{}", c.name, name);
                let var = lookup(
                    &Endpoint::new(c.name.clone(), name.clone()),
                    &format!("start value for {full}"),
                )?;
                let v = &d.variables[var.variable];
                if v.variable_type != value.variable_type() {
                    return Err(SystemError::StartValueType {
                        variable: full,
                        expected: v.variable_type,
                        given: value.variable_type(),
                    });
                }
                if matches!(v.causality, Causality::Independent | Causality::CalculatedParameter) {
                    return Err(SystemError::StartValueNotSettable {
                        variable: full,
                        causality: v.causality,
                    });
                }
                start_values.push((v.value_reference, *value));
            }
            if c.step_multiple == 0 {
                return Err(SystemError::ZeroStepMultiple(c.name.clone()));
            }
            components.push(ResolvedComponent {
                name: c.name.clone(),
                factory: Arc::clone(&c.factory),
                step_multiple: c.step_multiple,
                start_values,
            });
        }
        Ok(ResolvedSystem {
            components,
            connections,
            links,
        })
    }

    fn resolve_links(
        &self,
        lookup: &dyn Fn(&Endpoint, &str) -> Result<VarId, SystemError>,
        descriptions: &[&SlaveDescription],
        fed_by: &mut HashMap<VarId, usize>,
    ) -> Result<Vec<ResolvedLink>, SystemError> {
        let mut links = Vec::new();
        for (ci, c) in self.connections.iter().enumerate() {
            let Some(spec) = &c.link else { continue };
            let err = |message: String| SystemError::Link {
                connection: format!("{} -> {}", c.from, c.to),
                origin: spec.origin.clone(),
                message,
            };
            spec.validate().map_err(err)?;
            let context = format!("connection {} -> {}", c.from, c.to);
            let to = lookup(&c.to, &context)?;
            let tv = &descriptions[to.component].variables[to.variable];
            if tv.variable_type != VariableType::Real {
                return Err(err(format!(
                    "links carry Real values; {} is {}",
                    c.to, tv.variable_type
                )));
            }
            let receiver = &self.components[to.component];
            if receiver.step_multiple != 1 {
                return Err(err(format!(
                    "the receiving component '{}' has step multiple {}; links need a receiver \
                     stepping every base step",
                    receiver.name, receiver.step_multiple
                )));
            }
            let status = match &spec.status {
                None => None,
                Some(name) => {
                    let ep = Endpoint::new(c.to.component.clone(), name.clone());
                    let s = lookup(&ep, &format!("{context}: link status"))?;
                    let v = &descriptions[s.component].variables[s.variable];
                    if v.causality != Causality::Input || v.variable_type != VariableType::Real {
                        return Err(err(format!(
                            "status target {ep} must be a Real input, it is a {} {}",
                            v.variable_type, v.causality
                        )));
                    }
                    if let Some(&other) = fed_by.get(&s) {
                        let k = &self.connections[other];
                        return Err(err(format!(
                            "status target {ep} is already fed by {} -> {}",
                            k.from, k.to
                        )));
                    }
                    fed_by.insert(s, ci);
                    Some(s)
                }
            };
            links.push(ResolvedLink {
                connection: ci,
                name: format!("{}->{}", c.from, c.to),
                spec: spec.clone(),
                status,
            });
        }
        Ok(links)
    }
}

/// A link after validation.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedLink {
    /// Index into [`ResolvedSystem::connections`].
    pub connection: usize,
    /// `from->to`, the link's identity for the loss process.
    pub name: String,
    /// The declaration.
    pub spec: LinkSpec,
    /// The status input, a Real input of the receiving component.
    pub status: Option<VarId>,
}

/// A variable by indices: component index and variable index in its description.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId {
    /// Index into the system's components.
    pub component: usize,
    /// Index into that component's [`SlaveDescription::variables`].
    pub variable: usize,
}

/// A component after validation.
#[derive(Clone)]
pub struct ResolvedComponent {
    /// Instance name.
    pub name: String,
    /// Factory.
    pub factory: Arc<dyn SlaveFactory>,
    /// Step multiple (at least 1).
    pub step_multiple: u32,
    /// Start values by value reference, in the order given.
    pub start_values: Vec<(ValueReference, Value)>,
}

impl fmt::Debug for ResolvedComponent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ResolvedComponent")
            .field("name", &self.name)
            .field("step_multiple", &self.step_multiple)
            .field("start_values", &self.start_values)
            .finish_non_exhaustive()
    }
}

/// A connection after validation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolvedConnection {
    /// Source output.
    pub from: VarId,
    /// Destination input.
    pub to: VarId,
    /// Common type of both ends.
    pub variable_type: VariableType,
    /// Transformation (identity unless Real).
    pub transform: LinearTransformation,
    /// Carries a link with a delay: no direct feedthrough within the instant.
    pub delayed: bool,
}

/// A validated system, every name resolved.
#[derive(Debug, Clone)]
pub struct ResolvedSystem {
    /// Components, in declaration order.
    pub components: Vec<ResolvedComponent>,
    /// Connections, in declaration order.
    pub connections: Vec<ResolvedConnection>,
    /// Links, in connection order.
    pub links: Vec<ResolvedLink>,
}

impl ResolvedSystem {
    /// The description of component `c`.
    pub fn description(&self, c: usize) -> &SlaveDescription {
        self.components[c].factory.description()
    }

    /// `component.variable` for a resolved variable.
    pub fn name(&self, v: VarId) -> String {
        format!(
            "{}.{}",
            self.components[v.component].name,
            self.description(v.component).variables[v.variable].name
        )
    }
}
