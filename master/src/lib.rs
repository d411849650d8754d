//! Tern's co-simulation master: FMI 2.0 Co-Simulation algorithms over a [`Slave`] trait.
//!
//! The nouns follow libcosim: a [`slave::Slave`] hides the FFI of one FMU instance, a
//! [`system::System`] holds components and connections, an [`algorithm::Simulation`] steps the
//! slaves, [`observer::Observer`]s receive the results ([`results::CsvWriter`] writes CSV,
//! [`columns::ColumnBuffer`] keeps them as `Vec<f64>` columns, [`columns::ColumnWriter`] streams
//! them to Parquet or Arrow IPC).
//! Time is an integer count of nanosecond ticks ([`time::Ticks`]), never a summed float.
//!
//! ```
//! use tern_master::algorithm::{Simulation, SimulationConfig};
//! use tern_master::mock::{Gain, Integrator, MockFactory};
//! use tern_master::observer::MemoryObserver;
//! use tern_master::system::System;
//!
//! // x' = -x as an integrator fed back through a gain of -1.
//! let mut system = System::new();
//! system.add_component("int", MockFactory::new(Integrator { x0: 1.0 }).shared())?;
//! system.add_component("gain", MockFactory::new(Gain { k: -1.0, b: 0.0 }).shared())?;
//! system.connect("int.x", "gain.u")?;
//! system.connect("gain.y", "int.u")?;
//!
//! let sim = Simulation::new(&system, SimulationConfig::fixed_step(0.0, 1.0, 0.001)?)?;
//! assert_eq!(sim.component_order(), ["int", "gain"]); // no feedthrough first
//! let mut rows = MemoryObserver::new();
//! sim.run(&mut [&mut rows])?;
//! assert_eq!(rows.times.len(), 1001); // t = 0, 0.001, ..., 1 exactly
//! assert!((rows.last("int.x") - (-1.0f64).exp()).abs() < 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The FMU import module ([`import`]) is the one place allowed `unsafe`; everything else is
//! safe code.
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod algorithm;
pub mod columns;
pub mod graph;
#[allow(unsafe_code)]
pub mod import;
pub mod input_table;
pub mod link;
pub mod load;
pub mod mat4;
pub mod mock;
pub mod observer;
pub mod results;
pub mod runs;
pub mod slave;
pub mod ssp;
pub mod sweep;
pub mod system;
pub mod time;

pub use algorithm::{RunError, RunSummary, Simulation, SimulationConfig};
pub use slave::{Slave, SlaveFactory};
pub use system::System;
pub use time::Ticks;
