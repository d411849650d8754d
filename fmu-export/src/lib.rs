//! # fmu-export: the one implementation of the FMI 2.0 Co-Simulation C API
//!
//! A model implements the safe [`Model`] trait: a variable table ([`Model::variables`])
//! and a step function ([`Model::step`]). [`export_fmu!`] turns it into the complete set
//! of `fmi2*` C functions of `fmi2Functions.h`, and [`describe`] turns the same table into
//! modelDescription.xml, the GUID and the documentation page, so the binary and its XML
//! can never disagree.
//!
//! What the layer guarantees for every model (FMI 2.0 specification, chapters 2 and 4):
//! - the state machine of section 4.2.4: a call not allowed in the current state returns
//!   `fmi2Error` and logs the function and the state; after `fmi2Error` only the calls the
//!   standard allows still work ([`fsm`]);
//! - unknown value references, wrong types, NaN or infinity into a Real input or
//!   parameter, a fixed parameter changed after initialization, null pointers: `fmi2Error`
//!   with a message naming the variable, never undefined behaviour;
//! - a panic inside a model is caught at the entry point, logged, and answered with
//!   `fmi2Error`: the host process never aborts;
//! - FMU state get/set/free and a versioned, checksummed serialization ([`state`]);
//! - no globals: any number of instances in one process, on any threads;
//! - time is an integer count of nanosecond ticks ([`ticks`]): a `fmi2DoStep` from t to
//!   t+h ends exactly at t+h, split into equal integer-tick substeps no longer than
//!   [`Model::max_step`]; the number of substeps of one call is bounded by the Integer
//!   parameter `max_substeps` the layer adds to every FMU (default 100 000,
//!   [`describe::MAX_SUBSTEPS_DEFAULT`]): a longer step is refused with `fmi2Error`
//!   naming h, h_max and the limit, because an importer cannot interrupt a call.
//!
//! All `unsafe` code of the export side lives in [`ffi`].
#![deny(unsafe_code)]

pub mod declare;
pub mod describe;
pub mod ffi;
pub mod fsm;
pub mod instance;
pub mod local;
pub mod log;
pub mod resources;
pub mod state;
pub mod ticks;
pub mod vars;

pub use declare::{AXES, BODY, Var};
pub use instance::{Fault, Instance};
pub use log::{Ctx, Logger, Status};
pub use model_description;
pub use state::{StateReader, StateWriter};
pub use vars::{Kind, Store, Table, Value, Variable, matrix3, vector};

/// Static facts about a model, written to modelDescription.xml and its documentation.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// The modelIdentifier: file names of the binaries and of the `.fmu`.
    pub identifier: &'static str,
    /// Human-readable model name.
    pub name: &'static str,
    /// One paragraph: what the model is.
    pub description: &'static str,
    /// Default experiment: start time [s].
    pub start_time: f64,
    /// Default experiment: stop time [s].
    pub stop_time: f64,
    /// Default experiment: communication step size [s].
    pub step_size: f64,
    /// HTML fragment for documentation/index.html: frames, equations, the seed and
    /// equation numbers they come from, integrator and its properties.
    pub documentation: &'static str,
}

/// An error raised by a model.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The step cannot be completed as asked (for example a non-finite result); the
    /// importer may retry with a smaller step (`fmi2Discard`).
    Discard(String),
    /// Invalid parameters or state (`fmi2Error`).
    Error(String),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Discard(m) | ModelError::Error(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ModelError {}

/// A model exported as an FMI 2.0 Co-Simulation FMU.
///
/// The model never sees a raw pointer. Values of parameters, inputs and outputs live in
/// a [`Store`] indexed by value reference; the model keeps only its internal state
/// (continuous states, caches) in `Self`, which must be `Clone` (FMU state get/set) and
/// serializable through [`Model::save`] / [`Model::load`]. What it derives from its
/// parameters is its [`Model::Config`]: the layer builds it at initialization and hands it to
/// every later call, so no model runs unconfigured and none keeps an `Option` for it.
pub trait Model: Clone + 'static {
    /// What the model derives from its parameters (checked gains, built matrices, a parsed
    /// schedule), built by [`Model::configure`]; `()` for a model that needs none.
    type Config: Clone + std::fmt::Debug + 'static;

    /// Static facts: identifier, name, default experiment, documentation.
    fn info() -> ModelInfo;

    /// The variable table, with explicitly pinned value references.
    fn variables() -> Vec<Variable>;

    /// Checks the parameters in `store` and derives the configuration. Called whenever
    /// initialization computes the outputs, again after a tunable parameter changed, and when
    /// a restored (deserialized) FMU state is first used, so it must depend on the parameters
    /// only.
    fn configure(store: &Store, ctx: &mut Ctx<'_>) -> Result<Self::Config, ModelError>;

    /// A model holding the start values of `store` (after `fmi2Instantiate` and `fmi2Reset`,
    /// and before a serialized state is loaded into it).
    fn new(store: &Store) -> Self;

    /// Derives the initial state from the parameters and computes the outputs (it may check
    /// initial conditions and log what it finds). Called in initialization mode whenever values
    /// were set and outputs are read, and once at `fmi2ExitInitializationMode`, so it must be
    /// idempotent.
    fn initialize(&mut self, cfg: &Self::Config, store: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError>;

    /// Advances the state from time `t` by `dt` (0 < dt <= [`Model::max_step`]), reading
    /// inputs from `store`. Outputs are computed afterwards by [`Model::outputs`].
    fn step(
        &mut self,
        cfg: &Self::Config,
        store: &mut Store,
        t: f64,
        dt: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), ModelError>;

    /// Computes every output from the state and the current inputs at time `t`.
    fn outputs(&mut self, cfg: &Self::Config, store: &mut Store, t: f64);

    /// The longest internal step [s]; the communication step is split into equal
    /// substeps no longer than this.
    fn max_step(&self, _cfg: &Self::Config, _store: &Store) -> f64 {
        f64::INFINITY
    }

    /// A tunable parameter changed after initialization; `cfg` is already rebuilt from the new
    /// values by [`Model::configure`].
    fn parameters_changed(
        &mut self,
        _cfg: &Self::Config,
        _store: &mut Store,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// Writes the internal state (not the store, which the layer saves itself, nor the
    /// configuration, which is rebuilt from it). Nothing, for a stateless model.
    fn save(&self, _w: &mut StateWriter) {}

    /// Reads what [`Model::save`] wrote.
    fn load(&mut self, _r: &mut StateReader<'_>) -> Result<(), state::StateError> {
        Ok(())
    }
}
