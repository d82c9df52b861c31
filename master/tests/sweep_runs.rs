//! The library API and `cosim-master sweep` on the fixture FMU: a session's runs equal the
//! CLI's path, reruns after a failure start afresh, and sweeps give one table for any --jobs.

mod common;
use common::*;
use cosim_master::api::{Column, Session};
use cosim_master::execution::{run, RunOptions};
use cosim_master::modeldesc::Value;
use cosim_master::observer::MemoryObserver;

fn opts(params: &[&str]) -> RunOptions {
    RunOptions {
        stop: Some(1.0),
        step: Some(0.125),
        params: params.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    }
}

#[test]
fn session_runs_equal_fresh_runs_also_after_a_failure() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let good = opts(&["fixture.u=0.75", "fixture.k=3"]);
    let mut fresh = MemoryObserver::default();
    run(&fmu, &good, &mut [&mut fresh]).unwrap();
    let s = Session::open(&fmu).unwrap();
    let (first, r) = s.run_columns(&good);
    r.unwrap();
    // A run that fails (x becomes NaN at 0.5 s) keeps its columns up to the failure...
    let (failed, r) = s.run_columns(&opts(&["fixture.u=0.75", "fixture.nan_at=0.5"]));
    assert_eq!(r.unwrap_err().exit_code(), 1);
    assert_eq!(failed.time.last(), Some(&0.5));
    // ...and the next run starts from fresh instances.
    let (again, r) = s.run_columns(&good);
    r.unwrap();
    assert_eq!(first, again);
    assert_eq!(first.names, fresh.columns);
    for (i, name) in fresh.columns.iter().enumerate() {
        let want: Vec<Value> = fresh.rows.iter().map(|(_, v)| v[i].clone()).collect();
        let got: Vec<Value> = match &first.data[i] {
            Column::Real(v) => v.iter().map(|&x| Value::Real(x)).collect(),
            Column::Integer(v) => v.iter().map(|&x| Value::Integer(x)).collect(),
            Column::Boolean(v) => v.iter().map(|&x| Value::Boolean(x)).collect(),
            Column::String(v) => v.iter().map(|x| Value::String(x.clone())).collect(),
        };
        assert_eq!(got, want, "{name}");
    }
    assert!(s.check(&opts(&["fixture.nope=1"])).unwrap_err().to_string().contains("fixture.nope"));
}

fn sweep(
    fmu: &std::path::Path,
    table: &std::path::Path,
    out: &std::path::Path,
    jobs: &str,
) -> std::process::Output {
    cli(&[
        "sweep",
        fmu.to_str().unwrap(),
        "--table",
        table.to_str().unwrap(),
        "--jobs",
        jobs,
        "-o",
        out.to_str().unwrap(),
        "--stop-time",
        "1",
        "--step",
        "0.125",
        "--quiet",
    ])
}

#[test]
fn sweep_tables_are_the_same_for_any_jobs_and_keep_failed_runs() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let table = dir.path().join("runs.csv");
    let mut text = String::from("fixture.u,fixture.nan_at\n");
    for i in 0..7 {
        text += &format!("{:?},{}\n", 0.25 * i as f64, if i == 3 { "0.5" } else { "" });
    }
    std::fs::write(&table, text).unwrap();
    let (one, two) = (dir.path().join("1.csv"), dir.path().join("2.csv"));
    for (out, jobs) in [(&one, "1"), (&two, "3")] {
        let o = sweep(&fmu, &table, out, jobs);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let a = std::fs::read_to_string(&one).unwrap();
    assert_eq!(a, std::fs::read_to_string(&two).unwrap());
    let lines: Vec<&str> = a.lines().collect();
    assert_eq!(
        lines[0],
        "run,fixture.u,fixture.nan_at,status,exit_code,error,end_time,steps,nonfinite"
    );
    assert_eq!(lines.len(), 8);
    assert!(lines[1].starts_with("0,0.0,,ok,0,,1.0,8,"), "{}", lines[1]);
    assert!(
        lines[4].starts_with("3,0.75,0.5,failed,1,fixture.x is NaN at t = 0.5,0.5,4,"),
        "{}",
        lines[4]
    );
}

#[test]
fn sweep_refuses_a_bad_column_before_running() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let table = dir.path().join("runs.csv");
    std::fs::write(&table, "fixture.u,fixture.speed\n1,2\n").unwrap();
    let out = dir.path().join("out.csv");
    let o = sweep(&fmu, &table, &out, "2");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("column fixture.speed"), "{}", stderr(&o));
    assert!(!out.exists());
    std::fs::write(&table, "fixture.u\n1\nfast\n").unwrap();
    let o = sweep(&fmu, &table, &out, "2");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("runs.csv:3: --param fixture.u=fast"), "{}", stderr(&o));
}

/// A field of a Parquet row as the CSV writes it (missing: an empty field).
fn as_csv_text(f: &parquet::record::Field) -> String {
    use parquet::record::Field;
    match f {
        Field::Null => String::new(),
        Field::Long(i) => i.to_string(),
        Field::Double(x) => format!("{x:?}"),
        Field::Bool(b) => b.to_string(),
        Field::Str(s) => s.clone(),
        other => panic!("unexpected Parquet field {other:?}"),
    }
}

#[test]
fn sweep_writes_parquet_with_the_csv_columns_and_values() {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let table = dir.path().join("runs.csv");
    let mut text =
        String::from("fixture.u,fixture.count_in,fixture.flag_in,fixture.tag,fixture.nan_at\n");
    for i in 0..5 {
        let nan_at = if i == 2 { "0.5" } else { "" };
        let tag = if i == 1 { "\"a, \"\"quoted\"\" tag\"" } else { "" };
        text += &format!("{:?},{i},{},{tag},{nan_at}\n", 0.3 * i as f64, i % 2 == 0);
    }
    std::fs::write(&table, text).unwrap();
    let (csv, pq) = (dir.path().join("r.csv"), dir.path().join("r.parquet"));
    for out in [&csv, &pq] {
        let o = sweep(&fmu, &table, out, "2");
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let expected =
        cosim_master::sweep::Table::parse(&std::fs::read_to_string(&csv).unwrap(), "r.csv")
            .unwrap();
    let reader = SerializedFileReader::new(std::fs::File::open(&pq).unwrap()).unwrap();
    let schema = reader.metadata().file_metadata().schema_descr();
    let names: Vec<String> = schema.columns().iter().map(|c| c.name().to_string()).collect();
    assert_eq!(names, expected.names);
    assert_eq!(
        names[..6],
        [
            "run",
            "fixture.u",
            "fixture.count_in",
            "fixture.flag_in",
            "fixture.tag",
            "fixture.nan_at"
        ]
    );
    let rows: Vec<Vec<String>> = reader
        .get_row_iter(None)
        .unwrap()
        .map(|r| r.unwrap().get_column_iter().map(|(_, f)| as_csv_text(f)).collect())
        .collect();
    let want: Vec<Vec<String>> = expected.rows.iter().map(|(_, r)| r.clone()).collect();
    assert_eq!(rows, want);
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[1][4], "a, \"quoted\" tag");
    assert_eq!((rows[2][6].as_str(), rows[2][7].as_str()), ("failed", "1"));
    // Typed columns: the table's Integer input is INT64, its Boolean BOOLEAN, the metrics DOUBLE.
    use parquet::basic::Type as Physical;
    let ty = |i: usize| schema.column(i).physical_type();
    assert_eq!(
        [ty(0), ty(1), ty(2), ty(3), ty(4)],
        [
            Physical::INT64,
            Physical::DOUBLE,
            Physical::INT64,
            Physical::BOOLEAN,
            Physical::BYTE_ARRAY
        ]
    );
    assert_eq!(ty(names.len() - 1), Physical::DOUBLE);
    // Anything but .csv and .parquet is refused before running.
    let o = sweep(&fmu, &table, &dir.path().join("r.xlsx"), "1");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("r.xlsx: name the results file .csv or .parquet"),
        "{}",
        stderr(&o)
    );
}
