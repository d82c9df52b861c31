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

/// `cols` as the rows a `MemoryObserver` of `cosim-master run` holds.
fn values(cols: &cosim_master::api::Columns) -> Vec<Vec<Value>> {
    let as_values = |c: &Column| -> Vec<Value> {
        match c {
            Column::Real(v) => v.iter().map(|&x| Value::Real(x)).collect(),
            Column::Integer(v) => v.iter().map(|&x| Value::Integer(x)).collect(),
            Column::Boolean(v) => v.iter().map(|&x| Value::Boolean(x)).collect(),
            Column::String(v) => v.iter().map(|x| Value::String(x.clone())).collect(),
        }
    };
    cols.data.iter().map(as_values).collect()
}

fn fresh_run(fmu: &std::path::Path, o: &RunOptions) -> (Vec<String>, Vec<Vec<Value>>) {
    let mut fresh = MemoryObserver::default();
    run(fmu, o, &mut [&mut fresh]).unwrap();
    let by_column = (0..fresh.columns.len())
        .map(|i| fresh.rows.iter().map(|(_, v)| v[i].clone()).collect())
        .collect();
    (fresh.columns, by_column)
}

#[test]
fn session_runs_on_reset_instances_equal_fresh_runs_also_after_failures() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    // Parameters, an Integer and a Boolean input and a String parameter away from their starts.
    let good = opts(&[
        "fixture.u=0.75",
        "fixture.k=3",
        "fixture.x0=0.5",
        "fixture.count_in=4",
        "fixture.flag_in=true",
        "fixture.tag=changed",
    ]);
    let default = opts(&[]);
    let s = Session::open(&fmu).unwrap();
    let (first, r) = s.run_columns(&good);
    r.unwrap();
    assert_eq!(s.idle_instance_sets(), 1, "the instances are kept after the run");
    // Nothing of the first run leaks into a run that sets nothing: it equals a fresh default run.
    let (plain, r) = s.run_columns(&default);
    r.unwrap();
    assert_eq!((plain.names.clone(), values(&plain)), fresh_run(&fmu, &default));
    assert_ne!(values(&plain), values(&first));
    // Runs that fail (NaN output, fmi2Error, fmi2Discard, a panic in model code) are followed
    // by runs on the reset instances that equal fresh runs.
    for bad in [
        "fixture.nan_at=0.5",
        "fixture.fail_at=0.5",
        "fixture.discard_at=0.5",
        "fixture.panic_at=0.5",
    ] {
        let (failed, r) = s.run_columns(&opts(&["fixture.u=0.75", bad]));
        assert_eq!(r.unwrap_err().exit_code(), 1, "{bad}");
        assert!(failed.time.last().is_some_and(|&t| t <= 0.5), "{bad}");
        let (again, r) = s.run_columns(&good);
        r.unwrap();
        assert_eq!(again, first, "after {bad}");
        assert_eq!((again.names.clone(), values(&again)), fresh_run(&fmu, &good), "after {bad}");
        let (plain, r) = s.run_columns(&default);
        r.unwrap();
        assert_eq!(values(&plain), fresh_run(&fmu, &default).1, "after {bad}");
    }
    assert_eq!(s.idle_instance_sets(), 1);
    assert!(s.notes().is_empty(), "{:?}", s.notes());
    // Without reuse nothing is kept, and the values are the same.
    let mut s = Session::open(&fmu).unwrap();
    s.set_reuse(false);
    let (no_reuse, r) = s.run_columns(&good);
    r.unwrap();
    assert_eq!((no_reuse, s.idle_instance_sets()), (first, 0));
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
#[cfg(feature = "parquet")]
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

#[cfg(feature = "parquet")]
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
