//! Result observers: a CSV file written as the run goes, and memory (for tests).

use crate::error::Error;
use crate::modeldesc::Value;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Receives a run's results, row by row: the CSV writer, the in-memory recorder.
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
///
/// The rows are formatted and written by a thread of their own, off the step loop: rows are
/// handed over as their values in batches of [`BATCH_ROWS`] (or fewer, at least every 50 ms;
/// at most [`BATCHES_IN_FLIGHT`] batches wait), `finish` (and dropping the observer) waits
/// until every row is written and flushed. The thread starts with the first batch: a run
/// that ends before one is due (the paper's 20 s scenario: 200 rows in about 30 ms) has its
/// rows written by `finish` itself, without a thread to start and wait for. A write error is
/// returned by the next `row` that hands over a batch, or by `finish`.
pub struct CsvObserver {
    path: PathBuf,
    /// The header line, written when the file is created.
    header: String,
    created: bool,
    /// The file while no writer thread runs (before the first batch, after `finish`).
    idle: Option<Out>,
    writer: Option<Writer>,
    /// Rows not yet handed over, and when the last batch was.
    batch: Vec<Row>,
    sent: Instant,
}

type Out = std::io::BufWriter<std::fs::File>;
type Row = (f64, Vec<Value>);

/// Rows handed to the writer thread at once (one wake-up of it per batch, not per row).
pub const BATCH_ROWS: usize = 256;
/// Batches handed to the writer thread and not yet written, at most.
pub const BATCHES_IN_FLIGHT: usize = 4;

/// The writer thread and the channel to it.
struct Writer {
    tx: std::sync::mpsc::SyncSender<Vec<Row>>,
    thread: std::thread::JoinHandle<Result<Out, Error>>,
}

/// The writer thread: formats and writes every row it receives, then flushes.
fn write_rows(
    path: &Path,
    mut out: Out,
    rx: std::sync::mpsc::Receiver<Vec<Row>>,
) -> Result<Out, Error> {
    let (mut line, mut last_flush) = (String::new(), Instant::now());
    for batch in rx {
        line.clear();
        for (time, values) in batch {
            format_row(&mut line, time, &values);
        }
        out.write_all(line.as_bytes()).map_err(|e| Error::io(path, e))?;
        if last_flush.elapsed() >= Duration::from_millis(100) {
            out.flush().map_err(|e| Error::io(path, e))?;
            last_flush = Instant::now();
        }
    }
    out.flush().map_err(|e| Error::io(path, e))?;
    Ok(out)
}

/// One CSV line: the time and the values, Reals at full precision.
fn format_row(line: &mut String, time: f64, values: &[Value]) {
    use std::fmt::Write as _;
    let _ = write!(line, "{time:?}");
    for v in values {
        line.push(',');
        line.push_str(&format_value(v));
    }
    line.push('\n');
}

impl CsvObserver {
    /// A CSV observer writing to `path`.
    pub fn create(path: &Path) -> Result<Self, Error> {
        let path = path.to_path_buf();
        let (batch, sent) = (Vec::new(), Instant::now());
        let header = String::new();
        Ok(CsvObserver { path, header, created: false, idle: None, writer: None, batch, sent })
    }

    /// Whether the results file has been created (a first row was recorded).
    pub fn created(&self) -> bool {
        self.created
    }

    /// Creates the file with its header (kept as the idle file until a writer thread takes
    /// it).
    fn open(&mut self) -> Result<(), Error> {
        let f = std::fs::File::create(&self.path).map_err(|e| Error::io(&self.path, e))?;
        self.created = true;
        let mut w = std::io::BufWriter::new(f);
        w.write_all(self.header.as_bytes()).map_err(|e| Error::io(&self.path, e))?;
        self.idle = Some(w);
        Ok(())
    }

    /// The writer thread, started (and the file created with its header) if need be.
    fn writer(&mut self) -> Result<&Writer, Error> {
        if self.writer.is_none() {
            if self.idle.is_none() {
                self.open()?;
            }
            let out = self.idle.take().expect("opened above");
            let (tx, rx) = std::sync::mpsc::sync_channel(BATCHES_IN_FLIGHT);
            let path = self.path.clone();
            let thread = std::thread::Builder::new()
                .name("csv-writer".into())
                .spawn(move || write_rows(&path, out, rx))
                .map_err(|e| Error::io(&self.path, e))?;
            self.writer = Some(Writer { tx, thread });
        }
        Ok(self.writer.as_ref().expect("started above"))
    }

    /// Hands the rows waiting over to the writer thread; its error if it stopped at one.
    fn send(&mut self) -> Result<(), Error> {
        let batch = std::mem::take(&mut self.batch);
        self.sent = Instant::now();
        if self.writer()?.tx.send(batch).is_err() {
            // The thread stopped at a write error: that error.
            return self.stop();
        }
        Ok(())
    }

    /// Waits for the writer thread to write and flush every row (or, with no thread started,
    /// writes and flushes them here); its error, if it had one.
    fn stop(&mut self) -> Result<(), Error> {
        if self.writer.is_none() {
            return self.write_here();
        }
        if !self.batch.is_empty() {
            let batch = std::mem::take(&mut self.batch);
            let _ = self.writer.as_ref().map(|w| w.tx.send(batch));
        }
        let Some(Writer { tx, thread }) = self.writer.take() else { return Ok(()) };
        drop(tx);
        match thread.join() {
            Ok(Ok(out)) => {
                self.idle = Some(out);
                Ok(())
            }
            Ok(Err(e)) => Err(e),
            Err(_) => Err(Error::io(&self.path, std::io::Error::other("the CSV writer failed"))),
        }
    }
}

impl CsvObserver {
    /// Writes the rows waiting to the idle file and flushes it (no writer thread runs).
    fn write_here(&mut self) -> Result<(), Error> {
        let Some(out) = self.idle.as_mut() else {
            if self.batch.is_empty() {
                return Ok(());
            }
            // Only after the writer thread stopped at a write error (already returned).
            let gone = std::io::Error::other("the results file was closed after a write error");
            return Err(Error::io(&self.path, gone));
        };
        let mut line = String::new();
        for (time, values) in std::mem::take(&mut self.batch) {
            format_row(&mut line, time, &values);
        }
        out.write_all(line.as_bytes()).map_err(|e| Error::io(&self.path, e))?;
        out.flush().map_err(|e| Error::io(&self.path, e))
    }
}

impl Drop for CsvObserver {
    fn drop(&mut self) {
        let _ = self.stop();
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
        // The first row creates the file at once (and so reports a file that cannot be made).
        if !self.created {
            self.open()?;
        }
        self.batch.push((time, values.to_vec()));
        if self.batch.len() >= BATCH_ROWS || self.sent.elapsed() >= Duration::from_millis(50) {
            return self.send();
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<(), Error> {
        self.stop()
    }
}

#[derive(Debug, Default, Clone)]
/// An observer that keeps every row in memory (tests, the library API).
pub struct MemoryObserver {
    /// The recorded columns, `component.variable` each.
    pub columns: Vec<String>,
    /// Each row: its time and the columns' values.
    pub rows: Vec<(f64, Vec<Value>)>,
    /// Whether the run called `finish`.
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
    /// The rows' times.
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

    #[test]
    fn a_run_shorter_than_a_batch_is_written_without_a_thread_and_a_longer_one_starts_it() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        let mut o = CsvObserver::create(&p).unwrap();
        o.header(&["x".into()]).unwrap();
        o.row(0.0, &[Value::Real(1.5)]).unwrap();
        assert!(p.exists() && o.writer.is_none(), "the file at the first row, no thread yet");
        o.row(0.1, &[Value::Real(2.5)]).unwrap();
        o.finish().unwrap();
        assert!(o.writer.is_none());
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "time,x\n0.0,1.5\n0.1,2.5\n");
        for k in 0..BATCH_ROWS {
            o.row(1.0 + k as f64, &[Value::Real(0.0)]).unwrap();
        }
        assert!(o.writer.is_some(), "a full batch goes to the writer thread");
        o.finish().unwrap();
        let lines = std::fs::read_to_string(&p).unwrap().lines().count();
        assert_eq!(lines, 3 + BATCH_ROWS);
    }

    #[test]
    fn every_row_handed_to_the_writer_thread_is_written_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        let n = 3 * BATCH_ROWS + 7;
        let mut expected = String::from("time,x\n");
        {
            let mut o = CsvObserver::create(&p).unwrap();
            o.header(&["x".into()]).unwrap();
            for k in 0..n {
                let x = (k as f64).sqrt();
                o.row(k as f64, &[Value::Real(x)]).unwrap();
                expected.push_str(&format!("{:?},{x:?}\n", k as f64));
                if k == BATCH_ROWS + 3 {
                    // A finish in between writes what came so far; later rows follow it.
                    o.finish().unwrap();
                    assert_eq!(std::fs::read_to_string(&p).unwrap(), expected);
                }
            }
            // Dropped without finish (a failed run): every row still reaches the file.
        }
        assert_eq!(std::fs::read_to_string(&p).unwrap(), expected);
        // A file that cannot be created is reported at the first row.
        let mut bad = CsvObserver::create(&dir.path().join("no/such/dir/r.csv")).unwrap();
        let e = bad.row(0.0, &[Value::Real(1.0)]).unwrap_err().to_string();
        assert!(e.contains("no/such/dir/r.csv"), "{e}");
    }
}
