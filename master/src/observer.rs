//! Result observers: a CSV file written as the run goes, and memory (for tests).

use crate::error::Error;
use crate::modeldesc::Value;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

pub trait Observer {
    /// Called once with the recorded columns (`component.variable`), before any row.
    fn header(&mut self, columns: &[String]) -> Result<(), Error>;
    /// One communication point.
    fn row(&mut self, time: f64, values: &[Value]) -> Result<(), Error>;
    /// End of the run, also after a failure: everything recorded must be stored.
    fn finish(&mut self) -> Result<(), Error>;
}

/// A CSV field: quoted (quotes doubled) when it holds a comma, quote or line break.
pub(crate) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Formats a value for CSV. Reals use Rust's shortest round-trip representation, so parsing
/// the text gives back the same bits (`NaN`, `inf`, `-inf` for non-finite values).
pub fn format_value(v: &Value) -> String {
    match v {
        Value::Real(x) => format!("{x:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => (if *b { "1" } else { "0" }).to_string(),
        Value::String(s) => csv_field(s),
    }
}

/// Writes `time,comp.var,…` rows; flushed at least every 100 ms and at the end, so a crashed,
/// failed or interrupted run leaves its results on disk. The file is created with the first
/// row, i.e. once initialization succeeded: a scenario found invalid before that (exit 3, also
/// an initialization exchange that never settles) or an FMU failing to initialize leaves no
/// results file behind, not even an empty one.
pub struct CsvObserver {
    path: PathBuf,
    out: Option<std::io::BufWriter<std::fs::File>>,
    /// The header line, written when the file is created.
    header: String,
    last_flush: Instant,
    line: String,
}

impl CsvObserver {
    pub fn create(path: &Path) -> Result<Self, Error> {
        Ok(CsvObserver {
            path: path.to_path_buf(),
            out: None,
            header: String::new(),
            last_flush: Instant::now(),
            line: String::new(),
        })
    }

    /// Whether the results file has been created (a first row was recorded).
    pub fn created(&self) -> bool {
        self.out.is_some()
    }

    fn write_line(&mut self) -> Result<(), Error> {
        self.line.push('\n');
        let out = match self.out.as_mut() {
            Some(out) => out,
            None => {
                let f = std::fs::File::create(&self.path).map_err(|e| Error::io(&self.path, e))?;
                let mut w = std::io::BufWriter::new(f);
                w.write_all(self.header.as_bytes()).map_err(|e| Error::io(&self.path, e))?;
                self.out.insert(w)
            }
        };
        out.write_all(self.line.as_bytes()).map_err(|e| Error::io(&self.path, e))?;
        self.line.clear();
        if self.last_flush.elapsed() >= Duration::from_millis(100) {
            out.flush().map_err(|e| Error::io(&self.path, e))?;
            self.last_flush = Instant::now();
        }
        Ok(())
    }
}

impl Observer for CsvObserver {
    fn header(&mut self, columns: &[String]) -> Result<(), Error> {
        self.header.clear();
        self.header.push_str("time");
        for c in columns {
            self.header.push(',');
            self.header.push_str(&csv_field(c));
        }
        self.header.push('\n');
        Ok(())
    }

    fn row(&mut self, time: f64, values: &[Value]) -> Result<(), Error> {
        use std::fmt::Write as _;
        let _ = write!(self.line, "{time:?}");
        for v in values {
            self.line.push(',');
            self.line.push_str(&format_value(v));
        }
        self.write_line()
    }

    fn finish(&mut self) -> Result<(), Error> {
        match self.out.as_mut() {
            Some(out) => out.flush().map_err(|e| Error::io(&self.path, e)),
            None => Ok(()),
        }
    }
}

/// Keeps every row in memory.
#[derive(Debug, Default, Clone)]
pub struct MemoryObserver {
    pub columns: Vec<String>,
    pub rows: Vec<(f64, Vec<Value>)>,
    pub finished: bool,
}

impl MemoryObserver {
    /// The column of `name` as Reals (NaN where not Real).
    pub fn series(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(
            self.rows
                .iter()
                .map(|(_, v)| match &v[i] {
                    Value::Real(x) => *x,
                    Value::Integer(n) => *n as f64,
                    _ => f64::NAN,
                })
                .collect(),
        )
    }
    pub fn times(&self) -> Vec<f64> {
        self.rows.iter().map(|(t, _)| *t).collect()
    }
}

impl Observer for MemoryObserver {
    fn header(&mut self, columns: &[String]) -> Result<(), Error> {
        self.columns = columns.to_vec();
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<(), Error> {
        self.rows.push((time, values.to_vec()));
        Ok(())
    }
    fn finish(&mut self) -> Result<(), Error> {
        self.finished = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_bit_exact() {
        for x in [0.1, 1.0 / 3.0, -2.5e-300, 1e300, f64::MIN_POSITIVE, 123456.789, -0.0] {
            let s = format_value(&Value::Real(x));
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(format_value(&Value::Real(f64::NAN)), "NaN");
        assert_eq!(format_value(&Value::String("a,\"b\"".into())), "\"a,\"\"b\"\"\"");
    }

    #[test]
    fn csv_file_has_header_and_rows() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        let mut o = CsvObserver::create(&p).unwrap();
        o.header(&["a.x".into(), "b.n".into()]).unwrap();
        o.finish().unwrap();
        assert!(!p.exists() && !o.created(), "no file before the first row");
        o.row(0.0, &[Value::Real(0.5), Value::Integer(3)]).unwrap();
        o.row(0.1, &[Value::Real(-1e-7), Value::Integer(4)]).unwrap();
        o.finish().unwrap();
        let text = std::fs::read_to_string(&p).unwrap();
        assert_eq!(text, "time,a.x,b.n\n0.0,0.5,3\n0.1,-1e-7,4\n");
    }
}
