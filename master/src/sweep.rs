//! `cosim-master sweep`: one scenario run once per row of a table of parameters, on local
//! threads sharing one [`Session`], reduced to a table of parameters and metrics.
//!
//! Every row is checked (parameter names, types, record patterns) before any run starts. A run
//! that fails is a row with its error and exit code; the sweep goes on. Rows are written in
//! table order whatever the number of threads, and each run starts from instances reset
//! after an earlier run (fmi2Reset, see [`crate::api`]) or fresh ones, which give the same
//! values, so the table is the same for any `--jobs`.

use crate::api::Session;
use crate::error::Error;
use crate::execution::RunOptions;
use crate::metrics::Plan;
use crate::modeldesc::VarType;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub mod output;
pub use output::{Format, Results};

/// The parameter table: column names (`component.variable`) and one row of texts per run.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The parameters' names, `component.variable` each.
    pub names: Vec<String>,
    /// `(line in the file, values)`.
    pub rows: Vec<(usize, Vec<String>)>,
}

/// A CSV reader after RFC 4180 (fields quoted with `"`, `""` inside quotes, line breaks inside
/// quotes belong to the field) with the table's extras: a UTF-8 byte-order mark at the start is
/// skipped, blank lines and `#` comment lines between records are skipped, spaces around
/// unquoted fields are trimmed. Errors name the file and line.
struct CsvReader<'a> {
    chars: std::str::Chars<'a>,
    /// The line of the next character.
    line: usize,
    file: &'a str,
}

impl<'a> CsvReader<'a> {
    fn new(text: &'a str, file: &'a str) -> Self {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        CsvReader { chars: text.chars(), line: 1, file }
    }

    fn peek(&self) -> Option<char> {
        self.chars.clone().next()
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.chars.next();
        self.line += (c == Some('\n')) as usize;
        c
    }

    fn skip(&mut self, blank: &[char]) {
        while self.peek().is_some_and(|c| blank.contains(&c)) {
            self.bump();
        }
    }

    fn error(&self, line: usize, message: &str) -> Error {
        Error::Usage(format!("{}:{line}: {message}", self.file))
    }

    /// The next record and the line it starts on; `None` at the end of the text.
    fn record(&mut self) -> Result<Option<(usize, Vec<String>)>, Error> {
        loop {
            let rest = self.chars.as_str();
            if rest.is_empty() {
                return Ok(None);
            }
            let first = rest.split('\n').next().unwrap_or_default().trim();
            if !first.is_empty() && !first.starts_with('#') {
                break;
            }
            while !matches!(self.bump(), Some('\n') | None) {}
        }
        let (line, mut fields) = (self.line, Vec::new());
        loop {
            fields.push(self.field()?);
            if self.bump() != Some(',') {
                return Ok(Some((line, fields)));
            }
        }
    }

    /// One field, up to (not including) the `,` or line break after it.
    fn field(&mut self) -> Result<String, Error> {
        self.skip(&[' ', '\t']);
        if self.peek() == Some('"') {
            self.bump();
            return self.quoted();
        }
        let mut s = String::new();
        while let Some(c) = self.peek().filter(|&c| c != ',' && c != '\n') {
            if c == '"' {
                return Err(self.error(
                    self.line,
                    "a quote inside an unquoted field (quote the whole field and double the \
                     quotes in it: \"a \"\"b\"\"\")",
                ));
            }
            s.push(c);
            self.bump();
        }
        Ok(s.trim().to_string())
    }

    /// The rest of a quoted field, after its opening quote.
    fn quoted(&mut self) -> Result<String, Error> {
        let (start, mut s) = (self.line, String::new());
        loop {
            match self.bump() {
                None => {
                    return Err(self.error(
                        start,
                        "unterminated quote: the quoted field that starts on this line has no \
                         closing quote",
                    ))
                }
                Some('"') if self.peek() == Some('"') => {
                    self.bump();
                    s.push('"');
                }
                Some('"') => break,
                Some(c) => s.push(c),
            }
        }
        self.skip(&[' ', '\t', '\r']);
        match self.peek() {
            None | Some(',') | Some('\n') => Ok(s),
            Some(c) => {
                Err(self.error(self.line, &format!("{c:?} after the closing quote of a field")))
            }
        }
    }
}

impl Table {
    /// Reads a CSV table: a header of `component.variable` names, then one run a record (blank
    /// lines and lines starting with `#` are skipped; see [`CsvReader`]).
    pub fn read(path: &Path) -> Result<Table, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Table::parse(&text, &path.display().to_string())
    }

    /// Parses `text`, the table file `file` (named in messages), into its names and rows.
    pub fn parse(text: &str, file: &str) -> Result<Table, Error> {
        let mut reader = CsvReader::new(text, file);
        let Some((head, names)) = reader.record()? else {
            return Err(Error::Usage(format!("{file}: empty table (expected a header line)")));
        };
        let mut seen = std::collections::HashMap::new();
        for (i, n) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(Error::Usage(format!("{file}:{head}: column {} has no name", i + 1)));
            }
            if let Some(j) = seen.insert(n, i) {
                return Err(Error::Usage(format!(
                    "{file}:{head}: column {n} appears twice (columns {} and {})",
                    j + 1,
                    i + 1
                )));
            }
        }
        let mut rows = Vec::new();
        while let Some((line, values)) = reader.record()? {
            if values.len() != names.len() {
                return Err(Error::Usage(format!(
                    "{file}:{line}: {} values for {} columns",
                    values.len(),
                    names.len()
                )));
            }
            rows.push((line, values));
        }
        Ok(Table { names, rows })
    }

    /// The `--param` texts of row `i`; an empty field leaves the variable as the scenario
    /// sets it.
    pub fn params(&self, i: usize) -> Vec<String> {
        let row = self.names.iter().zip(&self.rows[i].1);
        row.filter(|(_, v)| !v.is_empty()).map(|(n, v)| format!("{n}={v}")).collect()
    }
}

/// What became of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// `None` for success, else the master's message and exit code.
    pub error: Option<(String, i32)>,
    /// The last recorded time (NaN when nothing was recorded) and the steps done.
    pub end_time: f64,
    /// The communication steps done.
    pub steps: usize,
    /// [`Plan::compute`]'s values; NaN for a failed run.
    pub metrics: Vec<f64>,
}

/// Runs `opts` in `session` and reduces the results with `plan`.
pub fn run_one(session: &Session, opts: &RunOptions, plan: &Plan, settle: f64) -> Outcome {
    let (cols, result) = session.run_columns(opts);
    let end_time = cols.time.last().copied().unwrap_or(f64::NAN);
    let steps = cols.time.len().saturating_sub(1);
    match result {
        Ok(_) => Outcome { error: None, end_time, steps, metrics: plan.compute(&cols, settle) },
        Err(e) => Outcome {
            error: Some((e.to_string(), e.exit_code())),
            end_time,
            steps,
            metrics: vec![f64::NAN; plan.names().len()],
        },
    }
}

/// The runs' options, each row checked before anything runs (errors name the table line).
pub fn plan_runs(
    session: &Session,
    table: &Table,
    base: &RunOptions,
    file: &str,
) -> Result<(Vec<RunOptions>, Plan), Error> {
    let sys = &session.loaded().system;
    if let Some(n) = table.names.iter().find(|n| sys.lookup(n).is_none()) {
        return Err(Error::Usage(format!(
            "{file}: column {n}: no such variable in {} (names are component.variable)",
            session.loaded().scenario.file
        )));
    }
    let mut runs = Vec::with_capacity(table.rows.len());
    let mut columns: Option<Vec<String>> = None;
    for i in 0..table.rows.len() {
        let mut opts = base.clone();
        opts.params.extend(table.params(i));
        let cols = session
            .check(&opts)
            .map_err(|e| Error::Usage(format!("{file}:{}: {e}", table.rows[i].0)))?;
        columns.get_or_insert(cols.columns);
        runs.push(opts);
    }
    let names = match columns {
        Some(c) => c,
        None => session.check(base)?.columns,
    };
    Ok((runs, Plan::new(&names)))
}

/// Runs every option set on `jobs` threads; outcomes in input order.
pub fn run_all(
    session: &Session,
    runs: &[RunOptions],
    plan: &Plan,
    settle: f64,
    jobs: usize,
    progress: bool,
) -> Vec<Outcome> {
    let outcomes = on_threads(runs.len(), jobs, progress, |i| {
        let out = run_one(session, &runs[i], plan, settle);
        let failed = out.error.is_some();
        (out, failed)
    });
    let lost = || Outcome {
        error: Some(("the run's thread stopped before it finished".into(), 1)),
        end_time: f64::NAN,
        steps: 0,
        metrics: vec![f64::NAN; plan.names().len()],
    };
    outcomes.into_iter().map(|o| o.unwrap_or_else(lost)).collect()
}

/// The sweep engine: `work(i)` for every i in 0..n on `jobs` threads, taken in order; the
/// results in index order whatever the thread count (`None` where a thread stopped first).
/// `work` returns its result and whether it failed, for the progress line on a terminal.
pub fn on_threads<T: Send>(
    n: usize,
    jobs: usize,
    progress: bool,
    work: impl Fn(usize) -> (T, bool) + Sync,
) -> Vec<Option<T>> {
    let slots: Vec<Mutex<Option<T>>> = (0..n).map(|_| Mutex::new(None)).collect();
    let (next, done, failed) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let show = progress && std::io::stderr().is_terminal();
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, n.max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= n {
                    break;
                }
                let (out, bad) = work(i);
                failed.fetch_add(bad as usize, Ordering::Relaxed);
                if let Ok(mut slot) = slots[i].lock() {
                    *slot = Some(out);
                }
                let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                if show {
                    let f = failed.load(Ordering::Relaxed);
                    eprint!("\r{k}/{n} runs, {f} failed");
                }
            });
        }
    });
    if show {
        eprintln!();
    }
    slots.into_iter().map(|m| m.into_inner().ok().flatten()).collect()
}

/// The declared types of the table's columns (checked to exist by [`plan_runs`]).
pub fn column_types(session: &Session, table: &Table) -> Vec<VarType> {
    let sys = &session.loaded().system;
    let ty = |n: &String| sys.lookup(n).map_or(VarType::String, |r| sys.var(r).ty);
    table.names.iter().map(ty).collect()
}

/// `cosim-master sweep` options.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// The .ssp, .ssd or .fmu file.
    pub file: std::path::PathBuf,
    /// Runs: a CSV with a header of component.variable names and one run a line.
    #[arg(long, value_name = "RUNS.csv")]
    pub table: std::path::PathBuf,
    /// Runs at once, on threads sharing the loaded FMUs [default: the number of cores].
    #[arg(long, short)]
    pub jobs: Option<usize>,
    /// Results table: run, parameters, status, exit_code, error, end_time, steps, metrics; CSV
    /// or Parquet by the extension (.csv, .parquet).
    #[arg(long, short, default_value = "sweep.csv")]
    pub output: std::path::PathBuf,
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    /// Start time of every run [default: the scenario's].
    pub start_time: Option<f64>,
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    /// Stop time of every run [default: the scenario's].
    pub stop_time: Option<f64>,
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    /// Communication step of every run [default: the scenario's].
    pub step: Option<f64>,
    /// A parameter for every run, before the table's values (repeatable).
    #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
    pub params: Vec<String>,
    /// Variables to record for the metrics, as glob patterns (repeatable) [default: every
    /// connected output].
    #[arg(long, value_name = "PATTERN")]
    pub record: Vec<String>,
    /// Start of the window of the RMS metrics, in s.
    #[arg(long, value_name = "SECONDS", default_value_t = crate::metrics::DEFAULT_SETTLE_S)]
    pub settle: f64,
    /// Instantiate the FMUs afresh for every run instead of resetting (fmi2Reset) and reusing
    /// the instances of an earlier run.
    #[arg(long)]
    pub fresh_instances: bool,
    /// No FMU log messages, warnings, progress or summary.
    #[arg(long, short)]
    pub quiet: bool,
    /// Refuse a run of more communication steps than this (checked for every row first).
    #[arg(long, value_name = "N", default_value_t = crate::execution::DEFAULT_MAX_STEPS)]
    pub max_steps: u64,
    /// Let the scenario load FMUs and .ssv files outside its archive (as `run`).
    #[arg(long)]
    pub allow_external: bool,
    /// Print the FMUs' log messages (as `run --fmu-log`).
    #[arg(long, value_name = "CATEGORIES", num_args = 0..=1, require_equals = true, default_missing_value = "")]
    pub fmu_log: Option<String>,
}

/// Runs `cosim-master sweep`.
pub fn execute(a: SweepArgs) -> Result<(), Error> {
    crate::fmu::QUIET.store(true, Ordering::Relaxed);
    Format::of(&a.output)?;
    let table = Table::read(&a.table)?;
    let base = RunOptions {
        start: a.start_time,
        stop: a.stop_time,
        step: a.step,
        params: a.params,
        record: a.record,
        max_steps: a.max_steps,
        fmu_log: crate::execution::fmu_log_categories(a.fmu_log.as_deref()),
        ..RunOptions::default()
    };
    let t0 = std::time::Instant::now();
    let mut session = Session::open_with(&a.file, a.allow_external)?;
    let inputs = session.loaded().inputs().chain([a.table.as_path()]);
    crate::execution::refuse_overwriting("--output", &a.output, inputs)?;
    session.set_reuse(!a.fresh_instances);
    let (runs, plan) = plan_runs(&session, &table, &base, &a.table.display().to_string())?;
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let jobs = a.jobs.unwrap_or(cores).max(1);
    if jobs > 1 && !session.concurrent_runs_allowed() {
        return Err(Error::Usage(format!(
            "--jobs {jobs}: an FMU of {} can be instantiated only once per process; use --jobs 1",
            a.file.display()
        )));
    }
    let outcomes = run_all(&session, &runs, &plan, a.settle, jobs, !a.quiet);
    let results = Results::new(&column_types(&session, &table), &table, &plan, &outcomes);
    output::write(&a.output, &results)?;
    if !a.quiet {
        let failed = outcomes.iter().filter(|o| o.error.is_some()).count();
        let wall = t0.elapsed().as_secs_f64();
        eprintln!(
            "{} runs ({failed} failed) on {jobs} threads in {wall:.2} s ({:.2} runs/s); results in {}",
            runs.len(),
            runs.len() as f64 / wall.max(1e-9),
            a.output.display()
        );
        session.notes().iter().for_each(|n| eprintln!("note: {n}"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_parse_with_quotes_comments_and_line_numbers() {
        let t =
            Table::parse("# gains\ncpg.adaptation, \"exo.x\"\n\ntrue,1.5\n\"a,b\",2\n", "t.csv")
                .unwrap();
        assert_eq!(t.names, ["cpg.adaptation", "exo.x"]);
        assert_eq!(
            t.rows,
            vec![(4, vec!["true".into(), "1.5".into()]), (5, vec!["a,b".into(), "2".into()])]
        );
        assert_eq!(t.params(0), ["cpg.adaptation=true", "exo.x=1.5"]);
        let sparse = Table::parse("a.x,b.y\n,2\n", "t.csv").unwrap();
        assert_eq!(sparse.params(0), ["b.y=2"]);
        let e = Table::parse("a.x,b.y\n1\n", "t.csv").unwrap_err().to_string();
        assert_eq!(e, "t.csv:2: 1 values for 2 columns");
        assert!(Table::parse("\n# only a comment\n", "t.csv").is_err());
    }

    fn refused(text: &str) -> String {
        Table::parse(text, "t.csv").unwrap_err().to_string()
    }

    #[test]
    fn a_quoted_field_with_line_breaks_is_one_field_of_one_run() {
        let t = Table::parse("a.s,b.y\n\"one\ntwo, \"\"three\"\"\",1\r\n# c\n3,\"4\"\n", "t.csv")
            .unwrap();
        assert_eq!(
            t.rows,
            vec![
                (2, vec!["one\ntwo, \"three\"".to_string(), "1".into()]),
                (5, vec!["3".into(), "4".into()])
            ]
        );
        // The line of a record after a multi-line field counts the field's lines.
        assert_eq!(refused("a.x,b.y\n\"1\n\n\",2\n3\n"), "t.csv:5: 1 values for 2 columns");
    }

    #[test]
    fn malformed_quotes_are_refused_with_the_line() {
        let e = refused("a.x,b.y\n1,2\n\"3,4\n5,6\n");
        assert!(e.starts_with("t.csv:3: unterminated quote"), "{e}");
        assert!(refused("\"a.x,b.y\n").starts_with("t.csv:1: unterminated quote"));
        let e = refused("a.x,b.y\n\"1\"2,3\n");
        assert_eq!(e, "t.csv:2: '2' after the closing quote of a field");
        let e = refused("a.x,b.y\n1\"2,3\n");
        assert!(e.starts_with("t.csv:2: a quote inside an unquoted field"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_skipped_and_duplicate_columns_are_refused() {
        let t = Table::parse("\u{feff}a.x,b.y\n1,2\n", "t.csv").unwrap();
        assert_eq!(t.names, ["a.x", "b.y"]);
        let e = refused("# runs\na.x,b.y, a.x\n1,2,3\n");
        assert_eq!(e, "t.csv:2: column a.x appears twice (columns 1 and 3)");
        assert_eq!(refused("a.x,,b.y\n"), "t.csv:1: column 2 has no name");
    }
}
