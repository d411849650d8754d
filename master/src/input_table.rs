//! An input table as a component: a CSV file whose columns drive inputs of an FMU.
//!
//! Format: a header `time,<name>,<name>,...` and one row per time point, times
//! non-decreasing. The value at time t is interpolated linearly between the rows around
//! t; a time that appears twice marks a step: from that time on the later row holds
//! (right-continuous, like fmpy's input tables for Co-Simulation). Before the first row the
//! first row holds, after the last row the last row holds.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::slave::{
    Causality, Dependencies, Slave, SlaveDescription, SlaveFactory, SlaveFailure, SlaveResult, StepOutcome,
    ValueReference, VariableDescription, VariableType,
};

/// A parsed input table.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    /// The CSV file.
    pub file: PathBuf,
    /// Column names (without `time`).
    pub names: Vec<String>,
    /// Row times [s], non-decreasing.
    pub times: Vec<f64>,
    /// `rows[k][j]`: value of column j at `times[k]`.
    pub rows: Vec<Vec<f64>>,
}

impl InputTable {
    /// Reads and checks a CSV table; errors name the file, line and column.
    pub fn read(path: &Path) -> Result<InputTable, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&text, path)
    }

    /// Parses CSV text (see the module docs).
    pub fn parse(text: &str, file: &Path) -> Result<InputTable, String> {
        let f = file.display();
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let (_, header) = lines.next().ok_or_else(|| format!("{f}: empty input table"))?;
        let cols: Vec<String> = header
            .split(',')
            .map(|s| s.trim().trim_matches('"').to_owned())
            .collect();
        if cols.first().map(String::as_str) != Some("time") {
            return Err(format!("{f}:1: the first column must be 'time', found '{}'", cols[0]));
        }
        let names = cols[1..].to_vec();
        if names.is_empty() {
            return Err(format!("{f}:1: no input columns after 'time'"));
        }
        let mut times = Vec::new();
        let mut rows = Vec::new();
        for (i, line) in lines {
            let n = i + 1;
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != cols.len() {
                return Err(format!(
                    "{f}:{n}: {} values where the header has {} columns",
                    cells.len(),
                    cols.len()
                ));
            }
            let mut vals = Vec::with_capacity(cells.len());
            for (j, c) in cells.iter().enumerate() {
                let v: f64 = c
                    .parse()
                    .map_err(|_| format!("{f}:{n}: column '{}': '{c}' is not a number", cols[j]))?;
                if !v.is_finite() {
                    return Err(format!("{f}:{n}: column '{}': {v} is not finite", cols[j]));
                }
                vals.push(v);
            }
            let t = vals.remove(0);
            if let Some(&last) = times.last()
                && t < last
            {
                return Err(format!("{f}:{n}: time {t} is before the previous row's {last}"));
            }
            times.push(t);
            rows.push(vals);
        }
        if times.is_empty() {
            return Err(format!("{f}: the input table has a header but no rows"));
        }
        Ok(InputTable {
            file: file.to_owned(),
            names,
            times,
            rows,
        })
    }

    /// Value of column `j` at time `t` (see the module docs).
    pub fn value(&self, j: usize, t: f64) -> f64 {
        let k = self.times.partition_point(|&x| x <= t);
        if k == 0 {
            return self.rows[0][j];
        }
        if k == self.times.len() {
            return self.rows[k - 1][j];
        }
        let (t0, t1) = (self.times[k - 1], self.times[k]);
        let (y0, y1) = (self.rows[k - 1][j], self.rows[k][j]);
        if t1 == t0 {
            return y1;
        }
        y0 + (y1 - y0) * ((t - t0) / (t1 - t0))
    }

    /// The table as a component factory; its outputs are the columns.
    pub fn factory(self) -> Arc<dyn SlaveFactory> {
        let variables = self
            .names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                VariableDescription::new(n.clone(), VariableType::Real, i as ValueReference, Causality::Output)
            })
            .collect::<Vec<_>>();
        let output_dependencies = (0..variables.len())
            .map(|i| (i, Dependencies::Only(Vec::new())))
            .collect();
        let description = SlaveDescription {
            model_name: format!("input table {}", self.file.display()),
            variables,
            can_save_state: true,
            can_interpolate_inputs: false,
            output_dependencies,
        };
        Arc::new(TableFactory {
            description,
            table: Arc::new(self),
        })
    }
}

struct TableFactory {
    description: SlaveDescription,
    table: Arc<InputTable>,
}

impl SlaveFactory for TableFactory {
    fn description(&self) -> &SlaveDescription {
        &self.description
    }
    fn instantiate(&self, _name: &str) -> SlaveResult<Box<dyn Slave>> {
        Ok(Box::new(TableSlave {
            table: self.table.clone(),
            t: 0.0,
            saved: 0.0,
        }))
    }
}

struct TableSlave {
    table: Arc<InputTable>,
    t: f64,
    saved: f64,
}

impl Slave for TableSlave {
    fn setup(&mut self, start: f64, _stop: Option<f64>) -> SlaveResult {
        self.t = start;
        Ok(())
    }
    fn enter_initialization(&mut self) -> SlaveResult {
        Ok(())
    }
    fn exit_initialization(&mut self) -> SlaveResult {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _no_set_state_prior: bool) -> SlaveResult<StepOutcome> {
        // The master's times are whole nanoseconds; `t + h` in floating point is not
        // (2.199 + 0.001 < 2.2), so round back to the nanosecond grid.
        self.t = ((t + h) * 1e9).round() / 1e9;
        Ok(StepOutcome::Ok)
    }
    fn get_real(&mut self, vrs: &[ValueReference], values: &mut [f64]) -> SlaveResult {
        for (&vr, v) in vrs.iter().zip(values.iter_mut()) {
            if vr as usize >= self.table.names.len() {
                return Err(SlaveFailure::error(format!("input table has no column {vr}")));
            }
            *v = self.table.value(vr as usize, self.t);
        }
        Ok(())
    }
    fn set_real(&mut self, _vrs: &[ValueReference], _values: &[f64]) -> SlaveResult {
        Err(SlaveFailure::error("an input table has no inputs"))
    }
    fn get_integer(&mut self, _vrs: &[ValueReference], _values: &mut [i32]) -> SlaveResult {
        Err(SlaveFailure::error("an input table has only Real columns"))
    }
    fn set_integer(&mut self, _vrs: &[ValueReference], _values: &[i32]) -> SlaveResult {
        Err(SlaveFailure::error("an input table has no inputs"))
    }
    fn get_boolean(&mut self, _vrs: &[ValueReference], _values: &mut [bool]) -> SlaveResult {
        Err(SlaveFailure::error("an input table has only Real columns"))
    }
    fn set_boolean(&mut self, _vrs: &[ValueReference], _values: &[bool]) -> SlaveResult {
        Err(SlaveFailure::error("an input table has no inputs"))
    }
    fn save_state(&mut self) -> SlaveResult {
        self.saved = self.t;
        Ok(())
    }
    fn restore_state(&mut self) -> SlaveResult {
        self.t = self.saved;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_steps_and_holds() {
        let t = InputTable::parse("time,f,g\n0,0,1\n1,10,1\n1,20,2\n2,20,2\n", Path::new("x.csv")).unwrap();
        assert_eq!(t.value(0, -1.0), 0.0);
        assert_eq!(t.value(0, 0.5), 5.0);
        assert_eq!(t.value(0, 1.0), 20.0, "right-continuous at a step");
        assert_eq!(t.value(1, 0.999), 1.0);
        assert_eq!(t.value(0, 5.0), 20.0);
    }

    #[test]
    fn step_end_times_land_on_the_nanosecond_grid() {
        let t = InputTable::parse("time,u\n0,0\n2.2,0\n2.2,1\n3,1\n", Path::new("x.csv")).unwrap();
        let mut s = TableSlave {
            table: Arc::new(t),
            t: 0.0,
            saved: 0.0,
        };
        s.do_step(2.199, 0.001, true).unwrap();
        let mut v = [0.0];
        s.get_real(&[0], &mut v).unwrap();
        assert_eq!(v[0], 1.0, "at t = 2.2 the step has happened");
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let e = InputTable::parse("time,f\n0,1\n1,x\n", Path::new("in.csv")).unwrap_err();
        assert_eq!(e, "in.csv:3: column 'f': 'x' is not a number");
        let e = InputTable::parse("t,f\n0,1\n", Path::new("in.csv")).unwrap_err();
        assert!(e.contains("first column must be 'time'"));
        let e = InputTable::parse("time,f\n1,1\n0,1\n", Path::new("in.csv")).unwrap_err();
        assert!(e.contains("in.csv:3: time 0 is before"));
        let e = InputTable::parse("time,f\n0,1,2\n", Path::new("in.csv")).unwrap_err();
        assert!(e.contains("3 values"));
    }
}
