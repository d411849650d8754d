//! The set-point schedule: `"t,depth,heading_deg; t,depth,heading_deg; ..."`.

/// One scheduled change of the set-points, applied from time `t` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    /// Time \[s\].
    pub t: f64,
    /// Depth set-point (down positive) \[m\].
    pub depth: f64,
    /// Heading set-point \[rad\] (given in degrees in the string).
    pub heading: f64,
}

/// Parses the schedule; empty (or only blanks) is no schedule. Times must increase strictly.
pub fn parse(text: &str) -> Result<Vec<Entry>, String> {
    let mut out: Vec<Entry> = Vec::new();
    for (i, row) in text.split(';').enumerate() {
        let row = row.trim();
        if row.is_empty() {
            continue;
        }
        let f: Vec<&str> = row.split(',').map(str::trim).collect();
        if f.len() != 3 {
            return Err(format!(
                "schedule entry {} '{row}': expected 't,depth,heading_deg' (3 numbers), got {}",
                i + 1,
                f.len()
            ));
        }
        let num = |s: &str, what: &str| {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("schedule entry {} '{row}': {what} '{s}' is not a finite number", i + 1))
        };
        let e = Entry {
            t: num(f[0], "time")?,
            depth: num(f[1], "depth")?,
            heading: num(f[2], "heading")?.to_radians(),
        };
        if let Some(last) = out.last()
            && e.t <= last.t
        {
            return Err(format!(
                "schedule entry {} '{row}': time {} s does not follow {} s (times must increase)",
                i + 1,
                e.t,
                last.t
            ));
        }
        out.push(e);
    }
    Ok(out)
}

/// The set-points `(depth, heading)` at time `t`: the last entry with `entry.t <= t`, else `initial`.
pub fn at(schedule: &[Entry], initial: (f64, f64), t: f64) -> (f64, f64) {
    schedule
        .iter()
        .rev()
        .find(|e| e.t <= t)
        .map_or(initial, |e| (e.depth, e.heading))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_applies_entries_from_their_times() {
        let s = parse(" 0,10,0; 60, 10, 90 ;120,5,90; ").unwrap();
        assert_eq!(s.len(), 3);
        assert_eq!(at(&s, (1.0, 2.0), -1.0), (1.0, 2.0));
        assert_eq!(at(&s, (1.0, 2.0), 0.0), (10.0, 0.0));
        assert_eq!(at(&s, (1.0, 2.0), 59.999), (10.0, 0.0));
        assert_eq!(at(&s, (1.0, 2.0), 60.0), (10.0, 90f64.to_radians()));
        assert_eq!(at(&s, (1.0, 2.0), 1e9).0, 5.0);
        assert!(parse("").unwrap().is_empty());
    }

    #[test]
    fn malformed_schedules_are_refused_with_the_entry() {
        assert!(parse("0,1").unwrap_err().contains("entry 1"));
        assert!(parse("0,1,2; 5,x,3").unwrap_err().contains("depth 'x'"));
        assert!(parse("5,1,2; 5,1,3").unwrap_err().contains("times must increase"));
        assert!(parse("0,inf,2").is_err());
    }
}
