//! The results table of `cosim-master sweep` as typed columns, written as CSV or Parquet
//! (chosen by the output file's extension) with the same columns and the same values.
//!
//! Columns: `run` (Integer), one per table column typed by the variable it sets (Real,
//! Integer, Boolean or String; an empty field is a missing value), `status`, `exit_code`,
//! `error` (missing for a run that succeeded), `end_time`, `steps`, then the metrics (Reals).
//! CSV writes Reals in shortest round-trip form and a missing value as an empty field; Parquet
//! writes DOUBLE, INT64, BOOLEAN and UTF-8 BYTE_ARRAY columns, each OPTIONAL, in one row group,
//! uncompressed.

use super::{Outcome, Table};
use crate::error::Error;
use crate::metrics::Plan;
use crate::modeldesc::{Value, VarType};
use crate::observer::csv_field;
use std::io::Write;
use std::path::Path;

/// One column's values.
#[derive(Clone, Debug, PartialEq)]
pub enum Cells {
    /// Integers, one per run (`None`: no value).
    Int(Vec<Option<i64>>),
    /// Reals, one per run.
    Real(Vec<Option<f64>>),
    /// Booleans, one per run.
    Bool(Vec<Option<bool>>),
    /// Texts, one per run.
    Text(Vec<Option<String>>),
}

/// The results table, one row a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    /// The columns' names.
    pub names: Vec<String>,
    /// The columns, in the names' order.
    pub columns: Vec<Cells>,
}

/// A table field as a value of the variable's type; `None` for an empty field. The rows were
/// checked with the same parser (`--param`) before the runs, so a field that does not parse
/// cannot occur; it would be a missing value.
fn parameter_cells(ty: VarType, texts: impl Iterator<Item = String>) -> Cells {
    let values: Vec<Option<Value>> =
        texts.map(|t| if t.is_empty() { None } else { Value::parse_as(ty, &t) }).collect();
    macro_rules! cells {
        ($kind:ident, $pat:pat => $out:expr) => {
            Cells::$kind(
                values
                    .iter()
                    .map(|v| match v {
                        Some($pat) => Some($out),
                        _ => None,
                    })
                    .collect(),
            )
        };
    }
    match ty.base() {
        VarType::Real => cells!(Real, Value::Real(x) => *x),
        VarType::Boolean => cells!(Bool, Value::Boolean(b) => *b),
        VarType::String => cells!(Text, Value::String(s) => s.clone()),
        VarType::Integer | VarType::Enumeration => cells!(Int, Value::Integer(i) => *i as i64),
    }
}

impl Results {
    /// The table of `outcomes` (one per row of `table`); `types` are the declared types of the
    /// table's columns.
    pub fn new(types: &[VarType], table: &Table, plan: &Plan, outcomes: &[Outcome]) -> Results {
        let n = outcomes.len();
        let mut names = vec!["run".to_string()];
        let mut columns = vec![Cells::Int((0..n as i64).map(Some).collect())];
        for (j, (name, ty)) in table.names.iter().zip(types).enumerate() {
            names.push(name.clone());
            let texts = table.rows.iter().take(n).map(|(_, row)| row[j].clone());
            columns.push(parameter_cells(*ty, texts));
        }
        let status = |o: &Outcome| Some(if o.error.is_some() { "failed" } else { "ok" }.into());
        let code = |o: &Outcome| Some(o.error.as_ref().map_or(0, |e| e.1 as i64));
        names.extend(["status", "exit_code", "error", "end_time", "steps"].map(String::from));
        columns.push(Cells::Text(outcomes.iter().map(status).collect()));
        columns.push(Cells::Int(outcomes.iter().map(code).collect()));
        columns.push(Cells::Text(outcomes.iter().map(|o| o.error.clone().map(|e| e.0)).collect()));
        columns.push(Cells::Real(outcomes.iter().map(|o| Some(o.end_time)).collect()));
        columns.push(Cells::Int(outcomes.iter().map(|o| Some(o.steps as i64)).collect()));
        for (k, metric) in plan.names().into_iter().enumerate() {
            names.push(metric);
            columns.push(Cells::Real(outcomes.iter().map(|o| o.metrics.get(k).copied()).collect()));
        }
        Results { names, columns }
    }

    fn rows(&self) -> usize {
        match self.columns.first() {
            Some(Cells::Int(v)) => v.len(),
            Some(Cells::Real(v)) => v.len(),
            Some(Cells::Bool(v)) => v.len(),
            Some(Cells::Text(v)) => v.len(),
            None => 0,
        }
    }
}

/// The output formats, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated text (`.csv`).
    Csv,
    /// Apache Parquet (`.parquet`).
    Parquet,
}

impl Format {
    /// `.csv` or `.parquet` (any case); anything else is a usage error naming the file.
    pub fn of(path: &Path) -> Result<Format, Error> {
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("csv") => Ok(Format::Csv),
            Some("parquet") if cfg!(feature = "parquet") => Ok(Format::Parquet),
            Some("parquet") => Err(Error::Usage(format!(
                "--output {}: this cosim-master was built without Parquet (feature \"parquet\"); \
                 name the file .csv",
                path.display()
            ))),
            _ => Err(Error::Usage(format!(
                "--output {}: name the results file .csv or .parquet (the extension chooses the \
                 format)",
                path.display()
            ))),
        }
    }
}

/// Writes `results` to `path` in the format its extension names.
pub fn write(path: &Path, results: &Results) -> Result<(), Error> {
    match Format::of(path)? {
        Format::Csv => write_csv(path, results),
        #[cfg(feature = "parquet")]
        Format::Parquet => parquet_file::write(path, results),
        #[cfg(not(feature = "parquet"))]
        Format::Parquet => unreachable!("Format::of refuses .parquet without the feature"),
    }
}

fn csv_cell(c: &Cells, i: usize) -> String {
    match c {
        Cells::Int(v) => v[i].map(|x| x.to_string()),
        Cells::Real(v) => v[i].map(|x| format!("{x:?}")),
        Cells::Bool(v) => v[i].map(|b| b.to_string()),
        Cells::Text(v) => v[i].as_deref().map(csv_field),
    }
    .unwrap_or_default()
}

fn write_csv(path: &Path, r: &Results) -> Result<(), Error> {
    let io = |e| Error::io(path, e);
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
    let header: Vec<String> = r.names.iter().map(|n| csv_field(n)).collect();
    writeln!(w, "{}", header.join(",")).map_err(io)?;
    for i in 0..r.rows() {
        let fields: Vec<String> = r.columns.iter().map(|c| csv_cell(c, i)).collect();
        writeln!(w, "{}", fields.join(",")).map_err(io)?;
    }
    w.flush().map_err(io)
}

#[cfg(feature = "parquet")]
mod parquet_file {
    use super::{Cells, Results};
    use crate::error::Error;
    use parquet::basic::{LogicalType, Repetition, Type as Physical};
    use parquet::column::writer::ColumnWriter;
    use parquet::data_type::ByteArray;
    use parquet::errors::ParquetError;
    use parquet::file::properties::WriterProperties;
    use parquet::file::writer::SerializedFileWriter;
    use parquet::schema::types::Type;
    use std::path::Path;
    use std::sync::Arc;

    fn field(name: &str, c: &Cells) -> Result<Arc<Type>, ParquetError> {
        let (physical, logical) = match c {
            Cells::Int(_) => (Physical::INT64, None),
            Cells::Real(_) => (Physical::DOUBLE, None),
            Cells::Bool(_) => (Physical::BOOLEAN, None),
            Cells::Text(_) => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
        };
        let t = Type::primitive_type_builder(name, physical)
            .with_repetition(Repetition::OPTIONAL)
            .with_logical_type(logical)
            .build()?;
        Ok(Arc::new(t))
    }

    /// The present values and the definition levels (1 present, 0 missing).
    fn present<T: Clone, U>(cells: &[Option<T>], f: impl Fn(T) -> U) -> (Vec<U>, Vec<i16>) {
        let levels = cells.iter().map(|c| c.is_some() as i16).collect();
        (cells.iter().flatten().cloned().map(f).collect(), levels)
    }

    fn write_cells(w: &mut ColumnWriter<'_>, c: &Cells) -> Result<(), ParquetError> {
        match (w, c) {
            (ColumnWriter::Int64ColumnWriter(w), Cells::Int(v)) => {
                let (x, d) = present(v, |x| x);
                w.write_batch(&x, Some(&d), None)?;
            }
            (ColumnWriter::DoubleColumnWriter(w), Cells::Real(v)) => {
                let (x, d) = present(v, |x| x);
                w.write_batch(&x, Some(&d), None)?;
            }
            (ColumnWriter::BoolColumnWriter(w), Cells::Bool(v)) => {
                let (x, d) = present(v, |x| x);
                w.write_batch(&x, Some(&d), None)?;
            }
            (ColumnWriter::ByteArrayColumnWriter(w), Cells::Text(v)) => {
                let (x, d) = present(v, |s| ByteArray::from(s.into_bytes()));
                w.write_batch(&x, Some(&d), None)?;
            }
            _ => return Err(ParquetError::General("column writer of another type".into())),
        }
        Ok(())
    }

    fn write_all(file: std::fs::File, r: &Results) -> Result<(), ParquetError> {
        let fields = r.names.iter().zip(&r.columns).map(|(n, c)| field(n, c));
        let fields = fields.collect::<Result<Vec<_>, _>>()?;
        let schema = Arc::new(Type::group_type_builder("sweep").with_fields(fields).build()?);
        let props = Arc::new(WriterProperties::builder().build());
        let mut w = SerializedFileWriter::new(file, schema, props)?;
        let mut group = w.next_row_group()?;
        for c in &r.columns {
            let Some(mut col) = group.next_column()? else {
                return Err(ParquetError::General("fewer columns than the schema".into()));
            };
            write_cells(col.untyped(), c)?;
            col.close()?;
        }
        group.close()?;
        w.close()?;
        Ok(())
    }

    /// Writes `r` as one Parquet row group.
    pub fn write(path: &Path, r: &Results) -> Result<(), Error> {
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        write_all(file, r).map_err(|e| Error::io(path, std::io::Error::other(e.to_string())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_by_extension_and_typed_parameter_columns() {
        assert_eq!(Format::of(Path::new("a/results.csv")).unwrap(), Format::Csv);
        match Format::of(Path::new("R.PARQUET")) {
            Ok(f) => assert!(cfg!(feature = "parquet") && f == Format::Parquet),
            Err(e) => assert!(!cfg!(feature = "parquet") && e.to_string().contains("without")),
        }
        let e = Format::of(Path::new("results.xlsx")).unwrap_err();
        assert_eq!(e.exit_code(), crate::error::exit_code::USAGE);
        assert!(e.to_string().contains("results.xlsx"), "{e}");
        let texts = ["1e-3", "", "2"].map(String::from);
        assert_eq!(
            parameter_cells(VarType::Real, texts.clone().into_iter()),
            Cells::Real(vec![Some(0.001), None, Some(2.0)])
        );
        assert_eq!(
            parameter_cells(VarType::Enumeration, ["3", ""].map(String::from).into_iter()),
            Cells::Int(vec![Some(3), None])
        );
        assert_eq!(
            parameter_cells(VarType::Boolean, ["1", "false"].map(String::from).into_iter()),
            Cells::Bool(vec![Some(true), Some(false)])
        );
        assert_eq!(
            parameter_cells(VarType::String, texts.into_iter()),
            Cells::Text(vec![Some("1e-3".into()), None, Some("2".into())])
        );
    }
}
