//! Bad input: each case gives a clear message naming what is wrong, a non-zero exit code, and no
//! panic (exit code 101 would be a Rust panic; a signal would be a crash).

mod common;
use common::*;
use std::path::Path;

fn fails_with(args: &[&str], code: i32, needles: &[&str]) -> String {
    let o = cli(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "args {args:?}\nstderr:\n{err}");
    // The fixture's own panic (caught inside the FMU) is printed by its panic hook on another
    // thread name; the master itself must never panic.
    assert!(!err.contains("thread 'main' panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "missing {n:?} in\n{err}");
    }
    // Nothing was simulated: no results file may be left behind (not even an empty one).
    if [2, 3, 4].contains(&code) {
        if let Some(i) = args.iter().position(|a| *a == "--output") {
            let out = Path::new(args[i + 1]);
            assert!(!out.exists(), "exit {code} left {}", out.display());
        }
    }
    err
}

fn run_args<'a>(file: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["run", file, "--output", out];
    v.extend_from_slice(extra);
    v
}

const SSD_HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="t">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="a" source="fixture.fmu"/>
      <ssd:Component name="b" source="fixture.fmu"/>
    </ssd:Elements>
"#;

fn ssd(dir: &Path, connections: &str) -> String {
    fixture_fmu(dir);
    let text = format!(
        "{SSD_HEAD}    <ssd:Connections>\n{connections}\n    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"1\"/>\n</ssd:SystemStructureDescription>\n"
    );
    let p = dir.join("SystemStructure.ssd");
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn archive_problems() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = d.join("r.csv");
    let out = out.to_str().unwrap();
    let not_zip = d.join("plain.ssp");
    std::fs::write(&not_zip, "this is not an archive").unwrap();
    fails_with(
        &run_args(not_zip.to_str().unwrap(), out, &[]),
        3,
        &["plain.ssp", "not a zip archive"],
    );
    let no_ssd = d.join("empty.ssp");
    zip(&no_ssd, &[("resources/readme.txt", b"hi".to_vec())]);
    fails_with(
        &run_args(no_ssd.to_str().unwrap(), out, &[]),
        3,
        &["empty.ssp", "no SystemStructure.ssd"],
    );
    let missing = d.join("nothing.ssp");
    fails_with(&run_args(missing.to_str().unwrap(), out, &[]), 4, &["nothing.ssp", "no such file"]);
}

#[test]
fn malformed_xml_names_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = ssd(dir.path(), "      <ssd:Connection startElement=\"a\" startConnector=\"x\" endElement=\"b\" endConnector=\"u\">");
    fails_with(
        &run_args(&p, dir.path().join("r.csv").to_str().unwrap(), &["--step", "0.1"]),
        3,
        &["SystemStructure.ssd:10:", "malformed XML", "expected `</ssd:Connection>`"],
    );
}

#[test]
fn unknown_component_connector_and_type_mismatch() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.csv");
    let out = out.to_str().unwrap();
    let p = ssd(dir.path(), "      <ssd:Connection startElement=\"nope\" startConnector=\"x\" endElement=\"b\" endConnector=\"u\"/>");
    fails_with(
        &run_args(&p, out, &["--step", "0.1"]),
        3,
        &["SystemStructure.ssd:9", "unknown component \"nope\""],
    );
    let p = ssd(dir.path(), "      <ssd:Connection startElement=\"a\" startConnector=\"speed\" endElement=\"b\" endConnector=\"u\"/>");
    fails_with(
        &run_args(&p, out, &["--step", "0.1"]),
        3,
        &["unknown connector \"speed\" of component a"],
    );
    let p = ssd(dir.path(), "      <ssd:Connection startElement=\"a\" startConnector=\"n_steps\" endElement=\"b\" endConnector=\"u\"/>");
    fails_with(
        &run_args(&p, out, &["--step", "0.1"]),
        3,
        &["mismatched types", "a.n_steps is Integer", "b.u is Real"],
    );
    let p = ssd(dir.path(), "      <ssd:Connection startElement=\"a\" startConnector=\"u\" endElement=\"b\" endConnector=\"u\"/>");
    fails_with(
        &run_args(&p, out, &["--step", "0.1"]),
        3,
        &["connection source a.u is an input variable"],
    );
}

#[test]
fn an_initialization_exchange_that_never_settles_leaves_no_results_file() {
    // a.k = 2·b.k and b.k = 2·a.k: every pass doubles the values.
    let dir = tempfile::tempdir().unwrap();
    let p = ssd(
        dir.path(),
        r#"      <ssd:Connection startElement="a" startConnector="twice_k" endElement="b" endConnector="k"/>
      <ssd:Connection startElement="b" startConnector="twice_k" endElement="a" endConnector="k"/>"#,
    );
    let out = dir.path().join("r.csv");
    fails_with(
        &run_args(&p, out.to_str().unwrap(), &["--step", "0.1"]),
        3,
        &["algebraic loop", "did not settle in 20 passes"],
    );
}

#[test]
fn algebraic_loop_between_feedthrough_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let p = ssd(
        dir.path(),
        "      <ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\" endConnector=\"u\"/>\n      <ssd:Connection startElement=\"b\" startConnector=\"y\" endElement=\"a\" endConnector=\"u\"/>",
    );
    fails_with(
        &run_args(&p, dir.path().join("r.csv").to_str().unwrap(), &["--step", "0.1"]),
        3,
        &["algebraic loop", "a.y → b.u", "b.y → a.u"],
    );
}

#[test]
fn missing_fmu_wrong_version_missing_binary_or_symbol() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = d.join("r.csv");
    let out = out.to_str().unwrap();
    let ssd_missing = d.join("m.ssd");
    std::fs::write(
        &ssd_missing,
        SSD_HEAD.replace(
            "source=\"fixture.fmu\"/>\n      <ssd:Component name=\"b\" source=\"fixture.fmu\"",
            "source=\"resources/gone.fmu\"",
        ) + "  </ssd:System>\n</ssd:SystemStructureDescription>\n",
    )
    .unwrap();
    fails_with(
        &run_args(ssd_missing.to_str().unwrap(), out, &["--step", "0.1", "--stop-time", "1"]),
        3,
        &["m.ssd:5", "component a: FMU file resources/gone.fmu not found"],
    );

    let v3 = make_fmu(
        &d.join("v3.fmu"),
        &fixture_xml().replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\""),
        Some(&fixture_so()),
    );
    fails_with(&run_args(v3.to_str().unwrap(), out, &[]), 3, &["v3.fmu", "fmiVersion is \"3.0\""]);

    let nobin = make_fmu(&d.join("nobin.fmu"), &fixture_xml(), None);
    fails_with(
        &run_args(nobin.to_str().unwrap(), out, &[]),
        3,
        &["nobin.fmu", "binaries/linux64/fixture.so is missing"],
    );

    // A real shared library that is not an FMU.
    let libm = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6"]
        .into_iter()
        .find(|p| Path::new(p).is_file())
        .expect("libm");
    let nosym = make_fmu(&d.join("nosym.fmu"), &fixture_xml(), Some(Path::new(libm)));
    fails_with(
        &run_args(nosym.to_str().unwrap(), out, &[]),
        3,
        &["nosym.fmu", "does not export the function fmi2GetTypesPlatform"],
    );

    let broken = make_fmu(
        &d.join("broken.fmu"),
        &fixture_xml().replace("</ModelVariables>", ""),
        Some(&fixture_so()),
    );
    fails_with(
        &run_args(broken.to_str().unwrap(), out, &[]),
        3,
        &["broken.fmu/modelDescription.xml:", "malformed XML"],
    );
}

#[test]
fn fmu_failures_during_the_run_keep_the_results() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let f = fmu.to_str().unwrap();
    let out = dir.path().join("r.csv");
    let o = out.to_str().unwrap();
    // fail_at = 0.3: the step from t = 0.2 reaches it and returns fmi2Error.
    fails_with(
        &run_args(f, o, &["--param", "fixture.fail_at=0.3"]),
        1,
        &["fixture: fmi2DoStep returned Error at t = 0.2", "fixture asked to fail at t = 0.3"],
    );
    let (_, rows) = read_csv(&out);
    assert_eq!(rows.iter().map(|r| r[0]).collect::<Vec<_>>(), vec![0.0, 0.1, 0.2]);

    fails_with(
        &run_args(f, o, &["--param", "fixture.discard_at=0.5"]),
        1,
        &["Discard", "last successful time 0.4"],
    );
    assert_eq!(read_csv(&out).1.len(), 5);

    fails_with(
        &run_args(f, o, &["--param", "fixture.panic_at=0.2"]),
        1,
        &["fmi2DoStep returned", "t = 0.1"],
    );

    fails_with(
        &run_args(f, o, &["--param", "fixture.nan_at=0.2", "--param", "fixture.u=1"]),
        1,
        &["fixture.x is NaN at t = 0.2"],
    );
    let (_, rows) = read_csv(&out);
    assert_eq!(rows.len(), 3);
    assert!(rows[2][1].is_nan(), "the NaN row is written before stopping");
}

#[test]
fn bad_options() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let f = fmu.to_str().unwrap();
    let out = dir.path().join("r.csv");
    let o = out.to_str().unwrap();
    fails_with(
        &run_args(f, o, &["--param", "fixture.nope=1"]),
        2,
        &["--param fixture.nope=1", "no variable fixture.nope"],
    );
    fails_with(&run_args(f, o, &["--param", "fixture.k=abc"]), 2, &["\"abc\" is not a valid Real"]);
    fails_with(&run_args(f, o, &["--param", "fixture.x=1"]), 2, &["output variable cannot be set"]);
    fails_with(
        &run_args(f, o, &["--record", "nothing.*"]),
        2,
        &["--record nothing.*: no variable matches"],
    );
    fails_with(&run_args(f, o, &["--step", "-0.1"]), 2, &["step size must be positive"]);
    fails_with(&["run", f, "--algorithm", "newton"], 2, &["invalid value 'newton'"]);
    let ssv = dir.path().join("bad.ssv");
    std::fs::write(&ssv, "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\">\n<ssv:Parameters>\n<ssv:Parameter name=\"fixture.k\"><ssv:Real value=\"two\"/></ssv:Parameter>\n</ssv:Parameters>\n</ssv:ParameterSet>\n").unwrap();
    fails_with(
        &run_args(f, o, &["--parameter-set", ssv.to_str().unwrap()]),
        3,
        &["bad.ssv:3", "parameter fixture.k", "\"two\" is not a valid Real"],
    );
}

#[test]
fn an_fmu_that_allows_one_instance_is_not_instantiated_twice() {
    let dir = tempfile::tempdir().unwrap();
    let xml = once_per_process_xml();
    make_fmu(&dir.path().join("fixture.fmu"), &xml, Some(&fixture_so()));
    let text = format!("{SSD_HEAD}  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"1\"/>\n</ssd:SystemStructureDescription>\n");
    let p = dir.path().join("once.ssd");
    std::fs::write(&p, text).unwrap();
    fails_with(
        &run_args(
            p.to_str().unwrap(),
            dir.path().join("r.csv").to_str().unwrap(),
            &["--step", "0.1"],
        ),
        3,
        &["fixture.fmu", "canBeInstantiatedOnlyOncePerProcess", "a, b"],
    );
}

#[test]
fn fmu_messages_are_forwarded_with_instance_and_status_unless_quiet() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu(dir.path());
    let f = fmu.to_str().unwrap();
    let out = dir.path().join("r.csv");
    let o = out.to_str().unwrap();
    let err = fails_with(&run_args(f, o, &["--param", "fixture.fail_at=0.3"]), 1, &[]);
    // The FMU's own message, through the C logger shim, then the master's error that repeats it.
    let logged = err.lines().position(|l| {
        l.starts_with("[fixture] Error") && l.contains("fixture asked to fail at t = 0.3")
    });
    let reported =
        err.lines().position(|l| l.starts_with("error: fixture: fmi2DoStep returned Error"));
    assert!(logged.is_some() && reported.is_some() && logged < reported, "{err}");
    let quiet = fails_with(&run_args(f, o, &["--param", "fixture.fail_at=0.3", "--quiet"]), 1, &[]);
    // Only the error under --quiet, which ends with the FMU's last log lines.
    let block: Vec<&str> = quiet.lines().skip(1).collect();
    assert_eq!(block[0], "  last log lines of fixture:", "{quiet}");
    assert!(block[1..].iter().all(|l| l.starts_with("    [fixture] ")), "{quiet}");
    assert!(
        quiet.starts_with(
            "error: fixture: fmi2DoStep returned Error at t = 0.2: fixture asked to fail"
        ),
        "{quiet}"
    );
}

#[test]
fn inspect_reports_bad_files_too() {
    let dir = tempfile::tempdir().unwrap();
    let junk = dir.path().join("junk.fmu");
    std::fs::write(&junk, "not an FMU").unwrap();
    fails_with(&["inspect", junk.to_str().unwrap()], 3, &["junk.fmu", "not a zip archive"]);
    // inspect reads the model description only: an FMU without a binary can still be described.
    let nobin = make_fmu(&dir.path().join("nobin.fmu"), &fixture_xml(), None);
    let o = cli(&["inspect", nobin.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("twice_k"));
}

#[test]
fn deeply_nested_xml_is_refused_with_the_file_and_line() {
    // 300,000 nested elements used to overflow the stack and abort the process.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.csv");
    let out = out.to_str().unwrap();
    let deep = format!("{}{}", "<x>".repeat(300_000), "</x>".repeat(300_000));
    let p = ssd(dir.path(), &deep);
    fails_with(
        &run_args(&p, out, &["--step", "0.1"]),
        3,
        &["SystemStructure.ssd:9: <x> is nested 257 elements deep, more than the limit of 256"],
    );
    let md = fixture_xml().replacen("</ModelVariables>", &format!("</ModelVariables>\n{deep}"), 1);
    let fmu = make_fmu(&dir.path().join("deep.fmu"), &md, Some(&fixture_so()));
    fails_with(
        &run_args(fmu.to_str().unwrap(), out, &[]),
        3,
        &["deep.fmu/modelDescription.xml:", "nest more than 256 deep"],
    );
}
